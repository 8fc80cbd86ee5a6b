#!/usr/bin/env python3
"""The CLI contract (doc/cli.md): exit codes, `error:` messages, outputs and the JSON report.

usage: test_cli.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import re
import os
import subprocess
import sys
import tempfile
from script_checks import check, finish, without_progress

BIN, DATA = sys.argv[1], sys.argv[2]
TMP = tempfile.mkdtemp()


def run(*args, stdin=None, progress=False):
    """The exit status, stdout and stderr (without its progress lines unless `progress`)."""
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr if progress else without_progress(p.stderr)


def wkt(name, text):
    path = os.path.join(TMP, name + ".wkt")
    with open(path, "w") as f:
        f.write(text)
    return path


def data(name):
    return os.path.join(DATA, name + ".wkt")


def out(name):
    return os.path.join(TMP, name)


# Success: every output format, the report, the summary.
for ext in ("off", "obj", "ply", "vtk", "vtu"):
    rc, so, se = run(data("letter_E"), "--size", "0.5", "--output", out("e." + ext))
    check(f"writes .{ext}", rc == 0 and os.path.getsize(out("e." + ext)) > 0, f"rc={rc} {se}")
check("summary on stdout", "224 quads" in so, so)
rc, so, se = run(data("letter_E"), "--size", "0.5", "--output", out("e.off"), "--report", out("e.json"), "--svg",
                 out("e.svg"), "--quiet")
check("quiet prints nothing", rc == 0 and so == "", so)

# Progress: Info lines on stderr once a run has taken a second (how many depends on the
# machine's speed, their form does not), none with --quiet.
big = wkt("big_square", "POLYGON((0 0, 1500 0, 1500 1500, 0 1500, 0 0))")
rc, so, se = run(big, "--size", "1", "--no-smooth", "--output", out("big.ply"), progress=True)
info = [l for l in se.splitlines() if l.startswith("Info: ")]
check("progress lines are Info: STAGE N % (T s), T >= 1",
      rc == 0 and all(re.fullmatch(r"Info: [a-z_]+ \d{1,3} % \((\d+\.\d) s\)", l) and float(l.split("(")[1].split()[0]) >= 1.0
                      for l in info) and len(info) == len(se.splitlines()), se)
rc, so, se = run(big, "--size", "1", "--no-smooth", "--output", out("big.ply"), "--quiet", progress=True)
check("quiet shows no progress", rc == 0 and se == "", se)
r = json.load(open(out("e.json")))
for key in ("status", "eps_deg", "holes", "vertices", "type_sum", "max_angle_deviation_deg", "corner_solver",
            "intervals", "nodes", "quads", "quality", "seconds"):
    check(f"report has {key}", key in r, key)
v = r["vertices"][3]
for key in ("loop", "index", "x", "y", "angle_deg", "type", "alpha", "virtual"):
    check(f"vertex has {key}", key in v, key)
check("vertex 3 of E is a CORNER", v["type"] == "CORNER" and v["alpha"] == -1 and v["index"] == 3, v)
check("type sum", r["type_sum"] == 4 and r["holes"] == 0, r["type_sum"])
check("solver status", r["corner_solver"]["status"] == "optimal" and r["corner_solver"]["seconds"] >= 0, r["corner_solver"])
q = r["quality"]
check("quality", q["structured"] is True and q["inverted"] == 0 and len(q["scaled_jacobian"]["histogram_0_to_1"]) == 10
      and q["scaled_jacobian"]["min"] == 1.0, q)
check("stage seconds", all(k in r["seconds"] for k in ("classify", "assign_corners", "fill", "meshing_total")), r["seconds"])
check("counts", r["nodes"] == 285 and r["quads"] == 224, (r["nodes"], r["quads"]))
check("svg written", open(out("e.svg")).read().startswith("<svg"), "")
off = open(out("e.off")).read().split()
check("OFF counts", off[0] == "OFF" and off[1] == "285" and off[2] == "224", off[:3])

# A hole: meshed, and the report places it.
rc, so, se = run(wkt("frame", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 4 6, 6 6, 6 4, 4 4))"), "--size", "0.5",
                 "--output", out("f.off"), "--report", out("f.json"))
f = json.load(open(out("f.json"))) if rc == 0 else {}
check("frame with a hole", rc == 0 and f["holes"] == 1 and [l["type_sum"] for l in f["loops"]] == [4, -4]
      and f["loops"][1]["origin"] == [8, 8], (rc, se, f.get("loops")))

# A face with a true arc (curve WKT).
rc, so, se = run(wkt("arc", "CURVEPOLYGON (COMPOUNDCURVE ((0 0, 8 0), CIRCULARSTRING (8 0, 10 2, 8 4), (8 4, 0 4, 0 0)))"),
                 "--size", "0.4", "--output", out("arc.off"), "--report", out("arc.json"))
check("CURVEPOLYGON", rc == 0 and json.load(open(out("arc.json")))["features"][0]["source"] == "user", (rc, se))
rc, so, se = run(wkt("badarc", "CURVEPOLYGON (CIRCULARSTRING (0 0, 1 1, 2 2, 0 0))"), "--size", "0.4", "--output", out("x.off"))
check("bad CURVEPOLYGON", rc == 2 and se.startswith("error: WKT, line 1, column 15: the CIRCULARSTRING of ring 0 has 4 points"), (rc, se))

# Options.
rc, so, se = run(data("hexagon"), "--size", "0.5", "--output", out("h.off"), "--classifier", "angle")
check("angle classifier fails on hexagon", rc == 3 and se.startswith("error: corner assignment (angle)"), se)
rc, so, se = run(data("hexagon"), "--size", "0.5", "--output", out("h.off"), "--classifier", "restricted", "--report", out("h.json"))
check("restricted classifier on hexagon", rc == 0, se)
rc, so, se = run(data("hexagon"), "--size", "0.5", "--output", out("h.off"), "--vertex-type", "0=SIDE", "--vertex-type",
                 "3=SIDE", "--report", out("h.json"))
h = json.load(open(out("h.json")))
types = {x["index"]: x["type"] for x in h["vertices"]}
check("--vertex-type", rc == 0 and types[0] == "SIDE" and types[3] == "SIDE" and h["vertices"][0]["fixed"], types)
rc, so, se = run(data("rect"), "--size", "0.5", "--output", out("r.off"), "--intervals", "0=5", "--report", out("r.json"))
rr = json.load(open(out("r.json")))
check("--intervals", rc == 0 and rr["intervals"]["edges"][0]["intervals"] == 5 and rr["intervals"]["edges"][2]["intervals"] == 5, se)
rc, so, se = run(data("v_notch_50"), "--size", "0.4", "--output", out("v.off"), "--no-smooth", "--report", out("v.json"))
check("--no-smooth", rc == 0 and json.load(open(out("v.json")))["smoothing"]["enabled"] is False, se)
rc, so, se = run(data("rect"), "--size", "0.5", "--output", out("r.off"), "--eps", "20", "--report", out("r.json"))
check("--eps in report", rc == 0 and json.load(open(out("r.json")))["eps_deg"] == 20, se)
rc, so, se = run(data("ellipse_96"), "--size", "0.3", "--output", out("c.off"), "--composite-tolerance", "0.05",
                 "--report", out("c.json"))
c = json.load(open(out("c.json")))
check("--composite-tolerance", rc == 0 and c["composite_tolerance"] == 0.05 and len(c["composite_dropped"]) > 0 and
      all(d[0] == 0 and 0 <= d[1] < 96 for d in c["composite_dropped"]) and 0 < c["composite_max_deviation"] <= 0.05 and
      len(c["vertices"]) + len(c["composite_dropped"]) == 96, c.get("composite_dropped"))

# Bad input: exit 2, message naming the problem.
bad = {
    "bad_bowtie": "error: self-intersection: outer boundary edge 0 (0, 0)-(4, 4) crosses outer boundary edge 2",
    "bad_empty": "error: WKT, line 1, column 9: the POLYGON is empty",
    "bad_garbage": "error: WKT, line 1, column 1: the input is a THIS; only POLYGON, CURVEPOLYGON, MULTIPOLYGON and GEOMETRYCOLLECTION are read",
    "bad_hole_outside": "error: hole 1 lies outside the outer boundary",
}
for name, message in bad.items():
    rc, so, se = run(data(name), "--size", "0.5", "--output", out("x.off"))
    check(name, rc == 2 and se.startswith(message), f"rc={rc} {se}")
cases = {
    "nan": ("POLYGON ((0 0, 1 0, nan 1, 0 0))", 2, "error: WKT, line 1, column 21: ring 0, point 2: 'nan' is not a finite number"),
    "two_points": ("POLYGON ((0 0, 1 0, 1 0, 0 0))", 2, "error: outer boundary has 2 distinct vertices"),
    "collinear": ("POLYGON ((0 0, 1 0, 2 0, 0 0))", 2, "error: outer boundary has zero area"),
    "linestring": ("LINESTRING (0 0, 1 1)", 2, "error: WKT, line 1, column 1: the input is a LINESTRING; only POLYGON, CURVEPOLYGON, MULTIPOLYGON and GEOMETRYCOLLECTION are read"),
    "broken": ("POLYGON ((0 0, 1 0, 1 1", 2, "error: WKT, line 1, column 24: expected ',' or ')', got the end of the text"),
    "hole_crossing": ("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (8 4, 12 4, 12 6, 8 6, 8 4))", 2, "error: hole 1 is not strictly inside the outer boundary"),
    "triangle": ("POLYGON ((0 0, 6 0, 3 5, 0 0))", 3, "error: corner assignment (optimal): the admissible types"),
    # Models: each polygon named.
    "model_overlap": ("MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((1 1, 3 1, 3 3, 1 3, 1 1)))", 2,
                      "error: polygons 0 and 1 overlap; a model's polygons may share edges, not area"),
    "model_degenerate": ("MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((9 9, 9 9, 9 9, 9 9)))", 2,
                         "error: polygon 1: outer boundary has 1 distinct vertices"),
    "model_triangle": ("MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((2 0, 5 1, 2 2, 2 0)))", 3,
                       "error: face 1 (polygon 1): corner assignment (optimal): the admissible types"),
    "model_arcs_overlap": ("GEOMETRYCOLLECTION (POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0)), CURVEPOLYGON (CIRCULARSTRING (1 0, 3 0, 1 0)))", 2,
                           "error: polygons 0 and 1 overlap; a model's polygons may share edges, not area"),
}
for name, (text, code, message) in cases.items():
    rc, so, se = run(wkt(name, text), "--size", "0.5", "--output", out("x.off"), "--report", out("x.json"))
    check(name, rc == code and se.startswith(message), f"rc={rc} {se}")
    rep = json.load(open(out("x.json")))
    check(name + " error report", rep["status"] == "error" and rep["exit_code"] == code, rep)
    check(name + " leaves no mesh", not os.path.exists(out("x.off")), "")
# A model with arcs: a square and a disk beside it that touches it at one point.
rc, so, se = run(wkt("model_arcs", "GEOMETRYCOLLECTION (POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0)), CURVEPOLYGON (CIRCULARSTRING (2 1, 4 1, 2 1)))"),
                 "--size", "0.25", "--output", out("arcs.off"))
check("a model with arcs meshes", rc == 0 and so.startswith(out("model_arcs.wkt") + ": a model of 2 polygons, 2 faces,"), so + se)
rc, so, se = run(wkt("model", "MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((2 0, 4 0, 4 2, 2 2, 2 0)))"), "--size", "0.5",
                 "--output", out("m.off"), "--svg", out("m.svg"))
svg = open(out("m.svg")).read() if rc == 0 else ""
check("--svg with a model: a path per region, the curves, a legend", rc == 0 and svg.count('<path fill="#') == 2
      and ">polygon 0</text>" in svg and ">polygon 1</text>" in svg and ">32 quads</text>" in svg, se)
rc, so, se = run(wkt("dup", "POLYGON ((0 0, 2 0, 2 0, 2 1, 0 1, 0 0))"), "--size", "0.5", "--output", out("d.off"))
check("repeated vertex warning", rc == 0 and "warning: outer boundary: vertex 2 repeats vertex 1 (2, 0); merged" in se, se)

# --keep-going: the triangle of "model_triangle" is left out, named, and the square meshed.
rc, so, se = run(wkt("model_triangle", cases["model_triangle"][0]), "--size", "0.5", "--output", out("k.msh"), "--report", out("k.json"),
                 "--keep-going")
k = json.load(open(out("k.json"))) if rc == 0 else {}
check("--keep-going", rc == 0 and k["left_out"] == 1 and k["quads"] == 16 and k["face_reports"][0]["left_out"] is None
      and k["face_reports"][1]["left_out"].startswith("corner assignment (optimal)")
      and se.startswith("warning: face 1 (polygon 1) left out (--keep-going): corner assignment (optimal): the admissible types")
      and "(1 left out)" in so, f"rc={rc} {se} {so}")
# A plate whose triangular hole needs a virtual corner on the ring it shares with the triangle
# that fills it: refused by name, or, with --keep-going, the plate left out and the program
# solved again over the triangle alone.
plug = wkt("plug", "MULTIPOLYGON (((0 0, 6 0, 6 6, 0 6, 0 0), (2 2, 2 4, 4 3, 2 2)), "
                   "((2 2, 4 3, 2 4, 2 2), (2.5 2.75, 2.5 3.25, 3 3.25, 3 2.75, 2.5 2.75)))")
virtual = "it puts a virtual vertex on an edge it shares with another face, from (2, 2); split that edge at the corner, or mesh the faces apart"
rc, so, se = run(plug, "--size", "0.25", "--output", out("p.msh"))
check("virtual vertex on a shared edge", rc == 3 and se == f"error: face 0 (polygon 0): {virtual}\n", f"rc={rc} {se}")
rc, so, se = run(plug, "--size", "0.25", "--output", out("p.msh"), "--report", out("p.json"), "--keep-going")
p = json.load(open(out("p.json"))) if rc == 0 else {}
check("--keep-going past a virtual vertex on a shared edge", rc == 0 and p["left_out"] == 1 and p["face_reports"][0]["left_out"] == virtual
      and p["face_reports"][0]["quads"] == 0 and p["quads"] == p["face_reports"][1]["quads"] > 0
      and f"warning: face 0 (polygon 0) left out (--keep-going): {virtual}\n" in se, f"rc={rc} {se}")

# Bad usage: exit 2.
usage = [
    ([data("rect"), "--output", out("x.off")], "error: --size is required"),
    ([data("rect"), "--size", "0.5"], "error: --output is required"),
    ([data("rect"), "--size", "abc", "--output", out("x.off")], "error: --size needs a number"),
    ([data("rect"), "--size", "-1", "--output", out("x.off")], "error: the element size must be a finite positive number"),
    ([data("rect"), "--size", "0.5", "--output", out("x.stl")], "error: --output must end in .off, .obj, .ply, .vtk, .vtu, .msh or .exo"),
    ([data("rect"), "--size", "0.5", "--output", out("x.ply"), "--binary"], "error: --binary is for a .msh or .vtk output"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--frobnicate"], "error: unknown option --frobnicate"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--classifier", "best"], "error: --classifier must be"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--composite-tolerance", "-1"],
     "error: --composite-tolerance needs a distance of at least 0 (0: off), got '-1'"),
    ([data("tomb_arc"), "--size", "0.5", "--output", out("x.off"), "--composite-tolerance", "0.1"],
     "error: the composite tolerance applies to polygons; a face with arcs is meshed on its arcs"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--vertex-type", "1=PEAK"], "error: --vertex-type: 'PEAK'"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--vertex-type", "9=SIDE"], "error: fixed vertex type: ring 0 has no vertex 9"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--layers", "3"], "error: --layers is for a sweep: give --extrude or --revolve"),
    ([data("rect"), "--size", "0.5", "--output", out("x.off"), "--extrude", "1"], "error: a sweep's hexahedra are written as .msh, .vtk, .vtu or .exo, got '"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--extrude", "0"], "error: --extrude needs a finite nonzero height, got '0'"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--revolve", "z", "90"],
     "error: --revolve needs the axis x or y, then the angle in degrees; got 'z'"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--revolve", "y", "361"], "error: --revolve needs an angle in (0, 360] degrees, got '361'"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--extrude", "1", "--revolve", "y", "90"],
     "error: one sweep a run: --extrude and --revolve were both given, or one twice"),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--revolve", "y", "90"],
     "error: the mesh touches the axis of revolution (x = 0) at node "),
    ([data("rect"), "--size", "0.5", "--output", out("x.msh"), "--threads", "-1"], "error: --threads needs a whole number of at least 0, got '-1'"),
    ([os.path.join(TMP, "missing.wkt"), "--size", "0.5", "--output", out("x.off")], "error: cannot read"),
    ([data("rect"), "--size", "0.5", "--output", os.path.join(TMP, "no", "such", "dir.off")], "error: cannot write"),
]
for args, message in usage:
    rc, so, se = run(*args)
    check(" ".join(args[1:]), rc == 2 and se.startswith(message), f"rc={rc} {se}")

finish()
