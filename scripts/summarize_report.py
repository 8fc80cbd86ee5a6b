#!/usr/bin/env python3
"""One-screen summary of a submap JSON report (used by `make demo`)."""
import json
import sys

r = json.load(open(sys.argv[1]))
types = {}
for v in r["vertices"]:
    types[v["type"]] = types.get(v["type"], 0) + 1
q = r["quality"]["scaled_jacobian"]
print(f"vertices      {len(r['vertices'])}: " + ", ".join(f"{k} {types[k]}" for k in ("END", "SIDE", "CORNER", "REVERSAL") if k in types))
print(f"type sum      {r['type_sum']} (holes {r['holes']}), max angle deviation {r['max_angle_deviation_deg']:.2f} deg")
print(f"sides         {r['sides']}, boundary intervals {r['intervals']['total']}, embedding constraints {r['intervals']['embedding_constraints']}")
print(f"mesh          {r['nodes']} nodes, {r['quads']} quads, structured: {r['quality']['structured']}, inverted: {r['quality']['inverted']}")
print(f"scaled Jac.   min {q['min']:.3f}, mean {q['mean']:.3f}, histogram 0..1: {q['histogram_0_to_1']}")
print("seconds       " + ", ".join(f"{k} {v:.4f}" for k, v in r["seconds"].items()))
