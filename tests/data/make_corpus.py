#!/usr/bin/env python3
# Writes the test corpus of tests/data/ (models, textures, scenes; real and
# broken). The files are committed, so the tests read real inputs; this
# script only documents how each was made and regenerates them:
#   python3 tests/data/make_corpus.py   (needs ImageMagick's `convert`)
# Expected counts in tests/cpu/test_model_loader.cpp follow from what is
# written here.
import base64
import json
import math
import os
import struct
import subprocess
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
M = os.path.join(HERE, "models")
T = os.path.join(HERE, "textures")
B = os.path.join(HERE, "broken")
S = os.path.join(HERE, "scenes")
for d in (M, T, B, S):
    os.makedirs(d, exist_ok=True)


def write(path, data, mode="w", newline="\n"):
    if isinstance(data, str) and mode == "w":
        with open(path, "w", newline=newline, encoding="utf-8") as f:
            f.write(data)
    else:
        with open(path, "wb") as f:
            f.write(data)


# --- PNG writer (no PIL on the machines) ---
def png(width, height, rows, colour_type):
    # colour_type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; rows: list of bytes
    raw = b"".join(b"\x00" + r for r in rows)
    def chunk(tag, body):
        return struct.pack(">I", len(body)) + tag + body + struct.pack(">I", zlib.crc32(tag + body) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def checker_rows(w, h, cell, a, b, channels):
    rows = []
    for y in range(h):
        r = bytearray()
        for x in range(w):
            c = a if ((x // cell) + (y // cell)) % 2 == 0 else b
            r += bytes(c[:channels])
        rows.append(bytes(r))
    return rows


# --- Textures ---
write(os.path.join(T, "rgba.png"), png(8, 8, checker_rows(8, 8, 2, (255, 200, 0, 255), (0, 80, 255, 128), 4), 6))
write(os.path.join(T, "grey.png"), png(4, 4, checker_rows(4, 4, 1, (200,), (50,), 1), 0))
write(os.path.join(T, "grey_alpha.png"), png(4, 2, checker_rows(4, 2, 1, (220, 255), (30, 100), 2), 4))
write(os.path.join(T, "npot.png"), png(5, 3, checker_rows(5, 3, 1, (255, 0, 0), (0, 255, 0), 3), 2))
# A red/white 16x16 checker in each of the other formats.
write(os.path.join(T, "source.png"), png(16, 16, checker_rows(16, 16, 4, (230, 30, 30), (250, 250, 250), 3), 2))
for ext in ("jpg", "bmp"):
    subprocess.run(["convert", os.path.join(T, "source.png"), os.path.join(T, "checker." + ext)], check=True)
# TGA written here, not by ImageMagick 6 (whose files put the top row first
# while their header says bottom-left origin): uncompressed BGR, bottom row
# first as the header's origin bit says, as most exporters write it.
tga_rows = checker_rows(16, 16, 4, (230, 30, 30), (250, 250, 250), 3)
tga = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 16, 16, 24, 0)
tga += b"".join(b"".join(r[i:i + 3][::-1] for i in range(0, 48, 3)) for r in reversed(tga_rows))
write(os.path.join(T, "checker.tga"), tga, mode="wb")
os.rename(os.path.join(T, "source.png"), os.path.join(T, "checker.png"))

# --- Models ---
CUBE_V = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
# Quads counter-clockwise seen from outside (1-based).
CUBE_F = [(1, 4, 3, 2), (5, 6, 7, 8), (1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (4, 1, 5, 8)]


def obj_cube(faces, mtl=None, material=None):
    s = ""
    if mtl:
        s += "mtllib %s\n" % mtl
    s += "".join("v %g %g %g\n" % v for v in CUBE_V)
    s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    if material:
        s += "usemtl %s\n" % material
    for f in faces:
        s += "f " + " ".join("%d/%d" % (i, k + 1) for k, i in enumerate(f)) + "\n"
    return s


# A cube of quads without normals: hard edges must stay hard (24 vertices).
write(os.path.join(M, "cube.obj"), "# a unit cube of quads, no normals; material with a space in its name\n"
      + obj_cube(CUBE_F, "cube.mtl", "red plastic"))
write(os.path.join(M, "cube.mtl"), "newmtl red plastic\nKa 0.2 0.05 0.05\nKd 0.8 0.1 0.1\nKs 0.5 0.5 0.5\n"
      "Ns 32\nmap_Kd ../textures/checker.png\n")
# The same cube with two faces wound the wrong way.
flipped = list(CUBE_F)
flipped[1] = tuple(reversed(flipped[1]))
flipped[3] = tuple(reversed(flipped[3]))
write(os.path.join(M, "cube_flipped.obj"), "# two faces (4 triangles) wound clockwise\n" + obj_cube(flipped))
# The whole cube inside out (closed: turned back by its volume).
write(os.path.join(M, "cube_inside_out.obj"), obj_cube([tuple(reversed(f)) for f in CUBE_F]))

# Other tools' conventions in one file: UTF-8 BOM, CRLF, no final newline,
# negative (relative) indices, a pentagon, two objects with two materials,
# a material name with spaces, comments and blank lines.
conv = ("\ufeff# written like a Windows exporter\r\nmtllib two_parts.mtl\r\n\r\n"
        "o ground\r\nv -2 0 -2\r\nv 2 0 -2\r\nv 2 0 2\r\nv -2 0 2\r\nvn 0 1 0\r\n"
        "usemtl Green Matte\r\nf -1//-1 -2//-1 -3//-1 -4//-1\r\n"
        "o roof\r\n" + "".join("v %.4f 1 %.4f\r\n" % (math.cos(math.radians(a)), math.sin(math.radians(a)))
                                for a in (0, 72, 144, 216, 288)) +
        "usemtl Blue Gloss\r\nf -1 -2 -3 -4 -5")  # last vertex first: counter-clockwise from above; no final newline
write(os.path.join(M, "two_parts.obj"), conv, newline="")
write(os.path.join(M, "two_parts.mtl"), "newmtl Green Matte\r\nKd 0.1 0.7 0.1\r\nKs 0 0 0\r\n"
      "newmtl Blue Gloss\r\nKd 0.1 0.1 0.8\r\nKs 1 1 1\r\nNs 100\r\n", newline="")

# A cylinder side of 12 segments (30 degrees apart: smoothed) with caps
# (90 degrees: hard), no normals.
seg = 12
cv, cf = [], []
for i in range(seg):
    a = 2 * math.pi * i / seg
    cv += [(math.cos(a), -1, math.sin(a)), (math.cos(a), 1, math.sin(a))]
for i in range(seg):
    j = (i + 1) % seg
    b0, t0, b1, t1 = 2 * i + 1, 2 * i + 2, 2 * j + 1, 2 * j + 2
    cf.append((b0, t0, t1, b1))
cf.append(tuple(2 * i + 2 for i in range(seg)))            # top cap, counter-clockwise from above
cf.append(tuple(2 * i + 1 for i in reversed(range(seg))))  # bottom cap
write(os.path.join(M, "cylinder.obj"), "# 12-sided cylinder, no normals\n" + "".join("v %.6f %g %.6f\n" % v for v in cv)
      + "".join("f " + " ".join(map(str, f)) + "\n" for f in cf))

# An open grid (3x3 quads) with one quad wound the other way.
gv = [(x, 0, z) for z in range(4) for x in range(4)]
gf = []
for z in range(3):
    for x in range(3):
        a = z * 4 + x + 1
        q = (a, a + 4, a + 5, a + 1)  # counter-clockwise from above (+y)
        gf.append(tuple(reversed(q)) if (x, z) == (1, 1) else q)
write(os.path.join(M, "grid_one_flipped.obj"), "".join("v %g %g %g\n" % v for v in gv)
      + "".join("f " + " ".join(map(str, f)) + "\n" for f in gf))


# glTF 2.0: two nodes (translated, scaled) with one triangle mesh each and
# two materials; buffers embedded, external, and binary (.glb). The first
# sits in front of the second (z 0.5), so they never overlap in depth.
def gltf_doc(uri):
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    idx = struct.pack("<3H", 0, 1, 2) + b"\x00\x00"
    blob = pos + idx
    doc = {
        "asset": {"version": "2.0", "generator": "lightlab make_corpus.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "translation": [2, 0, 0.5]}, {"mesh": 1, "scale": [3, 3, 3]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]},
                   {"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 1}]}],
        "materials": [{"name": "orange", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0, 1]}},
                      {"name": "teal", "pbrMetallicRoughness": {"baseColorFactor": [0, 0.5, 0.5, 1]}}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6, "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }
    if uri:
        doc["buffers"][0]["uri"] = uri
    return doc, blob


doc, blob = gltf_doc(None)
doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
write(os.path.join(M, "two_triangles_embedded.gltf"), json.dumps(doc, indent=1) + "\n")
doc, blob = gltf_doc("two_triangles.bin")
write(os.path.join(M, "two_triangles_external.gltf"), json.dumps(doc, indent=1) + "\n")
write(os.path.join(M, "two_triangles.bin"), blob, mode="wb")
doc, blob = gltf_doc(None)
js = json.dumps(doc).encode()
js += b" " * (-len(js) % 4)
bin_chunk = blob + b"\x00" * (-len(blob) % 4)
glb = (struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(bin_chunk))
       + struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bin_chunk), 0x004E4942) + bin_chunk)
write(os.path.join(M, "two_triangles.glb"), glb, mode="wb")


# glTF with an embedded base colour texture: a unit quad facing +z (UVs 0..1)
# whose material's baseColorTexture is the red/white checker (textures/
# checker.png's bytes): in a .glb as a bufferView image, in a .gltf as a
# data URI. The same PNG also as the emissive texture of the .glb, so the
# lighting maps are read from embedded images too.
def textured_quad_doc(image):
    pos = struct.pack("<12f", -0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0)
    nrm = struct.pack("<12f", *([0, 0, 1] * 4))
    uv = struct.pack("<8f", 0, 1, 1, 1, 1, 0, 0, 0)  # glTF's v points down the image
    idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\x00\x00"
    blob = pos + nrm + uv + idx
    doc = {
        "asset": {"version": "2.0", "generator": "lightlab make_corpus.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"name": "checker", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9729}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 48, "target": 34962},
                        {"buffer": 0, "byteOffset": 96, "byteLength": 32, "target": 34962},
                        {"buffer": 0, "byteOffset": 128, "byteLength": 12, "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                      {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    }
    return doc, blob


checker_png = open(os.path.join(T, "checker.png"), "rb").read()
doc, blob = textured_quad_doc(checker_png)
doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
doc["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(checker_png).decode()}]
write(os.path.join(M, "textured_quad_data_uri.gltf"), json.dumps(doc, indent=1) + "\n")
doc, blob = textured_quad_doc(checker_png)
blob += b"\x00" * (-len(blob) % 4)
doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(checker_png)})
doc["images"] = [{"bufferView": 4, "mimeType": "image/png"}]
doc["materials"][0]["emissiveTexture"] = {"index": 0}
doc["materials"][0]["emissiveFactor"] = [0.25, 0.25, 0.25]
blob += checker_png
blob += b"\x00" * (-len(blob) % 4)
doc["buffers"][0]["byteLength"] = len(blob)
js = json.dumps(doc).encode()
js += b" " * (-len(js) % 4)
write(os.path.join(M, "textured_quad.glb"),
      struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(blob))
      + struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob, mode="wb")

# PLY: a tetrahedron, ASCII and binary little-endian.
TV = [(1, 1, 1), (-1, -1, 1), (-1, 1, -1), (1, -1, -1)]
TF = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]  # counter-clockwise seen from outside
ply_head = ("ply\nformat %s 1.0\ncomment lightlab test corpus\nelement vertex 4\nproperty float x\n"
            "property float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n")
write(os.path.join(M, "tetra_ascii.ply"), ply_head % "ascii" + "".join("%g %g %g\n" % v for v in TV)
      + "".join("3 %d %d %d\n" % f for f in TF))
body = b"".join(struct.pack("<3f", *v) for v in TV) + b"".join(struct.pack("<B3i", 3, *f) for f in TF)
write(os.path.join(M, "tetra_binary.ply"), (ply_head % "binary_little_endian").encode() + body, mode="wb")
# OFF: the tetrahedron (counts after a comment line, as some writers put them).
write(os.path.join(M, "tetra.off"), "OFF\n# lightlab test corpus\n4 4 0\n" + "".join("%g %g %g\n" % v for v in TV)
      + "".join("3 %d %d %d\n" % f for f in TF))


# STL: the tetrahedron, ASCII and binary (normals zero, as many exporters write).
def tri_normal(f):
    a, b, c = (TV[i] for i in f)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    L = math.sqrt(sum(x * x for x in n))
    return [x / L for x in n]


stl = "solid tetra\n"
for f in TF:
    stl += "facet normal %g %g %g\n outer loop\n" % tuple(tri_normal(f))
    stl += "".join("  vertex %g %g %g\n" % TV[i] for i in f) + " endloop\nendfacet\n"
stl += "endsolid tetra\n"
write(os.path.join(M, "tetra_ascii.stl"), stl)
bstl = b"lightlab binary stl".ljust(80, b" ") + struct.pack("<I", len(TF))
for f in TF:
    bstl += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *TV[i]) for i in f) + b"\x00\x00"
write(os.path.join(M, "tetra_binary.stl"), bstl, mode="wb")

# --- Broken and hostile inputs ---
write(os.path.join(B, "empty.obj"), "")
write(os.path.join(B, "garbage.obj"), bytes((i * 97 + 13) % 256 for i in range(512)), mode="wb")
write(os.path.join(B, "garbage.png"), bytes((i * 31 + 7) % 256 for i in range(300)), mode="wb")
write(os.path.join(B, "text.png"), "this is not an image\n")
good_png = open(os.path.join(T, "checker.png"), "rb").read()
write(os.path.join(B, "truncated.png"), good_png[: len(good_png) // 2], mode="wb")
write(os.path.join(B, "truncated.glb"), glb[: len(glb) - 20], mode="wb")
write(os.path.join(B, "truncated.ply"), (ply_head % "binary_little_endian").encode() + body[:30], mode="wb")
write(os.path.join(B, "points_only.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1\np 2\nl 1 2\nl 2 3\n")
write(os.path.join(B, "nan.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 1 inf 1\n"
      "f 1 2 3\nf 1 2 4\nf 2 3 5\n")
write(os.path.join(B, "all_nan.obj"), "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write(os.path.join(B, "out_of_range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 99\n")
write(os.path.join(B, "degenerate.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
      "f 1 2 3\nf 1 2 4\nf 1 1 3\n")  # one good, one collinear, one repeated corner
# Headers that claim far more than the file holds.
write(os.path.join(B, "huge_claim.ply"), "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write(os.path.join(B, "huge_claim.stl"), b"x".ljust(80, b" ") + struct.pack("<I", 0xFFFFFFF0) + b"\x00" * 100,
      mode="wb")
# Headers whose counts are under the limits but far over what the body
# holds, in each format that declares counts; and an OBJ face naming a
# vertex two billion lines on (OBJ declares no counts).
write(os.path.join(B, "huge_claim.off"), "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write(os.path.join(B, "tight_claim.off"), "OFF\n# counts after a comment\n7000000 7000000 0\n0 0 0\n1 0 0\n0 1 0\n"
      "3 0 1 2\n")
write(os.path.join(B, "tight_claim.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 7000000\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n", mode="w")
write(os.path.join(B, "tight_claim.stl"), b"x".ljust(80, b" ") + struct.pack("<I", 7000000) + b"\x00" * 100,
      mode="wb")
# 85,899,346 x 50 wraps a 32-bit size check around to 4: assimp 5.2's own
# check passes it and reserves 3 GiB.
write(os.path.join(B, "wrap_claim.stl"), b"x".ljust(80, b" ") + struct.pack("<I", 85899346) + b"\x00" * 100,
      mode="wb")
# assimp's OpenGEX parser prints "nullptr returned by creating DDLNode." on
# stderr before it fails: our refusal must still be the one line.
write(os.path.join(B, "prints_to_stderr.ogex"), 'Metric (key = "up") {string {"z"}}\nCameraObject {}\n')
write(os.path.join(B, "huge_index.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2000000000\n")
ihdr = struct.pack(">IIBBBBB", 9000, 9000, 8, 6, 0, 0, 0)  # 81 Mpx: over our 64 Mpx, under stb's own limit
write(os.path.join(B, "huge_claim.png"), b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + ihdr
      + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr) & 0xFFFFFFFF) + b"\x00" * 64, mode="wb")
write(os.path.join(B, "bad_json.gltf"), '{"asset": {"version": "2.0"}, "meshes": [ {"primitives": [}\n')

# --- Scenes using the corpus ---
def scene(objects):
    return json.dumps({"camera": {"eye": [0, 2, 5], "target": [0, 0, 0]},
                       "lights": [{"type": "point", "position": [3, 4, 3]}],
                       "objects": objects}, indent=2) + "\n"


write(os.path.join(S, "model_fit.json"), scene([{"mesh": "../models/cube.obj", "fit": True}]))
write(os.path.join(S, "missing_texture.json"), scene([{"shape": "sphere",
                                                       "material": {"texture": "../textures/nosuch.png"}}]))
write(os.path.join(S, "broken_texture.json"), scene([{"shape": "sphere",
                                                      "material": {"texture": "../broken/truncated.png"}}]))
write(os.path.join(S, "all_formats.json"), scene([
    {"mesh": "../models/two_parts.obj", "fit": True, "translate": [-1.5, 0, 0]},
    {"mesh": "../models/two_triangles.glb", "fit": True},
    {"mesh": "../models/tetra_binary.ply", "fit": True, "translate": [1.5, 0, 0]},
    {"mesh": "../models/tetra_ascii.stl", "fit": True, "translate": [0, 1.2, 0]}]))
print("corpus written to", HERE)
