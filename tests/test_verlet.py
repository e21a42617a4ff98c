"""fix sph3d/verlet: the one-traversal step (kick-drift-kick with a predicted rho and u, the pair's
rates and forces from one pass over the pairs, pair_sph3d_fused.cpp).

- summation ordered: the same bits on 1 and 2 ranks, and a run resumed from a restart file ends on
  the bits of the run never stopped (with wallrho extrapolate, whose boundary densities come from the
  fluid each step, too);
- the fused loop's three lists (SPH3D's own half list, LAMMPS's half list with newton off, the ordered
  full list) agree to round-off;
- second order in time: on a smooth flow (the collapsing column's first 0.05 s, fixed dt) the error
  against a run at dt/8 falls by about 4 per halving of dt (fix sph3d/euler's by about 2);
- the same pair terms as the two-traversal step: at setup (same x, u and rho) fix sph3d/euler's
  forces and rates to round-off (measured: bit for bit);
- transport P_b is refused with an error naming the fix.
"""

import numpy as np
import pytest

from conftest import PREAMBLE, run_lmp
from test_faults import DYNAMICS, SCENE, STEPS, state

GRID1 = {"px": 1, "pz": 1, "ztop": 0.6}
GRID2 = {"px": 2, "pz": 1, "ztop": 0.6}


def deck(tail, integrator="verlet", keyword="", dyn=None):
    scene = SCENE.replace("summation ordered", "summation ordered " + keyword) if keyword else SCENE
    dyn = (dyn or DYNAMICS).replace("fix step all sph3d/euler", "fix step all sph3d/%s" % integrator)
    dyn = dyn.replace("dump fin all custom %d " % STEPS, "dump fin all custom 300 ")    # the state at 300
    return PREAMBLE + scene + dyn + "timestep $(0.4*v_h/v_c0)\n" + tail


@pytest.mark.parametrize("keyword", ["", "wallrho extrapolate"])
def test_ordered_is_bitwise_on_1_and_2_ranks_and_restarts(tmp_path, keyword):
    tail = "restart 150 r.*.rst\nrun 300\n"
    run_lmp(deck(tail, keyword=keyword), tmp_path / "one", vars_=GRID1)
    run_lmp(deck(tail, keyword=keyword), tmp_path / "two", np_=2, vars_=GRID2)
    a, b = state(tmp_path / "one"), state(tmp_path / "two")
    assert np.max(np.abs(a[:, 3])) > 0.1    # the column is collapsing (|u| > 0.1 m/s)
    assert a.shape == b.shape and np.array_equal(a, b), np.max(np.abs(a - b))
    dyn = DYNAMICS.replace("fix step all sph3d/euler", "fix step all sph3d/verlet").replace(
        "dump fin all custom %d " % STEPS, "dump fin all custom 300 ")
    resumed = PREAMBLE + "variable h equal 1.2*0.04\nread_restart r.150.rst\n" + dyn + "run 300 upto\n"
    run_lmp(resumed, tmp_path / "one", vars_={})
    c = state(tmp_path / "one")
    assert np.array_equal(a, c), np.max(np.abs(a - c))


def test_three_lists_agree(tmp_path):
    """SPH3D's own half list, LAMMPS's half list with newton off and the ordered full list: the same
    pairs in other orders, so the same particles after 300 steps to round-off that the flow amplifies
    (1e-9 relative: the two-traversal step's lists agree to 2e-14 after 150 steps, test_parallel)."""
    states = {}
    for name, extra in (("own", ""), ("off", "newton off\n"), ("ordered", "")):
        text = deck("run 300\n")
        if name != "ordered":
            text = text.replace("summation ordered", "summation fast")
        text = text.replace("units si\n", "units si\n" + extra, 1)
        run_lmp(text, tmp_path / name, np_=2, vars_=GRID2)
        states[name] = state(tmp_path / name)
    a = states["ordered"]
    # one scale per quantity (the periodic y velocities are round-off themselves)
    xs, vs, rs = np.max(np.abs(a[:, :3])), np.max(np.abs(a[:, 3:6])), np.max(np.abs(a[:, 6]))
    scale = np.array([xs, xs, xs, vs, vs, vs, rs])
    for other in ("own", "off"):
        b = states[other]
        assert a.shape == b.shape
        assert np.max(np.abs(a - b) / scale) < 1e-9, other


def collapse_at(tmp_path, integrator, dt, name):
    # the column's first 0.05 s at a fixed step (no fix sph3d/dt): a smooth flow, no splash yet
    dyn = DYNAMICS.replace("fix dt all sph3d/dt\n", "")
    n = int(round(0.05 / dt))
    text = deck("run %d\n" % n, integrator=integrator, dyn=dyn).replace(
        "timestep $(0.4*v_h/v_c0)", "timestep %.17g" % dt).replace(
        "dump fin all custom 300 ", "dump fin all custom %d " % n)
    run_lmp(text, tmp_path / name, vars_=GRID1)
    return state(tmp_path / name)


def test_second_order_in_time(tmp_path):
    """Self-convergence in dt: e(dt) = |s(dt) - s(dt/8)| (positions, velocities, densities) at
    t = 0.05 s, for dt = 0.2 and 0.1 h/c0 (the decks run at 0.4). Order p gives e(dt)/e(dt/2) =
    2^p (1 + O(dt)); the reference's own error adds (1/8)^p of e(dt). Order 2 gives about 4;
    the bound 3 (p > 1.58) fails a first-order step (2, as fix sph3d/euler's, checked beside it)."""
    h, c0 = 1.2 * 0.04, 10.0 * np.sqrt(2 * 9.81 * 0.4)
    base = 0.2 * h / c0
    ratios = {}
    for integ in ("verlet", "euler"):
        s = [collapse_at(tmp_path, integ, base / k, "%s%d" % (integ, k)) for k in (1, 2, 8)]
        e = [np.max(np.abs(s[k][:, 3:6] - s[2][:, 3:6])) for k in (0, 1)]    # the velocities
        ratios[integ] = e[0] / e[1]
    print("error ratio per halving of dt:", ratios)
    assert ratios["verlet"] > 3.0, ratios
    assert ratios["euler"] < 3.0, ratios    # the test tells the orders apart


def test_transport_is_refused(tmp_path):
    text = deck("run 1\n").replace("summation ordered", "summation ordered transport 1000")
    p = run_lmp(text, tmp_path, vars_=GRID1, check=False)
    assert p.returncode != 0
    assert "fix sph3d/verlet: pair_style sph3d transport is written for the Euler step" in p.stdout


def test_same_terms_as_the_two_traversal_step(tmp_path):
    """At setup (run 0) both fixes evaluate Eqs. (7) and (8) on the same x, u and rho (a stirred column): fix
    sph3d/euler in two traversals, fix sph3d/verlet in one. The same pairs in the same order through
    the same term functions: forces and rates agree to round-off (1e-12 of their scale)."""
    out = {}
    for integ in ("euler", "verlet"):
        dyn = DYNAMICS.replace("dump fin all custom %d final.dump id x y z vx vy vz c_rho" % STEPS,
                               "compute dr all property/atom drho\n"
                               "dump fin all custom 1 final.dump id fx fy fz c_dr")
        stir = "variable ux atom 0.3*sin(15*z)\nvariable uz atom 0.2*cos(11*x)\nvelocity fluid set v_ux NULL v_uz\n"
        text = deck(stir + "run 0\n", integrator=integ, dyn=dyn).replace("summation ordered", "summation fast")
        run_lmp(text, tmp_path / integ, vars_=GRID1)
        from sph3d.analysis import read_dump_exact
        a = read_dump_exact(tmp_path / integ / "final.dump")
        out[integ] = np.stack([a["fx"], a["fy"], a["fz"], a["c_dr"]], 1)
    a, b = out["euler"], out["verlet"]
    fs, rs = np.max(np.abs(a[:, :3])), np.max(np.abs(a[:, 3]))
    assert fs > 0 and rs > 0
    scale = np.array([fs, fs, fs, rs])
    print("same terms:", np.max(np.abs(a - b) / scale, axis=0))
    assert np.max(np.abs(a - b) / scale) < 1e-12
