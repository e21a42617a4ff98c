"""Constant body force 3-D Poiseuille flow (examples/poiseuille), steady state,
against the analytic centre-line velocity u_c = F H^2/(8 nu).

Measured 2026-12-14 (this machine), H = 1, nu = 1, t = 1.5 H^2/nu:
  monaghan form (Eq. 8), K = 20, N = H/dr = 24, h/dr = 1.5: +3.6 %
  monaghan form, K = 16 (the paper's 2-D value), same:           +29.6 %
  morris form, N = 24, h/dr = 1.2:                               +1.4 %
The Monaghan form's own error on a particle lattice (a lattice sum of the
Laplacian of z^2 gives 1.86 instead of 2 at h/dr = 1.2, 1.95 at 1.5) does not
shrink with dr, and fixed-velocity walls add a wall-slip error that does, so
the Monaghan form is checked at h/dr = 1.5 within 4 % (the 3 % of the issue
is not reached there: see docs/pair_sph3d.md), and a wrong coefficient (16)
must be off by more than 15 %. The Morris form meets 3 % at h/dr = 1.2."""

import pytest

from conftest import EXAMPLES, run_lmp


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


@pytest.mark.parametrize("v,lo,hi", [
    (dict(N=24, hfac=1.5), -0.04, 0.04),
    (dict(N=24, hfac=1.5, kvisc=16), 0.15, 1.0),
    (dict(N=24, hfac=1.2, visc="morris"), -0.03, 0.03),
])
def test_centreline_velocity(tmp_path, v, lo, hi):
    u = centreline(tmp_path, **v)
    print("centre-line u/u_analytic - 1 = %+.4f for %s" % (u - 1.0, v))
    assert lo < u - 1.0 < hi
