"""kvisc lattice: the viscous coefficient K of Eq. (8) normalised by the lattice
sum of the Laplacian of a quadratic at the scene's h/dr (the paper's form with
K = 20 under-reads nu lap u by 7 % at h/dr = 1.2: docs/pair_sph3d.md).

On a simple cubic lattice block at rest density (p = 0 everywhere), with
u_x = y^2 and the particle at the centre more than 2.5 h from the block's
faces, the viscous acceleration of the centre particle is nu lap u_x = 2 nu to
round-off (1e-10) with kvisc lattice, and 2 nu x (K/K_lattice) with K = 20:
about 7 % low at h/dr = 1.2. The K printed in the log equals an independent
numpy lattice sum to 1e-12. The Morris form's acceleration equals its own
numpy lattice sum to 1e-10 (0.3 % low at h/dr = 1.2, 1 % at 1.5)."""

import itertools
import re

import numpy as np
import pytest

from conftest import PREAMBLE, SETUP, run_lmp
from sph_reference import SIGMA3, dw
from sph3d import lammps_log

DR, NU = 0.01, 1.0e-3


def lattice_pairs(hfac):
    """(x, y, r^2 + eta^2 h^2, F = W'(r)/r) of the lattice neighbours of a particle within the support,
    eta = 0.1 as the style's default."""
    h = hfac * DR
    n = int(np.ceil(2.5 * h / DR))
    for i, j, k in itertools.product(range(-n, n + 1), repeat=3):
        x, y, z = i * DR, j * DR, k * DR
        r = np.sqrt(x * x + y * y + z * z)
        if 0 < r < 2.5 * h:
            yield x, y, r * r, r * r + (0.1 * h) ** 2, SIGMA3 * dw(r / h) / h ** 4 / r


def k_lattice(hfac):
    """The K that makes the paper's viscous form exact on the lattice for u_x = y^2."""
    return -4.0 / sum(DR ** 3 * F * x * x * y * y / reg for x, y, _, reg, F in lattice_pairs(hfac))


def morris_lattice_laplacian(hfac):
    """The Morris form's estimate of lap(y^2) on the lattice, over its exact value 2."""
    return -sum(DR ** 3 * F * r2 * y * y / reg for _, y, r2, reg, F in lattice_pairs(hfac))


@pytest.mark.parametrize("hfac", [1.2, 1.5])
@pytest.mark.parametrize("kvisc", ["lattice", "20", "morris"])
def test_quadratic_flow_is_exact(tmp_path, hfac, kvisc):
    deck = PREAMBLE + SETUP + f"""region box block -0.1 0.1 -0.1 0.1 -0.1 0.1 units box
create_box 1 box
lattice sc {DR} origin 0.0 0.0 0.0
region blk block -0.075 0.075 -0.075 0.075 -0.075 0.075 units box
create_atoms 1 region blk
mass 1 {1000.0 * DR ** 3}
set group all sph/rho 1000.0
variable ux atom y*y
velocity all set v_ux 0 0 units box
pair_style sph3d {hfac * DR} {"viscosity morris" if kvisc == "morris" else "kvisc " + kvisc}
pair_coeff 1 1 fluid 1000 10 7 {NU}
region mid sphere 0 0 0 {0.5 * DR} units box
group mid region mid
compute f mid reduce sum fx
thermo_style custom step c_f
thermo_modify format float %.17g
run 0
"""
    run_lmp(deck, tmp_path)
    log = (tmp_path / "log.lammps").read_text()
    fx = float(lammps_log.column(log, "c_f")[-1])
    ax = fx / (1000.0 * DR ** 3)
    K = k_lattice(hfac)
    if kvisc == "morris":    # its own lattice factor (test_poiseuille's prediction uses it)
        assert abs(ax - 2 * NU * morris_lattice_laplacian(hfac)) < 1e-10 * 2 * NU
    elif kvisc == "lattice":
        got = float(re.search(r"kvisc lattice = ([0-9.eE+-]+)", log).group(1))
        assert abs(got - K) < 1e-5 * K            # the log prints 6 digits
        assert abs(ax - 2 * NU) < 1e-10 * 2 * NU, (ax, 2 * NU)
    else:
        assert abs(ax - 2 * NU * 20.0 / K) < 1e-8 * 2 * NU, (ax, 2 * NU * 20.0 / K)
        if hfac == 1.2:
            assert 0.90 < ax / (2 * NU) < 0.95     # the paper's form under-reads by about 7 %
