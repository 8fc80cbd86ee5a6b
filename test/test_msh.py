#!/usr/bin/python3
"""The .msh output read back by Gmsh itself (Debian's python3-gmsh) and by meshio
(python3-meshio): MSH 4.1, ASCII and binary, with a physical surface for the face and a physical
curve per boundary loop; for a model, a physical surface per polygon and a physical curve per
model curve, each shared node once.

usage: test_msh.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

import gmsh
import meshio
from script_checks import check, finish

BIN, DATA = sys.argv[1], sys.argv[2]
TMP = tempfile.mkdtemp()


SIZES = {c["name"]: c["size"] for c in json.load(open(os.path.join(DATA, "index.json")))}


def mesh(case, out, *extra):
    report = os.path.join(TMP, case + ".json")
    p = subprocess.run([BIN, os.path.join(DATA, case + ".wkt"), "--size", repr(SIZES[case] / 2), "--output", out,
                        "--report", report, "--quiet", *extra], capture_output=True, text=True, timeout=120)
    check(f"{case} {out} exit", p.returncode == 0, p.stderr)
    return json.load(open(report)) if p.returncode == 0 else None


def read(path):
    """What Gmsh reads: physical groups with names, elements by type, nodes."""
    gmsh.clear()
    gmsh.open(path)
    groups = {(d, t): gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups()}
    types, _, element_nodes = gmsh.model.mesh.getElements()
    elements = {int(t): [list(map(int, n[i:i + (4 if t == 3 else 2)])) for i in range(0, len(n), 4 if t == 3 else 2)]
                for t, n in zip(types, element_nodes)}
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): (coords[3 * i], coords[3 * i + 1]) for i, t in enumerate(tags)}
    per_group = {}
    for d, t in groups:
        count = 0
        for e in gmsh.model.getEntitiesForPhysicalGroup(d, t):
            et, _, _ = gmsh.model.mesh.getElements(d, e)
            count += sum(len(gmsh.model.mesh.getElements(d, e)[1][i]) for i in range(len(et)))
        per_group[(d, t)] = count
    return groups, elements, nodes, per_group


def area(q, nodes):
    return 0.5 * sum(nodes[q[i]][0] * nodes[q[(i + 1) % 4]][1] - nodes[q[(i + 1) % 4]][0] * nodes[q[i]][1]
                     for i in range(4))


gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
# A face with a hole, and an O-grid (its hole is a loop of the same mesh).
for case in ("plate_square_hole", "ring_100"):
    ascii_path, binary_path = os.path.join(TMP, case + ".msh"), os.path.join(TMP, case + "_bin.msh")
    r = mesh(case, ascii_path)
    mesh(case, binary_path, "--binary")
    if r:
        with open(ascii_path, "rb") as f:
            check(f"{case} ASCII header", f.read(30).startswith(b"$MeshFormat\n4.1 0 8\n"))
        with open(binary_path, "rb") as f:
            check(f"{case} binary header", f.read(30).startswith(b"$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n"))
        got = [read(p) for p in (ascii_path, binary_path)]
        groups, elements, nodes, per_group = got[0]
        check(f"{case} physical groups", groups == {(2, 1): case, (1, 1): "outer boundary", (1, 2): "hole 1"}, str(groups))
        check(f"{case} quads", len(elements.get(3, [])) == r["quads"], f"{len(elements.get(3, []))} against {r['quads']}")
        check(f"{case} nodes", len(nodes) == r["nodes"], f"{len(nodes)} against {r['nodes']}")
        # Every border edge of the quads is a line of a boundary curve, and no other edge is.
        count = {}
        for q in elements.get(3, []):
            for i in range(4):
                e = tuple(sorted((q[i], q[(i + 1) % 4])))
                count[e] = count.get(e, 0) + 1
        border = {e for e, c in count.items() if c == 1}
        lines = {tuple(sorted(l)) for l in elements.get(1, [])}
        check(f"{case} lines are the border", lines == border and len(elements.get(1, [])) == len(border),
              f"{len(lines)} lines, {len(border)} border edges")
        check(f"{case} elements per group", per_group[(2, 1)] == r["quads"] and per_group.get((1, 1), 0) + per_group.get((1, 2), 0) == len(border)
              and per_group.get((1, 2), 0) > 0, str(per_group))
        check(f"{case} quads counter-clockwise", all(area(q, nodes) > 0 for q in elements.get(3, [])))
        check(f"{case} binary reads as ASCII", got[1] == got[0])

# Models: a plate cut into a square and two rectangles (a T-junction), and a plate whose hole
# another polygon fills.
MODELS = {
    "plate3": ("MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((2 0, 4 0, 4 1, 2 1, 2 0)), ((2 1, 4 1, 4 2, 2 2, 2 1)))",
               0.25, 3, 6, 128, 17 * 9),
    "filled_hole": ("GEOMETRYCOLLECTION (POLYGON ((0 0, 6 0, 6 4, 0 4, 0 0), (2 1, 2 3, 4 3, 4 1, 2 1)), "
                    "POLYGON ((2 1, 4 1, 4 3, 2 3, 2 1)))", 0.5, 2, 2, 96, 13 * 9),
}
for case, (text, size, regions, curves, quads, nodes_expected) in MODELS.items():
    wkt = os.path.join(TMP, case + ".wkt")
    with open(wkt, "w") as f:
        f.write(text + "\n")
    for binary in (False, True):
        path = os.path.join(TMP, case + ("_bin" if binary else "") + ".msh")
        report = os.path.join(TMP, case + ".json")
        p = subprocess.run([BIN, wkt, "--size", repr(size), "--output", path, "--report", report, "--quiet"] +
                           (["--binary"] if binary else []), capture_output=True, text=True, timeout=120)
        check(f"{case} exit", p.returncode == 0, p.stderr)
        if p.returncode != 0:
            continue
        r = json.load(open(report))
        check(f"{case} report", r["model"] and r["faces"] == regions and r["curves"] == curves and r["quads"] == quads
              and r["nodes"] == nodes_expected, str({k: r[k] for k in ("faces", "curves", "quads", "nodes")}))
        groups, elements, nodes, per_group = read(path)
        check(f"{case} physical surfaces", sorted(t for d, t in groups if d == 2) == list(range(1, regions + 1))
              and all(groups[(2, t)] == f"polygon {t - 1}" for t in range(1, regions + 1)), str(groups))
        check(f"{case} physical curves", len([1 for d, t in groups if d == 1]) == curves, str(groups))
        check(f"{case} quads and nodes", len(elements.get(3, [])) == quads and len(nodes) == nodes_expected,
              f"{len(elements.get(3, []))} quads, {len(nodes)} nodes")
        # Conforming: every edge of the quads has one or two of them, and a line on every edge
        # with one (the model's outer boundary) and on every edge between two regions.
        count = {}
        for q in elements.get(3, []):
            for i in range(4):
                e = tuple(sorted((q[i], q[(i + 1) % 4])))
                count[e] = count.get(e, 0) + 1
        lines = {tuple(sorted(l)) for l in elements.get(1, [])}
        check(f"{case} conforming", max(count.values()) == 2 and {e for e, c in count.items() if c == 1} <= lines,
              f"{sum(1 for c in count.values() if c == 1)} border edges")
        check(f"{case} quads per region", sum(per_group[(2, t)] for t in range(1, regions + 1)) == quads, str(per_group))
        m = meshio.read(path)
        check(f"{case} meshio", sum(len(c.data) for c in m.cells if c.type == "quad") == quads and len(m.points) == nodes_expected
              and set(m.field_data) == set(groups.values()), f"{[(c.type, len(c.data)) for c in m.cells]}, {list(m.field_data)}")

gmsh.finalize()

finish()
