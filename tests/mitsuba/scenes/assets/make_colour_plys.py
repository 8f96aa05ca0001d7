#!/usr/bin/env python3
"""Writes the PLY meshes with colours of tests/mitsuba/scenes/mesh-attribute.xml (Mitsuba's
vertex_color and face_color): a wavy grid with float vertex colours (ASCII) and an
icosahedron with float vertex and double face colours (binary, big-endian). Run from this directory."""
import math
import struct


def grid(n=8):
    verts, faces = [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = 2 * i / n - 1, 2 * j / n - 1
            z = 0.15 * math.sin(3 * x) * math.cos(2 * y)
            colour = (0.1 + 0.8 * i / n, 0.1 + 0.8 * j / n, 0.9 - 0.7 * (i + j) / (2 * n))
            verts.append(((x, y, z), colour))
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return verts, faces


def write_grid(path):
    verts, faces = grid()
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\n" % len(verts))
        for p in ("x", "y", "z", "red", "green", "blue"):
            f.write("property float %s\n" % p)
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(faces))
        for (p, c) in verts:
            f.write("%.6f %.6f %.6f %.4f %.4f %.4f\n" % (p + c))
        for t in faces:
            f.write("3 %d %d %d\n" % t)


def write_ico(path):
    g = (1 + 5 ** 0.5) / 2
    v = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g), (0, -1, -g),
         (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    with open(path, "wb") as out:
        out.write(b"ply\nformat binary_big_endian 1.0\nelement vertex 12\n"
                  b"property float x\nproperty float y\nproperty float z\n"
                  b"property float red\nproperty float green\nproperty float blue\n"
                  b"element face 20\nproperty list uchar int vertex_indices\n"
                  b"property double r\nproperty double g\nproperty double b\nend_header\n")
        for p in v:
            unit = [c / math.sqrt(1 + g * g) for c in p]
            out.write(struct.pack(">6f", *unit, *(0.5 + 0.4 * c for c in unit)))
        for k, t in enumerate(f):
            h = k / 20.0
            colour = (0.15 + 0.7 * h, 0.8 - 0.6 * h, 0.2 + 0.6 * abs(math.sin(5 * h)))
            out.write(struct.pack(">B3i3d", 3, *t, *colour))


write_grid("colour-grid.ply")
write_ico("colour-ico.ply")
