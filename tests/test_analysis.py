"""The Python layer: reference solutions, and dump analysis through MDAnalysis on
synthetic dumps whose answers are known exactly."""

import numpy as np
import pytest

from sph3d import analysis, reference
from sph3d.cases.poiseuille import observed_order

H, NU, F = 2.0, 0.01, 3.0e-4


def write_dump(path, frames, box=((-0.35, 0.8), (0.0, 0.8), (-0.35, 2.35))):
    """frames: list of (step, rows of id type x y z vx vy vz)."""
    with open(path, "w") as fh:
        for step, rows in frames:
            fh.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, len(rows)))
            fh.write("ITEM: BOX BOUNDS pp pp ff\n")
            for lo, hi in box:
                fh.write("%r %r\n" % (lo, hi))
            fh.write("ITEM: ATOMS id type x y z vx vy vz\n")
            for r in rows:
                fh.write("%d %d %r %r %r %r %r %r\n" % tuple(r))


def channel_rows(ufun, dr=0.1, seed=0):
    """wall layers (type 2) at z = 0, H; fluid (type 1) on layers in between with
    two particles per layer whose vx average to ufun(z)."""
    rng = np.random.default_rng(seed)
    rows, k = [], 1
    for z in (0.0, H):
        for x in (0.05, 0.15):
            rows.append((k, 2, x, 0.05, z, 0.0, 0.0, 0.0)); k += 1
    for z in np.arange(1, round(H / dr)) * dr:
        d = rng.uniform(-0.01, 0.01)
        u = ufun(z)
        rows.append((k, 1, 0.05, 0.05, z + 0.2 * dr * rng.uniform(-1, 1), u + d, 0.0, 0.0)); k += 1
        rows.append((k, 1, 0.15, 0.05, z, u - d, 0.0, 0.0)); k += 1
    return rows


def test_reference_steady():
    z = np.linspace(0, H, 2001)
    u = reference.poiseuille_steady(z, H, F, NU)
    assert u.max() == pytest.approx(F * H * H / (8 * NU), rel=1e-6)
    ub = np.trapz(u, z) / H
    assert ub == pytest.approx(F * H * H / (12 * NU), rel=1e-6)
    assert reference.poiseuille_force(ub, H, NU) == pytest.approx(F, rel=1e-6)


def test_reference_startup_solves_the_equation():
    # u_t = nu u_zz + F, u = 0 at the walls and at t = 0, -> steady profile
    z = np.linspace(0, H, 401)
    dz = z[1] - z[0]
    tv = reference.viscous_time(H, NU)
    for t in (0.1 * tv, 0.5 * tv, tv):
        dt = 1e-4 * tv
        u_t = (reference.poiseuille_startup(z, t + dt, H, F, NU) -
               reference.poiseuille_startup(z, t - dt, H, F, NU)) / (2 * dt)
        u = reference.poiseuille_startup(z, t, H, F, NU)
        u_zz = (u[2:] - 2 * u[1:-1] + u[:-2]) / dz ** 2
        resid = u_t[1:-1] - NU * u_zz - F
        assert np.max(np.abs(resid)) < 1e-3 * F  # second-order differences, dz = H/400
        assert abs(u[0]) < 1e-12 and abs(u[-1]) < 1e-12
    assert np.max(np.abs(reference.poiseuille_startup(z, 1e-9 * tv, H, F, NU))) < 1e-3 * F * tv
    late = reference.poiseuille_startup(z, 20 * tv, H, F, NU)
    assert np.allclose(late, reference.poiseuille_steady(z, H, F, NU), rtol=0, atol=1e-9)


def test_velocity_profile_from_dump(tmp_path):
    ufun = lambda z: 0.3 * z * (H - z)  # noqa: E731
    p = tmp_path / "synthetic.dump"
    write_dump(p, [(0, channel_rows(lambda z: 0.0)), (100, channel_rows(ufun))])
    u = analysis.universe(p)
    assert len(u.trajectory) == 2 and u.atoms.n_atoms == 4 + 2 * 19
    z, v, n = analysis.velocity_profile(u, 0.1, frame=-1)
    assert np.all(n == 2) and len(z) == 19
    assert np.allclose(z, np.arange(1, 20) * 0.1, atol=1e-6)      # heights above the lower wall
    # the +/- d noise averages out; MDAnalysis keeps coordinates and velocities
    # in float32 (relative precision 6e-8), hence 1e-6 on values of order 0.3
    assert np.allclose(v, ufun(z), rtol=0, atol=1e-6)
    z0, v0, _ = analysis.velocity_profile(u, 0.1, frame=0)
    assert np.allclose(v0, 0.0, atol=0.011)
    zz, vel = analysis.particle_heights(u)
    l2, linf = analysis.error_norms(vel[:, 0], ufun(np.round(zz / 0.1) * 0.1), 0.3)
    assert 0 < l2 <= linf <= 0.011 / 0.3 + 1e-6


def test_probe_series_from_dump(tmp_path):
    rows0 = channel_rows(lambda z: 0.0)
    frames = []
    for k in range(4):
        rows = [list(r) for r in rows0]
        for r in rows:
            if r[1] == 1:
                r[5] = 0.1 * k * r[0]    # vx grows with the frame, known per particle
                r[2] = r[2] + 0.01 * k
        frames.append((10 * k, rows))
    p = tmp_path / "probes.dump"
    write_dump(p, frames)
    steps, pos, vel = analysis.probe_series(analysis.universe(p), [7, 5])
    assert pos.shape == (4, 2, 3)
    assert np.allclose(vel[:, 0], 0.1 * np.arange(4) * 5, atol=1e-6)
    assert np.allclose(vel[:, 1], 0.1 * np.arange(4) * 7, atol=1e-6)
    # MDAnalysis moves the box origin to 0: x of the probes relative to each other is kept
    assert np.allclose(np.diff(pos[:, 0, 0]), 0.01, atol=1e-6)


def test_exact_reader_keeps_every_bit(tmp_path):
    rows = channel_rows(lambda z: 0.1 + z / 3.0)
    p = tmp_path / "exact.dump"
    write_dump(p, [(0, rows)])
    d = analysis.read_dump_exact(p)
    vx = np.array([r[5] for r in sorted(rows)])
    assert np.array_equal(d["vx"], vx)                   # float64, as written with repr
    u = analysis.universe(p)
    assert not np.array_equal(u.atoms.velocities[:, 0].astype(float), vx)   # float32 in MDAnalysis


def test_observed_order():
    N = np.array([12, 24, 48])
    assert observed_order(N, 3.0 / N ** 2) == pytest.approx(2.0, abs=1e-12)
    assert observed_order(N, 0.5 / N) == pytest.approx(1.0, abs=1e-12)


def test_read_ave_time(tmp_path):
    p = tmp_path / "a.txt"
    p.write_text("# Time-averaged data for fix x\n# TimeStep c_a c_b\n0 1 2\n10 3 4.5\n")
    names, a = analysis.read_ave_time(p)
    assert names == ["TimeStep", "c_a", "c_b"] and a.tolist() == [[0, 1, 2], [10, 3, 4.5]]
