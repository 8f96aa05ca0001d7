#!/usr/bin/env python3
"""Writes the test assets of the mesh-normals and serialized cases, from mesh.ply (an icosphere
of 80 faces with normals and uv):
  ico-flat.ply     the icosphere subdivided once (320 faces), positions only
  ico.serialized   Mitsuba's serialized format (version 4), three meshes behind one end-of-file
                   table: 0 a tetrahedron (float, no normals); 1 the icosphere with its normals
                   and uv, in double precision; 2 the subdivided icosphere without normals or uv
                   (float): Mitsuba computes its normals
Run from anywhere: python3 tests/mitsuba/scenes/assets/make_serialized.py"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def read_ply(path):
    lines = open(path).read().split("\n")
    end = lines.index("end_header")
    nv = int(next(l for l in lines if l.startswith("element vertex")).split()[2])
    verts = [list(map(float, l.split())) for l in lines[end + 1:end + 1 + nv]]
    faces = [list(map(int, l.split()))[1:4] for l in lines[end + 1 + nv:] if l.strip()]
    return verts, faces


def mesh(name, pos, faces, normals=None, uv=None, double=False):
    flags = (0x0001 if normals else 0) | (0x0002 if uv else 0) | (0x2000 if double else 0x1000)
    f = "d" if double else "f"
    data = struct.pack("<I", flags) + name.encode() + b"\0"
    data += struct.pack("<QQ", len(pos), len(faces))
    for arr in (pos, normals, uv):
        if arr:
            data += b"".join(struct.pack("<%d%s" % (len(v), f), *v) for v in arr)
    data += b"".join(struct.pack("<3I", *t) for t in faces)
    return struct.pack("<HH", 0x041C, 4) + zlib.compress(data)


def subdivide(pos, faces):
    """Each triangle into four, the new vertices pushed out onto the unit sphere."""
    pos, mid, out = [list(p) for p in pos], {}, []

    def middle(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            m = [(pos[a][i] + pos[b][i]) / 2 for i in range(3)]
            r = sum(x * x for x in m) ** 0.5
            pos.append([x / r for x in m])
            mid[key] = len(pos) - 1
        return mid[key]

    for a, b, c in faces:
        ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
        out += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
    return pos, out


verts, faces = read_ply(os.path.join(HERE, "mesh.ply"))
fine_pos, fine_faces = subdivide([v[:3] for v in verts], faces)
with open(os.path.join(HERE, "ico-flat.ply"), "w") as f:
    f.write("ply\nformat ascii 1.0\ncomment Tide test: mesh.ply's icosphere subdivided once "
            "(320 faces), without normals or uv (make_serialized.py)\n")
    f.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
            % len(fine_pos))
    f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n"
            % len(fine_faces))
    for p in fine_pos:
        f.write("%.6f %.6f %.6f\n" % tuple(p))
    for t in fine_faces:
        f.write("3 %d %d %d\n" % tuple(t))
tet = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
parts = [
    mesh("tetrahedron", tet, [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]),
    mesh("icosphere", [v[:3] for v in verts], faces, [v[3:6] for v in verts],
         [v[6:8] for v in verts], double=True),
    mesh("icosphere-flat", fine_pos, fine_faces),
]
out, offsets = b"", []
for p in parts:
    offsets.append(len(out))
    out += p
out += struct.pack("<%dQ" % len(offsets), *offsets) + struct.pack("<I", len(offsets))
open(os.path.join(HERE, "ico.serialized"), "wb").write(out)
