#!/usr/bin/python3
"""Reads an objects.glb with nothing but json and struct and checks it against map.json.

The container and accessors against the glTF 2.0 specification; every mesh against its map
object analytically: each vertex, taken into the object's frame, lies on the super-quadric of
map.json's axes and exponents (the implicit function is 1) and inside its box, the poles reach
+-a3, every triangle faces outwards, and the mesh has the (rings - 1) x segments + 2 vertices of
host/backend/mesh.h and as many as the object has in objects.ply. Exit 1 with one line per problem.

usage: check_glb.py objects.glb map.json objects.ply
"""
import json
import math
import struct
import sys

RINGS, SEGMENTS = 24, 48
PALETTE = {
    "display": (66, 135, 245), "table": (245, 166, 35), "bathtub": (80, 200, 220),
    "trashbin": (140, 140, 60), "sofa": (200, 60, 160), "chair": (230, 60, 50),
    "cabinet": (60, 180, 75), "bookshelf": (150, 90, 40),
}


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2, "not a glTF 2.0 binary"
    assert length == len(data), "header length %d, file %d bytes" % (length, len(data))
    chunks, at = [], 12
    while at < len(data):
        size, kind = struct.unpack_from("<I4s", data, at)
        assert size % 4 == 0, "chunk of %d bytes, not a multiple of 4" % size
        chunks.append((kind, data[at + 8:at + 8 + size]))
        at += 8 + size
    assert chunks[0][0] == b"JSON", "first chunk is not JSON"
    gltf = json.loads(chunks[0][1].decode("utf-8"))
    binary = chunks[1][1] if len(chunks) > 1 else b""
    assert len(chunks) == 1 or chunks[1][0] == b"BIN\0", "second chunk is not BIN"
    return gltf, binary


def accessor_data(gltf, binary, index, component, kind):
    a = gltf["accessors"][index]
    assert a["componentType"] == component and a["type"] == kind, "accessor %d is %s/%s" % (index, a["componentType"], a["type"])
    view = gltf["bufferViews"][a["bufferView"]]
    width = {"VEC3": 3, "SCALAR": 1}[kind]
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    assert start + 4 * width * a["count"] <= view.get("byteOffset", 0) + view["byteLength"] <= len(binary), "accessor %d overruns" % index
    fmt = "<%d%s" % (width * a["count"], "f" if component == 5126 else "I")
    flat = struct.unpack_from(fmt, binary, start)
    return a, [flat[i:i + width] for i in range(0, len(flat), width)] if width > 1 else list(flat)


def rotation_matrix(o):
    """Object to world: the angle-axis "rotation" when given, else a turn by "yaw" about +z."""
    r = o.get("rotation", [0.0, 0.0, o["yaw"]])
    angle = math.sqrt(sum(v * v for v in r))
    if angle < 1e-15:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    x, y, z = (v / angle for v in r)
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def to_object(p, o, r):
    d = [p[k] - o["center"][k] for k in range(3)]
    return [sum(r[k][i] * d[k] for k in range(3)) for i in range(3)]  # R^T d


def implicit(p, axes, eps):
    """Barr's super-quadric inside-outside function: 1 on the surface."""
    e1, e2 = eps
    xy = abs(p[0] / axes[0]) ** (2 / e2) + abs(p[1] / axes[1]) ** (2 / e2)
    return xy ** (e2 / e1) + abs(p[2] / axes[2]) ** (2 / e1)


def ply_vertex_counts(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    assert "format binary_little_endian 1.0" in header, "objects.ply is not binary"
    n = int(next(line for line in header if line.startswith("element vertex")).split()[2])
    counts = {}
    for i in range(n):  # float x, y, z; uchar r, g, b; int object: 19 bytes
        obj = struct.unpack_from("<i", data, end + 19 * i + 15)[0]
        counts[obj] = counts.get(obj, 0) + 1
    return counts


def srgb_to_linear(c):
    c /= 255
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def check(glb_path, map_path, ply_path):
    failures = []
    expect = lambda ok, what: ok or failures.append(what)
    gltf, binary = read_glb(glb_path)
    objects = json.load(open(map_path))["objects"]
    ply = ply_vertex_counts(ply_path)
    expect(gltf["asset"]["version"] == "2.0", "asset.version %s" % gltf["asset"]["version"])
    root = gltf["nodes"][gltf["scenes"][gltf["scene"]]["nodes"][0]]
    h = math.sqrt(0.5)
    expect(all(abs(a - b) < 1e-12 for a, b in zip(root["rotation"], [-h, 0, 0, h])), "root rotation %s" % root["rotation"])
    children = root.get("children", [])
    expect(len(children) == len(objects), "%d object nodes, map.json has %d objects" % (len(children), len(objects)))
    for o, n in zip(objects, children):
        node = gltf["nodes"][n]
        name = "%s %d" % (o["class"], o["id"])
        expect(node["name"] == name and node["extras"]["id"] == o["id"], "node %s for object %s" % (node["name"], name))
        mesh = gltf["meshes"][node["mesh"]]
        expect(mesh["name"] == o["class"], "%s: mesh named %s" % (name, mesh["name"]))
        (prim,) = mesh["primitives"]
        expect(prim.get("mode", 4) == 4, "%s: not triangles" % name)
        material = gltf["materials"][prim["material"]]
        want = [srgb_to_linear(c) for c in PALETTE.get(o["class"], (160, 160, 160))] + [1.0]
        got = material["pbrMetallicRoughness"]["baseColorFactor"]
        expect(material["name"] == o["class"] and all(abs(a - b) < 1e-9 for a, b in zip(got, want)),
               "%s: material %s %s, expected the linear class colour %s" % (name, material["name"], got, want))

        acc, positions = accessor_data(gltf, binary, prim["attributes"]["POSITION"], 5126, "VEC3")
        _, indices = accessor_data(gltf, binary, prim["indices"], 5125, "SCALAR")
        expect(len(positions) == (RINGS - 1) * SEGMENTS + 2, "%s: %d vertices" % (name, len(positions)))
        expect(len(positions) == ply.get(o["id"]), "%s: %d vertices, %s in objects.ply" % (name, len(positions), ply.get(o["id"])))
        for k in range(3):
            lo, hi = min(p[k] for p in positions), max(p[k] for p in positions)
            expect(acc["min"][k] == lo and acc["max"][k] == hi, "%s: accessor bounds %s %s" % (name, acc["min"], acc["max"]))
        r = rotation_matrix(o)
        local = [to_object(p, o, r) for p in positions]
        scale = max(o["axes"])
        worst = max(abs(implicit(p, o["axes"], o["epsilon"]) - 1) for p in local)
        expect(worst < 1e-3, "%s: a vertex off the super-quadric, |F - 1| = %.2g" % (name, worst))
        for k in range(3):
            expect(max(abs(p[k]) for p in local) <= o["axes"][k] + 1e-5 * scale, "%s: vertex outside the semi-axis %d" % (name, k))
        expect(abs(max(p[2] for p in local) - o["axes"][2]) < 1e-5 * scale and abs(min(p[2] for p in local) + o["axes"][2]) < 1e-5 * scale,
               "%s: poles not at +-a3" % name)
        # Inside map.json's box (turned by its own yaw about its own centre).
        b = o["box"]
        c, s = math.cos(b["yaw"]), math.sin(b["yaw"])
        for p in positions:
            d = [p[k] - b["center"][k] for k in range(3)]
            q = [c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]]
            if any(abs(q[k]) > b["size"][k] / 2 + 1e-4 for k in range(3)):
                failures.append("%s: vertex %s outside its box" % (name, p))
                break
        expect(len(indices) % 3 == 0 and max(indices) < len(positions), "%s: bad indices" % name)
        inward = 0
        for t in range(0, len(indices), 3):
            a, b2, c2 = (local[i] for i in indices[t:t + 3])
            u = [b2[k] - a[k] for k in range(3)]
            v = [c2[k] - a[k] for k in range(3)]
            normal = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            centroid = [(a[k] + b2[k] + c2[k]) / 3 for k in range(3)]
            area = math.sqrt(sum(x * x for x in normal))
            inward += area > 1e-12 * scale * scale and sum(normal[k] * centroid[k] for k in range(3)) <= 0
        expect(inward == 0, "%s: %d triangles face inwards" % (name, inward))
    return failures


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    failures = check(*sys.argv[1:])
    for f in failures:
        print("%s: %s" % (sys.argv[1], f))
    print("%s: %s" % (sys.argv[1], "ok" if not failures else "%d problems" % len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
