#!/usr/bin/python3
"""A PNG of a swept hexahedral .msh: its surface quads seen from above at an angle, filled by
physical surface and shaded by how they face the light, drawn back to front.

usage: sweep_picture.py MESH.msh OUT.png [WIDTH]
Reads with meshio and draws with PIL (Debian python3-meshio, python3-pil).
"""
import math
import sys

import meshio
import numpy as np
from PIL import Image, ImageDraw

COLOURS = [(141, 211, 199), (255, 255, 179), (190, 186, 218), (251, 128, 114), (128, 177, 211), (253, 180, 98),
           (179, 222, 105), (252, 205, 229)]

mesh = meshio.read(sys.argv[1])
width = int(sys.argv[3]) if len(sys.argv) > 3 else 900
# The view: turned 30 degrees about z, then tilted so that the viewer looks down at 35 degrees.
turn, tilt = math.radians(30), math.radians(-55)
rz = np.array([[math.cos(turn), -math.sin(turn), 0], [math.sin(turn), math.cos(turn), 0], [0, 0, 1]])
rx = np.array([[1, 0, 0], [0, math.cos(tilt), -math.sin(tilt)], [0, math.sin(tilt), math.cos(tilt)]])
view = (rx @ rz @ mesh.points.T).T  # x right, y up, z towards the viewer
light = np.array([0.3, 0.5, 0.8]) / np.linalg.norm([0.3, 0.5, 0.8])

tags = mesh.cell_data.get("gmsh:physical", [None] * len(mesh.cells))
faces = []
for block, tag in zip(mesh.cells, tags):
    if block.type != "quad":
        continue
    for quad, surface in zip(block.data, tag):
        p = view[quad]
        normal = np.cross(p[1] - p[0], p[3] - p[0])
        if normal[2] <= 0:  # faces away: the quads of a closed surface that face the viewer hide it
            continue
        shade = 0.55 + 0.45 * max(0.0, float(normal @ light) / (np.linalg.norm(normal) or 1))
        colour = tuple(int(c * shade) for c in COLOURS[(int(surface) - 1) % len(COLOURS)])
        faces.append((p[:, 2].mean(), p[:, :2], colour))
faces.sort(key=lambda f: f[0])
lo, hi = view[:, :2].min(axis=0), view[:, :2].max(axis=0)
margin = 10
scale = (width - 2 * margin) / max(hi[0] - lo[0], 1e-300)
height = int((hi[1] - lo[1]) * scale + 2 * margin)
image = Image.new("RGB", (width, height), "white")
draw = ImageDraw.Draw(image)
for _, xy, colour in faces:
    draw.polygon([(margin + (x - lo[0]) * scale, height - margin - (y - lo[1]) * scale) for x, y in xy], fill=colour,
                 outline=(70, 70, 70))
image.save(sys.argv[2])
