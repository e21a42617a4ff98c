"""fix sph3d/sample: with an adaptive (fix sph3d/dt) or a fixed time step, the
chosen dumps and thermo are written at the physical times start + k T, exactly
(to 1e-12 s: the step is shortened to land there), and the time step is not
otherwise changed (with a fixed timestep, every step is the user's or shorter,
never a sliver under half of it)."""

import numpy as np
import pytest

from conftest import EXAMPLES, run_lmp
from sph3d import lammps_log


def deck(adaptive, T, steps):
    text = (EXAMPLES / "collapse" / "in.collapse").read_text()
    text = text.replace("variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    text = text.replace("thermo_style   custom step time c_xmax f_bal\n", "").replace("thermo         ${ndump}\n", "")
    extra = ("fix dt all sph3d/dt\n" if adaptive else "") + \
        "fix samp all sph3d/sample %g dump snap thermo yes\n" % T + \
        "thermo 100000\nthermo_style custom step time dt f_samp f_samp[3]\n" \
        "dump_modify snap every 100000\n"
    return text.replace("run            ${nrun}", extra + "run %d" % steps)


@pytest.mark.parametrize("adaptive", [True, False])
def test_output_at_physical_times(tmp_path, adaptive):
    T = 0.0123     # not a multiple of the step
    run_lmp(deck(adaptive, T, 250), tmp_path, vars_={"dr": 0.02})
    rows = lammps_log.thermo(tmp_path / "log.lammps", run=0)[1]
    samples = rows[:-1]                      # the last row is the end of the run
    k = np.round(samples[:, 1] / T)
    assert np.array_equal(k, np.arange(len(samples)))
    assert np.max(np.abs(samples[:, 1] - k * T)) < 1e-12
    assert np.all(samples[:, 3] == 1) and rows[-1, 3] == 0
    assert samples[-1, 4] == len(samples)
    assert len(samples) >= 9
    text = (tmp_path / "collapse.dump").read_text().splitlines()
    dumped = [int(text[i + 1]) for i, l in enumerate(text) if l == "ITEM: TIMESTEP"]
    assert dumped == [int(s) for s in samples[:, 0]]
    steps = np.diff(samples[:, 0])
    dt0 = 0.4 * 1.2 * 0.02 / (10 * np.sqrt(2 * 9.81 * 0.2))
    if not adaptive:
        # T / dt = 25.4 user steps: each interval takes 26 steps, or 27 when the
        # halving rule splits the remainder (never a sliver of a step)
        n = np.ceil(T / dt0)
        assert np.all((steps >= n) & (steps <= n + 1))
