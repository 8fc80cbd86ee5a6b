#!/usr/bin/env python3
"""Peak memory of the submap CLI per quad, measured by /usr/bin/time -v (the maximum resident
set size), on n x n squares at size 1 without smoothing: 10^6 and 10^7 quads by default, each
written as .off (no vertex maps) and .vtk (with them). Results: doc/benchmarks.md.

usage: peak_memory.py SUBMAP_BINARY [N ...]
"""
import json
import os
import re
import subprocess
import sys
import tempfile

BIN = sys.argv[1]
SIDES = [int(n) for n in sys.argv[2:]] or [1000, 3163]
TMP = tempfile.mkdtemp()

print(f"{'quads':>12} {'output':>6} {'peak MB':>9} {'bytes/quad':>10} {'fill s':>7} {'surface_mesh s':>14} {'write s':>8}")
for n in SIDES:
    wkt = os.path.join(TMP, f"square_{n}.wkt")
    with open(wkt, "w") as f:
        f.write(f"POLYGON (({0} 0, {n} 0, {n} {n}, 0 {n}, 0 0))\n")
    for ext in ("off", "vtk"):
        out, report = os.path.join(TMP, "mesh." + ext), os.path.join(TMP, "report.json")
        p = subprocess.run(["/usr/bin/time", "-v", BIN, wkt, "--size", "1", "--no-smooth", "--output", out,
                            "--report", report, "--quiet"], capture_output=True, text=True)
        if p.returncode != 0:
            print(f"{n}: exit {p.returncode}: {p.stderr.strip()}")
            continue
        peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1)) * 1024
        r = json.load(open(report))
        s = r["seconds"]
        print(f"{r['quads']:>12} {ext:>6} {peak / 1e6:>9.0f} {peak / r['quads']:>10.1f} {s['fill']:>7.2f} "
              f"{s['surface_mesh']:>14.2f} {s['write']:>8.2f}")
        os.remove(out)
