"""Faces moved far from the origin, for the tests: the WKT moved, and check_mesh.py judging a mesh
of a moved face. check_mesh.py sums polygon areas as products about the origin, which far from it
lose more than its 1e-9 tolerance, so the face and the mesh are moved back before it judges them."""
import os
import re
import sys
import tempfile

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def shift_wkt(text, dx, dy):
    """The WKT with every point (x y) moved by (dx, dy)."""
    return re.sub(rf"({NUMBER})\s+({NUMBER})", lambda m: f"{float(m.group(1)) + dx!r} {float(m.group(2)) + dy!r}", text)


def check_moved(check, wkt, off, dx, dy):
    """check(wkt, off) on both moved back by (dx, dy)."""
    tmp = tempfile.mkdtemp()
    back_wkt, back_off = os.path.join(tmp, "back.wkt"), os.path.join(tmp, "back.off")
    open(back_wkt, "w").write(shift_wkt(open(wkt, encoding="latin-1").read(), -dx, -dy))
    words = open(off).read().split()
    nv, nf = int(words[1]), int(words[2])
    points = [f"{float(words[4 + 3 * i]) - dx!r} {float(words[5 + 3 * i]) - dy!r} {words[6 + 3 * i]}" for i in range(nv)]
    rest = words[4 + 3 * nv:]
    faces, k = [], 0
    for _ in range(nf):
        n = int(rest[k])
        faces.append(" ".join(rest[k:k + n + 1]))
        k += n + 1
    open(back_off, "w").write(f"OFF\n{nv} {nf} 0\n" + "\n".join(points + faces) + "\n")
    return check(back_wkt, back_off)
