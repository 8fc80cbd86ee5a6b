#!/usr/bin/python3
"""DXF drawings in: drawings written with ezdxf (Debian's python3-ezdxf) and meshed by the CLI.
Lines, arcs, circles and polylines with bulges give the same face as the curve WKT of it; a
layer is a region, named in the .msh that Gmsh reads; circles shared by two layers' faces are
one curve; the motor lamination drawn as DXF meshes into the mesh of its WKT, with polylines and
with true arcs; and a drawing that cannot be read is refused with its exact message.

usage: test_dxf.py SUBMAP_BINARY CORPUS_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import ezdxf
import gmsh
import meshio
from script_checks import check, finish

BIN, DATA = sys.argv[1], sys.argv[2]
HERE = os.path.dirname(os.path.abspath(__file__))
TMP = tempfile.mkdtemp()


def drawing(name, draw):
    """A drawing of `draw(modelspace)`, saved as NAME.dxf."""
    doc = ezdxf.new("R2010")
    draw(doc.modelspace())
    path = os.path.join(TMP, name + ".dxf")
    doc.saveas(path)
    return path


def run(inp, out, *extra):
    return subprocess.run([BIN, inp, "--output", out, "--quiet", *extra], capture_output=True, text=True, timeout=300)


def text(path):
    with open(path) as f:
        return f.read()


def wkt(name, body):
    path = os.path.join(TMP, name + ".wkt")
    with open(path, "w") as f:
        f.write(body)
    return path


def valid(wkt_path, mesh_path):
    p = subprocess.run([sys.executable, os.path.join(DATA, "check_mesh.py"), wkt_path, mesh_path], capture_output=True, text=True,
                       timeout=300)
    return p.returncode == 0, p.stdout + p.stderr


# A plate with a round hole: a closed LWPOLYLINE and a CIRCLE on one layer are one face with a
# hole, the face of the curve WKT: the same mesh, byte for byte.
plate = drawing("plate_circle", lambda m: (m.add_lwpolyline([(0, 0), (4, 0), (4, 3), (0, 3)], close=True),
                                           m.add_circle((2, 1.5), 0.75)))
plate_wkt = wkt("plate_circle", "CURVEPOLYGON ((0 0, 4 0, 4 3, 0 3, 0 0), CIRCULARSTRING (2.75 1.5, 1.25 1.5, 2.75 1.5))")
for inp, out in ((plate, "plate_dxf.off"), (plate_wkt, "plate_wkt.off")):
    p = run(inp, os.path.join(TMP, out), "--size", "0.25")
    check(f"{out} exit", p.returncode == 0, p.stderr)
check("circle hole: DXF mesh is the WKT's", text(os.path.join(TMP, "plate_dxf.off")) == text(os.path.join(TMP, "plate_wkt.off")))

# A slot (a stadium) as a polyline with bulges, whose arcs' middle points are exact: the mesh of
# its WKT. Then as two LINEs and two ARCs, drawn in another order and the other way round: ends
# computed from angles join within the tolerance, and the mesh passes the checker on the WKT.
slot_wkt = wkt("slot", "CURVEPOLYGON (COMPOUNDCURVE ((0 0, 2 0), CIRCULARSTRING (2 0, 3 1, 2 2), (2 2, 0 2), "
                       "CIRCULARSTRING (0 2, -1 1, 0 0)))")
bulged = drawing("slot_bulges", lambda m: m.add_lwpolyline([(0, 0, 0, 0, 0), (2, 0, 0, 0, 1), (2, 2, 0, 0, 0), (0, 2, 0, 0, 1)],
                                                           format="xyseb", close=True))
for inp, out in ((bulged, "slot_dxf.off"), (slot_wkt, "slot_wkt.off")):
    p = run(inp, os.path.join(TMP, out), "--size", "0.2")
    check(f"{out} exit", p.returncode == 0, p.stderr)
check("bulges: DXF mesh is the WKT's", text(os.path.join(TMP, "slot_dxf.off")) == text(os.path.join(TMP, "slot_wkt.off")),
      "different meshes")
# The bulge's sign: a negative bulge turns clockwise, so along the bottom of a plate drawn
# counter-clockwise it bulges up, into the plate.
dented = drawing("dented", lambda m: m.add_lwpolyline([(0, 0, 0, 0, -0.25), (4, 0, 0, 0, 0), (4, 2, 0, 0, 0), (0, 2, 0, 0, 0)],
                                                      format="xyseb", close=True))
dented_wkt = wkt("dented", "CURVEPOLYGON (COMPOUNDCURVE (CIRCULARSTRING (0 0, 2 0.5, 4 0), (4 0, 4 2, 0 2, 0 0)))")
for inp, out in ((dented, "dented_dxf.off"), (dented_wkt, "dented_wkt.off")):
    p = run(inp, os.path.join(TMP, out), "--size", "0.25")
    check(f"{out} exit", p.returncode == 0, p.stderr)
check("negative bulge: DXF mesh is the WKT's", text(os.path.join(TMP, "dented_dxf.off")) == text(os.path.join(TMP, "dented_wkt.off")),
      "different meshes")
pieces = drawing("slot_pieces", lambda m: (m.add_arc((0, 1), 1, 90, 270), m.add_line((2, 2), (0, 2)), m.add_arc((2, 1), 1, -90, 90),
                                           m.add_line((2, 0), (0, 0))))
out = os.path.join(TMP, "slot_pieces.off")
p = run(pieces, out, "--size", "0.2")
check("slot of lines and arcs exit", p.returncode == 0, p.stderr)
if p.returncode == 0:
    ok, detail = valid(slot_wkt, out)
    check("slot of lines and arcs: valid on the WKT's curves", ok, detail)

# Layers are regions: a plate of two parts on layers "left" and "right", sharing an edge that
# each closed polyline draws, meshed as one model; Gmsh reads the layers' names.
plates = drawing("two_layers", lambda m: (m.add_lwpolyline([(0, 0), (2, 0), (2, 2), (0, 2)], close=True, dxfattribs={"layer": "left"}),
                                          m.add_lwpolyline([(2, 0), (5, 0), (5, 2), (2, 2)], close=True, dxfattribs={"layer": "right"})))
out = os.path.join(TMP, "two_layers.msh")
p = run(plates, out, "--size", "0.25")
check("two layers exit", p.returncode == 0, p.stderr)
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
if p.returncode == 0:
    gmsh.open(out)
    names = {gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups(2)}
    _, tags, _ = gmsh.model.mesh.getElements(2)
    check("two layers: physical surfaces named after the layers", names == {"left", "right"}, str(names))
    check("two layers: 8 x 20 quads", sum(len(t) for t in tags) == 160, str(sum(len(t) for t in tags)))

# The motor lamination drawn as DXF (scripts/motor_lamination.py: each ring a closed polyline on
# its region's layer) meshes into the mesh of its WKT: the same nodes and quads, by coordinates;
# Gmsh reads a physical surface per layer, and meshio an Exodus block per layer.
script = os.path.join(HERE, "..", "scripts", "motor_lamination.py")
motor_wkt, motor_dxf = os.path.join(TMP, "motor.wkt"), os.path.join(TMP, "motor.dxf")
for path in (motor_wkt, motor_dxf):
    subprocess.run([sys.executable, script, path], check=True)
meshes = {}
for path, regions in ((motor_wkt, 43), (motor_dxf, 6)):
    out = path + ".msh"
    p = run(path, out, "--size", "0.5", "--report", path + ".json")
    check(f"{os.path.basename(path)} exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        report = json.load(open(path + ".json"))
        check(f"{os.path.basename(path)} report: {regions} regions", report["regions"] == regions
              and max(f["region"] for f in report["face_reports"]) == regions - 1, str(report["regions"]))
        m = meshio.read(out)
        quads = [c.data for c in m.cells if c.type == "quad"]
        meshes[path] = (sorted(map(tuple, m.points.tolist())),
                        sorted(tuple(sorted(tuple(m.points[n].tolist()) for n in q)) for block in quads for q in block))
if len(meshes) == 2:
    (pw, qw), (pd, qd) = meshes[motor_wkt], meshes[motor_dxf]
    check("motor: DXF nodes are the WKT's", pw == pd, f"{len(pw)} and {len(pd)} nodes")
    check("motor: DXF quads are the WKT's", qw == qd, f"{len(qw)} and {len(qd)} quads")
    gmsh.open(motor_dxf + ".msh")
    names = sorted(gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups(2))
    check("motor: a physical surface per layer", names == ["air_gap", "magnet", "rotor", "slot", "spacer", "stator"], str(names))
    exo = os.path.join(TMP, "motor_dxf.exo")
    p = run(motor_dxf, exo, "--size", "0.5")
    check("motor .exo exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        m = meshio.read(exo)
        check("motor .exo: a block per layer", len(m.cells) == 6 and sum(len(c.data) for c in m.cells) == len(qd),
              f"{len(m.cells)} blocks")

# A model with arcs: a plate on layer "matrix" with two round holes that disks on layer
# "inclusion" fill. Each circle is one curve of both faces, its nodes on the circle.
cells = drawing("inclusions", lambda m: (m.add_lwpolyline([(0, 0), (6, 0), (6, 3), (0, 3)], close=True, dxfattribs={"layer": "matrix"}),
                                         [m.add_circle(c, 1, dxfattribs={"layer": layer}) for c in ((1.5, 1.5), (4.5, 1.5))
                                          for layer in ("matrix", "inclusion")]))
out = os.path.join(TMP, "inclusions.msh")
p = run(cells, out, "--size", "0.2")
check("inclusions exit", p.returncode == 0, p.stderr)
if p.returncode == 0:
    gmsh.open(out)
    names = sorted(gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups(2))
    check("inclusions: a physical surface per layer", names == ["inclusion", "matrix"], str(names))
    m = meshio.read(out)
    on = sum(1 for x, y, _ in m.points for cx in (1.5, 4.5) if abs(math.hypot(x - cx, y - 1.5) - 1) < 1e-12)
    edges_seen = {}
    for c in m.cells:
        if c.type == "quad":
            for q in c.data:
                for e in zip(q, list(q[1:]) + [q[0]]):
                    edges_seen[tuple(sorted(e))] = edges_seen.get(tuple(sorted(e)), 0) + 1
    outside = [e for e, n in edges_seen.items() if n == 1]
    check("inclusions: the border is the plate's outline alone", all(
        min(abs(m.points[v][0]), abs(m.points[v][0] - 6), abs(m.points[v][1]), abs(m.points[v][1] - 3)) < 1e-12 for e in outside for v in e),
        f"{len(outside)} border edges")
    check("inclusions: nodes on both circles, each a multiple of 8", on > 0 and on % 16 == 0, str(on))

# The motor with true arcs (--arcs: each piece of a circle an arc, a CIRCULARSTRING in the WKT and
# a bulge in the DXF): every face of the mesh passes the checker on its own curves, and the DXF
# meshes into the WKT's nodes (to 1e-9: the DXF's arcs are its bulges, their middle points
# computed) and quads.
arcs_wkt, arcs_dxf = os.path.join(TMP, "motor_arcs.wkt"), os.path.join(TMP, "motor_arcs.dxf")
for path in (arcs_wkt, arcs_dxf):
    subprocess.run([sys.executable, script, path, "--arcs"], check=True)
arc_meshes = {}
for path in (arcs_wkt, arcs_dxf):
    p = run(path, path + ".msh", "--size", "0.5")
    check(f"{os.path.basename(path)} exit", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        arc_meshes[path] = meshio.read(path + ".msh")
if arcs_wkt in arc_meshes:
    m = arc_meshes[arcs_wkt]
    members = text(arcs_wkt).strip()[len("GEOMETRYCOLLECTION ("):-1]
    faces, depth, start = [], 0, 0
    for i, ch in enumerate(members):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch == "," and depth == 0:
            faces.append(members[start:i].strip())
            start = i + 1
    faces.append(members[start:].strip())
    quads = [(c.data, d) for c, d in zip(m.cells, m.cell_data["gmsh:physical"]) if c.type == "quad"]
    failed = []
    for k, face in enumerate(faces):  # the physical surface of polygon k is k + 1
        mine = [q for data, tags in quads for q, t in zip(data, tags) if t == k + 1]
        used = sorted({v for q in mine for v in q})
        index = {v: i for i, v in enumerate(used)}
        off = os.path.join(TMP, f"motor_arcs_{k}.off")
        with open(off, "w") as f:
            f.write(f"OFF\n{len(used)} {len(mine)} 0\n" + "".join(f"{m.points[v][0]!r} {m.points[v][1]!r} 0\n" for v in used)
                    + "".join("4 " + " ".join(str(index[v]) for v in q) + "\n" for q in mine))
        ok, detail = valid(wkt(f"motor_arcs_{k}", face), off)
        if not ok:
            failed.append(f"{k}: {detail[-200:]}")
    check(f"motor with arcs: each of its {len(faces)} faces passes the checker", len(faces) == 43 and not failed, str(failed[:3]))
if len(arc_meshes) == 2:
    a, b = arc_meshes[arcs_wkt], arc_meshes[arcs_dxf]
    cell = {}
    for j, q in enumerate(b.points):
        cell.setdefault((round(q[0] * 1e6), round(q[1] * 1e6)), []).append(j)
    match = []
    for q in a.points:
        kx, ky = round(q[0] * 1e6), round(q[1] * 1e6)
        near = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for j in cell.get((kx + dx, ky + dy), [])
                if math.hypot(*(b.points[j][:2] - q[:2])) < 1e-9]
        match.append(near[0] if len(near) == 1 else -1)
    check("motor with arcs: each WKT node is one DXF node", len(a.points) == len(b.points) and -1 not in match
          and len(set(match)) == len(match), f"{len(a.points)} and {len(b.points)} nodes")
    if -1 not in match:
        qa = sorted(tuple(sorted(match[v] for v in q)) for c in a.cells if c.type == "quad" for q in c.data)
        qb = sorted(tuple(sorted(q)) for c in b.cells if c.type == "quad" for q in c.data)
        check("motor with arcs: the DXF's quads are the WKT's", qa == qb, f"{len(qa)} and {len(qb)} quads")
gmsh.finalize()

# Drawings that are refused, with their messages (exit 2).
def refused(name, draw, message):
    path = drawing(name, draw)
    p = run(path, os.path.join(TMP, name + ".off"), "--size", "0.25")
    check(f"{name}: exit 2", p.returncode == 2, f"exit {p.returncode}: {p.stderr}")
    check(f"{name}: message", p.stderr == f"error: DXF '{path}': {message}\n", p.stderr)
    check(f"{name}: no mesh", not os.path.exists(os.path.join(TMP, name + ".off")))


# Ends join within 1e-9 of the drawing's extent (the diagonal of the box round the ends).
refused("open_chain", lambda m: (m.add_line((0, 0), (1, 0)), m.add_line((1, 0), (1, 1)), m.add_line((1, 1), (0, 0.5))),
        "layer '0': 1 open curve ends at (0, 0) (entity 0 (LINE)); each end of a line or arc must meet exactly one other of its layer, "
        f"within {1e-9 * math.hypot(1, 1)!r}")
refused("two_loops_at_a_point", lambda m: [m.add_line(a, b) for a, b in (((0, 0), (1, 0)), ((1, 0), (0, 1)), ((0, 1), (0, 0)),
                                                                         ((0, 0), (-1, 0)), ((-1, 0), (0, -1)), ((0, -1), (0, 0)))],
        "layer '0': 4 open curves end at (0, 0) (entity 0 (LINE)); each end of a line or arc must meet exactly one other of its layer, "
        f"within {1e-9 * math.hypot(2, 2)!r}")
refused("spline", lambda m: (m.add_lwpolyline([(0, 0), (1, 0), (1, 1)], close=True), m.add_spline([(0, 0), (1, 2), (3, 1)])),
        "entity 1 (SPLINE) on layer '0' is not read: draw faces with LINE, ARC, CIRCLE and LWPOLYLINE")
refused("tilted", lambda m: m.add_circle((0, 0), 1, dxfattribs={"extrusion": (0, 1, 1)}),
        "entity 0 (CIRCLE) on layer '0' is not in the XY plane")
refused("twice", lambda m: (m.add_lwpolyline([(0, 0), (1, 0), (1, 1)], close=True), m.add_lwpolyline([(1, 1), (0, 0), (1, 0)], close=True)),
        "layer '0' has two loops on the same curves, through (0, 0)")
refused("nothing_closed", lambda m: m.add_text("a note"), "no closed loop to mesh")
# Malformed files, refused before dxflib reads them: a number that is not one, a count beyond
# the file (which dxflib would allocate), binary DXF, bytes that are no DXF at all.
def refused_text(name, content, message):
    path = os.path.join(TMP, name + ".dxf")
    with open(path, "wb") as f:
        f.write(content)
    p = run(path, os.path.join(TMP, name + ".off"), "--size", "1")
    check(f"{name}: exit 2", p.returncode == 2, f"exit {p.returncode}: {p.stderr}")
    check(f"{name}: message", p.stderr == f"error: DXF '{path}': {message}\n", p.stderr)


refused_text("not_a_number", b"0\nSECTION\n2\nENTITIES\n0\nLINE\n8\n0\n10\nnot a number\n20\n0\n",
             "line 10: group 10 has 'not a number', not a finite number")
refused_text("huge_count", b"0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\nL\n90\n1215752191\n70\n1\n10\n0\n20\n0\n0\nENDSEC\n0\nEOF\n",
             "line 10: group 90 counts 1215752191, more than the file's 10 groups")
refused_text("binary", b"AutoCAD Binary DXF\r\n\x1a\x00" + bytes(range(256)), "binary DXF is not read: save the drawing as ASCII DXF")
refused_text("noise", bytes([0x8f, 0x21, 0x00, 0x35]) + b"\n0\n", "line 1: '?!?5' is not a group code")

finish()
