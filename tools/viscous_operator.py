#!/usr/bin/env python3
"""The viscous term of Eq. (8) measured on a particle arrangement: the ratio of
what the discrete sum gives to nu lap u for a quadratic velocity, particle by
particle, on the lattice the hill starts from and on the disordered particles
of a finished hill run (a frame of its tail dump).

For u_x = (z - z_a)^2 (nu lap u_x = 2 nu at a) the sums of the two forms, with
V_b = m_b/rho0, dwr = W'(r)/r (M5, support 2.5 h) and r^2 + eta^2 h^2, are

    monaghan (K):  a_x = -(K nu / 2) sum_b V_b dwr x_ab^2 z_ab^2 / (r^2 + eta^2)
    morris:        a_x = -2 nu sum_b V_b dwr z_ab^2 r^2 / (r^2 + eta^2)

(src/SPH3D/sph3d_pair_terms.h with rho_a = rho_b = rho0); the ratio a_x / (2 nu)
is the form's effective viscosity over nu for this shear. It is printed for the
fluid particles whose supports hold no wall particle (the interior), over the
mean and the spread, with the Shepard sum sum_b V_b W_ab (1 for a volume
filled exactly) beside it, and for u_x(y) and u_z(x) as well (the arrangement
may not be isotropic). The tail frame's densities are not in the dump: rho0 is
used, which the runs hold within 0.3 %.

    .venv/bin/python tools/viscous_operator.py RUNDIR [--frame -1] [--K 20]

RUNDIR holds hill.data (the particles as read) and hill.tail.dump (or
hill.dump), as bench/hill_scan.py leaves them (docs/validation, the
hill).
"""

import argparse
from pathlib import Path

import numpy as np

from sph3d import data
from sph3d.analysis import kernel_dWdr, kernel_W
from sph3d.cases.hill import id_sorted_frames


def kernel(r, h):
    """W and W'(r)/r of the M5 kernel (support 2.5 h), src/SPH3D/sph3d_kernel.h."""
    return kernel_W(r, h), kernel_dWdr(r, h) / np.maximum(r, 1e-12 * h)


def ratios(pos, vol, solid, box, h, K, eta=0.1, chunk=400):
    """Per interior particle: the monaghan and morris ratios for u_x(z), u_x(y), u_z(x), and the Shepard sum.
    pos (n,3) fluid, vol (n,), solid (m,3) wall and fictitious particles; x and y periodic."""
    L = box[:, 1] - box[:, 0]
    cut = 2.5 * h
    # the images in x and y within the support (the span may be under two supports)
    nimg = [int(np.ceil(cut / L[d])) for d in (0, 1)]
    shifts = np.array([(i * L[0], j * L[1], 0.0) for i in range(-nimg[0], nimg[0] + 1)
                       for j in range(-nimg[1], nimg[1] + 1)])
    # interior: no solid particle within the support (any image)
    interior = np.ones(len(pos), bool)
    for s in shifts:
        for i0 in range(0, len(pos), 2000):
            d = pos[i0:i0 + 2000, None, :] - (solid[None, :, :] + s)
            interior[i0:i0 + 2000] &= ~(np.einsum("ijk,ijk->ij", d, d) < cut * cut).any(axis=1)
    idx = np.nonzero(interior)[0]
    idx = idx[np.argsort(pos[idx, 0], kind="stable")]    # chunks compact in x: few candidates each
    out = np.zeros((len(idx), 7))
    eta2 = (eta * h) ** 2
    for c0 in range(0, len(idx), chunk):
        ia = idx[c0:c0 + chunk]
        acc = np.zeros((len(ia), 7))
        lo, hi = pos[ia, 0].min() - cut, pos[ia, 0].max() + cut
        for s in shifts:
            near = np.nonzero((pos[:, 0] + s[0] > lo) & (pos[:, 0] + s[0] < hi))[0]
            if not len(near):
                continue
            d = pos[ia, None, :] - (pos[None, near, :] + s)
            r2 = np.einsum("ijk,ijk->ij", d, d)
            m = (r2 < cut * cut) & (r2 > 0.0)
            r = np.sqrt(r2)
            w, dwr = kernel(r, h)
            V = np.broadcast_to(vol[None, near], r2.shape)
            g = np.where(m, V * dwr / (r2 + eta2), 0.0)
            x, y, z = d[..., 0], d[..., 1], d[..., 2]
            acc[:, 0] += (-(K / 4.0) * g * x * x * z * z).sum(axis=1)    # monaghan, u_x(z)
            acc[:, 1] += (-(K / 4.0) * g * x * x * y * y).sum(axis=1)    # monaghan, u_x(y)
            acc[:, 2] += (-(K / 4.0) * g * z * z * x * x).sum(axis=1)    # monaghan, u_z(x) (same as u_x(z))
            acc[:, 3] += (-g * z * z * r2).sum(axis=1)                   # morris, u_x(z)
            acc[:, 4] += (-g * y * y * r2).sum(axis=1)                   # morris, u_x(y)
            acc[:, 5] += (-g * x * x * r2).sum(axis=1)                   # morris, u_z(x)
            acc[:, 6] += np.where(m, V * w, 0.0).sum(axis=1) + np.where(r2 == 0.0, V * w, 0.0).sum(axis=1)
        out[c0:c0 + chunk] = acc
    return idx, out


def report(name, pos, idx, out):
    print(f"{name}: {len(idx)} interior particles")
    labels = ["monaghan u_x(z)", "monaghan u_x(y)", "monaghan u_z(x)", "morris u_x(z)", "morris u_x(y)",
              "morris u_z(x)", "Shepard sum"]
    for k, lab in enumerate(labels):
        v = out[:, k]
        print(f"  {lab:17s} mean {v.mean():.4f}  sd {v.std():.4f}  5-95 % {np.percentile(v, 5):.4f} "
              f"{np.percentile(v, 95):.4f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("rundir")
    ap.add_argument("--frame", type=int, default=-1)
    ap.add_argument("--K", type=float, default=20.0)
    ap.add_argument("--hdr", type=float, default=1.2, help="h/dr")
    a = ap.parse_args()
    rd = Path(a.rundir)
    d = data.read(rd / "hill.data")
    box, masses, x = d["box"], d["masses"], d["x"]
    fl = d["type"] == 1
    dr = round((masses[2] / 1000.0) ** (1 / 3), 9)
    h = a.hdr * dr
    solid = x[~fl]
    vol = np.full(fl.sum(), masses[1] / 1000.0)
    print(f"dr = {dr:g} m, h = {h:g} m, K = {a.K:g}; ratios are the discrete sum over nu lap u")
    idx, out = ratios(x[fl], vol, solid, box, h, a.K)
    report("the lattice read (hill.data)", x[fl], idx, out)
    dump = rd / "hill.tail.dump"
    if not dump.exists():
        dump = rd / "hill.dump"
    step, f = id_sorted_frames(dump)[a.frame]
    ids = d["id"][fl]
    assert np.array_equal(np.sort(ids), f[:, 0]), "the dump's fluid ids differ from the data file's"
    idx, out = ratios(f[:, 1:4], vol, solid, box, h, a.K)
    report(f"{dump.name} step {step}", f[:, 1:4], idx, out)


if __name__ == "__main__":
    main()
