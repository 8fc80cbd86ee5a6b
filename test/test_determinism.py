#!/usr/bin/env python3
"""Determinism: the same input gives byte-identical output, run after run and at any thread
count. Faces (straight, with holes, with true arcs, an O-grid) and models (polygons, and arcs
shared between faces) are meshed three times each, the models on 1, 2 and 5 threads; every mesh
file and the report without its timings (and a model's thread count) must be the same bytes each time.

usage: test_determinism.py SUBMAP_BINARY CORPUS_DIR MODELS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
from script_checks import check, finish

BIN, DATA, MODELS = sys.argv[1], sys.argv[2], sys.argv[3]
TMP = tempfile.mkdtemp()


def untimed(x):
    """The report without what may differ: its timings, and the threads a model ran on."""
    if isinstance(x, dict):
        return {k: untimed(v) for k, v in x.items() if k not in ("seconds", "threads")}
    return [untimed(v) for v in x] if isinstance(x, list) else x


def run(wkt, size, threads, tag):
    """The bytes of the .msh and .vtu, and the report without its seconds."""
    out = {}
    for ext in ("msh", "vtu"):
        path, report = os.path.join(TMP, f"{tag}.{ext}"), os.path.join(TMP, f"{tag}.json")
        p = subprocess.run([BIN, wkt, "--size", size, "--threads", str(threads), "--output", path,
                            "--report", report, "--quiet"], capture_output=True, text=True, timeout=300)
        if p.returncode != 0:
            return None, p.stderr
        out[ext] = open(path, "rb").read()
        out["report"] = json.dumps(untimed(json.load(open(report))), sort_keys=True)
    return out, ""


CASES = [  # (input, size, thread counts)
    (os.path.join(DATA, "letter_E.wkt"), "0.25", [1, 1, 1]),
    (os.path.join(DATA, "plate_square_hole.wkt"), "0.25", [1, 1, 1]),
    (os.path.join(DATA, "ring_100.wkt"), "0.4", [1, 1, 1]),
    (os.path.join(DATA, "bone_arcs.wkt"), "0.2", [1, 1, 1]),
    (os.path.join(MODELS, "cells_with_inclusions.wkt"), "0.125", [1, 2, 5]),
    (os.path.join(MODELS, "pin_in_lug.wkt"), "0.25", [1, 2, 5]),
]
for wkt, size, threads in CASES:
    name = os.path.basename(wkt)
    first, error = run(wkt, size, threads[0], "first")
    check(f"{name} meshes", first is not None, error)
    if first is None:
        continue
    for i, t in enumerate(threads[1:], 2):
        again, error = run(wkt, size, t, "again")
        check(f"{name} run {i} ({t} threads) meshes", again is not None, error)
        if again is None:
            continue
        for key in ("msh", "vtu", "report"):
            check(f"{name} run {i} ({t} threads): the same {key}", again[key] == first[key],
                  f"{len(again[key])} vs {len(first[key])} bytes")

finish()
