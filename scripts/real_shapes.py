#!/usr/bin/python3
"""A corpus of real planar outlines nobody in the project drew, to measure the mesher on.

usage (with /usr/bin/python3: it needs Debian's python3-fonttools and python3-gmsh):
  real_shapes.py generate OUTDIR
      writes OUTDIR/NAME.wkt and OUTDIR/index.json (the corpus format of
      ../shared/tools/run_corpus.py), the same bytes on every run:
      - glyph outlines (A-Z, a-z, 0-9) of six installed fonts: each outer contour with the holes
        directly inside it is one POLYGON, in font units; quadratic (and cubic) Bezier segments
        are flattened so that each piece turns by at most 10 degrees and is within 0.2% of the
        em of the curve; on-curve points are kept as the font gives them. Size em/50.
      - every surface of the purely planar (z = 0, no volume) 2D examples of Gmsh (gmsh-doc):
        a POLYGON of the boundary (lines kept, curves flattened as above with 0.2% of the
        face's bounding-box diagonal), and, when every curve is a line or a circular arc, a
        CURVEPOLYGON with true arcs (tag "arcs"). Size: median of the characteristic lengths
        the .geo gives the face's points, else 1/30 of the bounding-box diagonal.
      Every face is checked (simple rings, no ring touching another, holes inside the outer
      ring and not nested) before it is written; skipped faces are reported on stderr.
  real_shapes.py summarize RUN.json [--errors WARN.json]
      a markdown table per group (glyphs by font, gmsh polyline, gmsh arcs) of the --json output
      of run_corpus.py; with the --json output of `warnings`, refusals are bucketed on the full
      error message and faces meshed with a worse corner assignment are counted.
  real_shapes.py composite OUTDIR --factor F [--bin build/bin/submap] [--check check_mesh.py]
                [--json OUT.json]
      what --composite-tolerance (F times each face's size) buys on the POLYGON faces: each is
      meshed with the option; where the composite face's mesh is kept, that mesh is judged by
      check_mesh.py against the polygon without the dropped vertices, every dropped vertex's
      distance from the edge that replaced it is measured against the tolerance, and the face is
      meshed without the option for comparison, as is every face refused with it (elsewhere the
      two runs are the same). A table
      per group: faces meshed off and on, median min SJ off and on, faces gained.
  real_shapes.py warnings OUTDIR [--bin build/bin/submap] [--json OUT.json]
      runs the CLI on every face (timeout 60 s) and lists the faces whose run warns that the best
      corner assignment did not mesh.
Standard library, fontTools and gmsh only.
"""
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from fractions import Fraction

FONT_DIR_LIB = "/usr/share/fonts/truetype/liberation2"
FONT_DIR_FREE = "/usr/share/fonts/truetype/freefont"
FONTS = [("liberation_sans", FONT_DIR_LIB + "/LiberationSans-Regular.ttf"),
         ("liberation_serif", FONT_DIR_LIB + "/LiberationSerif-Regular.ttf"),
         ("liberation_mono", FONT_DIR_LIB + "/LiberationMono-Regular.ttf"),
         ("free_sans", FONT_DIR_FREE + "/FreeSans.ttf"),
         ("free_serif", FONT_DIR_FREE + "/FreeSerif.ttf"),
         ("free_mono", FONT_DIR_FREE + "/FreeMono.ttf")]
CHARS = [chr(c) for c in range(ord("A"), ord("Z") + 1)] + [chr(c) for c in range(ord("a"), ord("z") + 1)] + \
        [chr(c) for c in range(ord("0"), ord("9") + 1)]
GMSH_DOC = "/usr/share/doc/gmsh-doc/doc/gmsh"
GMSH_TREES = ["demos", "tutorial"]
MAX_TURN_DEG = 10.0
CHORD_REL = 0.002          # of the em (glyphs) or of the face's bounding-box diagonal (gmsh)
GMSH_TIMEOUT = 180
RUN_TIMEOUT = 60
WORSE_CORNERS = "warning: the best corner assignment did not mesh"
REFUSAL_PREFIXES = [("corner assignment", "corner assignment"), ("interval assignment", "interval assignment"),
                    ("interior fill", "interior fill"),
                    ("the structured mesh failed the self-check", "self-check"),
                    ("at element size", "at element size")]


def warn(msg):
    sys.stderr.write(msg + "\n")


# ------------------------------------------------------------------------------- geometry

def num(x):
    """A coordinate as WKT text: an integer where the value is one, else the float's repr."""
    x = float(x)
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def signed_area(ring):
    n = len(ring)
    return 0.5 * sum(ring[i][0] * ring[(i + 1) % n][1] - ring[(i + 1) % n][0] * ring[i][1] for i in range(n))


def orient(a, b, c):
    """Sign of the turn a, b, c; decided exactly (with fractions) when the float is in doubt."""
    l = (b[0] - a[0]) * (c[1] - a[1])
    r = (b[1] - a[1]) * (c[0] - a[0])
    d = l - r
    if abs(d) > 1e-12 * (abs(l) + abs(r)) and d != 0:
        return 1 if d > 0 else -1
    fa = [Fraction(v) for v in a]
    fb = [Fraction(v) for v in b]
    fc = [Fraction(v) for v in c]
    d = (fb[0] - fa[0]) * (fc[1] - fa[1]) - (fb[1] - fa[1]) * (fc[0] - fa[0])
    return (d > 0) - (d < 0)


def on_segment(p, a, b):
    """p, known collinear with a b, lies on the closed segment a b."""
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def segments_meet(a, b, c, d):
    """The closed segments a b and c d share a point."""
    o1, o2, o3, o4 = orient(a, b, c), orient(a, b, d), orient(c, d, a), orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return ((o1 == 0 and on_segment(c, a, b)) or (o2 == 0 and on_segment(d, a, b)) or
            (o3 == 0 and on_segment(a, c, d)) or (o4 == 0 and on_segment(b, c, d)))


def point_in_ring(p, ring):
    """1 strictly inside, 0 on the boundary, -1 outside (crossing number, exact orientation)."""
    inside = False
    n = len(ring)
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        if orient(a, b, p) == 0 and on_segment(p, a, b):
            return 0
        if (a[1] > p[1]) != (b[1] > p[1]):
            o = orient(a, b, p)
            if (o > 0) == (b[1] > a[1]):
                inside = not inside
    return 1 if inside else -1


def ring_inside(ring, other):
    """Whether ring lies inside other, judged at its first vertex that is not on other."""
    for p in ring:
        s = point_in_ring(p, other)
        if s != 0:
            return s > 0
    return False


def first_crossing(rings):
    """The first pair of boundary segments of a face that meet where they should not (adjacent
    segments of a ring may share their common vertex only), as text; None if there is none."""
    segs = []
    for r, ring in enumerate(rings):
        n = len(ring)
        for k in range(n):
            a, b = ring[k], ring[(k + 1) % n]
            segs.append((min(a[0], b[0]), max(a[0], b[0]), min(a[1], b[1]), max(a[1], b[1]), r, k, a, b))
    segs.sort(key=lambda s: (s[0], s[4], s[5]))
    for i, s in enumerate(segs):
        x0, x1, y0, y1, r, k, a, b = s
        for t in segs[i + 1:]:
            if t[0] > x1:
                break
            if t[3] < y0 or t[2] > y1:
                continue
            r2, k2, c, d = t[4], t[5], t[6], t[7]
            n = len(rings[r])
            if r == r2 and (k2 == (k + 1) % n or k == (k2 + 1) % n):
                # adjacent: they share one vertex; they must not fold back onto each other
                if k2 == (k + 1) % n:
                    p, q, w = a, b, d
                else:
                    p, q, w = c, d, b
                if orient(p, q, w) == 0 and ((w[0] - q[0]) * (p[0] - q[0]) + (w[1] - q[1]) * (p[1] - q[1])) > 0:
                    return "ring %d folds back at vertex %d %s" % (r, (k + 1) % n, fmt_pt(q))
                continue
            if segments_meet(a, b, c, d):
                return "ring %d edge %d %s-%s meets ring %d edge %d %s-%s" % (
                    r, k, fmt_pt(a), fmt_pt(b), r2, k2, fmt_pt(c), fmt_pt(d))
    return None


def fmt_pt(p):
    return "(%s %s)" % (num(p[0]), num(p[1]))


def validate_face(rings):
    """None if the face (outer ring first, then holes; no closing points) is fit to be written,
    else the reason it is not."""
    for r, ring in enumerate(rings):
        if len(ring) < 3:
            return "ring %d has %d vertices" % (r, len(ring))
        if signed_area(ring) == 0:
            return "ring %d has zero area" % r
        for k in range(len(ring)):
            if ring[k] == ring[(k + 1) % len(ring)]:
                return "ring %d repeats vertex %d" % (r, k)
    crossing = first_crossing(rings)
    if crossing:
        return crossing
    for r in range(1, len(rings)):
        if not ring_inside(rings[r], rings[0]):
            return "hole %d is not inside the outer ring" % r
        for q in range(1, len(rings)):
            if q != r and ring_inside(rings[r], rings[q]):
                return "hole %d is inside hole %d" % (r, q)
    return None


def nest(contours):
    """Faces from closed contours by nesting depth (even = outer): a list of (outer index, [hole
    indices]) in the order of the outer contours."""
    n = len(contours)
    inside = [[j != i and ring_inside(contours[i], contours[j]) for j in range(n)] for i in range(n)]
    depth = [sum(row) for row in inside]
    faces = [(i, []) for i in range(n) if depth[i] % 2 == 0]
    where = {i: f for f, (i, _) in enumerate(faces)}
    orphans = []
    for i in range(n):
        if depth[i] % 2 == 0:
            continue
        parents = [j for j in range(n) if inside[i][j] and depth[j] == depth[i] - 1 and depth[j] % 2 == 0]
        if not parents:
            orphans.append(i)
            continue
        j = min(parents, key=lambda j: (abs(signed_area(contours[j])), j))
        faces[where[j]][1].append(i)
    return faces, orphans


def oriented(ring, ccw):
    return list(ring) if (signed_area(ring) > 0) == ccw else list(reversed(ring))


def polygon_wkt(rings):
    return "POLYGON (" + ", ".join(
        "(" + ", ".join(num(p[0]) + " " + num(p[1]) for p in ring + [ring[0]]) + ")" for ring in rings) + ")\n"


def pieces_for_n(ctrl, n, blossom):
    """The n sub-curves (control points) of a Bezier curve split at uniform parameters."""
    return [blossom(ctrl, k / n, (k + 1) / n) for k in range(n)]


def leg_angle(u, v):
    """Angle in degrees between two vectors (0 if either is zero)."""
    nu, nv = math.hypot(*u), math.hypot(*v)
    if nu == 0 or nv == 0:
        return 0.0
    c = (u[0] * v[0] + u[1] * v[1]) / (nu * nv)
    s = (u[0] * v[1] - u[1] * v[0]) / (nu * nv)
    return abs(math.degrees(math.atan2(s, c)))


def dist_to_line(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    L = math.hypot(dx, dy)
    if L == 0:
        return math.hypot(p[0] - a[0], p[1] - a[1])
    return abs((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / L


def blossom(ctrl, u, v):
    """Control points of the part [u, v] of a quadratic or cubic Bezier curve (de Casteljau)."""
    def at(ts):
        pts = list(ctrl)
        for t in ts:
            pts = [((1 - t) * pts[i][0] + t * pts[i + 1][0], (1 - t) * pts[i][1] + t * pts[i + 1][1])
                   for i in range(len(pts) - 1)]
        return pts[0]
    deg = len(ctrl) - 1
    out = []
    for i in range(deg + 1):
        out.append(at([u] * (deg - i) + [v] * i))
    return out


def flatten_bezier(ctrl, tol):
    """Points after the first of a Bezier curve flattened into the fewest uniform pieces that
    each turn by at most MAX_TURN_DEG and stay within tol of their chord; the last point is the
    curve's own end point."""
    for n in range(1, 257):
        subs = pieces_for_n(ctrl, n, blossom)
        ok = True
        for q in subs:
            turn = sum(leg_angle((q[i + 1][0] - q[i][0], q[i + 1][1] - q[i][1]),
                                 (q[i + 2][0] - q[i + 1][0], q[i + 2][1] - q[i + 1][1])) for i in range(len(q) - 2))
            if len(q) == 3:
                err = dist_to_line(q[1], q[0], q[2]) / 2          # exact for a quadratic
            else:
                err = max(dist_to_line(p, q[0], q[-1]) for p in q[1:-1])  # a bound for a cubic
            if turn > MAX_TURN_DEG + 1e-9 or err > tol:
                ok = False
                break
        if ok:
            break
    return [q[-1] for q in subs[:-1]] + [ctrl[-1]]


# ---------------------------------------------------------------------------------- glyphs

def glyph_contours(font, name, tol):
    from fontTools.pens.basePen import BasePen

    class FlatPen(BasePen):
        def __init__(self, glyphset):
            super().__init__(glyphset)
            self.contours, self.cur = [], None

        def _moveTo(self, pt):
            self._finish()
            self.cur = [tuple(pt)]

        def _lineTo(self, pt):
            self.cur.append(tuple(pt))

        def _qCurveToOne(self, pt1, pt2):
            self.cur += flatten_bezier([self.cur[-1], tuple(pt1), tuple(pt2)], tol)

        def _curveToOne(self, pt1, pt2, pt3):
            self.cur += flatten_bezier([self.cur[-1], tuple(pt1), tuple(pt2), tuple(pt3)], tol)

        def _closePath(self):
            self._finish()

        def _endPath(self):
            self._finish()

        def _finish(self):
            if self.cur:
                self.contours.append(self.cur)
            self.cur = None

    gs = font.getGlyphSet()
    pen = FlatPen(gs)
    gs[name].draw(pen)
    pen._finish()
    out = []
    for c in pen.contours:
        ring = []
        for p in c:
            p = (int(p[0]) if float(p[0]).is_integer() else float(p[0]),
                 int(p[1]) if float(p[1]).is_integer() else float(p[1]))
            if not ring or ring[-1] != p:
                ring.append(p)
        while len(ring) > 1 and ring[-1] == ring[0]:
            ring.pop()
        if len(ring) >= 3 and signed_area(ring) != 0:
            out.append(ring)
    return out


def glyph_cases(outdir):
    from fontTools.ttLib import TTFont
    cases = []
    for family, path in FONTS:
        font = TTFont(path)
        em = font["head"].unitsPerEm
        cmap = font.getBestCmap()
        tol = CHORD_REL * em
        for ch in CHARS:
            label = ("lc_" + ch) if ch.islower() else ch
            base = "%s_%s" % (family, label)
            if ord(ch) not in cmap:
                warn("skip %s: no glyph for %r" % (base, ch))
                continue
            contours = glyph_contours(font, cmap[ord(ch)], tol)
            faces, orphans = nest(contours)
            for i in orphans:
                warn("skip %s contour %d: a hole with no outer contour around it" % (base, i))
            for f, (o, holes) in enumerate(faces):
                name = base if len(faces) == 1 else "%s_%d" % (base, f + 1)
                rings = [oriented(contours[o], True)] + [oriented(contours[h], False) for h in holes]
                bad = validate_face(rings)
                if bad:
                    warn("skip %s: %s" % (name, bad))
                    continue
                tags = ["real", "glyph", family] + (["holes"] if holes else [])
                cases.append(({"name": name, "file": name + ".wkt", "size": float(em) / 50.0, "expect": "mesh",
                               "tags": tags}, polygon_wkt(rings)))
    return cases


# ------------------------------------------------------------------------------------ gmsh

def gmsh_dump(geo, out_json):
    """Runs in a child process (a .geo may be slow, or exit): the boundary of every surface of
    GEO, sampled, with its characteristic lengths, as JSON in OUT_JSON."""
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    os.chdir(os.path.dirname(os.path.abspath(geo)))
    res = {"skip": None, "faces": []}
    try:
        gmsh.open(os.path.basename(geo))
    except Exception as e:
        res["skip"] = "gmsh cannot open it: %s" % e
        json.dump(res, open(out_json, "w"))
        return
    m = gmsh.model
    if m.getEntities(3):
        res["skip"] = "a 3D model (%d volumes)" % len(m.getEntities(3))
    elif not m.getEntities(2):
        res["skip"] = "no surface"
    else:
        zs = [m.getValue(0, t, [])[2] for _, t in m.getEntities(0)]
        if any(z != 0 for z in zs):
            res["skip"] = "not in the plane z = 0 (a point at z = %g)" % max(zs, key=abs)
    if res["skip"]:
        json.dump(res, open(out_json, "w"))
        gmsh.finalize()
        return
    # characteristic lengths at points, from the unrolled geometry
    lc = {}
    tmpd = tempfile.mkdtemp()
    try:
        un = os.path.join(tmpd, "m.geo_unrolled")
        gmsh.write(un)
        text = open(un).read()
        var = {k: float(v) for k, v in re.findall(r"^(cl__\d+)\s*=\s*([-+0-9.eE]+)\s*;", text, re.M)}
        for tag, body in re.findall(r"^Point\((\d+)\)\s*=\s*\{([^}]*)\}", text, re.M):
            f = [s.strip() for s in body.split(",")]
            if len(f) >= 4:
                v = var.get(f[3])
                if v is None:
                    try:
                        v = float(f[3])
                    except ValueError:
                        v = None
                if v is not None and 0 < v < 1e21:
                    lc[int(tag)] = v
    except Exception:
        pass
    finally:
        shutil.rmtree(tmpd, ignore_errors=True)

    def xy(v):
        return [float(v[0]), float(v[1])]

    for _, s in m.getEntities(2):
        face = {"tag": s, "problems": [], "loops": [], "lc": []}
        res["faces"].append(face)
        bb = m.getBoundingBox(2, s)
        diag = math.hypot(bb[3] - bb[0], bb[4] - bb[1])
        face["diag"] = diag
        tol = CHORD_REL * diag
        bnd = m.getBoundary([(2, s)], combined=False, oriented=True)
        seen = set()
        pieces = []
        for _, sc in bnd:
            c = abs(sc)
            if c in seen:
                face["problems"].append("curve %d appears twice in the boundary (a seam or an embedded curve)" % c)
                continue
            seen.add(c)
            ty = m.getType(1, c)
            ends = [t for _, t in m.getBoundary([(1, c)], combined=False, oriented=False)]
            lo, hi = m.getParametrizationBounds(1, c)
            t0, t1 = float(lo[0]), float(hi[0])
            if not (math.isfinite(t0) and math.isfinite(t1)) or abs(t1 - t0) > 1e12 or t1 <= t0 or \
                    ty in ("Discrete curve", "Partition curve", "Unknown"):
                face["problems"].append("curve %d of type %s has no usable parametrization" % (c, ty))
                continue
            if len(ends) == 2:
                pa, pb = ends
            elif len(ends) == 1:
                pa = pb = ends[0]
            else:
                pa = pb = None
            A = xy(m.getValue(0, pa, [])) if pa is not None else xy(m.getValue(1, c, [t0]))
            B = xy(m.getValue(0, pb, [])) if pb is not None else xy(m.getValue(1, c, [t1]))
            for tag in (pa, pb):
                if tag is not None and tag in lc:
                    face["lc"].append([tag, lc[tag]])
            ea, eb = xy(m.getValue(1, c, [t0])), xy(m.getValue(1, c, [t1]))
            if math.hypot(ea[0] - A[0], ea[1] - A[1]) > 1e-6 * diag or math.hypot(eb[0] - B[0], eb[1] - B[1]) > 1e-6 * diag:
                face["problems"].append("curve %d (%s): its parametrization does not start and end at its points" % (c, ty))
                continue
            closed = pa == pb
            if ty == "Line":
                pts = [A, B]
                arc = None
            else:
                def P(t):
                    return xy(m.getValue(1, c, [t]))

                def D(t):
                    return xy(m.getDerivative(1, c, [t]))
                pts = [A]

                def rec(ta, tb, pa_, pb_, depth, min_depth):
                    tm = 0.5 * (ta + tb)
                    pm = P(tm)
                    ok = depth >= min_depth and depth < 18
                    if ok:
                        ok = (leg_angle(D(ta), D(tb)) <= MAX_TURN_DEG and
                              leg_angle((pm[0] - pa_[0], pm[1] - pa_[1]), (pb_[0] - pm[0], pb_[1] - pm[1])) <= MAX_TURN_DEG and
                              max(dist_to_line(P(ta + (tb - ta) * k / 4.0), pa_, pb_) for k in (1, 2, 3)) <= tol)
                    if ok or depth >= 18:
                        pts.append(pb_)
                        return
                    rec(ta, tm, pa_, pm, depth + 1, min_depth)
                    rec(tm, tb, pm, pb_, depth + 1, min_depth)
                rec(t0, t1, A, B, 0, 2 if closed else 0)
                pts[-1] = B
                # a circular arc? (the circle through its ends and its middle carries every sample)
                arc = None
                M = P(0.5 * (t0 + t1))
                if closed:
                    cx, cy, r = (A[0] + M[0]) / 2, (A[1] + M[1]) / 2, math.hypot(A[0] - M[0], A[1] - M[1]) / 2
                else:
                    cc = circumcenter(A, M, B)
                    cx, cy, r = (cc[0], cc[1], math.hypot(A[0] - cc[0], A[1] - cc[1])) if cc else (0, 0, 0)
                if r > 0 and all(abs(math.hypot(q[0] - cx, q[1] - cy) - r) <= 1e-7 * r
                                 for q in [P(t0 + (t1 - t0) * k / 16.0) for k in range(1, 16)]):
                    arc = {"mid": M, "full": closed}
            if sc < 0:
                A, B, pa, pb = B, A, pb, pa
                pts = pts[::-1]
            if math.hypot(A[0] - B[0], A[1] - B[1]) == 0 and not closed:
                continue  # a degenerate curve
            pieces.append({"curve": sc, "type": ty, "pa": pa, "pb": pb, "a": A, "b": B, "pts": pts, "arc": arc})
        # chain the oriented curves into loops
        used = [False] * len(pieces)
        for i in range(len(pieces)):
            if used[i]:
                continue
            used[i] = True
            loop = [pieces[i]]
            if pieces[i]["pa"] != pieces[i]["pb"] or pieces[i]["pa"] is None:
                while loop[-1]["pb"] != loop[0]["pa"]:
                    nxt = [j for j in range(len(pieces)) if not used[j] and pieces[j]["pa"] == loop[-1]["pb"]]
                    if not nxt:
                        face["problems"].append("the boundary does not close at point %s" % loop[-1]["pb"])
                        break
                    if len(nxt) > 1:
                        face["problems"].append("loops touch at point %s" % loop[-1]["pb"])
                    used[nxt[0]] = True
                    loop.append(pieces[nxt[0]])
            face["loops"].append(loop)
    json.dump(res, open(out_json, "w"))
    gmsh.finalize()


def circumcenter(a, b, c):
    bx, by = b[0] - a[0], b[1] - a[1]
    cx, cy = c[0] - a[0], c[1] - a[1]
    d = 2.0 * (bx * cy - by * cx)
    if d == 0:
        return None
    b2, c2 = bx * bx + by * by, cx * cx + cy * cy
    return (a[0] + (cy * b2 - by * c2) / d, a[1] + (bx * c2 - cx * b2) / d)


def curve_wkt(loops):
    """CURVEPOLYGON of loops of pieces (already oriented): one COMPOUNDCURVE per ring, a full
    circle as a CIRCULARSTRING ring of its own."""
    def p(q):
        return num(q[0]) + " " + num(q[1])
    rings = []
    for loop in loops:
        if len(loop) == 1 and loop[0]["arc"] and loop[0]["arc"]["full"]:
            pc = loop[0]
            rings.append("CIRCULARSTRING (%s, %s, %s)" % (p(pc["a"]), p(pc["arc"]["mid"]), p(pc["a"])))
            continue
        parts, line = [], []
        for pc in loop:
            if pc["arc"]:
                if line:
                    parts.append("(" + ", ".join(p(q) for q in line) + ")")
                    line = []
                parts.append("CIRCULARSTRING (%s, %s, %s)" % (p(pc["a"]), p(pc["arc"]["mid"]), p(pc["b"])))
            else:
                if not line:
                    line = [pc["a"]]
                line.append(pc["b"])
        if line:
            parts.append("(" + ", ".join(p(q) for q in line) + ")")
        rings.append("COMPOUNDCURVE (" + ", ".join(parts) + ")")
    return "CURVEPOLYGON (" + ", ".join(rings) + ")\n"


def arc_circle(a, m, b):
    """Center, radius and signed sweep (> 0 counterclockwise) of the arc a -> b through m, as
    the reader takes it (a == b: the full circle with m opposite a, counterclockwise)."""
    if a == b:
        return ((a[0] + m[0]) / 2, (a[1] + m[1]) / 2), math.hypot(a[0] - m[0], a[1] - m[1]) / 2, 2 * math.pi
    c = circumcenter(a, m, b)
    r = math.hypot(a[0] - c[0], a[1] - c[1])
    u, w = (a[0] - m[0], a[1] - m[1]), (b[0] - m[0], b[1] - m[1])
    inscribed = math.atan2(abs(u[0] * w[1] - u[1] * w[0]), u[0] * w[0] + u[1] * w[1])
    ccw = orient(a, m, b) > 0
    return c, r, 2.0 * (math.pi - inscribed) * (1.0 if ccw else -1.0)


def piece_tangents(pc):
    """Unit directions of a piece at its start and at its end, in its direction of travel."""
    a, b = pc["a"], pc["b"]
    if not pc["arc"]:
        L = math.hypot(b[0] - a[0], b[1] - a[1])
        t = ((b[0] - a[0]) / L, (b[1] - a[1]) / L)
        return t, t
    c, r, sweep = arc_circle(a, pc["arc"]["mid"], b)
    sg = 1.0 if sweep > 0 else -1.0

    def tan(p):
        return (-sg * (p[1] - c[1]) / r, sg * (p[0] - c[0]) / r)
    return tan(a), tan(b)


def validate_arcs(loops):
    """None if the CURVEPOLYGON of these loops is fit to be written: no cusp (a piece leaving a
    vertex along the direction the previous one came in, so that exact arcs touch there), and
    the rings, with every arc sampled at 1 degree, pass validate_face."""
    for r, loop in enumerate(loops):
        if len(loop) < 2:
            continue
        for k in range(len(loop)):
            _, tin = piece_tangents(loop[k - 1])
            tout, _ = piece_tangents(loop[k])
            if leg_angle((-tin[0], -tin[1]), tout) < 1e-6:
                return "ring %d has a cusp (zero angle) at %s: its exact arcs touch there" % (r, fmt_pt(loop[k]["a"]))
    fine = []
    for loop in loops:
        ring = []
        for pc in loop:
            ring.append(tuple(pc["a"]))
            if pc["arc"]:
                c, rad, sweep = arc_circle(pc["a"], pc["arc"]["mid"], pc["b"])
                t0 = math.atan2(pc["a"][1] - c[1], pc["a"][0] - c[0])
                n = max(2, int(math.ceil(abs(math.degrees(sweep)))))
                for k in range(1, n):
                    t = t0 + sweep * k / n
                    ring.append((c[0] + rad * math.cos(t), c[1] + rad * math.sin(t)))
        fine.append(ring)
    bad = validate_face(fine)
    return ("with exact arcs, " + bad) if bad else None


def reverse_loop(loop):
    out = []
    for pc in reversed(loop):
        q = dict(pc)
        q["a"], q["b"], q["pa"], q["pb"], q["pts"] = pc["b"], pc["a"], pc["pb"], pc["pa"], pc["pts"][::-1]
        out.append(q)
    return out


def loop_polyline(loop):
    ring = []
    for pc in loop:
        for q in pc["pts"][:-1]:
            t = (q[0], q[1])
            if not ring or ring[-1] != t:
                ring.append(t)
    while len(ring) > 1 and ring[-1] == ring[0]:
        ring.pop()
    return ring


def canonical(rings):
    """Key of a face's geometry, independent of ring order, start vertex and orientation."""
    key = []
    for ring in rings:
        r = [(float("%.12g" % x), float("%.12g" % y)) for x, y in ring]
        if signed_area(r) < 0:
            r = r[::-1]
        k = r.index(min(r))
        key.append(tuple(r[k:] + r[:k]))
    return tuple(sorted(key))


def gmsh_cases(outdir, seen_keys):
    cases = []
    work = tempfile.mkdtemp(prefix="real_shapes_gmsh_")
    try:
        geos = []
        for tree in GMSH_TREES:
            shutil.copytree(os.path.join(GMSH_DOC, tree), os.path.join(work, tree))
        for root, dirs, files in os.walk(work):
            dirs.sort()
            for f in sorted(files):
                path = os.path.join(root, f)
                if f.endswith(".gz"):
                    import gzip
                    with gzip.open(path, "rb") as src, open(path[:-3], "wb") as dst:
                        dst.write(src.read())
                    f = f[:-3]
                    path = path[:-3]
                if f.endswith(".geo"):
                    geos.append(os.path.relpath(path, work))
        geos = sorted(set(geos))
        stems = {}
        for g in geos:
            stems.setdefault(os.path.basename(g)[:-4], []).append(g)
        for g in geos:
            stem = os.path.basename(g)[:-4]
            label = stem if len(stems[stem]) == 1 else os.path.dirname(g).replace("/", "_") + "_" + stem
            label = re.sub(r"[^A-Za-z0-9_]", "_", label)
            out = os.path.join(work, "dump.json")
            if os.path.exists(out):
                os.remove(out)
            try:
                subprocess.run([sys.executable, os.path.abspath(__file__), "_gmsh_dump", os.path.join(work, g), out],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=GMSH_TIMEOUT)
            except subprocess.TimeoutExpired:
                warn("skip gmsh %s: gmsh took more than %d s" % (g, GMSH_TIMEOUT))
                continue
            if not os.path.exists(out):
                warn("skip gmsh %s: gmsh failed on it" % g)
                continue
            res = json.load(open(out))
            if res["skip"]:
                warn("skip gmsh %s: %s" % (g, res["skip"]))
                continue
            for face in res["faces"]:
                name = "gmsh_%s_s%d" % (label, face["tag"])
                if face["problems"]:
                    warn("skip %s: %s" % (name, "; ".join(face["problems"])))
                    continue
                loops = face["loops"]
                polys = [loop_polyline(lp) for lp in loops]
                faces, orphans = nest(polys)
                if len(faces) != 1 or orphans:
                    warn("skip %s: its %d loops do not make one outer ring with holes" % (name, len(loops)))
                    continue
                o, holes = faces[0]
                if len(holes) != len(loops) - 1:
                    warn("skip %s: a loop is nested in a hole" % name)
                    continue
                order = [o] + holes
                loops = [loops[i] if (signed_area(polys[i]) > 0) == (k == 0) else reverse_loop(loops[i])
                         for k, i in enumerate(order)]
                rings = [loop_polyline(lp) for lp in loops]
                bad = validate_face(rings)
                if bad:
                    warn("skip %s: %s" % (name, bad))
                    continue
                key = canonical(rings)
                if key in seen_keys:
                    warn("skip %s: the same loops as %s" % (name, seen_keys[key]))
                    continue
                seen_keys[key] = name
                diag = face["diag"]
                size = diag / 30.0
                lcs = sorted(v for _, v in {t: v for t, v in face["lc"]}.items())
                if lcs:
                    med = statistics.median(lcs)
                    size = min(max(med, diag / 200.0), diag / 4.0)
                    if size != med:
                        warn("note %s: characteristic length %s clamped to %s (diagonal %s)" % (name, num(med), num(size), num(diag)))
                size = float(size)
                cases.append(({"name": name, "file": name + ".wkt", "size": size, "expect": "mesh",
                               "tags": ["real", "gmsh", "polyline"]}, polygon_wkt(rings)))
                curved = [pc for lp in loops for pc in lp if pc["type"] != "Line"]
                if not curved:
                    continue
                other = sorted({"%d (%s)" % (abs(pc["curve"]), pc["type"]) for pc in curved if not pc["arc"]})
                if other:
                    warn("no arcs version of %s: curves %s are not circular arcs" % (name, ", ".join(other)))
                    continue
                full_shared = [lp for lp in loops if len(lp) > 1 and any(pc["arc"]["full"] for pc in lp if pc["arc"])]
                if full_shared:
                    warn("no arcs version of %s: a full circle shares its loop" % name)
                    continue
                bad = validate_arcs(loops)
                if bad:
                    warn("no arcs version of %s: %s" % (name, bad))
                    continue
                cases.append(({"name": name + "_arcs", "file": name + "_arcs.wkt", "size": size, "expect": "mesh",
                               "tags": ["real", "gmsh", "arcs"]}, curve_wkt(loops)))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return cases


def generate(outdir):
    os.makedirs(outdir, exist_ok=True)
    cases = glyph_cases(outdir)
    nglyph = len(cases)
    cases += gmsh_cases(outdir, {})
    names = [c["name"].lower() for c, _ in cases]
    assert len(names) == len(set(names)), "duplicate names"
    for c, text in cases:
        with open(os.path.join(outdir, c["file"]), "w", newline="\n") as f:
            f.write(text)
    with open(os.path.join(outdir, "index.json"), "w", newline="\n") as f:
        json.dump([c for c, _ in cases], f, indent=1)
        f.write("\n")
    counts = {}
    for c, _ in cases:
        g = group_of(c["name"])
        counts[g] = counts.get(g, 0) + 1
    print("wrote %d faces to %s: %d glyph faces (%d with holes), %d gmsh faces" % (
        len(cases), outdir, nglyph, sum("holes" in c["tags"] for c, _ in cases), len(cases) - nglyph))
    for g in group_order(counts):
        print("  %-18s %d" % (g, counts[g]))


# ------------------------------------------------------------------------------- reporting

def group_of(name):
    if name.startswith("gmsh_"):
        return "gmsh arcs" if name.endswith("_arcs") else "gmsh polyline"
    for family, _ in FONTS:
        if name.startswith(family + "_"):
            return "glyph " + family
    return "other"


def group_order(groups):
    order = ["glyph " + f for f, _ in FONTS] + ["gmsh polyline", "gmsh arcs", "other"]
    return [g for g in order if g in groups]


def refusal_reason(msg):
    m = msg
    if m.startswith("FAIL rc=3:"):
        m = m[len("FAIL rc=3:"):]
    m = m.strip()
    for line in m.splitlines()[::-1]:
        if line.strip().startswith("error:"):
            m = line.strip()
            break
    if m.startswith("error:"):
        m = m[len("error:"):].strip()
    for prefix, label in REFUSAL_PREFIXES:
        if m.startswith(prefix):
            return label
    if msg.startswith("FAIL rc=3:") and len(msg) >= len("FAIL rc=3: ") + 100:
        return "truncated"   # run_corpus.py keeps the last 100 characters: use --errors
    return "other"


def summarize(run_json, errors_json=None):
    run = json.load(open(run_json))
    rows = run["rows"]
    full = {}
    if errors_json:
        for r in json.load(open(errors_json))["faces"]:
            full[r["name"]] = r
    groups = {}
    for r in rows:
        groups.setdefault(group_of(r["name"]), []).append(r)
    reasons = [label for _, label in REFUSAL_PREFIXES] + ["other", "truncated"]
    by_reason = {k: [] for k in reasons}
    invalid, crashes, otherfail, worse = [], [], [], []
    cols = ["group", "faces", "valid", "refused"] + ["ref: " + k for k in reasons] + \
           ["invalid", "crash", "other fail"] + (["worse corners"] if full else []) + \
           ["both meshed", "med SJmin ours", "med SJmin Gmsh", "ours >= Gmsh"]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for g in group_order(groups) + ["all"]:
        rs = rows if g == "all" else groups[g]
        valid = [r for r in rs if str(r.get("verdict", "")).startswith("valid")]
        refused = [r for r in rs if r.get("rc") == 3]
        cnt = {k: 0 for k in reasons}
        for r in refused:
            msg = full[r["name"]]["error"] if r["name"] in full and full[r["name"]].get("error") else r.get("verdict", "")
            k = refusal_reason(msg)
            cnt[k] += 1
            if g != "all":
                by_reason[k].append(r["name"])
        inv = [r for r in rs if str(r.get("verdict", "")).startswith("INVALID")]
        cr = [r for r in rs if r.get("rc") not in (0, 2, 3)]
        oth = [r for r in rs if r not in valid and r not in refused and r not in inv and r not in cr]
        if g != "all":
            invalid += inv
            crashes += cr
            otherfail += oth
        both = [r for r in valid if r.get("peer_sj_min") is not None and r.get("sj_min") is not None]
        ours = statistics.median([r["sj_min"] for r in both]) if both else None
        peer = statistics.median([r["peer_sj_min"] for r in both]) if both else None
        ge = sum(r["sj_min"] >= r["peer_sj_min"] - 1e-9 for r in both)
        vals = [g if g != "all" else "**all**", len(rs), len(valid), len(refused)] + [cnt[k] for k in reasons] + \
               [len(inv), len(cr), len(oth)]
        if full:
            w = [r["name"] for r in rs if full.get(r["name"], {}).get("worse_corners")]
            if g != "all":
                worse += w
            vals.append(len(w))
        vals += [len(both), "%.3f" % ours if ours is not None else "-", "%.3f" % peer if peer is not None else "-",
                 ("%d/%d" % (ge, len(both))) if both else "-"]
        out.append("| " + " | ".join(str(v) for v in vals) + " |")
    print("\n".join(out))
    print()
    for k in reasons:
        if by_reason[k]:
            names = by_reason[k]
            print("refused, %s (%d): %s%s" % (k, len(names), ", ".join(names[:15]), ", ..." if len(names) > 15 else ""))
    for label, lst in (("INVALID", invalid), ("CRASH", crashes), ("other failure", otherfail)):
        for r in lst:
            print("%s: %s rc=%s %s" % (label, r["name"], r.get("rc"), str(r.get("verdict", ""))[:160]))
    if full:
        print("meshed with a worse corner assignment (%d): %s" % (len(worse), ", ".join(worse)))
    for n in by_reason["other"][:15]:
        msg = full[n]["error"] if n in full and full[n].get("error") else \
            next(r.get("verdict", "") for r in rows if r["name"] == n)
        print("  other refusal %s: %s" % (n, msg[:160]))
    if by_reason["truncated"]:
        print("(run_corpus.py keeps only the last 100 characters of a message: pass --errors WARN.json, the --json "
              "output of the warnings subcommand, to bucket refusals by their first words)")


def warnings_run(outdir, binary, json_out=None):
    idx = json.load(open(os.path.join(outdir, "index.json")))
    tmp = tempfile.mkdtemp(prefix="real_shapes_warn_")
    off = os.path.join(tmp, "x.off")
    faces, hits = [], []
    try:
        for cs in idx:
            cmd = [binary, os.path.join(outdir, cs["file"]), "--size", repr(cs["size"]), "--output", off, "--quiet"]
            try:
                p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=RUN_TIMEOUT)
                rc, err = p.returncode, p.stderr.decode("utf-8", "replace")
            except subprocess.TimeoutExpired:
                rc, err = "timeout", ""
            lines = err.splitlines()
            w = [ln for ln in lines if ln.startswith(WORSE_CORNERS)]
            e = next((ln for ln in lines if ln.startswith("error:")), "")
            faces.append({"name": cs["name"], "rc": rc, "worse_corners": bool(w), "warnings": w, "error": e})
            if w:
                hits.append(cs["name"])
                print("%s: %s" % (cs["name"], w[0][:200]))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("faces meshed with a worse corner assignment: %d of %d" % (len(hits), len(idx)))
    if json_out:
        json.dump({"faces": faces}, open(json_out, "w"), indent=1)

def polygon_rings(wkt):
    """The rings of a POLYGON as point lists, without the closing point."""
    rings = []
    for body in re.findall(r"\(([^()]*)\)", wkt):
        pts = [tuple(float(c) for c in p.split()) for p in body.split(",")]
        rings.append(pts[:-1] if pts[0] == pts[-1] else pts)
    return rings


def segment_distance(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def run_cli(binary, wkt, size, extra, off, report):
    try:
        p = subprocess.run([binary, wkt, "--size", repr(size), "--output", off, "--report", report, "--quiet"] + extra,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=RUN_TIMEOUT)
    except subprocess.TimeoutExpired:
        return None
    r = json.load(open(report)) if os.path.exists(report) else {}
    return r if p.returncode == 0 and r.get("status") == "ok" else None


def composite_run(outdir, factor, binary, checker, json_out=None):
    idx = [cs for cs in json.load(open(os.path.join(outdir, "index.json"))) if "arcs" not in cs["tags"]]
    tmp = tempfile.mkdtemp(prefix="real_shapes_composite_")
    off, rep, reduced = (os.path.join(tmp, n) for n in ("x.off", "x.json", "reduced.wkt"))
    faces = []
    try:
        for cs in idx:
            wkt = os.path.join(outdir, cs["file"])
            tol = factor * cs["size"]
            on = run_cli(binary, wkt, cs["size"], ["--composite-tolerance", repr(tol)], off, rep)
            face = {"name": cs["name"], "group": group_of(cs["name"]), "on": on and on["quality"]["scaled_jacobian"]["min"]}
            dropped = on["composite_dropped"] if on else []
            face["dropped"] = len(dropped)
            if dropped:
                rings = polygon_rings(open(wkt).read())
                gone = set(map(tuple, dropped))
                kept = [[p for i, p in enumerate(r) if (l, i) not in gone] for l, r in enumerate(rings)]
                deviation = 0.0
                for l, r in enumerate(rings):
                    n = len(r)
                    for i in range(n):
                        if (l, i) not in gone:
                            continue
                        a, b = (i - 1) % n, (i + 1) % n
                        while (l, a) in gone:
                            a = (a - 1) % n
                        while (l, b) in gone:
                            b = (b + 1) % n
                        deviation = max(deviation, segment_distance(r[i], r[a], r[b]))
                face["deviation_rel"] = deviation / tol
                open(reduced, "w").write("POLYGON (" + ", ".join(
                    "(" + ", ".join("%r %r" % p for p in r + r[:1]) + ")" for r in kept) + ")\n")
                chk = subprocess.run([sys.executable, checker, reduced, off, "--json"], stdout=subprocess.PIPE)
                face["failures"] = json.loads(chk.stdout.decode())["failures"] if chk.stdout else ["checker failed"]
                plain = run_cli(binary, wkt, cs["size"], [], off, rep)
                face["off"] = plain and plain["quality"]["scaled_jacobian"]["min"]
            elif on is None:  # refused or out of time with the option; without it, the face alone
                plain = run_cli(binary, wkt, cs["size"], [], off, rep)
                face["off"] = plain and plain["quality"]["scaled_jacobian"]["min"]
            else:
                face["off"] = face["on"]
            faces.append(face)
            if dropped:
                print("%s: %s -> %.3f, %d vertices dropped, deviation %.2f of the tolerance%s" % (
                    cs["name"], "refused" if face["off"] is None else "%.3f" % face["off"], face["on"], len(dropped),
                    face["deviation_rel"], "" if not face["failures"] else ", INVALID: %s" % face["failures"]))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    groups = {}
    for f in faces:
        groups.setdefault(f["group"], []).append(f)
    print("\n| group | faces | meshed, off | meshed, on | median min SJ, off | median min SJ, on | composite kept | invalid |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    med = lambda fs, k: statistics.median([f[k] if f[k] is not None else 0.0 for f in fs])
    for g in group_order(groups) + ["all"]:
        fs = faces if g == "all" else groups[g]
        print("| %s | %d | %d | %d | %.3f | %.3f | %d | %d |" % (
            g, len(fs), sum(f["off"] is not None for f in fs), sum(f["on"] is not None for f in fs), med(fs, "off"),
            med(fs, "on"), sum(f["dropped"] > 0 for f in fs), sum(bool(f.get("failures")) or f.get("deviation_rel", 0) > 1 + 1e-9 for f in fs)))
    print("(a refused face counts as 0 in the medians)")
    if json_out:
        json.dump({"factor": factor, "faces": faces}, open(json_out, "w"), indent=1)


def arg(name, default=None):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cmd = sys.argv[1]
    if cmd == "generate":
        generate(sys.argv[2])
    elif cmd == "summarize":
        summarize(sys.argv[2], arg("--errors"))
    elif cmd == "composite":
        composite_run(sys.argv[2], float(arg("--factor", "0.1")), arg("--bin", "build/bin/submap"),
                      arg("--check", "../shared/tools/check_mesh.py"), arg("--json"))
    elif cmd == "warnings":
        warnings_run(sys.argv[2], arg("--bin", "build/bin/submap"), arg("--json"))
    elif cmd == "_gmsh_dump":
        gmsh_dump(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
