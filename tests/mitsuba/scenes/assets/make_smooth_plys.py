#!/usr/bin/env python3
"""Writes the low-poly PLY mesh of tests/mitsuba/scenes/smooth-normals.xml: a regular
tetrahedron (4 shared vertices, faces wound outwards, no normals), whose computed vertex normals
part 70.5 degrees from its faces' (the case's icosahedron is colour-ico.ply, from
make_colour_plys.py). Run from this directory."""
import math

v = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
faces = []
for t in [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]:
    a, b, c = (v[i] for i in t)
    e1 = [b[k] - a[k] for k in range(3)]
    e2 = [c[k] - a[k] for k in range(3)]
    n = (e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
         e1[0] * e2[1] - e1[1] * e2[0])
    centre = [sum(v[i][k] for i in t) for k in range(3)]
    outwards = sum(n[k] * centre[k] for k in range(3)) > 0
    faces.append(t if outwards else (t[0], t[2], t[1]))
with open("tetra.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
            "end_header\n")
    for p in v:
        f.write("%.6f %.6f %.6f\n" % tuple(c / math.sqrt(3) for c in p))
    for t in faces:
        f.write("3 %d %d %d\n" % t)
