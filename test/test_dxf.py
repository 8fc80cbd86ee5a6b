#!/usr/bin/python3
"""DXF drawings in: drawings written with ezdxf (Debian's python3-ezdxf) and meshed by the CLI.
Lines, arcs, circles and polylines with bulges give the same face as the curve WKT of it; a
layer is a region, named in the .msh that Gmsh reads; the motor lamination drawn as DXF meshes
into the mesh of its WKT; and a drawing that cannot be read is refused with its exact message.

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
