#!/usr/bin/python3
"""The .msh output read back by Gmsh itself (Debian's python3-gmsh): MSH 4.1, ASCII and binary,
with a physical surface for the face and a physical curve per boundary loop.

usage: test_msh.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

import gmsh

BIN, DATA = sys.argv[1], sys.argv[2]
TMP = tempfile.mkdtemp()
failures = []
passed = 0


def check(name, condition, detail=""):
    global passed
    if condition:
        passed += 1
    else:
        failures.append(f"{name}: {detail}")


SIZES = {c["name"]: c["size"] for c in json.load(open(os.path.join(DATA, "index.json")))}


def mesh(case, out, *extra):
    report = os.path.join(TMP, case + ".json")
    p = subprocess.run([BIN, os.path.join(DATA, case + ".wkt"), "--size", repr(SIZES[case] / 2), "--output", out,
                        "--report", report, "--quiet", *extra], capture_output=True, text=True, timeout=120)
    check(f"{case} {out} exit", p.returncode == 0, p.stderr)
    return json.load(open(report)) if p.returncode == 0 else None


def read(path):
    """What Gmsh reads: physical groups with names, elements by type, nodes."""
    gmsh.clear()
    gmsh.open(path)
    groups = {(d, t): gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups()}
    types, _, element_nodes = gmsh.model.mesh.getElements()
    elements = {int(t): [list(map(int, n[i:i + (4 if t == 3 else 2)])) for i in range(0, len(n), 4 if t == 3 else 2)]
                for t, n in zip(types, element_nodes)}
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): (coords[3 * i], coords[3 * i + 1]) for i, t in enumerate(tags)}
    per_group = {}
    for d, t in groups:
        count = 0
        for e in gmsh.model.getEntitiesForPhysicalGroup(d, t):
            et, _, _ = gmsh.model.mesh.getElements(d, e)
            count += sum(len(gmsh.model.mesh.getElements(d, e)[1][i]) for i in range(len(et)))
        per_group[(d, t)] = count
    return groups, elements, nodes, per_group


def area(q, nodes):
    return 0.5 * sum(nodes[q[i]][0] * nodes[q[(i + 1) % 4]][1] - nodes[q[(i + 1) % 4]][0] * nodes[q[i]][1]
                     for i in range(4))


gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
# A face with a hole, and an O-grid (its hole is a loop of the same mesh).
for case in ("plate_square_hole", "ring_100"):
    ascii_path, binary_path = os.path.join(TMP, case + ".msh"), os.path.join(TMP, case + "_bin.msh")
    r = mesh(case, ascii_path)
    mesh(case, binary_path, "--binary")
    if r:
        with open(ascii_path, "rb") as f:
            check(f"{case} ASCII header", f.read(30).startswith(b"$MeshFormat\n4.1 0 8\n"))
        with open(binary_path, "rb") as f:
            check(f"{case} binary header", f.read(30).startswith(b"$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n"))
        got = [read(p) for p in (ascii_path, binary_path)]
        groups, elements, nodes, per_group = got[0]
        check(f"{case} physical groups", groups == {(2, 1): case, (1, 1): "outer boundary", (1, 2): "hole 1"}, str(groups))
        check(f"{case} quads", len(elements.get(3, [])) == r["quads"], f"{len(elements.get(3, []))} against {r['quads']}")
        check(f"{case} nodes", len(nodes) == r["nodes"], f"{len(nodes)} against {r['nodes']}")
        # Every border edge of the quads is a line of a boundary curve, and no other edge is.
        count = {}
        for q in elements.get(3, []):
            for i in range(4):
                e = tuple(sorted((q[i], q[(i + 1) % 4])))
                count[e] = count.get(e, 0) + 1
        border = {e for e, c in count.items() if c == 1}
        lines = {tuple(sorted(l)) for l in elements.get(1, [])}
        check(f"{case} lines are the border", lines == border and len(elements.get(1, [])) == len(border),
              f"{len(lines)} lines, {len(border)} border edges")
        check(f"{case} elements per group", per_group[(2, 1)] == r["quads"] and per_group.get((1, 1), 0) + per_group.get((1, 2), 0) == len(border)
              and per_group.get((1, 2), 0) > 0, str(per_group))
        check(f"{case} quads counter-clockwise", all(area(q, nodes) > 0 for q in elements.get(3, [])))
        check(f"{case} binary reads as ASCII", got[1] == got[0])

gmsh.finalize()

print(f"{passed} checks passed, {len(failures)} failed")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
