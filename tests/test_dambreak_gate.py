"""examples/dambreak's gate (-var gatev V): a wall on the water's dry face lifted by fix move
at V from t = 0, with a fixed step that the sampling times fall on (fix sph3d/sample beside
fix move). At dr = 8 cm to 0.35 s on 2 ranks: the run keeps every fluid particle in the tank
(none lost, none behind a wall), the step is the largest under 0.4 h/c0 that pdt = 1 ms is a
whole number of (1 ms here: 0.4 h/c0 = 1.17 ms), and the water reaches H3 (x = 1.488 m) later
than without the gate: at 0.35 s the gate (2 m/s) has just cleared the 0.55 m column, while the
free column's front has passed H3 (its height there is above 0.1 m against under 0.05 m with the
gate; the two measured at 8 cm: 0.11 m at 0.30 s and 0.15 m at 0.40 s without, 0 and 0.01 m with).
And the gate needs the scene built from blocks: with a data file it is an error."""

import numpy as np

from conftest import EXAMPLES, run_lmp
from sph3d import analysis, lammps_log

DECK = EXAMPLES / "dambreak" / "in.dambreak"


def run(tmp_path, name, **v):
    wd = tmp_path / name
    run_lmp(DECK, wd, np_=2, vars_=dict({"dr": 0.08, "tend": 0.35, "edir": EXAMPLES}, **v))
    _, h = analysis.read_ave_time(wd / "dambreak.heights")
    _, c = analysis.read_ave_time(wd / "dambreak.checks")
    return wd, h, c


def test_gate_holds_the_water_back_and_loses_nothing(tmp_path):
    wd, hg, cg = run(tmp_path, "gate", gatev=2.0)
    _, hf, _ = run(tmp_path, "free")
    assert cg[:, 1].min() == cg[:, 1].max() and cg[:, 2].max() == 0    # fluid count; behind walls
    cols, th = lammps_log.thermo(wd / "log.lammps")
    assert np.all(th[:, cols.index("Dt")] == 0.001)
    k = np.argmin(np.abs(hg[:, 0] - 0.35))
    assert hf[k, 3] > 0.1 and hg[k, 3] < 0.05, (hf[k, 3], hg[k, 3])


def test_gate_with_a_data_file_is_an_error(tmp_path):
    (tmp_path / "x.data").write_text("not read\n")
    p = run_lmp(DECK, tmp_path, vars_={"dr": 0.08, "tend": 0.01, "edir": EXAMPLES, "gatev": 2.0,
                                       "data": "x.data"}, check=False)
    assert p.returncode != 0 and "in.dambreak: gatev needs the scene built from blocks (data none)" in p.stdout
