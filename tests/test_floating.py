"""Floating bodies through LAMMPS's fix rigid: examples/floating, a box of wall +
fictitious particles whose mass and inertia fix rigid reads from a file (not
the SPH masses of its particles), pushed by the pair's forces on its particles.

Asserted at dr = 2.5 cm (21,440 particles, 2 ranks):
- a box of half the density of water (0.3 x 0.3 x 0.15 m), released 2.5 cm
  above its equilibrium, comes to rest at half its height below the water
  level beside it (Archimedes) within 2 % of its height, the issue's target:
  the equilibrium of a damped heave fitted over 0.5-3 s (five periods), the
  level read by height probes (within 0.05 dr of a lattice's surface,
  test_probe), 3 mm = 0.12 dr in all; it stays level (tilt < 0.01 dr) and no
  fluid particle gets inside it;
- the same with fix sph3d/verlet (fix rigid with the one-traversal step);
- the same with the paper's Eq. (13) for the boundary densities floats higher
  (the drift wallrho extrapolate removes; docs/validation/floating): its draft
  error is larger than with extrapolate (a comparison, no tolerance to tune);
- a box of 1.5 times the density of water sinks and rests on the floor: its
  bottom within 0.1 dr of the floor's face (the contact wall's range is 0.5 dr;
  its weight pushes it 0.12 mm into it at 10^4 J/m^2), at rest;
- two boxes in one fix rigid (bodystyle group), of densities 500 and 700 kg/m^3 in a 1.0 x 0.6 m tank,
  with fix sph3d/dt's adaptive step: each comes to rest at its own Archimedes draft within 2 % of its
  height (the same target and fit as the single box), with no fluid inside either. The waves each
  one's heave sends to the other pitch them (measured: up to 4.5 mm of spread of a box's particle
  heights, 0.9 degrees; the single box in its symmetric tank stays under 0.01 dr): physical, with no
  reference here, so no bound on the tilt; the draft is read at the body's centre, which the pitch
  does not move;
- the two boxes as one fix rigid/small molecule (molecule IDs from fix property/atom mol,
  examples/floating/rigid_small.lmp), with fix sph3d/dt, follow fix rigid's heave to rounding: 1e-9 m
  over 0.3 s at dr = 5 cm (the two fixes integrate the same scheme on the same forces, summed in
  another order: a relative 1e-16 a step over some 300 steps of a 0.3-m height is about 1e-14 m, so
  1e-9 m leaves a margin of 10^5, while a wrong mass, centre or weight moves a box by millimetres);
- fix rigid on fluid particles is an error naming the fix and the group; fix rigid/small without
  molecule IDs is an error saying how to add them."""

from pathlib import Path

import numpy as np
import pytest

from conftest import EXAMPLES, run_lmp
from sph3d.cases import floating

DR = 0.025


@pytest.fixture(scope="module")
def half_density(tmp_path_factory):
    wd = tmp_path_factory.mktemp("floating_half")
    return floating.run_floating(wd, nprocs=2, fit_from=0.5, dr=DR, tend=3.0)


def check_half_density(r):
    # the body's weight from fix rigid's gravity keyword: LAMMPS's warning about gravity on rigid bodies
    # read from a file (which it gives without the keyword) does not appear
    assert "Gravity may not be correctly applied" not in Path(r["log"]).read_text()
    H = r["sides_m"][2]
    assert r["draft_start_m"] == pytest.approx(r["draft_archimedes_m"] - DR)    # released one layer high
    assert abs(r["fit"]["eq"] - 0.5 * H) <= 0.02 * H, r["fit"]
    assert r["fit"]["rms_residual"] < 0.1 * r["fit"]["amplitude"]    # the heave is a damped oscillation
    assert r["tilt_max_m"] < 0.01 * DR
    assert r["fluid_inside_max"] == 0


def test_half_density_box_floats_with_verlet(tmp_path):
    # fix rigid with fix sph3d/verlet's step: the same targets
    check_half_density(floating.run_floating(tmp_path, nprocs=2, fit_from=0.5, dr=DR, tend=3.0, integrator="verlet"))


def test_half_density_box_floats_at_half_its_height(half_density):
    check_half_density(half_density)


def test_eq13_boundary_densities_float_higher(tmp_path, half_density):
    r = floating.run_floating(tmp_path, nprocs=2, fit_from=0.5, dr=DR, tend=3.0, wallrho="continuity")
    assert r["draft_error_over_H"] < 0 and abs(r["draft_error_over_H"]) > abs(half_density["draft_error_over_H"]), (
        r["fit"], half_density["fit"])


def test_two_bodies_in_one_fix_rigid_with_the_adaptive_step(tmp_path):
    r = floating.run_floating(tmp_path, nprocs=2, fit_from=0.5, dr=DR, tend=3.0, bodies=2, Lx=1.0, Ly=0.6,
                              adaptive=1)
    assert "Gravity may not be correctly applied" not in Path(r["log"]).read_text()
    assert "fix dt all sph3d/dt" in Path(r["log"]).read_text()
    H = r["sides_m"][2]
    for body, rhob in ((r, 500.0), (r["second_body"], 700.0)):
        assert body["draft_archimedes_m"] == pytest.approx(rhob / 1000.0 * H)
        assert abs(body["fit"]["eq"] - body["draft_archimedes_m"]) <= 0.02 * H, body["fit"]
        assert body["fit"]["rms_residual"] < 0.1 * body["fit"]["amplitude"]
        assert body["fluid_inside_max"] == 0


def test_dense_box_rests_on_the_floor(tmp_path):
    r = floating.run_floating(tmp_path, nprocs=2, dr=DR, tend=1.5, rhob=1500.0)
    lo, hi = r["rest_bottom_m"]
    assert -0.1 * DR <= lo and hi <= 0.1 * DR, r["rest_bottom_m"]
    assert r["rest_speed_max"] < 0.01    # m/s: it fell at 0.7 m/s
    assert r["fluid_inside_max"] == 0


def test_fix_rigid_on_fluid_is_an_error(tmp_path):
    block = ('if "${rigid} == small" then "include ${edir}/floating/rigid_small.lmp" &\n'
             ' else "fix float body rigid ${rstyle} infile ${out}.rigid gravity grav"')
    text = (EXAMPLES / "floating" / "in.floating").read_text()
    assert block in text
    text = text.replace(block, "group wet union body fluid\nfix float wet rigid single gravity grav")
    p = run_lmp(text, tmp_path, vars_={"dr": 0.05, "tend": 0.01, "edir": EXAMPLES}, check=False)
    assert p.returncode != 0
    assert "fix sph3d/euler: fix float (rigid) group wet holds" in p.stdout, p.stdout[-2000:]
    assert "fluid particles: a floating body is made of wall and fictitious particles only" in p.stdout


def test_two_bodies_as_rigid_small_follow_fix_rigid(tmp_path):
    kw = dict(nprocs=2, fit_from=0.05, dr=0.05, tend=0.3, bodies=2, Lx=1.0, Ly=0.6, adaptive=1)
    a = floating.run_floating(tmp_path / "rigid", **kw)
    b = floating.run_floating(tmp_path / "small", rigid="small", **kw)
    log = Path(b["log"]).read_text()
    assert "fix float body rigid/small molecule" in log and "Gravity may not be correctly applied" not in log
    for ra, rb in ((a, b), (a["second_body"], b["second_body"])):
        za, zb = np.array(ra["series"]["zc"]), np.array(rb["series"]["zc"])
        assert len(za) == len(zb) > 50
        assert za.max() - za.min() > 0.1 * DR    # it moved (released off its equilibrium): the check can fail
        assert np.abs(za - zb).max() < 1e-9
        assert np.abs(np.array(ra["series"]["draft"]) - np.array(rb["series"]["draft"])).max() < 1e-9


def test_fix_rigid_small_without_molecule_ids_is_an_error(tmp_path):
    # LAMMPS's rigid/small reads its body file through molecule IDs (it crashed here without them)
    text = (EXAMPLES / "floating" / "in.floating").read_text()
    line = 'else "fix float body rigid ${rstyle} infile ${out}.rigid gravity grav"'
    assert line in text
    text = text.replace(line, 'else "variable bid atom gmask(body)" "fix float body rigid/small custom v_bid infile '
                        '${out}.rigid gravity grav"')
    p = run_lmp(text, tmp_path, vars_={"dr": 0.05, "tend": 0.01, "edir": EXAMPLES}, check=False)
    assert p.returncode != 0
    assert ("fix sph3d/euler: fix float (rigid/small) needs molecule IDs, which atom_style sph3d does not carry: "
            "add them with fix property/atom mol ghost yes") in p.stdout, p.stdout[-2000:]


# wallrho extrapolate on the serial/parallel check's collapsing column (test_faults' scene): summation
# ordered gives the same bits on 1 and 2 ranks (each boundary particle sums its fluid neighbours itself, in
# atom-ID order), and a restart carries the keyword (a run resumed at step 150 ends on the same bits)
def dynamics():
    from test_faults import DYNAMICS, STEPS
    assert "dump fin all custom %d " % STEPS in DYNAMICS
    return DYNAMICS.replace("dump fin all custom %d " % STEPS, "dump fin all custom 300 ")    # the state at 300


def wallrho_deck(tail, keyword="wallrho extrapolate"):
    from conftest import PREAMBLE
    from test_faults import SCENE
    scene = SCENE.replace("summation ordered", "summation ordered " + keyword)
    return PREAMBLE + scene + dynamics() + "timestep $(0.4*v_h/v_c0)\n" + tail


def test_wallrho_extrapolate_is_bitwise_on_1_and_2_ranks_and_restarts(tmp_path):
    from conftest import PREAMBLE
    from test_faults import state
    grid1, grid2 = {"px": 1, "pz": 1, "ztop": 0.6}, {"px": 2, "pz": 1, "ztop": 0.6}
    tail = "restart 150 r.*.rst\nrun 300\n"
    run_lmp(wallrho_deck(tail), tmp_path / "one", vars_=grid1)
    run_lmp(wallrho_deck(tail), tmp_path / "two", np_=2, vars_=grid2)
    a, b = state(tmp_path / "one"), state(tmp_path / "two")
    assert a.shape == b.shape and np.array_equal(a, b), np.max(np.abs(a - b))
    resumed = PREAMBLE + "variable h equal 1.2*0.04\nread_restart r.150.rst\n" + dynamics() + "run 300 upto\n"
    run_lmp(resumed, tmp_path / "one", vars_={})
    c = state(tmp_path / "one")
    assert np.array_equal(a, c), np.max(np.abs(a - c))
    # and the keyword changes the run (the boundary densities differ from Eq. 13's)
    run_lmp(wallrho_deck("run 300\n", keyword=""), tmp_path / "eq13", vars_=grid1)
    d = state(tmp_path / "eq13")
    assert not np.array_equal(a[:, 6], d[:, 6])


def test_wallrho_extrapolate_newton_off_and_own_list_agree(tmp_path):
    """The three ways the boundary sums are gathered (SPH3D's own list, LAMMPS's half list with newton off,
    the ordered full list) give the same densities to round-off after 150 steps of the collapsing column
    (1e-9 relative: the collapse deck's newton on/off runs agree to 2e-14 after 150 steps, test_parallel;
    the order of the sums differs, and the flow amplifies round-off)."""
    from test_faults import state
    grid = {"px": 1, "pz": 1, "ztop": 0.6}
    for name, keyword, extra in (("own", "summation fast wallrho extrapolate", ""),
                                 ("off", "summation fast wallrho extrapolate", "newton off\n"),
                                 ("ordered", "wallrho extrapolate", "")):
        deck = wallrho_deck("run 300\n", keyword=keyword)
        if name != "ordered":
            deck = deck.replace("summation ordered summation fast", "summation fast")
        deck = deck.replace("units si\n", "units si\n" + extra, 1)
        run_lmp(deck, tmp_path / name, np_=2, vars_=dict(grid, px=2))
    a, b, c = (state(tmp_path / n) for n in ("own", "off", "ordered"))
    for other in (b, c):
        assert a.shape == other.shape
        assert np.max(np.abs(a[:, 6] / other[:, 6] - 1.0)) < 1e-9
        assert np.max(np.abs(a[:, :3] - other[:, :3])) < 1e-9
