#!/usr/bin/env python3
"""Generates the triangle meshes used by the bullet plugin's scenes.

    python3 make_meshes.py OUT_DIR

sphere_224x224.obj: radius 5 cm, 224 slices x 224 stacks, two triangles per
grid cell (100,352 triangles, the 448 at the poles degenerate), the sphere of
the CHAI3D finger-proxy comparison. torus.obj: major radius 4 cm, minor 1.5
cm, 48 x 24 cells (2,304 triangles), convex outside and saddle-shaped inside.
Both are generated here, so they are covered by the project's licence.
Units: metres. Faces wind counter-clockwise seen from outside.
"""
import math
import os
import sys


def write_obj(path, comment, vertices, faces):
    with open(path, "w") as f:
        f.write("# " + comment + "\n")
        for x, y, z in vertices:
            f.write("v %.9g %.9g %.9g\n" % (x, y, z))
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def uv_sphere(radius, slices, stacks):
    vertices = []
    for i in range(stacks + 1):
        theta = math.pi * i / stacks  # from the north pole
        for j in range(slices + 1):
            phi = 2.0 * math.pi * j / slices
            vertices.append((radius * math.sin(theta) * math.cos(phi), radius * math.cos(theta),
                             -radius * math.sin(theta) * math.sin(phi)))
    faces = []
    row = slices + 1
    for i in range(stacks):
        for j in range(slices):
            a, b = i * row + j, i * row + j + 1
            c, d = (i + 1) * row + j, (i + 1) * row + j + 1
            faces.append((a, c, d))
            faces.append((a, d, b))
    return vertices, faces


def torus(major, minor, nu, nv):
    vertices = []
    for i in range(nu):
        u = 2.0 * math.pi * i / nu
        for j in range(nv):
            v = 2.0 * math.pi * j / nv
            r = major + minor * math.cos(v)
            vertices.append((r * math.cos(u), minor * math.sin(v), -r * math.sin(u)))
    faces = []
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j
            b = ((i + 1) % nu) * nv + j
            c = ((i + 1) % nu) * nv + (j + 1) % nv
            d = i * nv + (j + 1) % nv
            faces.append((a, b, c))
            faces.append((a, c, d))
    return vertices, faces


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    v, f = uv_sphere(0.05, 224, 224)
    write_obj(os.path.join(out, "sphere_224x224.obj"),
              "UV sphere r = 0.05 m, 224 slices x 224 stacks, %d triangles (make_meshes.py)" % len(f), v, f)
    v, f = torus(0.04, 0.015, 48, 24)
    write_obj(os.path.join(out, "torus.obj"),
              "torus R = 0.04 m, r = 0.015 m, 48 x 24, %d triangles (make_meshes.py)" % len(f), v, f)


if __name__ == "__main__":
    main()
