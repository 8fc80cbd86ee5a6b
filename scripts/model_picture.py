#!/usr/bin/python3
"""A PNG of a model's .msh: quads filled by physical surface, lines of physical curves dark.

usage: model_picture.py MESH.msh OUT.png [WIDTH]
Reads with meshio and draws with PIL (Debian python3-meshio, python3-pil).
"""
import sys

import meshio
from PIL import Image, ImageDraw

COLOURS = [(141, 211, 199), (255, 255, 179), (190, 186, 218), (251, 128, 114), (128, 177, 211), (253, 180, 98),
           (179, 222, 105), (252, 205, 229)]

mesh = meshio.read(sys.argv[1])
width = int(sys.argv[3]) if len(sys.argv) > 3 else 800
xs, ys = mesh.points[:, 0], mesh.points[:, 1]
margin = 10
scale = (width - 2 * margin) / max(xs.max() - xs.min(), 1e-300)
height = int((ys.max() - ys.min()) * scale + 2 * margin)
image = Image.new("RGB", (width, height), "white")
draw = ImageDraw.Draw(image)


def at(n):
    return (margin + (xs[n] - xs.min()) * scale, height - margin - (ys[n] - ys.min()) * scale)


tags = mesh.cell_data.get("gmsh:physical", [None] * len(mesh.cells))
for block, tag in zip(mesh.cells, tags):
    if block.type != "quad":
        continue
    for quad, region in zip(block.data, tag):
        draw.polygon([at(n) for n in quad], fill=COLOURS[(int(region) - 1) % len(COLOURS)], outline=(90, 90, 90))
for block in mesh.cells:
    if block.type == "line":
        for a, b in block.data:
            draw.line([at(a), at(b)], fill=(0, 0, 0), width=3)
image.save(sys.argv[2])
