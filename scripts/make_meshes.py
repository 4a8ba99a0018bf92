#!/usr/bin/env python3
"""Writes the example meshes of graphs/meshes/ with the standard library only: a vertex-coloured
square pyramid as glTF 2.0 (one .gltf, its buffer embedded as a data URI)."""
import base64
import json
import math
import os
import struct


def pyramid():
    # Apex above a square base of side 2 at y = -0.6; flat normals, one colour per corner.
    apex = (0.0, 0.9, 0.0)
    base = [(-1.0, -0.6, 1.0), (1.0, -0.6, 1.0), (1.0, -0.6, -1.0), (-1.0, -0.6, -1.0)]
    colours = [(1.0, 0.25, 0.2, 1.0), (0.95, 0.8, 0.2, 1.0), (0.2, 0.7, 0.35, 1.0), (0.25, 0.4, 0.95, 1.0)]
    white = (1.0, 1.0, 1.0, 1.0)
    positions, normals, colors = [], [], []

    def triangle(a, b, c, ca, cb, cc):
        e1 = [b[i] - a[i] for i in range(3)]
        e2 = [c[i] - a[i] for i in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        length = math.sqrt(sum(x * x for x in n))
        n = [x / length for x in n]
        for p, col in ((a, ca), (b, cb), (c, cc)):
            positions.append(p)
            normals.append(n)
            colors.append(col)

    for i in range(4):  # the sides, counter-clockwise seen from outside
        j = (i + 1) % 4
        triangle(base[i], base[j], apex, colours[i], colours[j], white)
    triangle(base[0], base[3], base[2], colours[0], colours[3], colours[2])  # the bottom, seen from below
    triangle(base[0], base[2], base[1], colours[0], colours[2], colours[1])
    return positions, normals, colors


def write_gltf(path, positions, normals, colors):
    count = len(positions)
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    data += b"".join(struct.pack("<3f", *n) for n in normals)
    data += b"".join(struct.pack("<4f", *c) for c in colors)
    views = [(0, 12 * count), (12 * count, 12 * count), (24 * count, 16 * count)]
    doc = {
        "asset": {"version": "2.0", "generator": "fenyx scripts/make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "pyramid"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "COLOR_0": 2}, "mode": 4}]}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n} for o, n in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3",
             "min": [min(p[i] for p in positions) for i in range(3)],
             "max": [max(p[i] for p in positions) for i in range(3)]},
            {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": count, "type": "VEC4"},
        ],
    }
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "graphs", "meshes")
    os.makedirs(out, exist_ok=True)
    write_gltf(os.path.join(out, "pyramid.gltf"), *pyramid())


if __name__ == "__main__":
    main()
