"""Constant body force 3-D Poiseuille flow (examples/poiseuille), steady state,
against the analytic centre-line velocity u_c = F H^2/(8 nu).

The prediction for each run is the analytic one times the lattice error of its
viscous operator at its h/dr, from theory: on the cubic lattice the run starts
and stays on, the paper's form with coefficient K reads nu lap u as
nu (K / K_lattice) lap u (K_lattice: the lattice sum of test_kvisc_lattice,
20.67 at h/dr = 1.5), so u_c is K_lattice/K times the exact one; the Morris
form's lattice sum of the Laplacian of a quadratic gives its factor the same
way. The tolerance is the walls' budget: the no-slip plane of fixed-velocity
wall particles placed within an eighth of a spacing of the fluid's boundary at
each wall moves u_c by at most 4 (dr/8)/H = 2.1 % at H/dr = 24 (the second-order
error of the SPH sums on a parabola is below 0.1 % there). A wrong viscous
coefficient (16 where 20 is meant: +25 %) or a wrong form is far outside.
Measured 2026-12-14: +3.6 % (K = 20, h/dr = 1.5), +29.6 % (K = 16), +1.4 %
(morris, h/dr = 1.2)."""

import pytest

from conftest import EXAMPLES, run_lmp
from test_kvisc_lattice import k_lattice, morris_lattice_laplacian

WALL_BUDGET = 4 * (1 / 8) / 24     # the no-slip plane within dr/8 of the fluid's boundary at each wall


def predicted(v):
    """u_c / u_exact on the lattice for a run's options."""
    if v.get("visc") == "morris":
        return 1.0 / morris_lattice_laplacian(v["hfac"])
    return k_lattice(v["hfac"]) / v.get("kvisc", 20.0)


def centreline(tmp_path, **v):
    run_lmp(EXAMPLES / "poiseuille" / "in.poiseuille", tmp_path,
            vars_=dict(H=1, nu=1, ub=2.0 / 3.0, drive="force", tend=1.5, **v))
    lines = [l.split() for l in (tmp_path / "poiseuille.profile").read_text().splitlines()
             if not l.startswith("#")]
    head = max(k for k, l in enumerate(lines) if len(l) == 3)  # "step nbins count" of the last block
    prof = [(float(r[1]), float(r[3])) for r in lines[head + 1:head + 1 + int(lines[head][1])] if float(r[2]) > 0]
    z, u = min(prof, key=lambda p: abs(p[0] - 0.5))
    assert abs(z - 0.5) < 1e-9
    return u  # analytic: umax = 1


@pytest.mark.parametrize("v", [dict(N=24, hfac=1.5), dict(N=24, hfac=1.5, kvisc=16),
                               dict(N=24, hfac=1.2, visc="morris")])
def test_centreline_velocity(tmp_path, v):
    u = centreline(tmp_path, **v)
    want = predicted(v)
    print("centre-line u/u_analytic = %.4f, lattice prediction %.4f for %s" % (u, want, v))
    assert abs(u - want) < WALL_BUDGET * want
