#!/usr/bin/env python3
"""A motor lamination as a model: a stator with open slots, the air gap, and a rotor with
surface-mounted magnets round its iron and a shaft hole, written as WKT (a GEOMETRYCOLLECTION of
polygons that share edges) or as a DXF drawing (each ring a closed LWPOLYLINE on its region's
layer, written with ezdxf: run it with Debian's /usr/bin/python3), as Gmsh's own example machines
are drawn.

Every circle is a polyline whose vertices the faces that share it take from one list, all at
the bore's angles, so the shared curves match exactly. With --arcs each piece of a circle between
two of those vertices is a true circular arc instead (a CIRCULARSTRING through the point halfway
along it, or a polyline bulge), the same arc in both faces that share it. The faces, by polygon index in the WKT, with their DXF layer:
  0               (stator) the stator iron: its outer circle, and a hole that runs along the bore and round
                  every slot;
  1 .. S          (slot) the slots: each a quadrilateral opening onto the bore;
  S + 1           (air_gap) the air gap: an annulus between the bore (with the slots' mouths) and the rotor;
  S + 2           (rotor) the rotor iron: an annulus round the shaft (the shaft is a hole of the model);
  S + 3 ..        (magnet, spacer) for each pole, its magnet and then the spacer to the next pole: sectors of the
                  ring between the rotor iron and the air gap.

usage: motor_lamination.py OUT.{wkt,dxf} [--slots 24] [--poles 8] [--points-per-slot 4] [--arcs]
"""
import argparse
import math


class Polar(tuple):
    """A point, rounded to the 12 digits the WKT is written with (the DXF has the same points),
    that remembers its radius and angle: two consecutive points of a ring at one radius are the
    ends of an arc of that circle."""

    def __new__(cls, r, t):
        self = super().__new__(cls, (float(f"{r * math.cos(t):.12g}"), float(f"{r * math.sin(t):.12g}")))
        self.r, self.t = r, t
        return self


polar = Polar


def sweep(p, q):
    """The angle from p to q on their circle, in (-pi, pi]."""
    d = math.fmod(q.t - p.t, 2 * math.pi)
    return d - 2 * math.pi if d > math.pi else d + 2 * math.pi if d <= -math.pi else d


def edges(ring, arcs):
    """A ring's edges: (p, q, None) for a segment, (p, q, middle) for an arc."""
    out = []
    for i, p in enumerate(ring):
        q = ring[(i + 1) % len(ring)]
        out.append((p, q, polar(p.r, p.t + sweep(p, q) / 2) if arcs and p.r == q.r else None))
    return out


def xy(p):
    return f"{p[0]:.12g} {p[1]:.12g}"


def ring_text(ring, arcs):
    """A ring as WKT: a linestring, a CIRCULARSTRING, or a COMPOUNDCURVE of runs of each."""
    runs = []
    for p, q, m in edges(ring, arcs):
        if not runs or (runs[-1][0] is None) != (m is None):
            runs.append((m, [p]))
        runs[-1][1].extend([q] if m is None else [m, q])
    text = [("" if m is None else "CIRCULARSTRING ") + "(" + ", ".join(map(xy, points)) + ")" for m, points in runs]
    return text[0] if len(text) == 1 else "COMPOUNDCURVE (" + ", ".join(text) + ")"


def polygon_text(rings, arcs):
    return ("CURVEPOLYGON (" if arcs else "POLYGON (") + ", ".join(ring_text(r, arcs) for r in rings) + ")"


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


def wkt_text(faces, arcs):
    return "GEOMETRYCOLLECTION (" + ", ".join(polygon_text(rings, arcs) for _, rings in faces) + ")\n"


def write_dxf(faces, path, arcs):
    import ezdxf
    doc = ezdxf.new("R2010")
    for layer, rings in faces:
        if layer not in doc.layers:
            doc.layers.add(layer)
        for ring in rings:
            # An arc from a vertex is its bulge: the tangent of a quarter of its signed sweep.
            points = [(p[0], p[1], 0.0 if m is None else math.tan(sweep(p, q) / 4)) for p, q, m in edges(ring, arcs)]
            doc.modelspace().add_lwpolyline(points, format="xyb", close=True, dxfattribs={"layer": layer})
    doc.saveas(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output")
    parser.add_argument("--slots", type=int, default=24)
    parser.add_argument("--poles", type=int, default=8)
    parser.add_argument("--points-per-slot", type=int, default=4)
    parser.add_argument("--arcs", action="store_true", help="circles as true arcs, not polylines")
    args = parser.parse_args()
    faces = lamination(args.slots, args.poles, args.points_per_slot)
    if args.output.endswith(".dxf"):
        write_dxf(faces, args.output, args.arcs)
    else:
        with open(args.output, "w") as f:
            f.write(wkt_text(faces, args.arcs))


if __name__ == "__main__":
    main()
