#!/usr/bin/python3
"""submap_2() against Gmsh's transfinite mesher on the n x n square (10^6 quads by default), side
by side in one run, each in a fresh process (as a user runs them): Gmsh's `generate(2)` time,
and the CLI's report (the meshing stages, then the Surface_mesh build), `--no-smooth` as a
transfinite mesh has no smoothing. Results: doc/benchmarks.md. Needs Debian's python3-gmsh (run
with /usr/bin/python3).

usage: gmsh_transfinite.py SUBMAP_BINARY [N] [RUNS]
       gmsh_transfinite.py --gmsh N      (one Gmsh run: prints its seconds and quads)
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import gmsh



def gmsh_seconds(n):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.add("square")
    p = [gmsh.model.geo.addPoint(x, y, 0) for x, y in ((0, 0), (n, 0), (n, n), (0, n))]
    lines = [gmsh.model.geo.addLine(p[i], p[(i + 1) % 4]) for i in range(4)]
    s = gmsh.model.geo.addPlaneSurface([gmsh.model.geo.addCurveLoop(lines)])
    for c in lines:
        gmsh.model.geo.mesh.setTransfiniteCurve(c, n + 1)
    gmsh.model.geo.mesh.setTransfiniteSurface(s)
    gmsh.model.geo.mesh.setRecombine(2, s)
    gmsh.model.geo.synchronize()
    start = time.perf_counter()
    gmsh.model.mesh.generate(2)
    seconds = time.perf_counter() - start
    quads = len(gmsh.model.mesh.getElementsByType(3)[0])
    gmsh.finalize()
    return seconds, quads


if sys.argv[1] == "--gmsh":
    print(*gmsh_seconds(int(sys.argv[2])))
    sys.exit(0)
BIN = sys.argv[1]
N = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
RUNS = int(sys.argv[3]) if len(sys.argv) > 3 else 3
TMP = tempfile.mkdtemp()
wkt = os.path.join(TMP, "square.wkt")
with open(wkt, "w") as f:
    f.write(f"POLYGON ((0 0, {N} 0, {N} {N}, 0 {N}, 0 0))\n")
print(f"{'gmsh 2D s':>10} {'submap_2 s':>11} {'+ Surface_mesh s':>17} {'ratio':>6}  (gmsh / submap_2, gmsh / with Surface_mesh)")
for _ in range(RUNS):
    g, quads = subprocess.run([sys.executable, __file__, "--gmsh", str(N)], check=True, capture_output=True,
                              text=True).stdout.split()
    g = float(g)
    report = os.path.join(TMP, "report.json")
    subprocess.run([BIN, wkt, "--size", "1", "--no-smooth", "--output", os.path.join(TMP, "mesh.ply"), "--report", report,
                    "--quiet"], check=True)
    s = json.load(open(report))["seconds"]
    ours, built = s["meshing_total"], s["meshing_total"] + s["surface_mesh"]
    print(f"{g:>10.3f} {ours:>11.3f} {built:>17.3f} {g / ours:>6.2f} {g / built:>6.2f}   {quads} quads")
