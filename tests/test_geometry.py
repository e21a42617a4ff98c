"""sph3d.geometry: wall + three fictitious layers along curved walls, fluid
clear of them, LAMMPS data files (the periodic hill's walls; later scenes).

- A flat wall built through the curve path gives exactly the particles of the
  block decks' convention (examples/common: layers at (k + 1/2) dr behind the
  face, fluid at (i + 1/2) dr), compared with LAMMPS's own lattice in a deck.
- wall_depth 0 (the wall layers on the surface, the hill's layout since
  2026-12-16): flat walls give exactly the channel deck's particles
  (examples/poiseuille: walls at z = 0 and H, fictitious at k dr behind, fluid
  at dr ... H - dr), read from a real run's first frame; the hill's wall
  layers on the floor and the roof and its fluid at least a spacing from both.
- A cylinder: every fictitious particle inside the solid at its layer's depth
  (to 0.05 dr, the polyline's budget), every fluid particle at least 0.5 dr
  from the surface, neighbours along each layer at most 1.1 dr apart.
- The hill: along each layer no gap wider than 1.1 dr behind its concave foot
  or convex crest; and a particle-tracking run (dr = H/8, gravity tilted along
  the floor, 0.4 s, real lmp) in which no fluid particle ever gets behind the
  wall layer (signed distance < -dr/2, or < 0 with the layers on the surface)
  nor is lost.
- Bad input: a self-intersecting profile, dr <= 0, a span or period that is
  not a multiple of dr, a wall depth outside [0, 1] spacing.
"""

import numpy as np
import pytest

from conftest import EXAMPLES, PREAMBLE, read_dump_last, run_lmp
from sph3d import geometry as g


def test_flat_walls_give_the_block_decks_particles(tmp_path):
    L, W, H, dr = 0.24, 0.06, 0.1, 0.02
    floor = g.Profile.flat(0.0, 0.0, L, solid="below", periodic=True)
    roof = g.Profile.flat(H, 0.0, L, solid="above", periodic=True)
    sc = g.channel_scene([floor, roof], L, W, dr)
    deck = PREAMBLE + f"""
units si
atom_style sph3d
boundary p p f
variable edir index {EXAMPLES}
variable lsx equal {dr}
variable lsy equal {dr}
variable lsz equal {dr}
variable lx0 equal 0
variable ly0 equal 0
variable lz0 equal 0
include ${{edir}}/common/lattice.lmp
region box block 0 {L} 0 {W} {-4 * dr} {H + 4 * dr} units box
create_box 3 box
region fl block INF INF INF INF 0 {H} units box
region w1 block INF INF INF INF {-dr} 0 units box
region w2 block INF INF INF INF {H} {H + dr} units box
region f1 block INF INF INF INF {-4 * dr} {-dr} units box
region f2 block INF INF INF INF {H + dr} {H + 4 * dr} units box
create_atoms 1 region fl
create_atoms 2 region w1
create_atoms 2 region w2
create_atoms 3 region f1
create_atoms 3 region f2
write_dump all custom blocks.dump id type x y z modify format float %.15g
"""
    run_lmp(deck, tmp_path)
    d = read_dump_last(tmp_path / "blocks.dump")
    key = lambda t, x, y, z: sorted(zip(t.astype(int), np.round(x / dr, 6), np.round(y / dr, 6),  # noqa: E731
                                        np.round(z / dr, 6)))
    ours = key(sc["type"], sc["x"][:, 0], sc["x"][:, 1], sc["x"][:, 2])
    lmps = key(d["type"], d["x"], d["y"], d["z"])
    assert len(ours) == len(lmps) == (12 * 3 * 5) + 2 * 4 * (12 * 3)
    assert ours == lmps


def test_walls_on_the_surface_give_the_channel_decks_particles(tmp_path):
    N, nxy, H = 6, 4, 2.0
    dr = H / N
    run_lmp(EXAMPLES / "poiseuille" / "in.poiseuille", tmp_path,
            vars_={"N": N, "nxy": nxy, "tend": 1e-3, "dumpdt": 1e-3, "edir": EXAMPLES})
    from sph3d.analysis import read_dump_exact
    d = read_dump_exact(tmp_path / "poiseuille.dump", frame=0)
    floor = g.Profile.flat(0.0, 0.0, nxy * dr, solid="below", periodic=True)
    roof = g.Profile.flat(H, 0.0, nxy * dr, solid="above", periodic=True)
    sc = g.channel_scene([floor, roof], nxy * dr, nxy * dr, dr, zcells=(-0.5 * dr, H + 0.5 * dr, N + 1),
                         wall_depth=0.0)
    key = lambda t, x, y, z: sorted(zip(t.astype(int), np.round(x / dr, 6), np.round(y / dr, 6),  # noqa: E731
                                        np.round(z / dr, 6)))
    ours = key(sc["type"], sc["x"][:, 0], sc["x"][:, 1], sc["x"][:, 2])
    deck = key(d["type"], d["x"], d["y"], d["z"])
    assert len(ours) == len(deck) == nxy * nxy * (N - 1 + 2 * 4)
    assert ours == deck


def test_hill_walls_on_the_surface():
    dr = 0.0035
    sc = g.hill_scene(dr, 2 * dr, wall_depth=0.0)
    x, t, lay = sc["x"], sc["type"], sc["layer"]
    floor = g.Profile.from_function(g.hill_floor, 0.0, g.HILL_L, periodic=True)
    dist = np.minimum(floor.distance(x[:, 0], x[:, 2]), g.HILL_TOP - x[:, 2])
    # each layer k at depth k dr behind its wall (0.05 dr: the polyline's budget), the wall layer on it
    for k in range(4):
        m = lay == k
        assert np.all(np.abs(dist[m] + k * dr) < 0.05 * dr), k
    # the fluid at least half a spacing from both walls (the cells' height dz is within 2 % of dr), the
    # flat part's first layers exactly one dz from the floor and from the roof
    dz = sc["cell"][2]
    assert abs(dz / dr - 1) < 0.02
    assert dist[t == g.FLUID].min() >= 0.5 * min(dr, dz) - 1e-9 * dr
    assert dist[t == g.FLUID].min() < 0.9 * dr     # some nearer than a spacing: the slopes' (next test)
    flat = (t == g.FLUID) & (np.abs(x[:, 0] - 4.5 * g.HILL_H) < dr)
    assert abs(x[flat, 2].min() - dz) < 1e-9 and abs(g.HILL_TOP - x[flat, 2].max() - dz) < 1e-9


@pytest.mark.parametrize("dr", [0.002, 0.001])
def test_hill_first_layer_as_full_on_the_slopes_as_on_the_flat(dr):
    """The fluid within 1.5 dr of the floor, counted per dr^2 of wall: on the
    lee (x/H 0.3-1) and the windward face (7.3-8.7), where the floor slopes
    across the lattice, as many as on the flat floor (x/H 3-6: one a dr^2,
    its first layer), within 10 %: what counting a lattice's points in a band
    over the slopes' 12-50 spacings of arc allows (a point more or less at
    each end of a row is 4-8 %). The clearance of 1 (the hill's scene until
    2026-12-21) gives about 0.5 there (the slopes' distances spread evenly
    from 1 dr, so the band [1, 1.5) dr holds half): it fails this."""
    floor = g.Profile.from_function(g.hill_floor, 0.0, g.HILL_L, periodic=True)
    H = g.HILL_H

    def per_area(sc, lo, hi):
        x = sc["x"][sc["type"] == g.FLUID]
        m = (x[:, 0] > lo * H) & (x[:, 0] < hi * H) & (x[:, 2] < g.hill_floor(x[:, 0]) + 2 * dr)
        d = floor.distance(x[m, 0], x[m, 2])
        xs = np.linspace(lo, hi, 4001) * H
        arc = np.trapz(np.sqrt(1 + np.gradient(g.hill_floor(xs), xs) ** 2), xs)
        return (d < 1.5 * dr).sum() / (arc / dr)    # one row in y

    new, old = g.hill_scene(dr, dr, 0.0), g.hill_scene(dr, dr, 0.0, clearance=1.0)
    flat = per_area(new, 3.0, 6.0)
    assert abs(flat - 1.0) < 0.02 and abs(per_area(old, 3.0, 6.0) - flat) < 1e-12
    for lo, hi in ((0.3, 1.0), (7.3, 8.7)):
        assert abs(per_area(new, lo, hi) / flat - 1) < 0.10, (lo, hi, per_area(new, lo, hi))
        assert per_area(old, lo, hi) / flat < 0.6, (lo, hi)


def layer_gaps(q, closed):
    qq = np.vstack([q, q[:1]]) if closed else q
    return np.hypot(*np.diff(qq, axis=0).T)


def test_cylinder_layers_inside_and_fluid_clear():
    dr, R = 0.004, 0.03
    cyl = g.Profile.circle(0.1, 0.1, R, solid="inside")
    for k in range(4):
        q = cyl.layer((k + 0.5) * dr, dr)
        d = cyl.distance(q[:, 0], q[:, 1])
        assert np.all(np.abs(d + (k + 0.5) * dr) < 0.05 * dr), k
        assert np.all(np.hypot(q[:, 0] - 0.1, q[:, 1] - 0.1) < R)
        assert layer_gaps(q, True).max() < 1.1 * dr
    # fluid on the lattice around it, clear of the surface by half a spacing
    xs = (np.arange(50) + 0.5) * dr
    X, Z = [a.ravel() for a in np.meshgrid(xs, xs, indexing="ij")]
    keep = cyl.distance(X, Z) >= 0.5 * dr
    r = np.hypot(X[keep] - 0.1, Z[keep] - 0.1)
    assert r.min() >= R + 0.5 * dr - 1e-3 * dr
    assert (~keep).sum() > 0.9 * np.pi * R ** 2 / dr ** 2    # the cylinder's cells are left out


@pytest.mark.parametrize("dr", [0.0035, 0.002])
def test_hill_layers_have_no_gaps(dr):
    floor = g.Profile.from_function(g.hill_floor, 0.0, g.HILL_L, periodic=True)
    for k in range(4):
        q = floor.layer((k + 0.5) * dr, dr)
        d = floor.distance(q[:, 0], q[:, 1])
        assert np.all(np.abs(d + (k + 0.5) * dr) < 0.05 * dr), k
        gaps = np.hypot(np.diff(q[:, 0]), np.diff(q[:, 1]))
        assert gaps.max() < 1.1 * dr, (k, gaps.max() / dr)
        # across the period: the first point follows the last one
        assert np.hypot(q[0, 0] + g.HILL_L - q[-1, 0], q[0, 1] - q[-1, 1]) < 1.1 * dr


def test_hill_counts_at_the_paper_resolution():
    """At dr = 1 mm and a 16 mm span the fluid's cells (their height fitted to
    the 84.98 mm between the flat floor and the roof) fill the volume between
    the floor and the roof to 1 % (cells at half a spacing from the curved
    hill: the error is of order dr over the 85 mm height). The paper's Table 3
    (315,008 fluid, 8,096 wall, 12,384 fictitious) is printed beside ours: its
    wall and fictitious counts follow its own layering, docs/validation."""
    floor = g.Profile.from_function(g.hill_floor, 0.0, g.HILL_L, periodic=True)
    roof = g.Profile.flat(g.HILL_TOP, 0.0, g.HILL_L, solid="above", periodic=True)
    dr, span = 0.001, 0.016
    sc = g.channel_scene([floor, roof], g.HILL_L, span, dr, zcells=(0.0, g.HILL_TOP))
    c = g.counts(sc)
    cell = np.prod(sc["cell"])
    x = np.linspace(0.0, g.HILL_L, 200001)
    area = np.trapz(g.HILL_TOP - g.hill_floor(x), x)
    print("dr = 1 mm, span 16 mm:", c, "paper: fluid 315008 wall 8096 fictitious 12384")
    assert abs(c["fluid"] * cell / (area * span) - 1) < 0.01, (c, area * span / cell)
    assert abs(c["fluid"] / 315008 - 1) < 0.01, c     # the paper's fluid count, the same volume


@pytest.mark.parametrize("wall_depth", [0.5, 0.0])
def test_hill_particles_stay_out_of_the_walls(tmp_path, wall_depth):
    dr = g.HILL_H / 8
    floor = g.Profile.from_function(g.hill_floor, 0.0, g.HILL_L, periodic=True)
    roof = g.Profile.flat(g.HILL_TOP, 0.0, g.HILL_L, solid="above", periodic=True)
    sc = g.channel_scene([floor, roof], g.HILL_L, 4 * dr, dr, wall_depth=wall_depth)
    g.write_data(tmp_path / "hill.data", sc, rho0=1000.0)
    c0 = 10 * np.sqrt(2 * 9.81 * g.HILL_TOP)
    h = 1.2 * dr
    deck = PREAMBLE + f"""
units si
atom_style sph3d
boundary p p f
comm_modify vel yes
atom_modify map array
read_data hill.data
group fluid type 1
pair_style sph3d {h} ddiff 0.1 ddiff_form fourtakas
pair_coeff 1 1 fluid 1000 {c0} 7 1e-6
pair_coeff 2 2 wall 1000 {c0} 7
pair_coeff 3 3 fictitious 1000 {c0} 7
neighbor {0.3 * h} bin
neigh_modify every 1 delay 0 check yes
fix grav fluid gravity 9.81 vector 1 0 -1
fix step all sph3d/euler
timestep {0.4 * h / c0}
dump d fluid custom 200 track.dump id x y z
dump_modify d format float %.10g
thermo 500
run {int(0.4 / (0.4 * h / c0))}
"""
    run_lmp(deck, tmp_path)
    lines = (tmp_path / "track.dump").read_text().splitlines()
    heads = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    nfluid = int((sc["type"] == 1).sum())
    worst = np.inf
    moved = 0.0
    first = None
    for i0 in heads:
        n = int(lines[i0 - 5])
        assert n == nfluid
        a = np.array([l.split() for l in lines[i0 + 1:i0 + 1 + n]], dtype=float)
        a = a[np.argsort(a[:, 0])]
        x = np.mod(a[:, 1], g.HILL_L)
        dist = np.minimum(floor.distance(x, a[:, 3]), roof.distance(x, a[:, 3]))
        worst = min(worst, dist.min())
        first = a[:, 1:4] if first is None else first
        moved = max(moved, np.abs(a[:, 1] - first[:, 0]).max())
    assert moved > 5 * dr          # the water did run along the floor, over the crest
    assert worst > -wall_depth * dr, worst / dr     # never behind the wall layer


@pytest.mark.parametrize("make,message", [
    (lambda: g.Profile([[0, 0], [1, 1], [1, 0], [0, 1]]), "the profile crosses itself"),
    (lambda: g.channel_scene([g.Profile.flat(0, 0, 0.2, periodic=True)], 0.2, 0.05, 0.0), "must be a positive number"),
    (lambda: g.channel_scene([g.Profile.flat(0, 0, 0.2, periodic=True)], 0.2, 0.05, -0.01),
     "must be a positive number"),
    (lambda: g.channel_scene([g.Profile.flat(0, 0, 0.2, periodic=True)], 0.2, 0.05, 0.02),
     "the span 0.05 is not a multiple of dr = 0.02"),
    (lambda: g.channel_scene([g.Profile.flat(0, 0, 0.21, periodic=True)], 0.21, 0.04, 0.02),
     "the period 0.21 is not a multiple of dr = 0.02"),
    (lambda: g.Profile([[0, 0]]), "at least 2 points"),
    (lambda: g.Profile([[0, 0], [1, np.nan]]), "finite"),
    (lambda: g.Profile.circle(0, 0, 1, solid="below"), "must be 'inside' or 'outside'"),
    (lambda: g.channel_scene([g.Profile.flat(0, 0, 0.2, periodic=True)], 0.2, 0.04, 0.02, wall_depth=-0.5),
     "wall_depth must be a number of spacings in"),
    (lambda: g.hill_scene(0.0035, 0.007, wall_depth=0.25), "the hill's wall_depth must be 0 or 0.5"),
    (lambda: g.hill_scene(0.0035, 0.007, clearance=0.0), r"the hill's clearance must be a number of spacings in \(0, 1\]"),
    (lambda: g.hill_scene(0.0035, 0.007, clearance=float("nan")), "the hill's clearance must be"),
])
def test_bad_input(make, message):
    with pytest.raises(g.GeometryError, match=message):
        make()
