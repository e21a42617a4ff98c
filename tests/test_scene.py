"""The exact scene (examples/common) and the wall model, on the decks users run.

- Volume: the MARIN dam break's water holds its physical volume, 1.228 x 1 x
  0.55 m^3, to 1 % (the issue's budget; whole cells make it exact up to round-
  off) at the five resolutions of the convergence study, the tank's wall layer
  sits half a spacing behind x = 0 and the floor's behind z = 0, and H4 reads at
  t = 0 the wetted length of the column, sum_k dz rho0/rho(z_k) (hydrostatic
  water is 0.25 % compressed on average), within 0.05 dr (the probe's lattice-
  sum budget, tests/test_probe.py).
- Wall sensors: in the tank at rest (hydrostatic start, run 0) the floor, side-
  wall, interior and corner sensors read rho0 g (d - z) within 2 % at dr = 2 cm
  and 1 cm (the issue's budget; the Shepard sum without the correction reads
  about 16 % low on the floor).
- No water on walls: a 0.2 x 0.2 x 0.4 m column collapsing from an end wall
  (dr = 2 cm, ddiff 0.1) leaves no fluid particle within 1.5 dr of a vertical
  wall more than 3 dr above the water beside it after 1.2 s. With
  'walltension yes' (boundary densities free to fall below rho0, as before)
  the same count is positive (measured 180 of 2,000): the check sees the film.
"""

import re

import numpy as np
import pytest

from conftest import EXAMPLES, read_dump_last, run_lmp

G, RHO0 = 9.81, 1000.0


def lround(x):
    # LAMMPS's round(): halves away from zero (Python's round() rounds them to even)
    return int(np.floor(x + 0.5))


def deck(name, run="run            100000000", replace_run="run 0"):
    text = (EXAMPLES / name).read_text().replace("variable edir    index ..", "variable edir    index %s" % EXAMPLES)
    text = text.replace("variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    return text.replace(run, replace_run)


@pytest.mark.parametrize("dr", [0.08, 0.06, 0.04, 0.0275, 0.55 / 30])
def test_dambreak_scene_is_exact(tmp_path, dr):
    text = deck("dambreak/in.dambreak", replace_run="write_dump boundary custom walls.dump id type x y z modify format float %.15g\nrun 0")
    run_lmp(text, tmp_path, vars_={"dr": dr, "fluiddt": 100.0})
    log = (tmp_path / "log.lammps").read_text()
    v, vp = map(float, re.search(r"fluid volume ([0-9.]+) m\^3, physical ([0-9.]+) m\^3", log).groups())
    assert abs(vp - 1.228 * 0.55) < 1e-9
    assert abs(v / vp - 1.0) < 0.01, (v, vp)
    w = read_dump_last(tmp_path / "walls.dump")
    tsx = 3.22 / lround(3.22 / dr)
    tsz = 0.55 / lround(0.55 / dr)
    walls = w["type"] == 2
    assert abs(w["x"][walls].min() + 0.5 * tsx) < 1e-9 and abs(w["x"][walls].max() - 3.22 - 0.5 * tsx) < 1e-9
    assert abs(w["z"][walls].min() + 0.5 * tsz) < 1e-9
    rows = np.loadtxt(tmp_path / "dambreak.heights", ndmin=2)
    c0 = 10 * np.sqrt(2 * G * 0.55)
    B = RHO0 * c0 ** 2 / 7
    zk = (np.arange(lround(0.55 / dr)) + 0.5) * tsz
    wet = tsz * np.sum(1.0 / (1.0 + RHO0 * G * (0.55 - zk) / B) ** (1 / 7))
    assert rows[0, 0] == 0.0 and abs(rows[0, 4] - wet) < 0.05 * dr, (rows[0, 4], wet)


@pytest.mark.parametrize("dr", [0.02, 0.01])
def test_wall_sensors_read_the_hydrostatic_pressure(tmp_path, dr):
    run_lmp(deck("tank/in.tank", run="run            ${nrun}"), tmp_path, vars_={"dr": dr})
    rows = np.loadtxt(tmp_path / "tank.pressures", ndmin=2)
    d = 0.3
    exact = RHO0 * G * (d - np.array([0.0, 0.5 * d, 0.5 * d, 0.0]))   # floor, side wall, interior, corner
    got = rows[0, 1:5]
    assert np.all(np.abs(got / exact - 1.0) < 0.02), (got, exact)


def collapse(tmp_path, extra_pair=""):
    text = deck("collapse/in.collapse", run="run            ${nrun}", replace_run="run            ${nrun}")
    text = text.replace("ddiff_form ${dform}", "ddiff_form ${dform}" + extra_pair)
    text = text.replace("fix            bal all balance 200 1.1 shift x 10 1.05", "")
    text = text.replace(" f_bal", "")
    run_lmp(text, tmp_path, np_=2, vars_={"dr": 0.02, "Lx": 0.8, "Ly": 0.2, "Lz": 0.5, "wx": 0.2, "wz": 0.4,
                                          "ddiff": 0.1, "tend": 1.2, "dumpdt": 1.2})
    s = read_dump_last(tmp_path / "collapse.dump")
    fl = s["type"] == 1
    pos = np.c_[s["x"], s["y"], s["z"]][fl]
    from sph3d.analysis import hanging_on_walls
    n, _ = hanging_on_walls(pos, 0.02, [(0, 0.0, 1), (0, 0.8, -1), (1, 0.0, 1), (1, 0.2, -1)])
    return n, fl.sum(), s


def test_no_water_hangs_on_the_walls(tmp_path):
    n, nfluid, s = collapse(tmp_path)
    assert nfluid == 10 * 10 * 20
    assert n == 0
    fl = s["type"] == 1
    assert np.all((s["x"][fl] > 0) & (s["x"][fl] < 0.8) & (s["y"][fl] > 0) & (s["y"][fl] < 0.2) & (s["z"][fl] > 0))


def test_the_hanging_check_sees_tension(tmp_path):
    n, _, _ = collapse(tmp_path, " walltension yes")
    assert n > 0
