#!/usr/bin/env python3
"""Quality histograms of the three classifiers on the paper's figure-like faces (doc/pipeline.md).

usage: quality_histograms.py SUBMAP_BINARY OUTPUT.svg
Runs the CLI on test/corpus faces with angle-only (Whiteley), restricted (Ruiz-Girones, MeshKit)
and optimal + templates, and draws each run's scaled-Jacobian histogram (tenths of [0, 1]), or
"refused" with the reason.
"""
import json
import os
import subprocess
import sys
import tempfile

binary, output = sys.argv[1], sys.argv[2]
corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "corpus")
cases = [("three_quarter_round", 0.3, "Fig. 10 knob"), ("lug", 0.4, "Fig. 12 lug"),
         ("plate_round_hole", 0.5, "round hole"), ("half_circle_end", 0.4, "half-circle end")]
runs = [("angle only", ["--classifier", "angle", "--no-templates"]),
        ("restricted (±1)", ["--classifier", "restricted", "--no-templates"]),
        ("optimal + templates", [])]
tmp = tempfile.mkdtemp()
cw, ch, pad = 240, 140, 30
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{pad + len(runs) * cw}" height="{pad + len(cases) * ch + 10}" '
       'font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/>']
for j, (name, _) in enumerate(runs):
    svg.append(f'<text x="{pad + j * cw + 10}" y="18" font-weight="bold">{name}</text>')
for i, (case, size, label) in enumerate(cases):
    y0 = pad + i * ch
    for j, (name, extra) in enumerate(runs):
        x0 = pad + j * cw + 10
        report = os.path.join(tmp, "r.json")
        subprocess.run([binary, os.path.join(corpus, case + ".wkt"), "--size", str(size), "--output",
                        os.path.join(tmp, "m.off"), "--report", report, "--quiet"] + extra,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        r = json.load(open(report))
        svg.append(f'<text x="{x0}" y="{y0 + 12}">{label}</text>')
        if r["status"] != "ok":
            reason = r["error"][:44] + ("..." if len(r["error"]) > 44 else "")
            svg.append(f'<text x="{x0}" y="{y0 + 60}" fill="#b00">refused</text>')
            svg.append(f'<text x="{x0}" y="{y0 + 76}" fill="#b00" font-size="8">{reason}</text>')
            continue
        q = r["quality"]["scaled_jacobian"]
        h = q["histogram_0_to_1"]
        top = max(h)
        for b, count in enumerate(h):
            bh = 80 * count / top if top else 0
            svg.append(f'<rect x="{x0 + b * 19}" y="{y0 + 100 - bh}" width="16" height="{bh}" fill="#36618e"/>')
        svg.append(f'<line x1="{x0}" y1="{y0 + 100}" x2="{x0 + 190}" y2="{y0 + 100}" stroke="black"/>')
        svg.append(f'<text x="{x0}" y="{y0 + 113}" font-size="9">0</text><text x="{x0 + 183}" y="{y0 + 113}" font-size="9">1</text>')
        svg.append(f'<text x="{x0}" y="{y0 + 126}" font-size="10">SJ min {q["min"]:.2f}, mean {q["mean"]:.2f}; {r["quads"]} quads</text>')
svg.append("</svg>")
open(output, "w").write("\n".join(svg) + "\n")
