#!/usr/bin/env python3
"""The shear stress that each term of Eq. (8) carries across a plane z = c of a
flow u_x(z), from a dump with densities: the pressure term and the viscous term
(K = 20 form), each over rho0 nu dU/dz at the plane (the viscous stress the
fluid should carry: 1 and 0 for a perfect discretisation).

For every pair (a above the plane, b below it, within the support 2.5 h,
periodic images in x and y) the force on a from b, as
src/SPH3D/sph3d_pair_terms.h computes it, with m_a = m_b = m:

    pressure:  F_ab = -m^2 (p_a + p_b)/(rho_a rho_b) dwr r_ab
    viscous:   F_ab =  m^2 K nu (u_ab . r_ab)/((rho_a + rho_b)(r^2 + eta^2)) dwr r_ab

and p = rho0 c0^2/7 ((rho/rho0)^7 - 1) (Eq. 2, no background); the x-momentum
that the fluid below the plane gives the fluid above it, per area, is
-sum F_ab,x / A = the shear stress. dU/dz at the plane from a parabola through
the fluid particles within 2 dr of it. Averaged over the dump's last frames.

    channel: examples/poiseuille dumps (id type x y z vx vy vz rho), planes c in dr
        .venv/bin/python tools/shear_stress.py channel DUMP --N 24 --nu 0.04 --c0 15 [--planes 5 7 17 19]
    hill: a hill run's tail dump (id x y z vx vz vy rho), the flat floor 2.6 < x/H < 6.4, planes c in H
        .venv/bin/python tools/shear_stress.py hill RUNDIR [--planes 0.3 0.5 2.3 2.6]

(docs/validation, the hill: a sheared disordered particle
arrangement carries part of its shear stress through the pressure term.)
"""

import argparse
import collections
from pathlib import Path

import numpy as np

from viscous_operator import kernel
from sph3d import data
from sph3d.dump import frames as read_frames


def frames(path, last):
    """The last `last` frames of a LAMMPS text dump: (box 3x2, columns array) each."""
    return [(f["box"], f["data"]) for f in collections.deque(read_frames(path), maxlen=last)]


def pressure(rho, c0, rho0=1000.0):
    """Eq. (2) without a background pressure (in.hill's and in.poiseuille's)."""
    return rho0 * c0 ** 2 / 7.0 * ((rho / rho0) ** 7 - 1.0)


def plane_stress(pos, vel, rho, m, above, below, box, h, nu, c0, rho0=1000.0, K=20.0, eta=0.1, p=None):
    """(pressure-term, viscous-term) x-force that `below` gives `above` (index arrays); p: the
    particles' pressures in the pressure term (default: Eq. 2 from rho)."""
    L = box[:, 1] - box[:, 0]
    cut2 = (2.5 * h) ** 2
    if p is None:
        p = pressure(rho, c0, rho0)
    ni = [int(np.ceil(2.5 * h / L[d])) for d in (0, 1)]
    fp = fv = 0.0
    for i in range(-ni[0], ni[0] + 1):
        for j in range(-ni[1], ni[1] + 1):
            for c0_ in range(0, len(above), 500):
                A = above[c0_:c0_ + 500]
                d = pos[A, None, :] - (pos[None, below, :] + np.array([i * L[0], j * L[1], 0.0]))
                r2 = (d ** 2).sum(-1)
                mk = (r2 < cut2) & (r2 > 0.0)
                _, dwr = kernel(np.sqrt(np.where(mk, r2, 1.0)), h)
                dwr = np.where(mk, dwr, 0.0)
                ra, rb = rho[A, None], rho[None, below]
                fp += (-m * m * (p[A, None] + p[None, below]) / (ra * rb) * dwr * d[..., 0]).sum()
                ur = ((vel[A, None, :] - vel[None, below, :]) * d).sum(-1)
                fv += (m * m * K * nu * ur / ((ra + rb) * (r2 + (eta * h) ** 2)) * dwr * d[..., 0]).sum()
    return -fp, -fv


def split(fr, fluid_sel, xsel, planes, dr, h, nu, c0, m, cols, rho0=1000.0):
    """Per plane: the mean and spread over the frames of both terms over rho0 nu dU/dz, and
    of the part of the pressure term that the fluid's mean pressure P carries (every p
    replaced by P: the arrangement's anisotropy times P; the rest is the pressures'
    differences from P); with the mean of P (Pa) over the frames."""
    ix, iz, iv, ir = cols
    res = {c: [] for c in planes}
    for box, a in fr:
        fl = fluid_sel(a)
        pos, vel, rho = a[:, ix:ix + 3], a[:, iv], a[:, ir]
        area = (box[1, 1] - box[1, 0]) * (xsel[1] - xsel[0] if xsel else box[0, 1] - box[0, 0])
        inx = np.ones(len(a), bool) if not xsel else (pos[:, 0] > xsel[0]) & (pos[:, 0] < xsel[1])
        for c in planes:
            near = np.flatnonzero(fl & inx & (np.abs(pos[:, 2] - c) < 2 * dr))
            q = np.polyfit(pos[near, 2] - c, vel[near, 0], 2)
            dudz = q[1]
            above = np.flatnonzero(fl & inx & (pos[:, 2] > c) & (pos[:, 2] < c + 2.5 * h))
            below = np.flatnonzero(fl & (pos[:, 2] < c) & (pos[:, 2] > c - 2.5 * h))
            sp, sv = plane_stress(pos, vel, rho, m, above, below, box, h, nu, c0, rho0)
            pm = float(np.mean(pressure(rho[fl], c0, rho0)))
            spm, _ = plane_stress(pos, vel, rho, m, above, below, box, h, 0.0, c0, rho0, p=np.full(len(rho), pm))
            tau = rho0 * nu * dudz * area
            res[c].append((sp / tau, sv / tau, spm / tau, pm))
    return {c: (np.mean(v, axis=0), np.std(v, axis=0)) for c, v in res.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", choices=["channel", "hill"])
    ap.add_argument("path")
    ap.add_argument("--N", type=int, default=24, help="channel: H/dr (H = 2 m)")
    ap.add_argument("--nu", type=float, default=None)
    ap.add_argument("--c0", type=float, default=None)
    ap.add_argument("--planes", type=float, nargs="+", default=None)
    ap.add_argument("--frames", type=int, default=5)
    a = ap.parse_args()
    if a.case == "channel":
        dr = 2.0 / a.N
        h, nu, c0 = 1.2 * dr, a.nu or 0.01, a.c0 or 15.0
        planes = [c * dr for c in (a.planes or (5, 7, 17, 19))]
        fr = frames(a.path, a.frames)
        out = split(fr, lambda x: x[:, 1] == 1, None, planes, dr, h, nu, c0, 1000.0 * dr ** 3, (2, 4, slice(5, 8), 8))
        unit = dr
    else:
        H = 0.028
        rd = Path(a.path)
        masses = data.read(rd / "hill.data")["masses"]
        mass = [masses[1], masses[2]]
        dr = round((mass[1] / 1000.0) ** (1 / 3), 9)
        h, nu, c0 = 1.2 * dr, a.nu or 1.785e-3 * H / 50, a.c0 or 0.036
        planes = [c * H for c in (a.planes or (0.3, 0.5, 2.3, 2.6))]
        fr = frames(rd / "hill.tail.dump", a.frames)
        if fr[0][1].shape[1] < 8:
            raise SystemExit("shear_stress: the tail dump has no densities (runs from 2026-12-16 on)")
        # columns id x y z vx vz vy rho: velocities as (vx, vy, vz)
        fr = [(b, np.c_[x[:, :5], x[:, 6], x[:, 5], x[:, 7]]) for b, x in fr]
        out = split(fr, lambda x: np.ones(len(x), bool), (2.6 * H, 6.4 * H), planes, dr, h, nu, c0, mass[0],
                    (1, 3, slice(4, 7), 7))
        unit = H
    print(f"{a.case}: dr = {dr:g}, h = {h:g}, nu = {nu:g}, c0 = {c0:g}; shear stress of each term over "
          f"rho0 nu dU/dz, mean (sd) over {len(fr)} frames")
    for c, (m_, s_) in out.items():
        print(f"  plane z = {c / unit:.3g} {'dr' if a.case == 'channel' else 'H'}: pressure term {m_[0]:+.3f} "
              f"({s_[0]:.3f}), viscous term {m_[1]:+.3f} ({s_[1]:.3f}), sum {m_[0] + m_[1]:.3f}; of the pressure "
              f"term, the mean pressure's part {m_[2]:+.3f} ({s_[2]:.3f}) at P = {m_[3]:.3g} Pa")


if __name__ == "__main__":
    main()
