#!/usr/bin/env python3
"""Every stage of the submap CLI against the number of holes: nx x ny plates (pitch 1) with a
round hole (a 16-gon of radius 0.3) in each cell, at size 0.12 without smoothing, 1 to 10,000
holes by default, the best of R runs per stage (milliseconds, from the JSON report's
"seconds"). Results: doc/benchmarks.md.

usage: holes_scaling.py SUBMAP_BINARY [R] [NXxNY ...]
"""
import json
import math
import os
import subprocess
import sys
import tempfile

BIN = sys.argv[1]
RUNS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
PLATES = [tuple(int(n) for n in a.split("x")) for a in sys.argv[3:]] or [(1, 1), (10, 10), (25, 20), (50, 40), (100, 40), (100, 100)]
STAGES = ["validate", "classify", "match_features", "assign_corners", "parameterize_sides", "assign_intervals",
          "discretize", "fill", "untangle", "measure_quality", "check"]
TMP = tempfile.mkdtemp()


def plate(nx, ny):
    rings = [f"(0 0,{nx} 0,{nx} {ny},0 {ny},0 0)"]
    for j in range(ny):
        for i in range(nx):
            hole = [(i + 0.5 + 0.3 * math.cos(-math.pi * t / 8), j + 0.5 + 0.3 * math.sin(-math.pi * t / 8)) for t in range(16)]
            rings.append("(" + ",".join(f"{x!r} {y!r}" for x, y in hole + hole[:1]) + ")")
    return "POLYGON(" + ",".join(rings) + ")\n"


print("| holes | quads | " + " | ".join(STAGES) + " | meshing_total |")
print("|" + "---:|" * (len(STAGES) + 3))
for nx, ny in PLATES:
    wkt = os.path.join(TMP, f"plate_{nx}x{ny}.wkt")
    with open(wkt, "w") as f:
        f.write(plate(nx, ny))
    best, quads = {}, 0
    for _ in range(RUNS):
        report = os.path.join(TMP, "report.json")
        subprocess.run([BIN, wkt, "--size", "0.12", "--no-smooth", "--output", os.path.join(TMP, "mesh.msh"), "--report", report,
                        "--quiet"], check=True)
        with open(report) as f:
            r = json.load(f)
        quads = r["quads"]
        for k, v in r["seconds"].items():
            best[k] = min(best.get(k, v), v)
    cells = [f"{nx * ny:,}", f"{quads:,}"] + [f"{1e3 * best.get(k, 0):.2f}" for k in STAGES] + [f"{1e3 * best['meshing_total']:.0f}"]
    print("| " + " | ".join(cells) + " |", flush=True)
