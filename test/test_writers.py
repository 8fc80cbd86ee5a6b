#!/usr/bin/python3
"""Every mesh format the CLI writes, read back by meshio (Debian's python3-meshio, a reader we
did not write): the same points, bit for bit, and the same quads or hexahedra in .obj, .ply,
.vtk (ASCII and binary), .vtu and .msh; the same point and cell data in the three VTK files; a
model's regions in VTK and .vtu; a sweep's hexahedra and regions in .vtk, binary .vtk and .vtu.

usage: test_writers.py SUBMAP_BINARY CORPUS_DIR
"""
import os
import subprocess
import sys
import tempfile

import meshio
import numpy as np
from script_checks import check, finish

BIN, DATA = sys.argv[1], sys.argv[2]
TMP = tempfile.mkdtemp()


def write(wkt, name, *extra):
    path = os.path.join(TMP, name)
    p = subprocess.run([BIN, wkt, "--output", path, "--quiet", *extra], capture_output=True, text=True, timeout=120)
    check(f"{name} exit", p.returncode == 0, p.stderr)
    return meshio.read(path) if p.returncode == 0 else None


def cells(m, kind):
    return np.concatenate([c.data for c in m.cells if c.type == kind]) if m is not None else None


def same(name, a, b):
    """Equal arrays; a scalar per item may come as (n,) or (n, 1)."""
    if a is not None and b is not None:
        a, b = np.asarray(a).reshape(len(a), -1), np.asarray(b).reshape(len(b), -1)
    check(name, a is not None and b is not None and a.shape == b.shape and np.array_equal(a, b),
          f"{None if a is None else a.shape} vs {None if b is None else b.shape}")


def same_as_ascii_vtk(wkt, stem, kind, *options):
    """The binary .vtk and the .vtu of `wkt` against its ASCII .vtk: points, cells, regions."""
    ref = write(wkt, stem + ".vtk", *options)
    for name, extra in ((stem + "_bin.vtk", ["--binary"]), (stem + ".vtu", [])):
        m = write(wkt, name, *options, *extra)
        if m is None or ref is None:
            continue
        same(f"{name} points", m.points, ref.points)
        same(f"{name} {kind}", cells(m, kind), cells(ref, kind))
        same(f"{name} regions", m.cell_data.get("region", [None])[0], ref.cell_data["region"][0])
    return ref


# One face: the letter E, with the vertex types and logical indices of build_surface_mesh().
E = os.path.join(DATA, "letter_E.wkt")
ref = write(E, "e.vtk", "--size", "0.25")
check("letter E has quads", ref is not None and len(cells(ref, "quad")) == 896, "")
for name, extra in (("e.obj", []), ("e.ply", []), ("e_bin.vtk", ["--binary"]), ("e.vtu", []), ("e.msh", []),
                    ("e_bin.msh", ["--binary"])):
    m = write(E, name, "--size", "0.25", *extra)
    if m is None or ref is None:
        continue
    if name.endswith(".msh"):  # nodes by entity there: the quads as their corners' coordinates
        def corners(mesh):
            return sorted(tuple(tuple(mesh.points[i]) for i in q) for q in cells(mesh, "quad"))
        check(f"{name} quads", len(m.points) == len(ref.points) and corners(m) == corners(ref), "")
        continue
    same(f"{name} points", m.points, ref.points)
    same(f"{name} quads", cells(m, "quad"), cells(ref, "quad"))
    if name.endswith((".vtk", ".vtu")):
        for key in ("vertex_type", "logical_ik"):
            same(f"{name} point data {key}", m.point_data.get(key), ref.point_data.get(key))
        same(f"{name} scaled_jacobian", m.cell_data.get("scaled_jacobian", [None])[0], ref.cell_data["scaled_jacobian"][0])
if ref is not None:
    t = ref.point_data["vertex_type"].ravel()
    check("E's vertex types (alpha: 4 corners, 8 ends, the rest sides and interior)",
          sorted(set(int(x) for x in t)) == [-1, 0, 1, 2] and int(sum(t == -1)) == 4 and int(sum(t == 1)) == 8,
          str(np.unique(t, return_counts=True)))
    check("E's scaled Jacobians", float(ref.cell_data["scaled_jacobian"][0].min()) > 0.99, "")

# A model: four faces of a plate, its regions as cell data.
model = os.path.join(TMP, "plate4.wkt")
with open(model, "w") as f:
    f.write("MULTIPOLYGON (((0 0, 2 0, 2 1, 0 1, 0 0)), ((2 0, 3 0, 3 1, 2 1, 2 0)), "
            "((0 1, 2 1, 2 3, 0 3, 0 1)), ((2 1, 3 1, 3 3, 2 3, 2 1)))\n")

ref = same_as_ascii_vtk(model, "plate4", "quad", "--size", "0.25")
if ref is not None:
    region = ref.cell_data["region"][0].ravel()
    check("plate's regions", [int(sum(region == r)) for r in range(4)] == [32, 16, 64, 32], str(np.bincount(region)))

# A sweep: the plate extruded in three layers.
ref = same_as_ascii_vtk(model, "plate4_x", "hexahedron", "--size", "0.25", "--extrude", "0.5", "--layers", "3")
if ref is not None:
    check("sweep's hexahedra", len(cells(ref, "hexahedron")) == 3 * 144 and len(ref.points) == 4 * 169,
          f"{len(cells(ref, 'hexahedron'))} hexahedra, {len(ref.points)} points")

finish()
