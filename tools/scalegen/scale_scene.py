#!/usr/bin/env python3
"""Scenes for the scale measurements (docs/performance.md): a lit, gently waving grid of about TRIANGLES
triangles, split into DRAWS primitives (one mesh node each), a point light and a camera that sees all of it.

Usage: python3 tools/scalegen/scale_scene.py --triangles 1000000 [--draws 1] [--unshared] -o /tmp/scale_1m.gltf
Writes OUT.gltf and OUT.bin (generated data: never committed). Deterministic: the same arguments give the
same bytes. Only the standard library (array, json, math).
"""
import argparse
import array
import json
import math
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--triangles", type=int, required=True)
    ap.add_argument("--draws", type=int, default=1)
    ap.add_argument("--unshared", action="store_true",
                    help="every triangle its own three vertices (indices 0, 1, 2, ...): no vertex is reused, so a "
                         "renderer's vertex cache cannot matter (docs/performance.md)")
    ap.add_argument("-o", "--output", required=True, help="OUT.gltf (OUT.bin is written beside it)")
    a = ap.parse_args()
    n = max(1, round(math.sqrt(a.triangles / 2.0)))  # columns; 2 n^2 triangles in all
    draws = max(1, min(a.draws, n))
    base = os.path.splitext(a.output)[0]
    bin_name = os.path.basename(base) + ".bin"
    blob = bytearray()
    doc = {"asset": {"version": "2.0", "generator": "lampa tools/scalegen/scale_scene.py"},
           "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [], "accessors": [], "bufferViews": [],
           "materials": [{"name": "matte", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.6, 0.5, 1.0],
                                                                    "metallicFactor": 0.0, "roughnessFactor": 0.5}}],
           "extensionsUsed": ["KHR_lights_punctual"],
           "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1.0, 0.95, 0.9],
                                                              "intensity": 1.0}]}},
           "cameras": [{"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.1, "zfar": 20.0}}]}
    total = 0
    for d in range(draws):
        r0, r1 = n * d // draws, n * (d + 1) // draws
        rows = r1 - r0
        verts = grid_rows(n, r0, r1)  # this strip's rows only (shared edge rows are repeated per strip)
        idx = array.array("I")
        for j in range(rows):
            for i in range(n):
                k = j * (n + 1) + i
                idx.extend((k, k + 1, k + n + 2, k, k + n + 2, k + n + 1))
        if a.unshared:  # the same triangles, unwelded
            welded = verts
            verts = array.array("f")
            for k in idx:
                verts.extend(welded[6 * k:6 * k + 6])
            idx = array.array("I", range(len(idx)))
        total += len(idx) // 3
        vcount = len(verts) // 6
        pos_min = [min(verts[c::6]) for c in range(3)]
        pos_max = [max(verts[c::6]) for c in range(3)]
        vb = len(blob)
        blob += verts.tobytes()
        ib = len(blob)
        blob += idx.tobytes()
        bv = len(doc["bufferViews"])
        doc["bufferViews"] += [{"buffer": 0, "byteOffset": vb, "byteLength": ib - vb, "byteStride": 24, "target": 34962},
                               {"buffer": 0, "byteOffset": ib, "byteLength": len(blob) - ib, "target": 34963}]
        ac = len(doc["accessors"])
        doc["accessors"] += [
            {"bufferView": bv, "byteOffset": 0, "componentType": 5126, "count": vcount, "type": "VEC3",
             "min": pos_min, "max": pos_max},
            {"bufferView": bv, "byteOffset": 12, "componentType": 5126, "count": vcount, "type": "VEC3"},
            {"bufferView": bv + 1, "componentType": 5125, "count": len(idx), "type": "SCALAR"}]
        doc["meshes"].append({"primitives": [{"attributes": {"POSITION": ac, "NORMAL": ac + 1}, "indices": ac + 2,
                                              "material": 0}]})
        doc["nodes"].append({"name": "strip%d" % d, "mesh": d})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)
    doc["nodes"] += [{"name": "light", "extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0.3, 0.4, 1.2]},
                     {"name": "camera", "camera": 0, "translation": [0.0, -1.6, 1.9],
                      "rotation": [0.3826834, 0.0, 0.0, 0.9238795]}]
    doc["scenes"][0]["nodes"] += [len(doc["nodes"]) - 2, len(doc["nodes"]) - 1]
    doc["buffers"] = [{"uri": bin_name, "byteLength": len(blob)}]
    with open(base + ".bin", "wb") as f:
        f.write(blob)
    with open(base + ".gltf", "w") as f:
        json.dump(doc, f, indent=1)
    print("%s: %d triangles in %d draw(s), %.1f MiB of data" % (base + ".gltf", total, draws, len(blob) / 2**20))
    return 0


def grid_rows(n, r0, r1):
    """Vertices (x, y, z, nx, ny, nz) of rows r0..r1 (inclusive) of an (n+1) x (n+1) grid over [-1, 1]^2 with a
    wave in z."""
    v = array.array("f")
    for j in range(r0, r1 + 1):
        y = -1.0 + 2.0 * j / n
        for i in range(n + 1):
            x = -1.0 + 2.0 * i / n
            z = 0.05 * math.sin(6.0 * x) * math.cos(5.0 * y)
            dzdx = 0.3 * math.cos(6.0 * x) * math.cos(5.0 * y)
            dzdy = -0.25 * math.sin(6.0 * x) * math.sin(5.0 * y)
            inv = 1.0 / math.sqrt(dzdx * dzdx + dzdy * dzdy + 1.0)
            v.extend((x, y, z, -dzdx * inv, -dzdy * inv, inv))
    return v


if __name__ == "__main__":
    sys.exit(main())
