"""A piston wave maker moved by LAMMPS's fix move variable (examples/wavemaker):
a 5 m flume of 0.2 m of water, periodic across, the piston's stroke S = 2 cm
ramped in over one period of 1 s (sph3d.cases.wavemaker).

At dr = 2.5 cm (8 layers of water, 10,240 particles) this checks that the
stroke becomes the wave linear theory predicts, not its accuracy (that is the
resolution study of docs/validation, "Moving and floating walls"):
- no fluid particle gets behind the piston or is lost;
- the wave at the two gauges (1 and 1.5 m) has the paddle's frequency: the
  first harmonic fitted at omega holds most of the signal (the residual after
  removing it is under half of its variance);
- its height against Biesel's H/S within an error budget: at most Biesel's plus
  the probe's resolution (0.05 dr over the wave's height: 7 % here) and 2 % of
  second-order terms at steepness H/L = 0.015 (a dissipative scheme does not
  amplify a wave); at least Biesel's times (1 + e), e the error that the
  committed finer runs (dr = 1.67 and 1.25 cm at the same gauge,
  docs/validation/wavemaker/default.json) give when their dr^2 trend is
  extrapolated to this dr, less the same probe and second-order terms. A
  piston that moves the wrong amount (fix move's lattice units scale a
  displacement by the spacing, 0.025 here; a NULL component is integrated with
  the fluid's forces) is far outside."""

import json

import numpy as np
import pytest

from conftest import ROOT

from sph3d.cases import wavemaker


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return wavemaker.run_wavemaker(tmp_path_factory.mktemp("wavemaker"), nprocs=2, dr=0.025, period=1.0)


def test_no_fluid_behind_the_piston(run):
    assert run["fluid_lost"] == 0
    assert run["behind_piston_max"] == 0


def predicted_error(gauge, dr):
    """The committed finer runs' error at a gauge (T = 1 s), extrapolated as dr^2 to dr."""
    runs = json.loads((ROOT / "docs" / "validation" / "wavemaker" / "default.json").read_text())["runs"]
    (d1, e1), (d2, e2) = sorted((r["variables"]["dr"], r["gauges"][gauge]["error"]) for r in runs.values()
                                if r["period_s"] == 1.0 and r["variables"]["dr"] < 0.02)
    return e1 + (e2 - e1) * (dr ** 2 - d1 ** 2) / (d2 ** 2 - d1 ** 2)


def test_the_wave_follows_biesel_within_the_bounds(run):
    theory = run["H_over_S_biesel"]
    assert theory == pytest.approx(1.015, rel=0.01)    # kd = 1.04 for T = 1 s at 0.2 m
    dr = run["variables"]["dr"]
    for name, g in run["gauges"].items():
        assert g["periods"] >= 3, g
        slack = 0.05 * dr / g["H_m"] + 0.02
        lo = theory * (1 + predicted_error(name, dr) - slack)
        hi = theory * (1 + slack)
        print("%s: H/S %.3f, bounds %.3f .. %.3f (Biesel %.3f)" % (name, g["H_over_S"], lo, hi, theory))
        assert lo <= g["H_over_S"] <= hi, (name, g)


def test_the_wave_has_the_paddle_frequency(run):
    t = np.array(run["series"]["t"])
    w = 2 * np.pi / run["period_s"]
    for name, key in (("xg1", "g1"), ("xg2", "g2")):
        y = np.array(run["series"][key])
        t0, t1 = run["gauges"][name]["window_s"]
        s = (t >= t0) & (t <= t1)
        A = np.column_stack([np.ones(s.sum()), np.cos(w * t[s]), np.sin(w * t[s])])
        c, *_ = np.linalg.lstsq(A, y[s], rcond=None)
        resid = y[s] - A @ c
        assert np.var(resid) < 0.5 * np.var(y[s] - y[s].mean()), name
