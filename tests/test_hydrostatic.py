"""Water at rest in a tank of wall + 3 fictitious layers under gravity
(examples/tank, 0.2 m deep, dr = 2 cm, c0 = 10 sqrt(2 g d)) for 2 s.
It must stay at rest: the largest particle speed stays below 5 % of
sqrt(2 g d) = 1.98 m/s, i.e. 0.099 m/s (measured 2026-12-14: 0.034 m/s, the
residual settling of the initial lattice; 0.037 m/s after the
continuity/force reordering), and no fluid particle is ever
outside the tank's inner faces (walls at x, y = 0, 0.2 and z = 0)."""

import math

import numpy as np

from conftest import EXAMPLES, read_dump_last, run_lmp


def test_tank_at_rest(tmp_path):
    text = (EXAMPLES / "tank" / "in.tank").read_text().replace(
        "variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    run_lmp(text, tmp_path, vars_={"nthermo": 100})
    # thermo: step time max-speed min-z of the fluid, every 100 steps
    log = (tmp_path / "log.lammps").read_text().splitlines()
    i = next(k for k, l in enumerate(log) if l.split()[:2] == ["Step", "Time"])
    rows = []
    for l in log[i + 1:]:
        if l.startswith("Loop time"):
            break
        rows.append([float(x) for x in l.split()])
    rows = np.array(rows)
    assert rows[-1, 1] >= 2.0
    vmax = rows[:, 2].max()
    print("largest fluid speed over 2 s: %.4g m/s" % vmax)
    assert vmax < 0.05 * math.sqrt(2 * 9.81 * 0.2)
    assert rows[:, 3].min() > 0.0  # never below the floor's wall plane
    s = read_dump_last(tmp_path / "tank.dump")
    fl = s["type"] == 1
    for c in ("x", "y"):
        assert np.all((s[c][fl] > 0.0) & (s[c][fl] < 0.2))
    assert np.all(s["z"][fl] > 0.0)
    assert fl.sum() == 9 * 9 * 9  # nothing lost: 9 x 9 lattice columns, 9 layers
