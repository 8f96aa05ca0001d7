#!/usr/bin/env python3
"""Writes the procedural maps of the normalmap and bumpmap cases as 8-bit PNGs (standard library
only: the PNG is zlib-compressed scanlines).

  domes.png      a tangent-space normal map, 32 x 32: a 4 x 4 grid of spherical domes, the
                 normal (x, y, z) of the height field stored as (x + 1) / 2 per channel, x along
                 the image's columns (u) and y down its rows (v), as Mitsuba's normalmap reads it
  domes-dx.png   the same with the green channel inverted (the other common convention): the
                 negative control's map
  ridges.png     a height map for bumpmap, 16 x 16, grey: diagonal ridges and a dimple
  glow.png       an emitter's radiance for emit-texture, 16 x 8: warm and cool bands with a
                 brighter spot, every texel between 0.35 and 1 (sRGB-decoded when read)
"""
import math
import os
import struct
import zlib


def write_png(path, width, height, channels, rows):
    """rows: height lists of width * channels values in [0, 1]."""
    kind = {1: 0, 3: 2}[channels]
    raw = b"".join(
        b"\0" + bytes(max(0, min(255, round(v * 255))) for v in row) for row in rows)

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, kind, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def dome_normal(x, y, size=32, cells=4):
    """The normal at texel centre (x, y) of a grid of domes of radius 0.42 of a cell."""
    cell = size / cells
    cx = (x + 0.5) % cell / cell - 0.5
    cy = (y + 0.5) % cell / cell - 0.5
    r2, big = cx * cx + cy * cy, 0.42 * 0.42
    if r2 >= big:
        return (0.0, 0.0, 1.0)
    h = math.sqrt(big - r2)  # a sphere's cap: its gradient is -(cx, cy) / h
    nx, ny, nz = cx / h, cy / h, 1.0
    norm = math.sqrt(nx * nx + ny * ny + nz * nz)
    # Flattened to 60% of the sphere's slope, so no normal lies near the horizon.
    nx, ny = 0.6 * nx / norm, 0.6 * ny / norm
    return (nx, ny, math.sqrt(max(0.0, 1.0 - nx * nx - ny * ny)))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    size = 32
    for name, green in (("domes.png", 1.0), ("domes-dx.png", -1.0)):
        rows = []
        for y in range(size):
            row = []
            for x in range(size):
                nx, ny, nz = dome_normal(x, y, size)
                row += [(nx + 1) / 2, (green * ny + 1) / 2, (nz + 1) / 2]
            rows.append(row)
        write_png(os.path.join(here, name), size, size, 3, rows)
    n = 16
    rows = []
    for y in range(n):
        row = []
        for x in range(n):
            u, v = (x + 0.5) / n, (y + 0.5) / n
            ridge = 0.5 + 0.5 * math.sin(2 * math.pi * 2 * (u + v))
            d2 = (u - 0.7) ** 2 + (v - 0.3) ** 2
            dimple = -0.6 * math.exp(-d2 / 0.02)
            row.append(max(0.0, min(1.0, 0.25 + 0.5 * ridge + dimple)))
        rows.append(row)
    write_png(os.path.join(here, "ridges.png"), n, n, 1, rows)
    rows = []
    for y in range(8):
        row = []
        for x in range(16):
            band = (x // 4) % 2
            spot = 0.3 if (x - 11) ** 2 + (y - 2) ** 2 <= 2 else 0.0
            warm, cool = (1.0, 0.75, 0.45), (0.45, 0.65, 1.0)
            c = warm if band == 0 else cool
            row += [min(1.0, 0.7 * ch + spot) for ch in c]
        rows.append(row)
    write_png(os.path.join(here, "glow.png"), 16, 8, 3, rows)


if __name__ == "__main__":
    main()
