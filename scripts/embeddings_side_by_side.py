#!/usr/bin/env python3
"""The two embeddings of a face with one hole, side by side (doc/pipeline.md, section 3).

usage: embeddings_side_by_side.py SUBMAP_BINARY OUTPUT.svg
Meshes the annulus (test/corpus/ring_100), the gear with a bore and the flange (examples/data) with
--embedding holes and --embedding o-grid, and lays out the four pictures of the CLI with their
beta, minimum scaled Jacobian and quad count (or the refusal), marking the one --embedding auto
picks.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

binary, output = sys.argv[1], sys.argv[2]
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
cases = [("annulus (ring_100)", os.path.join(root, "test", "corpus", "ring_100.wkt"), 0.4),
         ("gear with a bore", os.path.join(root, "examples", "data", "gear_with_bore.wkt"), 0.3),
         ("flange, bore and 4 bolt holes", os.path.join(root, "examples", "data", "flange.wkt"), 0.25)]
runs = [("logical hole", "holes"), ("O-grid", "o-grid")]
tmp = tempfile.mkdtemp()
cell, pad, caption = 330, 10, 70
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{len(runs) * cell + pad}" height="{len(cases) * (cell + caption) + pad}" '
       'font-family="sans-serif" font-size="12"><rect width="100%" height="100%" fill="white"/>']
for i, (label, wkt, size) in enumerate(cases):
    auto = os.path.join(tmp, "auto.json")
    subprocess.run([binary, wkt, "--size", str(size), "-o", os.path.join(tmp, "auto.off"), "--report", auto, "-q"], check=True)
    chosen = json.load(open(auto))["embedding"]
    for j, (name, flag) in enumerate(runs):
        stem = os.path.join(tmp, f"{i}_{flag}")
        run = subprocess.run([binary, wkt, "--size", str(size), "--embedding", flag, "-o", stem + ".off", "--report",
                              stem + ".json", "--svg", stem + ".svg", "-q"], capture_output=True, text=True)
        x, y = pad + j * cell, pad + i * (cell + caption)
        if run.returncode != 0:
            svg.append(f'<text x="{x + 8}" y="{y + cell + 16}" font-weight="bold">{name}: refused</text>')
            words, lines = run.stderr.strip()[len("error: "):].split(), [""]
            for w in words:
                if len(lines[-1]) + len(w) > 60: lines.append("")
                lines[-1] += w + " "
            for n, line in enumerate(lines[:4]):
                svg.append(f'<text x="{x + 8}" y="{y + cell + 32 + 12 * n}" font-size="10">{line}</text>')
            continue
        r = json.load(open(stem + ".json"))
        picture = open(stem + ".svg").read()
        body = picture[picture.index(">", picture.index("<svg")) + 1:picture.rindex("</svg>")]
        width, height = (float(v) for v in re.search(r'width="([\d.]+)" height="([\d.]+)"', picture).groups())
        scale = min(cell / width, cell / height)
        svg.append(f'<g transform="translate({x},{y}) scale({scale:.5f})">{body}</g>')
        mark = " (auto)" if r["embedding"] == chosen else ""
        q = r["quality"]["scaled_jacobian"]
        svg.append(f'<text x="{x + 8}" y="{y + cell + 16}" font-weight="bold">{label}: {name}{mark}</text>')
        svg.append(f'<text x="{x + 8}" y="{y + cell + 32}">beta {r["max_angle_deviation_deg"]:.1f} deg, '
                   f'min SJ {q["min"]:.3f}, mean {q["mean"]:.3f}, {r["quads"]} quads</text>')
svg.append("</svg>")
open(output, "w").write("\n".join(svg) + "\n")
