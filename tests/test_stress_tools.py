"""The two measuring tools of the viscous term (tools/viscous_operator.py,
tools/shear_stress.py) against the lattice sum that defines kvisc lattice
(an independent numpy sum, test_kvisc_lattice.k_lattice, itself checked
against the package's logged K there).

On a simple cubic lattice of spacing dr at h/dr = 1.2, for u_x = (z - z_a)^2
the K = 20 form gives 2 nu x 20/K_lattice at every particle (Laplacian), and a
uniform shear u_x = gamma z carries rho nu gamma x 20/K_lattice across any
plane between two layers (the pairs crossing a plane with separation r number
|z|/V per area: the same lattice sum; over rho0/rho when the particles' density
is not rho0). Both to round-off (1e-9 relative). The
pressure term of a lattice at one uniform density carries no shear stress
(each pair has its mirror image x -> -x): zero to 1e-12 of the pressure's
scale. These are what the tools report as 1 and 0 for a perfect
discretisation; a wrong kernel, sign or pair count in a tool moves them."""

import sys
from pathlib import Path

import numpy as np

from test_kvisc_lattice import k_lattice

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
import shear_stress  # noqa: E402
import viscous_operator  # noqa: E402

DR = 0.01


def lattice(nx, ny, nz):
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    pos = (np.c_[i.ravel(), j.ravel(), k.ravel()] + 0.5) * DR
    box = np.array([[0.0, nx * DR], [0.0, ny * DR], [0.0, nz * DR]])
    return pos, box


def test_laplacian_ratio_on_the_lattice_is_20_over_k_lattice():
    pos, box = lattice(8, 8, 14)
    h = 1.2 * DR
    # no walls: the particles 3 dr or more from the block's z faces have full supports
    idx, out = viscous_operator.ratios(pos, np.full(len(pos), DR ** 3), np.zeros((0, 3)), box, h, 20.0)
    z = pos[idx, 2]
    full = (z > 3.0 * DR) & (z < 11.0 * DR)
    expect = 20.0 / k_lattice(1.2)
    assert full.sum() == 8 * 8 * 8
    np.testing.assert_allclose(out[full, 0], expect, rtol=1e-9)    # monaghan, u_x(z)
    np.testing.assert_allclose(out[full, 1], expect, rtol=1e-9)    # u_x(y): the cubic lattice is isotropic here
    np.testing.assert_allclose(out[full, 6], 1.0, atol=2e-3)       # the Shepard sum of a filled lattice


def test_shear_stress_on_the_lattice():
    pos, box = lattice(6, 6, 16)
    h, nu, c0, gamma = 1.2 * DR, 1.0e-3, 10.0, 0.5
    vel = np.zeros_like(pos)
    vel[:, 0] = gamma * pos[:, 2]
    rho = np.full(len(pos), 1000.0 * (1.0 + 1.0e-3))    # a uniform, nonzero pressure
    c = 8.0 * DR    # between two layers, 8 layers from either end: full supports both sides
    above = np.flatnonzero((pos[:, 2] > c) & (pos[:, 2] < c + 2.5 * h))
    below = np.flatnonzero((pos[:, 2] < c) & (pos[:, 2] > c - 2.5 * h))
    m = 1000.0 * DR ** 3
    sp, sv = shear_stress.plane_stress(pos, vel, rho, m, above, below, box, h, nu, c0)
    area = (box[0, 1] - box[0, 0]) * (box[1, 1] - box[1, 0])
    tau = 1000.0 * nu * gamma * area
    p = 1000.0 * c0 ** 2 / 7.0 * ((1.0 + 1.0e-3) ** 7 - 1.0)
    assert abs(sp) < 1e-12 * p * area
    # the same pressures given directly (the mean-pressure split's path) give the same force,
    # and a sheared copy of the lattice (x += 0.2 z: an anisotropic arrangement) at that uniform
    # pressure carries shear stress (the arrangement's part, which the split isolates), opposite
    # in sign for the opposite shear
    sp2, _ = shear_stress.plane_stress(pos, vel, rho, m, above, below, box, h, nu, c0, p=np.full(len(pos), p))
    assert abs(sp2 - sp) < 1e-12 * p * area
    sheared = []
    for s in (0.2, -0.2):
        q = pos.copy()
        q[:, 0] = np.mod(q[:, 0] + s * q[:, 2], box[0, 1])
        sheared.append(shear_stress.plane_stress(q, vel, rho, m, above, below, box, h, nu, c0,
                                                 p=np.full(len(pos), p))[0])
    assert abs(sheared[0]) > 1e-6 * p * area     # round-off is 1e-12 (above); a kernel sum off a mirror-symmetric lattice is not
    np.testing.assert_allclose(sheared[1], -sheared[0], rtol=1e-9)
    # the viscous term divides by the particles' rho (1.001 rho0), the nominal stress has rho0
    np.testing.assert_allclose(sv / tau, 20.0 / k_lattice(1.2) / (1.0 + 1.0e-3), rtol=1e-9)
