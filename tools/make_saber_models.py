#!/usr/bin/env python3
"""The lightsaber's models (assets/models/), surfaces of revolution about +y
written as OBJ without normals (LightLab's loader makes them: smooth around,
hard at the hilt's steps, docs/files.md).

  saber-blade.obj  radius 1 (the scene scales x and z to the blade's
                   thickness), from y = 0 at the emitter to 1.75, then a
                   rounded tip to 1.85
  saber-hilt.obj   the grip below the emitter, y = -0.40 to 0: pommel,
                   grip with ridges, the emitter's wider collar

Run from the repository root: python3 tools/make_saber_models.py
"""
import math

SEGMENTS = 32


def lathe(profile, path, comment):
    """profile: (radius, y) from the bottom up; r = 0 at an end closes it."""
    verts, faces = [], []
    rings = []
    for r, y in profile:
        if r == 0.0:
            verts.append((0.0, y, 0.0))
            rings.append([len(verts)] * SEGMENTS)
            continue
        ring = []
        for i in range(SEGMENTS):
            a = 2.0 * math.pi * i / SEGMENTS
            verts.append((r * math.cos(a), y, -r * math.sin(a)))
            ring.append(len(verts))
        rings.append(ring)
    for lo, hi in zip(rings, rings[1:]):
        for i in range(SEGMENTS):
            j = (i + 1) % SEGMENTS
            a, b, c, d = lo[i], lo[j], hi[j], hi[i]
            # counter-clockwise seen from outside; no degenerate triangles at a closed end
            if a != b:
                faces.append((a, b, c))
            if c != d:
                faces.append((a, c, d))
    with open(path, "w") as f:
        f.write(f"# {comment}\n# made by tools/make_saber_models.py (CC0, assets/LICENSE.md)\n")
        for v in verts:
            f.write("v %.5f %.5f %.5f\n" % v)
        for t in faces:
            f.write("f %d %d %d\n" % t)


blade = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.75)]
for k in range(1, 7):  # the tip: a quarter ellipse, 0.1 tall
    t = k / 6.0 * math.pi / 2.0
    blade.append((math.cos(t) if k < 6 else 0.0, 1.75 + 0.1 * math.sin(t)))
lathe(blade, "assets/models/saber-blade.obj", "lightsaber blade: radius 1, y 0 to 1.85")

hilt = [(0.0, -0.40), (0.05, -0.40), (0.058, -0.385), (0.058, -0.35), (0.048, -0.34)]
y = -0.34
for _ in range(6):  # the grip's ridges
    hilt += [(0.048, y), (0.053, y + 0.012), (0.053, y + 0.03), (0.048, y + 0.042)]
    y += 0.042
hilt += [(0.05, -0.08), (0.068, -0.07), (0.068, -0.01), (0.04, 0.0), (0.0, 0.0)]
lathe(hilt, "assets/models/saber-hilt.obj", "lightsaber hilt: y -0.40 to 0, the emitter at the top")
