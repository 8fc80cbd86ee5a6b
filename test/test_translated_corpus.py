#!/usr/bin/env python3
"""The public corpus moved far from the origin meshes as it does at the origin (issue 8): survey
coordinates (5e5, 5e6) and (1e8, 1e8). Every case gives the same exit code; a mesh has the same
nodes, quads and vertex types, the same minimum scaled Jacobian (to 0.02), every node where the
origin's mesh has it (to 1e-6 of the size) where neither untangling nor smoothing ran, and it
passes the independent checker.

usage: test_translated_corpus.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

BIN, DATA = sys.argv[1], sys.argv[2]
sys.path.insert(0, DATA)
from check_mesh import check, parse_off  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from moved_check import check_moved, shift_wkt  # noqa: E402

TMP = tempfile.mkdtemp()
failures, passed = [], 0


def mesh(wkt, size, name, extra):
    off, rep = os.path.join(TMP, name + ".off"), os.path.join(TMP, name + ".json")
    p = subprocess.run([BIN, wkt, "--size", repr(size), "--output", off, "--report", rep, "--quiet", *extra],
                       capture_output=True, timeout=300)
    report = json.load(open(rep)) if os.path.exists(rep) else {}
    return p.returncode, off, report


for case in json.load(open(os.path.join(DATA, "index.json"))):
    source = os.path.join(DATA, case["file"])
    text = open(source, encoding="latin-1").read()
    for extra in ([], ["--no-smooth"]):
        rc0, off0, rep0 = mesh(source, case["size"], "origin", extra)
        for dx, dy in ((5e5, 5e6), (1e8, 1e8)):
            name = f"{case['name']} at ({dx:g}, {dy:g}){' ' + extra[0] if extra else ''}"
            moved = os.path.join(TMP, "moved.wkt")
            open(moved, "w").write(shift_wkt(text, dx, dy))
            rc, off, rep = mesh(moved, case["size"], "moved", extra)
            if rc != rc0:
                failures.append(f"{name}: exit {rc}, at the origin {rc0}")
                continue
            if rc != 0:
                passed += 1
                continue
            V0, F0 = parse_off(off0)
            V, F = parse_off(off)
            types0 = [v["type"] for v in rep0["vertices"]]
            types = [v["type"] for v in rep["vertices"]]
            if F != F0 or len(V) != len(V0) or types != types0:
                failures.append(f"{name}: {len(V)} nodes, {len(F)} quads, against {len(V0)}, {len(F0)}"
                                f"{'' if types == types0 else ', other vertex types'}")
                continue
            # The fill interpolates, so its nodes move with the input's rounding; the untangler's
            # pattern search and smoothing's stopping rule take discrete steps that rounding can
            # tip, and are judged by the quality they reach.
            worst = max(max(abs(a[0] + dx - b[0]), abs(a[1] + dy - b[1])) for a, b in zip(V0, V))
            exact = bool(extra) and rep0["untangling"]["inverted_before"] == 0
            quality = abs(rep["quality"]["scaled_jacobian"]["min"] - rep0["quality"]["scaled_jacobian"]["min"])
            result = check_moved(check, moved, off, dx, dy)
            if (exact and worst > 1e-6 * case["size"]) or quality > 0.02 or result["failures"]:
                failures.append(f"{name}: nodes moved by {worst / case['size']:.2e} of the size, minimum scaled Jacobian "
                                f"by {quality:.3f}; {result['failures']}")
                continue
            passed += 1

print(f"{passed} passed, {len(failures)} failed")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
