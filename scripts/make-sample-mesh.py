#!/usr/bin/env python3
"""Writes resources/samples/bumpy-capsule.obj: the bundled sample skin.

A closed capsule (radius 0.5, straight part 1.0 along x) with smooth bumps, so
that shading shows shape; parameters below. Run it again to regenerate."""
import math, os

RADIUS, LENGTH, RINGS, SEGMENTS, BUMPS, BUMP_DEPTH = 0.5, 1.0, 48, 64, 6, 0.1

def point(u, v):
    # u in [0, 1] along the capsule (hemisphere, cylinder, hemisphere), v around it
    cap = RADIUS * math.pi / 2
    total = 2 * cap + LENGTH
    s = u * total
    if s < cap:
        a = s / RADIUS
        x, r = -LENGTH / 2 - RADIUS * math.cos(a), RADIUS * math.sin(a)
    elif s > cap + LENGTH:
        a = (total - s) / RADIUS
        x, r = LENGTH / 2 + RADIUS * math.cos(a), RADIUS * math.sin(a)
    else:
        x, r = s - cap - LENGTH / 2, RADIUS
    r *= 1 + BUMP_DEPTH * math.sin(BUMPS * 2 * math.pi * v) * math.sin(math.pi * u) ** 2
    t = 2 * math.pi * v
    return x, r * math.cos(t), r * math.sin(t)

def main():
    verts = [(-LENGTH / 2 - RADIUS, 0.0, 0.0)]
    for i in range(1, RINGS):
        for j in range(SEGMENTS):
            verts.append(point(i / RINGS, j / SEGMENTS))
    verts.append((LENGTH / 2 + RADIUS, 0.0, 0.0))
    ring = lambda i, j: 1 + (i - 1) * SEGMENTS + j % SEGMENTS  # 0-based index
    faces = []
    for j in range(SEGMENTS):
        faces.append((0, ring(1, j + 1), ring(1, j)))
        last = len(verts) - 1
        faces.append((last, ring(RINGS - 1, j), ring(RINGS - 1, j + 1)))
    for i in range(1, RINGS - 1):
        for j in range(SEGMENTS):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)
            faces += [(a, b, c), (a, c, d)]
    out = os.path.join(os.path.dirname(__file__), "..", "resources", "samples", "bumpy-capsule.obj")
    with open(out, "w") as f:
        f.write("# StampForge sample skin, written by scripts/make-sample-mesh.py\n")
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))

if __name__ == "__main__":
    main()
