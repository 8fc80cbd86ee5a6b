#!/usr/bin/env python3
"""A motor lamination as a model: a stator with open slots, the air gap, and a rotor with
surface-mounted magnets round its iron and a shaft hole, written as WKT (a GEOMETRYCOLLECTION of
polygons that share edges) or as a DXF drawing (each ring a closed LWPOLYLINE on its region's
layer, written with ezdxf: run it with Debian's /usr/bin/python3), as Gmsh's own example machines
are drawn.

Every circle is a polyline whose vertices the faces that share it take from one list, all at
the bore's angles, so the shared curves match exactly. The faces, by polygon index in the WKT, with their DXF layer:
  0               (stator) the stator iron: its outer circle, and a hole that runs along the bore and round
                  every slot;
  1 .. S          (slot) the slots: each a quadrilateral opening onto the bore;
  S + 1           (air_gap) the air gap: an annulus between the bore (with the slots' mouths) and the rotor;
  S + 2           (rotor) the rotor iron: an annulus round the shaft (the shaft is a hole of the model);
  S + 3 ..        (magnet, spacer) for each pole, its magnet and then the spacer to the next pole: sectors of the
                  ring between the rotor iron and the air gap.

usage: motor_lamination.py OUT.{wkt,dxf} [--slots 24] [--poles 8] [--points-per-slot 4]
"""
import argparse
import math


def polar(r, t):
    """A point, rounded to the 12 digits the WKT is written with: the DXF has the same points."""
    return (float(f"{r * math.cos(t):.12g}"), float(f"{r * math.sin(t):.12g}"))


def ring_text(points):
    closed = list(points) + [points[0]]
    return "(" + ", ".join(f"{x:.12g} {y:.12g}" for x, y in closed) + ")"


def polygon_text(outer, *holes):
    return "POLYGON (" + ", ".join(ring_text(r) for r in (outer, *holes)) + ")"


def lamination(slots=24, poles=8, points_per_slot=4, outer=60.0, bore=36.0, slot_bottom=50.0, rotor=35.0,
               rotor_iron=30.0, shaft=10.0, slot_fraction=0.45, magnet_fraction=0.75):
    pitch = 2 * math.pi / slots
    half = slot_fraction * pitch / 2
    # The bore, counter-clockwise: for each slot its two mouth corners, then points of the
    # tooth's tip arc up to the next slot.
    angles, mouths = [], []
    for k in range(slots):
        c = k * pitch
        a, b = c - half, c + half
        mouths.append((len(angles), a, b))
        angles += [a, b] + [b + (pitch - 2 * half) * j / (points_per_slot + 1) for j in range(1, points_per_slot + 1)]
    if len(angles) % poles:
        raise SystemExit(f"{len(angles)} points round the bore do not divide into {poles} poles")
    bore_points = [polar(bore, t) for t in angles]
    # The stator's hole: the bore with a detour round each slot, from mouth a out to the bottom
    # and back to mouth b.
    stator_hole = []
    for k, (i, a, b) in enumerate(mouths):
        stator_hole += [polar(bore, a), polar(slot_bottom, a), polar(slot_bottom, b)]
        end = mouths[k + 1][0] if k + 1 < slots else len(angles)
        stator_hole += bore_points[i + 1:end]
    stator_outer = [polar(outer, t) for t in angles]
    slot_polygons = [[polar(bore, a), polar(bore, b), polar(slot_bottom, b), polar(slot_bottom, a)] for _, a, b in mouths]
    # The rotor's circles at the bore's angles: the air gap's and the rotor iron's O-grids then
    # run radially across them.
    at = lambda r: [polar(r, t) for t in angles]
    rotor_points, iron_points, shaft_points = at(rotor), at(rotor_iron), at(shaft)
    # Each pole's sectors of the ring between the iron and the air gap: its magnet over
    # `magnet_fraction` of the pole's points, then the spacer.
    n, per_pole = len(angles), len(angles) // poles
    magnet_points = round(magnet_fraction * per_pole)
    sectors = []
    for p in range(poles):
        for first, last in ((p * per_pole, p * per_pole + magnet_points), (p * per_pole + magnet_points, (p + 1) * per_pole)):
            idx = [j % n for j in range(first, last + 1)]
            sectors.append([iron_points[j] for j in idx] + [rotor_points[j] for j in reversed(idx)])
    faces = [("stator", [stator_outer, stator_hole[::-1]])]
    faces += [("slot", [p]) for p in slot_polygons]
    faces.append(("air_gap", [bore_points, rotor_points[::-1]]))
    faces.append(("rotor", [iron_points, shaft_points[::-1]]))
    faces += [("magnet" if k % 2 == 0 else "spacer", [p]) for k, p in enumerate(sectors)]
    return faces


def wkt_text(faces):
    return "GEOMETRYCOLLECTION (" + ", ".join(polygon_text(*rings) for _, rings in faces) + ")\n"


def write_dxf(faces, path):
    import ezdxf
    doc = ezdxf.new("R2010")
    for layer, rings in faces:
        if layer not in doc.layers:
            doc.layers.add(layer)
        for ring in rings:
            doc.modelspace().add_lwpolyline(ring, format="xy", close=True, dxfattribs={"layer": layer})
    doc.saveas(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output")
    parser.add_argument("--slots", type=int, default=24)
    parser.add_argument("--poles", type=int, default=8)
    parser.add_argument("--points-per-slot", type=int, default=4)
    args = parser.parse_args()
    faces = lamination(args.slots, args.poles, args.points_per_slot)
    if args.output.endswith(".dxf"):
        write_dxf(faces, args.output)
    else:
        with open(args.output, "w") as f:
            f.write(wkt_text(faces))


if __name__ == "__main__":
    main()
