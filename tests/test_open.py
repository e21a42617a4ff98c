"""fix sph3d/open: an inlet and an outlet on a plane channel (examples/open_channel,
H/dr = 10, L = 4 H, Re = 20, two flow-through times L/ub from the developed
profile), real lmp runs: nothing lost, the fluid neither fills nor drains, the
profile between L/4 and 3L/4 stays Poiseuille's, the inlet's extrapolated density
is the Poiseuille pressure drop's, 1 = 2 ranks bitwise with summation ordered (also
with rcb load balancing), a restart goes on as the run would, and every bad input a named error."""

import struct
from pathlib import Path

import numpy as np
import pytest

from conftest import EXAMPLES, run_lmp

from sph3d import dump, lammps_log

DECK = EXAMPLES / "open_channel" / "in.open_channel"
H, LH, N, UB, RE, NXY, CFAC = 1.0, 4, 10, 1.0, 20.0, 4, 10
DR = H / N


def channel(tmp_path, np_=1, **var):
    run = run_lmp(DECK, tmp_path, np_=np_, vars_=var)
    cols, rows = lammps_log.thermo(run.log)
    return {c: rows[:, k] for k, c in enumerate(cols)}, tmp_path / ("%s.dump" % var.get("out", "open_channel"))


@pytest.fixture(scope="module", params=["euler", "verlet"])
def steady(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("open_" + request.param)
    return channel(tmp, integrator=request.param)


def test_nothing_is_lost_and_the_buffers_stay_full(steady):
    th, _ = steady
    # every particle is fluid, in a buffer, or a wall: the fluid's count changes only through the planes,
    # exactly (the counts are integers)
    nf0 = th["v_nf"][0]
    assert np.array_equal(th["v_nf"], nf0 + th["f_in[1]"] - th["f_out[1]"])
    # the mass through the plane: the count times the particles' mass rho0 dr^3 (a sum of equal terms)
    assert np.allclose(th["f_in[2]"], th["f_in[1]"] * 1000.0 * DR ** 3, rtol=1e-12)
    # the inlet's buffer: its 7 layers of columns (N-1 across z, NXY across y), less at most the one
    # a refill waits for
    ncol = (N - 1) * NXY
    assert (th["f_in[5]"] >= 6 * ncol).all() and (th["f_in[5]"] <= 7 * ncol).all()
    assert th["f_in[3]"][-1] > 0 and th["f_out[4]"][-1] > 0    # particles were made and deleted


def test_the_fluid_neither_fills_nor_drains(steady):
    th, _ = steady
    # the inflow's rate is the profile's flux ub H over the span: ub H W / dr^3 particles a second
    W = NXY * DR
    t = th["Time"]
    rate = UB * H * W / DR ** 3
    half = t >= t[-1] / 2
    into = th["f_in[1]"][half]
    out = th["f_out[1]"][half]
    # budget: the count through a plane lags the flux by at most one particle a column (N-1) NXY
    span = t[half][-1] - t[half][0]
    assert abs((into[-1] - into[0]) - rate * span) <= (N - 1) * NXY
    # steady: what leaves equals what comes in, to the fluid's count's swing; in steady flow the fluid
    # holds its count to one lattice layer of the section, (N-1) NXY particles (both planes cross layers
    # at their own phase)
    assert abs((out[-1] - out[0]) - (into[-1] - into[0])) <= (N - 1) * NXY
    assert np.ptp(th["v_nf"][half]) <= (N - 1) * NXY


def test_the_profile_stays_poiseuille_and_the_inlet_carries_the_pressure_drop(steady):
    th, path = steady
    c = dump.columns(dump.frame(path, -1))
    L = LH * H
    mid = (c["type"] == 1) & (c["x"] > L / 4) & (c["x"] < 3 * L / 4)
    k = np.rint(c["z"][mid] / DR).astype(int)
    prof = np.array([c["vx"][mid][k == j].mean() for j in range(1, N)])
    z = np.arange(1, N) * DR
    exact = 6 * UB * z * (H - z) / H ** 2
    l2 = np.sqrt(np.mean((prof - exact) ** 2)) / (1.5 * UB)
    # budget: the periodic channel's L2 at Re = 20 is 1.2 % at H/dr = 8 and 0.54 % at 12 (docs/validation/
    # poiseuille, quick), about 1 % at 10; the open ends add the density change of the pressure drop along
    # x (u varies as 1/rho: 1 %) : 3 %
    assert l2 < 0.03, prof
    assert np.sqrt(np.mean(c["vz"][mid] ** 2)) < 0.01 * 1.5 * UB    # no cross flow (the same 1 %-scale budget)
    # the inlet's density, extrapolated from the fluid at the plane, is rho(dp) of Poiseuille's drop
    # dp = 12 rho nu ub L / H^2 over the outlet's p = 0: with B = rho0 c0^2 / 7, rho0 (1 + dp/B)^(1/7)
    nu = UB * H / RE
    dp = 12 * 1000.0 * nu * UB * L / H ** 2
    B = 1000.0 * (CFAC * 1.5 * UB) ** 2 / 7
    excess = (1 + dp / B) ** (1 / 7) - 1
    half = th["Time"] >= th["Time"][-1] / 2
    got = th["f_in[6]"][half].mean() / 1000.0 - 1
    # the start (uniform rho0) sends a pressure wave that rings at 2 L / c0 and damps slowly: the
    # second half's mean within 30 % of the excess (0 or the wrong sign: a broken extrapolation)
    assert abs(got - excess) < 0.3 * excess, (got, excess)


def test_one_and_two_ranks_bitwise_with_summation_ordered(tmp_path):
    """1.5 s: particles made at the inlet (new IDs in the columns' order) and deleted at the outlet."""
    a, pa = channel(tmp_path / "1", summation="ordered", tend=1.5)
    b, pb = channel(tmp_path / "2", np_=2, summation="ordered", tend=1.5)
    assert a["f_in[3]"][-1] > 0 and a["f_out[4]"][-1] > 0
    fa, fb = dump.frame(pa, -1), dump.frame(pb, -1)
    assert fa["data"].shape == fb["data"].shape
    assert np.array_equal(fa["data"], fb["data"])    # %.17g: every bit


def test_load_balancing_keeps_the_run_bitwise(tmp_path):
    """comm_style tiled with fix balance rcb every 50 steps on 2 ranks, the sub-domains following the particles
    made at the inlet and deleted at the outlet: the same bits as 1 rank (a particle made on no rank, or on two,
    or an ID out of order would change the count or the bits)."""
    a, pa = channel(tmp_path / "1", summation="ordered", tend=1.5)
    b, pb = channel(tmp_path / "2", np_=2, summation="ordered", tend=1.5, balance="rcb")
    log = (tmp_path / "2" / "log.lammps").read_text()
    imb = float(log.split("balance: imbalance factor ")[1].split()[0])
    assert 1.0 <= imb <= 1.1    # rcb cuts at equal counts: within fix balance's 1.0 threshold to a few particles
    assert np.array_equal(a["v_np"], b["v_np"]) and b["f_in[3]"][-1] > 0 and b["f_out[4]"][-1] > 0
    fa, fb = dump.frame(pa, -1), dump.frame(pb, -1)
    assert np.array_equal(fa["data"], fb["data"])


def test_an_atom_style_inflow_is_the_parabolic_one(tmp_path):
    """inflow atom: Poiseuille's profile as an atom-style variable of z (the speed at each buffer particle; each
    column's rear where its rear-most particle is) against inflow parabolic (a number times the fix's own
    parabola), 1.5 s. The speeds agree to round-off, so the two runs make the same particles (a column's
    refill may fall a step apart where its rear meets dr to round-off: at most one particle a column) and the
    velocity profile between L/4 and 3L/4 agrees far below 1e-3 u_max (a step's shift of a refill moves a
    particle by u dt < 0.01 dr)."""
    a, pa = channel(tmp_path / "p", tend=1.5)
    b, pb = channel(tmp_path / "a", tend=1.5, inflow="atom")
    ncols = (N - 1) * NXY
    assert b["f_in[3]"][-1] > ncols    # particles made at every column
    assert abs(a["f_in[3]"][-1] - b["f_in[3]"][-1]) <= ncols and abs(a["f_in[1]"][-1] - b["f_in[1]"][-1]) <= ncols
    prof = []
    for p in (pa, pb):
        c = dump.columns(dump.frame(p, -1))
        m = (c["type"] == 1) & (c["x"] > 0.25 * LH * H) & (c["x"] < 0.75 * LH * H)
        k = np.round(c["z"][m] / DR).astype(int)
        prof.append(np.array([c["vx"][m][k == j].mean() for j in range(1, N)]))
    assert np.abs(prof[0] - prof[1]).max() < 1e-3 * 1.5 * UB, np.abs(prof[0] - prof[1]).max()


def test_a_restart_goes_on_as_the_run(tmp_path):
    """0.8 s, a restart, 0.8 s more against 1.6 s straight: the same particles (IDs, types) and state to
    round-off: the restart's first list build orders the sums anew (1e-16 relative a step, kept far
    below 1e-9 by a laminar flow over 250 steps)"""
    whole, pw = channel(tmp_path / "w", tend=1.6)
    channel(tmp_path / "r", tend=0.8, save="half")
    part, pr = channel(tmp_path / "r", tend=0.8, resume="half", out="second")
    assert whole["v_np"][-1] == part["v_np"][-1] and whole["f_in[1]"][-1] == part["f_in[1]"][-1]
    assert whole["f_out[1]"][-1] == part["f_out[1]"][-1] and whole["f_in[3]"][-1] == part["f_in[3]"][-1]
    cw, cr = dump.columns(dump.frame(pw, -1)), dump.columns(dump.frame(pr, -1))
    assert np.array_equal(cw["id"], cr["id"]) and np.array_equal(cw["type"], cr["type"])
    for name, scale in (("x", DR), ("z", DR), ("vx", UB), ("vz", UB), ("c_rhoa", 1000.0)):
        assert np.abs(cw[name] - cr[name]).max() < 1e-9 * scale, name


@pytest.mark.parametrize("integrator", ["euler", "verlet"])
def test_runs_one_step_each_go_on_as_one_run(tmp_path, integrator):
    """The deck's run as one-step runs against the run straight, with summation ordered: the same bits.
    A run's setup finds the particles that passed the outlet's end since the last list build (due to go at
    the next) and deletes them before it checks the buffer (it stopped with 'lie outside the buffer' at
    the first such setup); and it recomputes the last step's forces from the state they were computed
    from (the step's end changes the groups only; the new buffer particles' transverse velocity and the
    far walls' density change at the next step's start: a setup's forces after the end's changes moved
    the state by 4e-6 m in 60 one-step runs)."""
    v = {"tend": 0.19, "summation": "ordered", "integrator": integrator}
    straight, pw = channel(tmp_path / "w", **v)
    text = DECK.read_text()
    assert text.count("run            ${nrun}\n") == 1
    text = text.replace("run            ${nrun}\n", "variable r loop ${nrun}\nlabel again\nrun 1\nnext r\njump SELF again\n")
    wd = tmp_path / "split"
    wd.mkdir()
    run = run_lmp(text, wd, vars_=v)
    assert Path(run.log).read_text().count("Loop time") >= 50    # one run a step
    cols, rows = lammps_log.thermo(run.log)
    split = {c: rows[:, k] for k, c in enumerate(cols)}
    assert split["f_out[1]"][-1] > 0    # particles went out through the outlet, so the check could fail
    for c in ("v_np", "f_in[1]", "f_out[1]", "f_in[3]", "f_out[4]"):
        assert straight[c][-1] == split[c][-1], c
    cw, cs = dump.columns(dump.frame(pw, -1)), dump.columns(dump.frame(wd / "open_channel.dump", -1))
    for name in ("id", "type", "x", "z", "vx", "vz", "c_rhoa"):
        assert np.array_equal(cw[name], cs[name]), name


# bad input: (a line of the deck or its scene, what it becomes, the message); each run stops at its setup
INLET = "fix            in inbuf sph3d/open inlet x lo 0 ${depth} ${dr} velocity ${uin} ${shape} fluidgroup fluid"
OUTLET = "fix            out outbuf sph3d/open outlet x hi ${L} ${depth} ${dr} pressure 0 fluidgroup fluid"
STEP = "fix            step step sph3d/${integrator}"
IN = "fix in inbuf sph3d/open inlet x lo 0 "
BAD = [
    (INLET, IN, "fix sph3d/open: too few arguments"),
    (INLET, "fix in inbuf sph3d/open middle x lo 0 ${depth} ${dr}", "the kind is inlet or outlet, got 'middle'"),
    (INLET, "fix in inbuf sph3d/open inlet w lo 0 ${depth} ${dr}", "fix sph3d/open: the axis is x, y or z, got 'w'"),
    (INLET, "fix in inbuf sph3d/open inlet x left 0 ${depth} ${dr}",
     "the side is lo or hi (where the buffer lies), got 'left'"),
    (INLET, IN + "0 ${dr}", "fix sph3d/open: depth must be > 0, got 0"),
    (INLET, IN + "${depth} 1.0", "dr (the buffer's lattice spacing) must be > 0 and <= depth, got 1"),
    (OUTLET, "fix out outbuf sph3d/open outlet y hi 0.3 ${depth} ${dr}",
     "fix sph3d/open: the y axis is periodic: an open boundary needs a non-periodic axis"),
    (OUTLET, OUTLET + " velocity 1", "fix sph3d/open: velocity is an inlet's keyword"),
    (INLET, IN + "${depth} ${dr} velocity -1", "velocity is the inward speed and must be >= 0, got -1"),
    (OUTLET, OUTLET + " parabolic z 0 1", "fix sph3d/open: parabolic is an inlet's keyword"),
    (INLET, IN + "${depth} ${dr} velocity 1 parabolic x 0 1",
     "parabolic takes a transverse axis (not x), each at most once, got 'x'"),
    (INLET, IN + "${depth} ${dr} velocity 1 parabolic z 0 1 parabolic z 0 1",
     "parabolic takes a transverse axis (not x), each at most once, got 'z'"),
    (INLET, IN + "${depth} ${dr} velocity 1 parabolic z 1 0", "fix sph3d/open: parabolic needs lo < hi, got 1 0"),
    (OUTLET, OUTLET + " bogus 1", "unknown keyword or missing value 'bogus' (velocity, parabolic, pressure, "),
    (OUTLET, OUTLET + " fluidgroup water", "fix sph3d/open: fluidgroup: no group water"),
    (OUTLET, OUTLET + " fluidgroup outbuf", "fix sph3d/open: fluidgroup outbuf is the fix's own group or all"),
    (INLET, IN + "${depth} ${dr}", "fix sph3d/open: an inlet needs velocity U (or v_name)"),
    (STEP, "", "fix sph3d/open: needs fix sph3d/euler or fix sph3d/verlet (the fluid's group)"),
    (STEP, "fix step all sph3d/euler", "the integrator fix step is on group all: give it the fluid's group"),
    (INLET, IN + "$(4*v_dr) ${dr} velocity 1",
     "fix sph3d/open: the buffer's depth 0.4 is thinner than twice the kernel's support"),
    (OUTLET, OUTLET.replace("${L}", "$(v_L+0.2)"), "(and dr beyond) is not inside the box on its axis"),
    (INLET, IN + "${depth} ${dr} velocity v_nope", "fix sph3d/open: variable nope does not exist"),
    (INLET, "variable us string 1\n" + IN + "${depth} ${dr} velocity v_us",
     "fix sph3d/open: variable us is neither equal- nor atom-style"),
    (INLET, IN + "${depth} ${dr} velocity v_ux parabolic z 0 1",
     "fix sph3d/open: parabolic with the atom-style variable ux: the variable gives the profile"),
    (INLET, "variable un atom -1+0*x\n" + IN + "${depth} ${dr} velocity v_un",
     "fix sph3d/open: atom-style variable un gives a buffer particle a negative (or NaN) inward speed"),
    (INLET, INLET.replace("inbuf", "solid"), "holds particles of a type that is not fluid (pair_coeff ... fluid)"),
    (INLET, INLET.replace("inbuf", "fluid").replace(" fluidgroup fluid", ""), "particles of group fluid are also in group step of fix step"),
    (INLET, INLET.replace("inbuf", "outbuf"), "particles of group outbuf lie outside the buffer (0 to 0.7 outward"),
    (INLET, "group none empty\n" + INLET.replace("inbuf", "none"),
     "the inlet's group none has no particles: fill the buffer"),
    ("create_atoms   1 region fluid\n", "", "no fluid of group step within the support"),
    (INLET, "variable un equal -1\n" + IN + "${depth} ${dr} velocity v_un",
     "fix sph3d/open: variable un gives the inlet's speed -1 at step"),
]


@pytest.mark.parametrize("old,new,message", BAD, ids=[b[2][:45] for b in BAD])
def test_bad_input_is_a_named_error(tmp_path, old, new, message):
    deck = DECK.read_text()
    scene = (EXAMPLES / "open_channel" / "scene.lmp").read_text()
    if old in scene:    # a line of the scene: the deck reads an edited copy
        (tmp_path / "open_channel").mkdir()
        (tmp_path / "open_channel" / "scene.lmp").write_text(scene.replace(old, new))
        deck = deck.replace("${edir}/open_channel/scene.lmp", "open_channel/scene.lmp")
    else:
        assert deck.count(old) == 1
        deck = deck.replace(old, new)
    p = run_lmp(deck, tmp_path, vars_={"tend": 0.0032}, check=False)
    out = p.stdout + p.stderr
    assert p.returncode != 0 or "ERROR" in out
    assert message in out, out[-1500:]


def test_restart_of_another_format_is_refused(tmp_path):
    channel(tmp_path, tend=0.0032, save="r")
    path = tmp_path / "r.restart"
    data = path.read_bytes()
    tag = struct.pack("<dd", 53504834.0, 1.0)
    assert data.count(tag) == 2    # the inlet's and the outlet's
    path.write_bytes(data.replace(tag, struct.pack("<dd", 53504834.0, 5.0)))
    p = run_lmp(DECK, tmp_path, vars_={"tend": 0.0032, "resume": "r"}, check=False)
    assert "fix sph3d/open: this restart file's state of fix in is not of format 1" in p.stdout + p.stderr
