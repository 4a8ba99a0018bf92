#!/usr/bin/env python3
"""Writes the example textures of graphs/textures/ (RGBA8 PNGs), with the standard library only."""
import os
import struct
import zlib


def write_png(path, width, height, pixel):
    rows = b"".join(b"\x00" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "graphs", "textures")
    os.makedirs(out, exist_ok=True)
    # 8x8 cells of 8 texels: warm and cool, so orientation and tiling show.
    write_png(os.path.join(out, "checker.png"), 64, 64,
              lambda x, y: (230, 140, 40, 255) if ((x // 8) + (y // 8)) % 2 == 0 else (40, 90, 200, 255))
    # Specular mask: a bright disc in the middle, dull outside.
    def mask(x, y):
        d = ((x - 31.5) ** 2 + (y - 31.5) ** 2) ** 0.5
        v = 255 if d < 20 else 30
        return (v, v, v, 255)
    write_png(os.path.join(out, "specular_mask.png"), 64, 64, mask)
    # A 4x4 texture with distinct texels, for 1:1 texel-to-pixel tests.
    write_png(os.path.join(out, "texels4.png"), 4, 4,
              lambda x, y: (x * 60 + 15, y * 60 + 15, (x + y) * 25 + 10, 255))
    # Bricks: a tangent-space normal map (glTF's convention: +x along u, +y the texture's up) of a
    # height field, bricks of 32 x 16 texels in rows offset by half a brick, 2-texel mortar joints
    # and a 3-texel bevel, tiling seamlessly.
    write_png(os.path.join(out, "brick_normal.png"), 64, 64, brick_normal)
    # Their albedo (sRGB-encoded, as painted colour textures are): each brick a slightly different
    # red-brown, grey mortar; and a linear specular mask (data): bricks dull, joints duller still.
    write_png(os.path.join(out, "brick_albedo.png"), 64, 64, brick_albedo)
    write_png(os.path.join(out, "brick_specular.png"), 64, 64, brick_specular)


def brick_index(x, y):
    row = y // 16
    return row * 2 + (x + (16 if row % 2 else 0)) // 32


def brick_albedo(x, y):
    if brick_height(x, y) == 0.0:
        return (150, 145, 135, 255)
    shade = (brick_index(x, y) * 37) % 7 - 3  # a stable variation per brick
    return (178 + 6 * shade, 86 + 3 * shade, 62 + 2 * shade, 255)


def brick_specular(x, y):
    v = 20 if brick_height(x, y) == 0.0 else 70 + ((brick_index(x, y) * 53) % 5) * 8
    return (v, v, v, 255)


def brick_height(x, y):
    row = (y // 16) % 4
    bx = (x + (16 if row % 2 else 0)) % 32
    by = y % 16
    edge = min(bx, 31 - bx, by, 15 - by) - 1  # distance into the brick from its joint
    return 0.0 if edge < 0 else min(1.0, edge / 3.0)


def brick_normal(x, y):
    h = lambda u, v: brick_height(u % 64, v % 64)
    strength = 2.0
    du = (h(x + 1, y) - h(x - 1, y)) / 2
    dup = (h(x, y - 1) - h(x, y + 1)) / 2  # rows grow downwards; the texture's up is -y
    n = (-strength * du, -strength * dup, 1.0)
    length = sum(c * c for c in n) ** 0.5
    return tuple(int(round((c / length + 1) / 2 * 255)) for c in n) + (255,)


if __name__ == "__main__":
    main()
