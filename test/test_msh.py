#!/usr/bin/python3
"""The .msh output read back by Gmsh itself (Debian's python3-gmsh) and by meshio
(python3-meshio): MSH 4.1, ASCII and binary, with a physical surface for the face and a physical
curve per boundary loop; for a model, a physical surface per polygon and a physical curve per
model curve, each shared node once; for a sweep, hexahedra with a physical volume per polygon
and a physical surface per swept curve and per end, in .msh and .vtk; and Exodus II (.exo),
read by meshio, with an element block per polygon.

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
    size = {1: 2, 3: 4, 5: 8}  # lines, quads, hexahedra
    elements = {int(t): [list(map(int, n[i:i + size[t]])) for i in range(0, len(n), size[t])]
                for t, n in zip(types, element_nodes)}
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {int(t): (coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]) for i, t in enumerate(tags)}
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

# Sweeps: the plate of three parts extruded in 2 layers, and two squares turned a full turn
# about y in 12; hexahedra in .msh (ASCII and binary) and .vtk, read by Gmsh and meshio.
SWEEPS = {
    "plate3_extruded": ("plate3", ["--extrude", "0.5", "--layers", "2"], 2, 3, 6, 128, 17 * 9, True),
    "squares_turned": ("squares", ["--revolve", "y", "360", "--layers", "12"], 12, 2, 3, 32, 9 * 5, False),
}
with open(os.path.join(TMP, "squares.wkt"), "w") as f:
    f.write("MULTIPOLYGON (((1 0, 3 0, 3 2, 1 2, 1 0)), ((3 0, 5 0, 5 2, 3 2, 3 0)))\n")
for case, (model, sweep, layers, regions, curves, quads, nodes2d, ends) in SWEEPS.items():
    wkt = os.path.join(TMP, model + ".wkt")
    size = "0.25" if model == "plate3" else "0.5"
    hexes, rings = layers * quads, layers + 1 if ends else layers
    for binary in (False, True):
        path = os.path.join(TMP, case + ("_bin" if binary else "") + ".msh")
        p = subprocess.run([BIN, wkt, "--size", size, "--output", path, *sweep] + (["--binary"] if binary else []),
                           capture_output=True, text=True, timeout=120)
        check(f"{case} exit", p.returncode == 0, p.stderr)
        if p.returncode != 0:
            continue
        check(f"{case} summary", f"swept into {hexes} hexahedra" in p.stdout, p.stdout)
        groups, elements, nodes, per_group = read(path)
        check(f"{case} hexahedra and nodes", len(elements.get(5, [])) == hexes and len(nodes) == rings * nodes2d,
              f"{len(elements.get(5, []))} hexahedra, {len(nodes)} nodes")
        volumes = sorted(t for d, t in groups if d == 3)
        check(f"{case} physical volumes", volumes == list(range(1, regions + 1))
              and all(groups[(3, t)] == f"polygon {t - 1}" for t in volumes), str(groups))
        names = {groups[k] for k in groups if k[0] == 2}
        expected = {f"polygon {r} {end}" for r in range(regions) for end in ("source", "target")} if ends else set()
        check(f"{case} physical surfaces", len(names) == curves + len(expected) and expected <= names, str(sorted(names)))
        check(f"{case} hexahedra per volume", sum(per_group[(3, t)] for t in volumes) == hexes, str(per_group))
        if ends:
            check(f"{case} ends", all(per_group[k] == per_group[k2] for k in per_group for k2 in per_group
                                      if groups[k].endswith(" source") and groups[k2] == groups[k][:-7] + " target"), str(per_group))
        m = meshio.read(path)
        check(f"{case} meshio", sum(len(c.data) for c in m.cells if c.type == "hexahedron") == hexes
              and len(m.points) == rings * nodes2d, f"{[(c.type, len(c.data)) for c in m.cells]}")
    vtk = os.path.join(TMP, case + ".vtk")
    p = subprocess.run([BIN, wkt, "--size", size, "--output", vtk, *sweep], capture_output=True, text=True, timeout=120)
    check(f"{case} .vtk exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        m = meshio.read(vtk)
        region = m.cell_data.get("region", [[]])[0]
        check(f"{case} .vtk", [c.type for c in m.cells] == ["hexahedron"] and len(m.cells[0].data) == hexes
              and sorted(set(int(x) for x in region)) == list(range(regions)), f"{[(c.type, len(c.data)) for c in m.cells]}")
    exo = os.path.join(TMP, case + ".exo")
    p = subprocess.run([BIN, wkt, "--size", size, "--output", exo, *sweep], capture_output=True, text=True, timeout=120)
    check(f"{case} .exo exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        m = meshio.read(exo)
        check(f"{case} .exo", [c.type for c in m.cells] == ["hexahedron"] * regions and sum(len(c.data) for c in m.cells) == hexes
              and len(m.points) == rings * nodes2d, f"{[(c.type, len(c.data)) for c in m.cells]}")

# The motor lamination of scripts/motor_lamination.py: a stator with 24 open slots, the air gap,
# and a rotor with 8 surface magnets and their spacers round its iron (43 faces). Gmsh reads one
# physical surface per polygon and the report's quads and curves; every curve two regions share
# has one set of nodes: each of its lines is an edge of a quad of both regions.
motor = os.path.join(TMP, "motor.wkt")
subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "motor_lamination.py"), motor],
               check=True)
path, report = os.path.join(TMP, "motor.msh"), os.path.join(TMP, "motor.json")
p = subprocess.run([BIN, motor, "--size", "0.5", "--output", path, "--report", report, "--quiet"], capture_output=True, text=True, timeout=300)
check("motor exit", p.returncode == 0, p.stderr)
if p.returncode == 0:
    r = json.load(open(report))
    groups, elements, nodes, per_group = read(path)
    check("motor faces", r["faces"] == 43 and sorted(t for d, t in groups if d == 2) == list(range(1, 44)), str(r["faces"]))
    check("motor quads and curves", len(elements.get(3, [])) == r["quads"] and len([1 for d, t in groups if d == 1]) == r["curves"],
          f"{len(elements.get(3, []))} quads against {r['quads']}")
    region_of = {}
    for d, t in groups:
        if d == 2:
            for e in gmsh.model.getEntitiesForPhysicalGroup(d, t):
                for tags in gmsh.model.mesh.getElements(d, e)[1]:
                    region_of.update((int(q), t) for q in tags)
    _, quad_tags, quad_nodes = gmsh.model.mesh.getElements(2)
    regions_at = {}
    for tag, i in zip(quad_tags[0], range(0, len(quad_nodes[0]), 4)):
        q = [int(n) for n in quad_nodes[0][i:i + 4]]
        for k in range(4):
            regions_at.setdefault(tuple(sorted((q[k], q[(k + 1) % 4]))), []).append(region_of[int(tag)])
    lines = [tuple(sorted(l)) for l in elements.get(1, [])]
    interface = [l for l in lines if len(regions_at.get(l, [])) == 2]
    check("motor conforming", all(len(v) <= 2 for v in regions_at.values())
          and all(len(regions_at.get(l, [])) in (1, 2) for l in lines)
          and {e for e, v in regions_at.items() if len(v) == 1} <= set(lines)
          and all(a != b for a, b in (regions_at[l] for l in interface)), f"{len(interface)} interface lines")
    m = meshio.read(path)
    check("motor meshio", sum(len(c.data) for c in m.cells if c.type == "quad") == r["quads"], "")
    exo = os.path.join(TMP, "motor.exo")
    p = subprocess.run([BIN, motor, "--size", "0.5", "--output", exo, "--quiet"], capture_output=True, text=True, timeout=300)
    check("motor .exo exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        m = meshio.read(exo)
        check("motor .exo", len(m.cells) == 43 and all(c.type == "quad" for c in m.cells)
              and sum(len(c.data) for c in m.cells) == r["quads"] and len(m.points) == r["nodes"],
              f"{len(m.cells)} blocks, {sum(len(c.data) for c in m.cells)} quads")

gmsh.finalize()

finish()
