#!/usr/bin/env python3
"""Writes glint's own skin and morph test assets into assets/gltf/ (run from anywhere; standard library only):

- skinned_cylinder.gltf: a cylinder (radius 0.25, y from 0 to 2, 24 rings x 16 segments, NORMAL) skinned to two
  joints (node 1 at the origin, node 2 its child at y = 1), JOINTS_0 as UNSIGNED_BYTE and WEIGHTS_0 as
  normalized UNSIGNED_SHORT, inverse bind matrices; clip "bend": joint 2 turns about z, 0 -> 60 deg -> -30 deg
  -> 0 (LINEAR, keys at 0, 1, 2, 3 s) and scales non-uniformly (STEP at 1.5 s).
- morph_sphere.gltf: a UV sphere (radius 1, 24 x 12, NORMAL) with two morph targets: 0 blends it into the cube
  [-0.8, 0.8]^3 (POSITION and NORMAL displacements), 1 (a sparse accessor) lifts the top cap by 0.3; the mesh's
  default weights (0, 0), and clip "blend" animating both weights (CUBICSPLINE, keys at 0, 1, 2 s).

The buffers are embedded (base64), so each file stands alone; both stay far below 100 KB.
"""

import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "assets", "gltf")


class Buffer:
    """One binary buffer with its views and accessors."""

    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def view(self, payload):
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)})
        self.data.extend(payload)
        return len(self.views) - 1

    def accessor(self, fmt, component_type, kind, rows, normalized=False, bounds=False):
        flat = [x for r in rows for x in r]
        view = self.view(struct.pack("<" + fmt * len(flat), *flat))
        acc = {"bufferView": view, "componentType": component_type, "count": len(rows), "type": kind}
        if normalized:
            acc["normalized"] = True
        if bounds:
            n = len(rows[0])
            acc["min"] = [min(struct.unpack("<f", struct.pack("<f", r[i]))[0] for r in rows) for i in range(n)]
            acc["max"] = [max(struct.unpack("<f", struct.pack("<f", r[i]))[0] for r in rows) for i in range(n)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def floats(self, kind, rows, bounds=False):
        return self.accessor("f", 5126, kind, rows, bounds=bounds)

    def gltf(self, body):
        body["asset"] = {"version": "2.0", "generator": "glint scripts/make_deform_assets.py"}
        body["accessors"] = self.accessors
        body["bufferViews"] = self.views
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()
        body["buffers"] = [{"byteLength": len(self.data), "uri": uri}]
        return body


def write(name, body):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        json.dump(body, f, separators=(",", ":"))
        f.write("\n")
    print(path, os.path.getsize(path), "bytes")


def smoothstep(a, b, x):
    t = min(max((x - a) / (b - a), 0.0), 1.0)
    return t * t * (3 - 2 * t)


def skinned_cylinder():
    rings, segments, radius = 24, 16, 0.25
    positions, normals, joints, weights = [], [], [], []
    for i in range(rings + 1):
        y = 2.0 * i / rings
        w = smoothstep(0.7, 1.3, y)
        w1 = round(w * 65535)
        for j in range(segments):
            a = 2 * math.pi * j / segments
            positions.append((radius * math.cos(a), y, radius * math.sin(a)))
            normals.append((math.cos(a), 0.0, math.sin(a)))
            joints.append((0, 1, 0, 0))
            weights.append((65535 - w1, w1, 0, 0))
    indices = []
    for i in range(rings):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            c, d = a + segments, b + segments
            indices += [a, c, b, b, c, d]
    buf = Buffer()
    idx = buf.accessor("H", 5123, "SCALAR", [(i,) for i in indices])
    pos = buf.floats("VEC3", positions, bounds=True)
    nor = buf.floats("VEC3", normals)
    jnt = buf.accessor("B", 5121, "VEC4", joints)
    wgt = buf.accessor("H", 5123, "VEC4", weights, normalized=True)
    # Column-major inverse bind matrices: joint 1 at the origin (identity), joint 2 at y = 1.
    ibm = buf.floats("MAT4", [
        (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1),
        (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1),
    ])
    times = buf.floats("SCALAR", [(0.0,), (1.0,), (2.0,), (3.0,)], bounds=True)

    def rot_z(deg):
        h = math.radians(deg) / 2
        return (0.0, 0.0, math.sin(h), math.cos(h))

    rotations = buf.floats("VEC4", [rot_z(0), rot_z(60), rot_z(-30), rot_z(0)])
    scale_times = buf.floats("SCALAR", [(0.0,), (1.5,), (3.0,)], bounds=True)
    scales = buf.floats("VEC3", [(1, 1, 1), (1.4, 0.8, 1.2), (1, 1, 1)])
    body = {
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"name": "cylinder", "mesh": 0, "skin": 0},
            {"name": "root joint", "children": [2]},
            {"name": "bending joint", "translation": [0, 1, 0]},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor, "JOINTS_0": jnt,
                                                   "WEIGHTS_0": wgt}, "indices": idx, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.5}}],
        "skins": [{"joints": [1, 2], "inverseBindMatrices": ibm, "skeleton": 1}],
        "animations": [{
            "name": "bend",
            "samplers": [{"input": times, "output": rotations, "interpolation": "LINEAR"},
                         {"input": scale_times, "output": scales, "interpolation": "STEP"}],
            "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}},
                         {"sampler": 1, "target": {"node": 2, "path": "scale"}}],
        }],
    }
    write("skinned_cylinder.gltf", buf.gltf(body))


def cube_point(p):
    """The point of the cube [-0.8, 0.8]^3 on the ray through p, and the cube's normal there."""
    m = max(abs(c) for c in p)
    axis = max(range(3), key=lambda i: abs(p[i]))
    n = [0.0, 0.0, 0.0]
    n[axis] = math.copysign(1.0, p[axis])
    return tuple(0.8 * c / m for c in p), tuple(n)


def morph_sphere():
    sectors, stacks = 24, 12
    positions, normals = [], []
    for i in range(stacks + 1):
        phi = math.pi * i / stacks
        for j in range(sectors + 1):
            theta = 2 * math.pi * j / sectors
            p = (math.sin(phi) * math.cos(theta), math.cos(phi), -math.sin(phi) * math.sin(theta))
            positions.append(p)
            normals.append(p)
    indices = []
    for i in range(stacks):
        for j in range(sectors):
            a, b = i * (sectors + 1) + j, i * (sectors + 1) + j + 1
            c, d = a + sectors + 1, b + sectors + 1
            if i != 0:
                indices += [a, c, b]
            if i != stacks - 1:
                indices += [b, c, d]
    cube_dp, cube_dn = [], []
    for p, n in zip(positions, normals):
        q, m = cube_point(p)
        cube_dp.append(tuple(q[k] - p[k] for k in range(3)))
        cube_dn.append(tuple(m[k] - n[k] for k in range(3)))
    buf = Buffer()
    idx = buf.accessor("H", 5123, "SCALAR", [(i,) for i in indices])
    pos = buf.floats("VEC3", positions, bounds=True)
    nor = buf.floats("VEC3", normals)
    t0p = buf.floats("VEC3", cube_dp, bounds=True)
    t0n = buf.floats("VEC3", cube_dn)
    # Target 1: sparse, the top cap (y > 0.8) lifted by 0.3; every other displacement zero.
    lifted = [k for k, p in enumerate(positions) if p[1] > 0.8]
    ind_view = buf.view(struct.pack("<" + "H" * len(lifted), *lifted))
    val_view = buf.view(struct.pack("<" + "f" * 3 * len(lifted), *[x for _ in lifted for x in (0.0, 0.3, 0.0)]))
    buf.accessors.append({
        "componentType": 5126, "count": len(positions), "type": "VEC3",
        "min": [0.0, 0.0, 0.0], "max": [0.0, 0.3, 0.0],
        "sparse": {"count": len(lifted), "indices": {"bufferView": ind_view, "componentType": 5123},
                   "values": {"bufferView": val_view}},
    })
    t1p = len(buf.accessors) - 1
    times = buf.floats("SCALAR", [(0.0,), (1.0,), (2.0,)], bounds=True)
    # CUBICSPLINE: per key (in-tangents, values, out-tangents), two weights each.
    keys = [
        (0.0, 0.0), (0.0, 0.0), (1.5, 0.0),
        (0.0, 0.0), (1.0, 1.0), (0.0, 0.0),
        (-1.5, 0.0), (0.0, 0.0), (0.0, 0.0),
    ]
    weights = buf.floats("SCALAR", [(w,) for k in keys for w in k])
    body = {
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "morphing sphere", "mesh": 0}],
        "meshes": [{
            "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor}, "indices": idx, "material": 0,
                            "targets": [{"POSITION": t0p, "NORMAL": t0n}, {"POSITION": t1p}]}],
            "weights": [0.0, 0.0],
        }],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.6, 0.8, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 0.4}}],
        "animations": [{
            "name": "blend",
            "samplers": [{"input": times, "output": weights, "interpolation": "CUBICSPLINE"}],
            "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
        }],
    }
    write("morph_sphere.gltf", buf.gltf(body))


if __name__ == "__main__":
    skinned_cylinder()
    morph_sphere()
