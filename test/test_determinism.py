#!/usr/bin/env python3
"""Determinism: the same input gives byte-identical output, run after run, at any thread count
and under any load. Faces (straight, with holes, with true arcs, an O-grid) and models (polygons,
and arcs shared between faces) are meshed three times each, the models on 1, 2 and 5 threads;
every mesh file and the report without its timings (and a model's thread count) must be the same
bytes each time. A glyph whose best corner assignment fails at the disjunctive interval
program's work limit is meshed alone and again beside a busy process per core: the budgets are
counted in work, not seconds.

usage: test_determinism.py SUBMAP_BINARY CORPUS_DIR MODELS_DIR REAL_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
from script_checks import check, finish

BIN, DATA, MODELS, REAL = sys.argv[1:5]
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


def busy():
    """A process spinning on every core."""
    return [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(os.cpu_count() or 2)]


# (input, size, thread counts; "loaded": the run beside busy(), a warning the runs must give)
CASES = [
    (os.path.join(DATA, "letter_E.wkt"), "0.25", [1, 1, 1], None),
    (os.path.join(DATA, "plate_square_hole.wkt"), "0.25", [1, 1, 1], None),
    (os.path.join(DATA, "ring_100.wkt"), "0.4", [1, 1, 1], None),
    (os.path.join(DATA, "bone_arcs.wkt"), "0.2", [1, 1, 1], None),
    (os.path.join(MODELS, "cells_with_inclusions.wkt"), "0.125", [1, 2, 5], None),
    (os.path.join(MODELS, "pin_in_lug.wkt"), "0.25", [1, 2, 5], None),
    (os.path.join(REAL, "free_sans_lc_m.wkt"), "20", [1, "loaded"],
     "the MIP solver did not finish within the work this solve may take"),
]
for wkt, size, threads, warning in CASES:
    name = os.path.basename(wkt)
    first, error = run(wkt, size, threads[0], "first")
    check(f"{name} meshes", first is not None, error)
    if first is None:
        continue
    if warning:
        check(f"{name}: the warning names the work limit", warning in first["report"], first["report"][-400:])
    for i, t in enumerate(threads[1:], 2):
        load = busy() if t == "loaded" else []
        try:
            again, error = run(wkt, size, 1 if load else t, "again")
        finally:
            for p in load:
                p.kill()
                p.wait()
        t = "1 thread, loaded" if load else f"{t} threads"
        check(f"{name} run {i} ({t}) meshes", again is not None, error)
        if again is None:
            continue
        for key in ("msh", "vtu", "report"):
            check(f"{name} run {i} ({t}): the same {key}", again[key] == first[key],
                  f"{len(again[key])} vs {len(first[key])} bytes")

finish()
