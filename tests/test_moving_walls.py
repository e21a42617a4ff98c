"""Moving walls through LAMMPS's fix move: examples/piston, a piston of wall +
three fictitious layers spanning a tank pushed into 0.2 m of water, with
fix sph3d/euler on every particle (no double integration: it moves fluid only).
Asserted at a coarse size (dr = 2.5 cm, 8 layers of water): no fluid particle
ever behind the piston's front face at 0.5 m/s (0.48 s), none below its top at
2 m/s (0.2 s; the impulsive start throws a jet that may fall over the top, and
by 0.28 s over the tank's far wall), nothing lost, and no LAMMPS warning of a
double integration; the 0.5 m/s case with fix sph3d/verlet too. The issue that
asked for it saw 93 of 3,510 fluid particles behind the piston at 0.5 m/s."""

import re

import numpy as np
import pytest

from conftest import EXAMPLES, run_lmp
from sph3d import lammps_log

DECK = EXAMPLES / "piston" / "in.piston"


@pytest.mark.parametrize("upist,tend,integrator", [(0.5, 0.48, "euler"), (2.0, 0.2, "euler"), (0.5, 0.48, "verlet")])
def test_piston_keeps_the_water_in_front(tmp_path, upist, tend, integrator):
    p = run_lmp(DECK, tmp_path, np_=2, vars_={"dr": 0.025, "upist": upist, "tend": tend, "edir": EXAMPLES,
                                              "integrator": integrator})
    assert "time integrated more than once" not in p.stdout
    m = re.search(r"Fix halt condition for fix-id stop met on step \d+ with value (\S+)", p.stdout)
    assert m and float(m.group(1)) >= tend, p.stdout[-2000:]    # the run reached tend
    cols, rows = lammps_log.thermo(tmp_path / "log.lammps")
    behind, below_top = rows[:, cols.index("c_nbh")], rows[:, cols.index("c_nlk")]
    assert np.all(below_top == 0), rows
    if upist == 0.5:
        assert np.all(behind == 0), rows
    nf = rows[:, cols.index("v_nf")]
    assert np.all(nf == nf[0])


def test_fix_move_refuses_a_changing_step(tmp_path):
    for fixline, message in (("fix dt all sph3d/dt", "fix sph3d/dt changes the time step, which fix move push"),
                             ("fix samp all sph3d/sample 0.01",
                              "fix sph3d/sample shortens steps to land on the sampling times (0.01 s from 0 s is not "
                              "a whole number of steps of")):
        text = DECK.read_text().replace("timestep $(0.4*v_h/v_c0)", "%s\ntimestep $(0.4*v_h/v_c0)" % fixline)
        d = tmp_path / fixline.split()[1]
        p = run_lmp(text, d, vars_={"dr": 0.04, "tend": 0.01, "edir": EXAMPLES}, check=False)
        assert p.returncode != 0 and message in p.stdout, p.stdout[-2000:]


def test_fix_move_with_samples_on_the_steps(tmp_path):
    """With a fixed step that the sampling times fall on, fix sph3d/sample shortens no step, so fix move
    may move walls beside it: the step never changed (thermo's Dt), the samples are evenly spaced to the
    file's 10 digits and that spacing is 8 steps to thermo's 6 digits of Dt (1e-6)."""
    dt = "0.4*v_h/v_c0"
    text = DECK.read_text().replace("timestep $(%s)" % dt, "timestep $(%s)\n"
                                    "fix samp all sph3d/sample $(8*%s) file samples.txt v_nf" % (dt, dt))
    assert "fix samp" in text
    run_lmp(text, tmp_path, vars_={"dr": 0.04, "tend": 0.05, "edir": EXAMPLES})
    rows = np.loadtxt(tmp_path / "samples.txt")
    cols, th = lammps_log.thermo(tmp_path / "log.lammps")
    step = th[0, cols.index("Dt")]
    assert np.all(th[:, cols.index("Dt")] == step)
    t = rows[:, 0]
    gaps = np.diff(t)
    # each time is printed to 10 digits (relative 5e-10): a gap is known to 5e-10 of its two ends
    assert len(rows) >= 5 and np.all(np.abs(gaps - gaps.mean()) <= 5e-10 * (t[1:] + t[:-1]) + 1e-15), t
    assert gaps.mean() == pytest.approx(8 * step, rel=1e-6)
