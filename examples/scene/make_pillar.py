#!/usr/bin/env python3
"""Write pillar.stl: a closed vertical pillar with a 24-sided cross-section
(radius 0.06 m, from the floor z = 0 to z = 0.25 m, axis at x = 0.3, y = 0.25),
the obstacle of examples/scene/pillar.toml. Run: /usr/bin/python3 make_pillar.py"""

import math
from pathlib import Path

import meshio
import numpy as np


def pillar(xc=0.3, yc=0.25, r=0.06, z0=0.0, z1=0.25, n=24):
    a = 2 * math.pi * np.arange(n) / n
    ring = np.stack([xc + r * np.cos(a), yc + r * np.sin(a)], axis=1)
    pts = np.vstack([np.column_stack([ring, np.full(n, z0)]), np.column_stack([ring, np.full(n, z1)]),
                     [[xc, yc, z0], [xc, yc, z1]]])
    tri = []
    for k in range(n):
        j = (k + 1) % n
        tri += [[k, j, n + j], [k, n + j, n + k]]       # the side, normals outwards
        tri += [[2 * n, j, k], [2 * n + 1, n + k, n + j]]  # bottom (down), top (up)
    return pts, np.array(tri)


if __name__ == "__main__":
    pts, tri = pillar()
    out = Path(__file__).resolve().parent / "pillar.stl"
    meshio.write(out, meshio.Mesh(pts, [("triangle", tri)]), file_format="stl", binary=False)
    print("wrote", out)
