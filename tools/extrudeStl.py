#!/usr/bin/env python3
"""Writes a closed ASCII STL: a convex polygon of the x-y plane extruded along z.

    tools/extrudeStl.py NAME Z0 Z1 X0 Y0 X1 Y1 ... > NAME.stl

The vertices go round the polygon counter-clockwise (seen from +z); the
triangles are wound so that their normals point out of the solid (the
right-hand rule), as Spume's STL reader expects. A box is the extrusion of a
rectangle."""
import sys


def facet(out, a, b, c):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    norm = sum(x * x for x in n) ** 0.5
    n = [x / norm for x in n]
    out.write("  facet normal %.9g %.9g %.9g\n    outer loop\n" % tuple(n))
    for p in (a, b, c):
        out.write("      vertex %.9g %.9g %.9g\n" % tuple(p))
    out.write("    endloop\n  endfacet\n")


def main():
    name, z0, z1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    xy = [float(v) for v in sys.argv[4:]]
    poly = list(zip(xy[0::2], xy[1::2]))
    if len(poly) < 3:
        sys.exit("at least three vertices")
    out = sys.stdout
    out.write("solid %s\n" % name)
    n = len(poly)
    for i in range(n):  # the sides, outward for a counter-clockwise polygon
        (xa, ya), (xb, yb) = poly[i], poly[(i + 1) % n]
        facet(out, (xa, ya, z0), (xb, yb, z0), (xb, yb, z1))
        facet(out, (xa, ya, z0), (xb, yb, z1), (xa, ya, z1))
    for i in range(1, n - 1):  # the caps, by fans: -z below, +z above
        facet(out, (poly[0][0], poly[0][1], z0), (poly[i + 1][0], poly[i + 1][1], z0), (poly[i][0], poly[i][1], z0))
        facet(out, (poly[0][0], poly[0][1], z1), (poly[i][0], poly[i][1], z1), (poly[i + 1][0], poly[i + 1][1], z1))
    out.write("endsolid %s\n" % name)


main()
