#!/usr/bin/env python3
"""Runs the copied public corpus through run_corpus.py (the independent checker) and fails
unless every case meets what this release promises (doc/limits in README):
  - cases outside `template` and `holes`: valid, with optimal corners; `error` cases clean;
  - `template` and `holes` cases: a valid mesh (their corners are not checked against the
    oracle, which knows neither templates nor how the turning splits between loops);
  - a case with `sj_min_at_least` (test/real): a minimum scaled Jacobian at least that, a guard
    on which corners the face gets (set below the value measured when it was added);
  - nothing crashes or times out.

usage: check_corpus.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

binary, corpus = sys.argv[1], sys.argv[2]
runner = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run_corpus.py")
index = {c["name"]: c for c in json.load(open(os.path.join(corpus, "index.json")))}
report = os.path.join(tempfile.mkdtemp(), "corpus.json")
subprocess.run([sys.executable, runner, corpus, "--bin", binary, "--json", report], check=True, stdout=subprocess.DEVNULL)
rows = json.load(open(report))["rows"]

failures = []
for row in rows:
    tags = set(index[row["name"]]["tags"])
    verdict = row["verdict"]
    clean_refusal = row["rc"] in (2, 3) and (verdict.startswith("ok: clean refusal") or verdict.startswith("FAIL rc=") and "error:" in verdict)
    if row["expect"] == "error":
        ok = verdict.startswith("clean error")
    elif row["expect"] == "either":
        ok = verdict.startswith("valid") or clean_refusal
    elif "template" in tags or "holes" in tags:
        ok = verdict.startswith("valid")
    else:
        ok = verdict == "valid" and row.get("max_dev") is not None and row["max_dev"] <= row["oracle_dev"] + 1e-6
    floor = index[row["name"]].get("sj_min_at_least")
    if ok and floor is not None and not (row.get("sj_min") is not None and row["sj_min"] >= floor):
        ok, verdict = False, f"{verdict}, min SJ {row.get('sj_min')} below {floor}"
    if not ok:
        failures.append(f"{row['name']}: {verdict}")
print(f"{len(rows) - len(failures)} passed, {len(failures)} failed")
for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
