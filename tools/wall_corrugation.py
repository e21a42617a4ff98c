#!/usr/bin/env python3
"""How hard a wall of particles holds a fluid particle in place: the pressure
term of Eq. (8) from a flat wall (the wall layer and its three fictitious
layers on a square lattice of spacing dr, h = 1.2 dr, the M5 kernel) on one
fluid particle at a height d above the wall layer, with p_a + p_b = 2 P and
rho = rho0 = 1000:

    f = -sum_b m_b (p_a + p_b) / (rho_a rho_b) grad_a W_ab,   m_b = rho0 dr^3.

Its normal part pushes the particle off the wall; its tangential part, with
the wall lattice's period dr, is a corrugation: a particle slower than its
neighbours can sit in one of its wells. Both scale with P, the absolute
pressure, which a background pressure raises. Printed per pascal, at several
heights and lateral positions, beside the hill's viscous and driving
accelerations (docs/validation, the hill).

    .venv/bin/python tools/wall_corrugation.py [--dr 0.002]
"""

import argparse

import numpy as np

from sph3d.analysis import kernel_dWdr as dwdr  # (the M5 kernel's dW/dr, src/SPH3D/sph3d_kernel.h)


def wall_force(pos, dr, h, P=1.0, rho0=1000.0, layers=4):
    """The pressure term's acceleration (3-vector, m/s^2) on a fluid particle at pos (the wall layer at z = 0,
    its particles at (i dr, j dr), the fictitious layers below), for p_a = p_b = P."""
    n = int(np.ceil(2.5 * h / dr)) + 2
    i = np.arange(-n, n + 1)
    X, Y, Z = np.meshgrid(i * dr, i * dr, -np.arange(layers) * dr, indexing="ij")
    r = np.asarray(pos, float) - np.c_[X.ravel(), Y.ravel(), Z.ravel()]
    rr = np.linalg.norm(r, axis=1)
    g = (dwdr(rr, h) / rr)[:, None] * r
    return -(2.0 * P / rho0 ** 2) * rho0 * dr ** 3 * g.sum(axis=0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dr", type=float, default=0.002)
    a = ap.parse_args()
    dr, h = a.dr, 1.2 * a.dr
    print(f"flat particle wall, dr = {dr:g} m, h = 1.2 dr; accelerations per Pa of p_a = p_b (m/s^2)")
    print("height d/dr   normal      tangential amplitude (over x at y = 0 | y = dr/2)")
    for d in (0.8, 1.0, 1.2, 1.5):
        xs = np.linspace(0.0, dr, 41)
        t0 = max(abs(wall_force((x, 0.0, d * dr), dr, h)[0]) for x in xs)
        t1 = max(abs(wall_force((x, 0.5 * dr, d * dr), dr, h)[0]) for x in xs)
        fn = wall_force((0.5 * dr, 0.5 * dr, d * dr), dr, h)[2]
        print(f"  {d:4.2f}      {fn:9.3e}   {t0:9.3e} | {t1:9.3e}")
    ub, H, re = 1.785e-3, 0.028, 50.0
    nu = ub * H / re
    print(f"the hill: nu U/dr^2 at U = 0.1 U_b: {nu * 0.1 * ub / dr ** 2:.2e} m/s^2; "
          f"its driving gradient 4.07e-06 m/s^2")


if __name__ == "__main__":
    main()
