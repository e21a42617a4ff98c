"""pair_style sph3d transport P_b, the transport velocity (pair_sph3d_transport.cpp):
the particles move by dt (u + du), du = dt F_b/m, F_b the force that Eq. (8)'s
pressure term gives a uniform pressure P_b. Checked in real lmp runs on a
periodic box of water at rest whose particles were moved off their lattice."""

import numpy as np

from conftest import PREAMBLE, SETUP, read_dump_last, run_lmp

from sph3d.analysis import kernel_dWdr, read_dump_exact

DR, N, RHO0, C0 = 0.01, 8, 1000.0, 10.0    # 8^3 particles, a spacing of 1 cm, c0 = 10 m/s
H = 1.2 * DR
MASS = RHO0 * DR ** 3
DT = 0.4 * H / C0
PB = 0.02 * RHO0 * C0 ** 2    # 2,000 Pa: the scale of the channel and hill runs (docs/pair_sph3d.md)


def deck(steps, transport, summation="fast", jitter=0.25, dump_every=None, stir=False):
    L = N * DR
    dump_every = dump_every or max(steps, 1)
    extra = f" transport {transport:g}" if transport else ""
    return PREAMBLE + SETUP.replace("boundary f f f", "boundary p p p") + f"""region box block 0 {L} 0 {L} 0 {L} units box
create_box 1 box
lattice sc {DR}
create_atoms 1 box
mass 1 {MASS}
set group all sph/rho {RHO0}
{"velocity all create 1.0 8765 dist gaussian loop geom" if stir else ""}
{"displace_atoms all random %g %g %g 4711 units box" % ((jitter * DR,) * 3) if jitter else ""}
pair_style sph3d {H}{extra} summation {summation}
pair_coeff 1 1 fluid {RHO0} {C0} 7 1.0e-4
neighbor {0.3 * H} bin
neigh_modify every 1 delay 0 check yes
fix 1 all sph3d/euler
timestep {DT}
dump d all custom {dump_every} out.dump id x y z vx vy vz
dump_modify d sort id format float %.17g
run {steps}
"""


def pair_offsets(x):
    """Every pair within the support in the periodic box: (i, j, r_i - r_j), minimum image."""
    L = N * DR
    d = x[:, None, :] - x[None, :, :]
    d -= L * np.round(d / L)
    r = np.sqrt((d ** 2).sum(axis=2))
    np.fill_diagonal(r, np.inf)
    return d, r


def test_first_step_moves_by_the_background_force(tmp_path):
    """Step 1 from rest, all densities rho0: u1 = dt f0/m and r1 = r0 + dt (u1 + du1) with
    du1 = dt F_b(r0)/m, F_b,a = -sum_b m^2 2 P_b/rho0^2 W'(r)/r r_ab. F_b is evaluated here with
    numpy from the initial positions; the run's r1 - r0 - dt u1 must be dt du1 to round-off
    (tolerance 1e-9 of its scale: the positions are printed to 17 digits, the sums differ in order),
    on 1 rank and on 2 (the ghosts' parts summed back to their owners)."""
    for np_ in (1, 2):
        wd = tmp_path / f"np{np_}"
        wd.mkdir()
        run_lmp(deck(1, PB, dump_every=1), wd, np_=np_)
        f0 = read_dump_exact(wd / "out.dump", 0)
        f1 = read_dump_exact(wd / "out.dump", 1)
        x0 = np.column_stack([f0["x"], f0["y"], f0["z"]])
        x1 = np.column_stack([f1["x"], f1["y"], f1["z"]])
        u1 = np.column_stack([f1["vx"], f1["vy"], f1["vz"]])
        d, r = pair_offsets(x0)
        dwr = np.where(r < 2.5 * H, kernel_dWdr(r, H) / r, 0.0)
        fb = -(MASS ** 2 * 2.0 * PB / RHO0 ** 2 * dwr)[:, :, None] * d
        fb = fb.sum(axis=1)
        expected = DT * DT * fb / MASS
        got = x1 - x0 - DT * u1
        L = N * DR
        got -= L * np.round(got / L)    # a particle through a periodic face
        scale = np.abs(expected).max()
        assert scale > 1e-6 * DR    # the jitter gives a real push (measured: 1.7e-3 dr in the first step)
        assert np.abs(got - expected).max() <= 1e-9 * scale + 1e-15, np_


def test_a_lattice_does_not_move(tmp_path):
    """On the perfect lattice F_b vanishes by symmetry (each neighbour's push has its mirror
    image), so transport must not move a particle at rest: 200 steps, 1e-9 dr (round-off of
    sums of ~100 terms of size P_b m dr/h, far below; a missing periodic image of the background
    term would leave the particles at the box's faces a one-sided push of a whole neighbour's)."""
    run_lmp(deck(200, PB, jitter=0.0), tmp_path)
    f = read_dump_last(tmp_path / "out.dump")
    x = np.column_stack([f["x"], f["y"], f["z"]])
    assert np.abs(x - np.round(x / DR) * DR).max() < 1e-9 * DR


def test_momentum_is_conserved(tmp_path):
    """The transport term is a pair term, antisymmetric in a,b: on a periodic box (no walls, no
    external force) with random velocities, the total momentum after 200 steps on 2 ranks is
    its initial value to round-off, 1e-12 of sum(m |u|) (the plain scheme's own test,
    test_conservation.py, measures ~1e-15)."""
    wd = tmp_path
    run_lmp(deck(200, PB, stir=True, dump_every=200), wd, np_=2)
    f0 = read_dump_exact(wd / "out.dump", 0)
    f1 = read_dump_exact(wd / "out.dump", 1)
    for k in ("vx", "vy", "vz"):
        scale = MASS * np.abs(f1[k]).sum()
        assert scale > 0.0
        assert abs(MASS * (f1[k].sum() - f0[k].sum())) <= 1e-12 * scale, k


def test_ordered_summation_is_bit_exact_with_transport(tmp_path):
    """summation ordered with transport: 1 and 2 ranks give the same particles bit for bit
    after 100 steps (du migrates with its particle and reaches the ghosts)."""
    out = {}
    for np_ in (1, 2):
        wd = tmp_path / f"np{np_}"
        wd.mkdir()
        run_lmp(deck(100, PB, summation="ordered"), wd, np_=np_)
        out[np_] = read_dump_last(wd / "out.dump")
    for k in ("x", "y", "z", "vx", "vy", "vz"):
        assert np.array_equal(out[1][k], out[2][k]), k
    assert np.abs(out[1]["vx"]).max() > 0.0    # the particles moved


def test_restart_keeps_the_shift(tmp_path):
    """du is in restart files (the fix property/atom the pair defines): 50 steps, write_restart,
    read_restart, 50 more steps give the particles of 100 steps in one run to round-off (1e-13 of the
    largest velocity measured, tolerance 1e-10). Not bit for bit: particles that crossed a periodic face
    are put back in the box at the restart's setup, earlier than in the one run, and their ghost images
    differ in the last bit; the plain scheme stirred alike differs as much (docs/pair_sph3d.md).
    Restarting without du would move every particle by dt du less in its first step, which is
    dt^2 F_b/m, far above round-off (test_first_step_moves_by_the_background_force)."""
    L = N * DR
    (tmp_path / "one").mkdir()
    run_lmp(deck(100, PB, summation="ordered", stir=True), tmp_path / "one")
    wd = tmp_path / "two"
    wd.mkdir()
    run_lmp(deck(50, PB, summation="ordered", stir=True) + "write_restart r.bin\n", wd)
    run_lmp(PREAMBLE + f"""read_restart r.bin
comm_modify vel yes
neighbor {0.3 * H} bin
neigh_modify every 1 delay 0 check yes
fix 1 all sph3d/euler
dump d all custom 50 out2.dump id x y z vx vy vz
dump_modify d sort id format float %.17g
run 50
""", wd)
    a = read_dump_last(tmp_path / "one" / "out.dump")
    b = read_dump_last(wd / "out2.dump")
    vmax = max(np.abs(a[k]).max() for k in ("vx", "vy", "vz"))
    assert vmax > 0.0
    for k in ("x", "y", "z"):
        d = a[k] - b[k]
        d -= L * np.round(d / L)    # the restart's periodic remap
        assert np.abs(d).max() <= 1e-10 * DR, k
    for k in ("vx", "vy", "vz"):
        assert np.abs(a[k] - b[k]).max() <= 1e-10 * vmax, k


def test_transport_errors(tmp_path):
    """Bad input: a negative P_b, and a deck's own per-atom sph3d_du that is not 3 doubles."""
    bad = deck(0, 0.0).replace(f"pair_style sph3d {H}", f"pair_style sph3d {H} transport -1")
    res = run_lmp(bad, tmp_path, check=False)
    assert res.returncode != 0
    assert "pair_style sph3d: transport P_b (the background pressure of the transport velocity) must be >= 0, got -1" \
        in res.output
    wd = tmp_path / "custom"
    wd.mkdir()
    bad = deck(0, PB).replace("pair_style sph3d", "fix mine all property/atom d_sph3d_du\npair_style sph3d", 1)
    res = run_lmp(bad, wd, check=False)
    assert res.returncode != 0
    assert "pair_style sph3d: transport: the per-atom array sph3d_du exists but is not 3 doubles" in res.output
