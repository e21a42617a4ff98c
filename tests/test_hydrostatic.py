"""Water at rest in a tank of wall + 3 fictitious layers under gravity
(examples/tank with its default options: 0.4 x 0.4 m, 0.3 m deep, dr = 2 cm,
c0 = 10 sqrt(2 g d), every particle started hydrostatically) for 10 s on 2
ranks, its pair style written with nothing but `pair_style sph3d h ddiff 0.1`:
the style's defaults (the hydrostatic diffusion form under gravity) must hold
water at rest.

- It stays at rest: the largest particle speed stays below 5 % of
  sqrt(2 g d) = 2.43 m/s, i.e. 0.121 m/s (measured 2026-12-15: 0.094 m/s, the
  settling of the initial cubic lattice), and the kinetic energy at 10 s is
  below its largest value (it decays, it does not grow).
- It holds its floor pressure: the floor sensor (compute sph3d/probe at the
  wall) read over 0.1-s windows, as a pressure sensor integrates, stays within
  2 % of rho0 g d for the whole 10 s (the issue's budget; measured 2026-12-15:
  +0.1 % to +1.7 %, single 0.01-s samples within 2.2 %). With the Molteni form
  the floor read 22 % low at 9.7 s (docs/validation/tank.md).
- Nothing leaves: every fluid particle stays inside the tank's faces.
- fix sph3d/euler's running density extremes (f_ID[1], f_ID[2]) bound every
  fluid density of the last state, and they are those of water at rest: the
  largest compression at least the hydrostatic one of the deepest particle,
  (1 + rho0 g z/B)^(1/7) - 1 at z = d - dr/2 (0.00477), less 1e-4 (its own
  settling), and at most that plus the water-hammer compression U/c0 of the
  largest speed the test allows (0.121 / 24.26 = 0.005); the smallest no
  lower than -0.005 by the same bound (the surface starts at rho0 + 2e-4)."""

import math

import numpy as np

from conftest import EXAMPLES, read_dump_last, run_lmp

D, L, G, RHO0 = 0.3, 0.4, 9.81, 1000.0


def test_tank_at_rest(tmp_path):
    text = (EXAMPLES / "tank" / "in.tank").read_text().replace(
        "variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    text += '\nprint "SPH3D_PFORM [${pform}]"'
    text += '\nprint "SPH3D_EXTREMES $(f_step[1]:%.12g) $(f_step[2]:%.12g)"\n'
    run_lmp(text, tmp_path, np_=2, vars_={"tend": 10.0})
    # the deck's pair style had no option beyond 'ddiff 0.1' (its pform, the other options, empty)
    assert "SPH3D_PFORM []" in (tmp_path / "log.lammps").read_text()
    a = np.loadtxt(tmp_path / "tank.pressures")     # time, floor, side wall, interior, corner, KE, max speed
    assert a[-1, 0] > 10.0 - 0.011
    vmax = a[:, 6].max()
    print("largest fluid speed over 10 s: %.4g m/s" % vmax)
    assert vmax < 0.05 * math.sqrt(2 * G * D)
    assert a[-1, 5] < a[:, 5].max()
    floor = a[:, 1] / (RHO0 * G * D) - 1.0
    n = len(floor) // 10 * 10
    windows = floor[:n].reshape(-1, 10).mean(axis=1)
    print("floor pressure, 0.1-s means: %+.4f .. %+.4f; samples %+.4f .. %+.4f"
          % (windows.min(), windows.max(), floor.min(), floor.max()))
    assert np.all(np.abs(windows) < 0.02)
    s = read_dump_last(tmp_path / "tank.dump")
    fl = s["type"] == 1
    for c in ("x", "y"):
        assert np.all((s[c][fl] > 0.0) & (s[c][fl] < L))
    assert np.all(s["z"][fl] > 0.0)
    assert fl.sum() == 20 * 20 * 15  # nothing lost: 20 x 20 columns, 15 layers
    log = (tmp_path / "log.lammps").read_text()
    hi, lo = (float(v) for v in log.split("SPH3D_EXTREMES ")[-1].split()[:2])
    dev = s["c_rho"][fl] / RHO0 - 1.0
    c0 = 10.0 * math.sqrt(2 * G * D)
    hydro = (1.0 + 7.0 * G * (D - 0.01) / c0 ** 2) ** (1.0 / 7.0) - 1.0
    hammer = 0.05 * math.sqrt(2 * G * D) / c0
    print("running extremes of rho/rho0 - 1: %+.5f %+.5f (last state %+.5f %+.5f; hydrostatic %.5f)"
          % (hi, lo, dev.max(), dev.min(), hydro))
    assert hi >= dev.max() and lo <= dev.min()
    assert hydro - 1e-4 <= hi <= hydro + hammer
    assert lo >= -hammer
