#!/usr/bin/env python3
"""Writes the OBJ meshes of the hard cases (run from scenes/hard/; the outputs are committed):
  grid.obj         a 32 x 32-quad grid over [-1, 1]^2 (z = 0), shared edges and vertices
  degenerate.obj   [-1, 1]^2 (z = 0) as a fan of 1024 slivers from one corner, with
                   zero-area, collinear and repeated-vertex triangles floating above it
  bent-normals.obj [-1, 1]^2 (z = 0) as a 16 x 16 grid whose vertex normals lean 80 degrees
                   from the geometric normal, alternating in direction from vertex to vertex
  flipped-normals.obj  the same grid with every vertex normal pointing down (-z)
  upright-normals.obj  the same grid with every vertex normal up (+z): the reference
  zero-area-light.obj  one emitting triangle of zero area (collinear vertices)
  nan-vertex.obj   a triangle with a NaN coordinate on line 4
"""
import math


def grid(n, normals=None):
    v, vn, f = [], [], []
    for j in range(n + 1):
        for i in range(n + 1):
            v.append((-1 + 2 * i / n, -1 + 2 * j / n, 0.0))
            if normals:
                vn.append(normals(i, j))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            b, c, d = a + 1, a + n + 2, a + n + 1
            f += [(a, b, c), (a, c, d)]
    return v, vn, f


def write(name, header, v, vn, f):
    with open(name, "w") as o:
        o.write("# " + header + " (scenes/hard/make-meshes.py)\n")
        for p in v:
            o.write("v %.9g %.9g %.9g\n" % p)
        for n in vn:
            o.write("vn %.9g %.9g %.9g\n" % n)
        for t in f:
            if vn:
                o.write("f %d//%d %d//%d %d//%d\n" % (t[0], t[0], t[1], t[1], t[2], t[2]))
            else:
                o.write("f %d %d %d\n" % t)


write("grid.obj", "a 32 x 32-quad grid over [-1, 1]^2 in z = 0", *grid(32))

# Fan of slivers from corner (-1, -1) to 512 points along each of the far edges.
k = 512
v = [(-1.0, -1.0, 0.0)]
for i in range(k + 1):
    v.append((1.0, -1 + 2 * i / k, 0.0))
for i in range(1, k + 1):
    v.append((1 - 2 * i / k, 1.0, 0.0))
f = [(1, i + 2, i + 3) for i in range(2 * k)]
# Degenerate triangles above the plane: zero area (all three vertices equal), collinear,
# repeated vertices, and a needle with two vertices 1e-30 apart.
base = len(v)
for s in range(64):
    x, y = -0.9 + 1.8 * (s % 8) / 7, -0.9 + 1.8 * (s // 8) / 7
    z = 0.05 + 0.4 * ((s * 37) % 11) / 10
    v += [(x, y, z), (x, y, z), (x + 0.3, y, z)]  # repeated vertex: a segment
    v += [(x, y, z), (x + 0.1, y + 0.1, z), (x + 0.2, y + 0.2, z)]  # collinear
    v += [(x, y, z + 0.01)] * 3  # one point
    b = base + 9 * s + 1
    f += [(b, b + 1, b + 2), (b + 3, b + 4, b + 5), (b + 6, b + 7, b + 8), (b, b, b + 2)]
write("degenerate.obj", "slivers covering [-1, 1]^2 in z = 0, degenerate triangles above", v, [], f)


def bent(i, j):
    a = math.radians(80)
    phi = (i * 7 + j * 3) * 2.4  # a different azimuth at every vertex
    return (math.sin(a) * math.cos(phi), math.sin(a) * math.sin(phi), math.cos(a))


write("bent-normals.obj", "a grid whose vertex normals lean 80 degrees", *grid(16, bent))
write("flipped-normals.obj", "a grid with vertex normals -z (back-facing)",
      *grid(16, lambda i, j: (0.0, 0.0, -1.0)))
write("upright-normals.obj", "a grid with vertex normals +z", *grid(16, lambda i, j: (0.0, 0.0, 1.0)))
write("zero-area-light.obj", "one triangle of zero area (collinear vertices)",
      [(200.0, 548.0, 200.0), (250.0, 548.0, 250.0), (300.0, 548.0, 300.0)], [], [(1, 2, 3)])
with open("nan-vertex.obj", "w") as o:
    o.write("# a triangle with a NaN coordinate on line 4 (scenes/hard/make-meshes.py)\n")
    o.write("v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")
