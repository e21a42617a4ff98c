"""Scenes from files (sph3d.scene, `python3 -m sph3d scene`).

- The MARIN dam break written as a scene file (examples/scene/marin.toml)
  gives the deck's particles (examples/dambreak/in.dambreak, built by LAMMPS
  from its block regions) at 8 and 4 cm: the same positions (to the 1e-9 m of
  the data file's 12 digits), the same types, and the same densities (the
  hydrostatic start; to 1e-9 relative: the same formula on the same numbers).
- A closed STL surface: the signed distance to a unit cube written as 12
  triangles equals the analytic box distance at random points (1e-12, the
  same geometry); the STL pillar of examples/scene keeps every wall and
  fictitious particle inside it at depths (0, dr] and (dr, 4 dr], every fluid
  particle at least dr/2 outside, and has the particle counts of the analytic
  cylinder of the same radius within the faceting (the 24-gon's area is 1.1 %
  short of the circle's: counts within 3 %).
- Bad scenes give one clear message each (exit status 2): a missing file, an
  unknown key, an open surface, a self-intersecting one; a solid thinner than
  the kernel's support is built with a warning that says so.
"""

import subprocess
import sys

import numpy as np
import pytest

from conftest import EXAMPLES, env, run_lmp
from sph3d import scene as S    # importable: conftest puts python/ on the path


def deck_particles(tmp_path, dr):
    text = (EXAMPLES / "dambreak" / "in.dambreak").read_text().replace(
        "run            100000000", "dump dd all custom 1 deck.dump id type x y z c_rho\n"
        "dump_modify dd format float %.15g\nrun 0 post no")
    run_lmp(text, tmp_path, vars_={"edir": EXAMPLES, "dr": dr})
    a = np.loadtxt(tmp_path / "deck.dump", skiprows=9)
    return a[:, 1].astype(int), a[:, 2:5], a[:, 5]


def data_particles(path):
    lines = path.read_text().splitlines()
    i = lines.index("Atoms # sph3d")
    b = np.array([l.split() for l in lines[i + 2:]], float)
    return b[:, 1].astype(int), b[:, 3:6], b[:, 2]


@pytest.mark.parametrize("dr", [0.08, 0.04])
def test_marin_scene_file_gives_the_deck(tmp_path, dr):
    from scipy.spatial import cKDTree
    t0, x0, r0 = deck_particles(tmp_path, dr)
    toml = (EXAMPLES / "scene" / "marin.toml").read_text().replace("dr = 0.04", "dr = %g" % dr)
    (tmp_path / "marin.toml").write_text(toml)
    p = subprocess.run([sys.executable, "-m", "sph3d", "scene", str(tmp_path / "marin.toml"), "-o",
                        str(tmp_path / "marin.data")], env=env(), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    t1, x1, r1 = data_particles(tmp_path / "marin.data")
    assert len(t1) == len(t0)
    d, j = cKDTree(x1).query(x0)
    assert d.max() < 1e-9
    assert len(set(j)) == len(j)
    assert np.array_equal(t0, t1[j])
    assert np.allclose(r0, r1[j], rtol=1e-9, atol=0)
    assert (r0 > 1000.0 * (1 + 1e-6)).sum() > 0.5 * (t0 == 1).sum()    # the start is hydrostatic
    assert (tmp_path / "in.scene").is_file()


def cube(lo=0.0, hi=1.0):
    p = np.array([[x, y, z] for x in (lo, hi) for y in (lo, hi) for z in (lo, hi)])
    # faces as quads of vertex indices (x = lo, x = hi, y = lo, y = hi, z = lo, z = hi), outward normals
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tri = []
    for a, b, c, d in quads:
        tri += [(a, b, c), (a, c, d)]
    return p, np.array(tri)


def test_signed_distance_of_a_cube():
    p, t = cube()
    srf = S.Surface(p, t, "cube")
    rng = np.random.default_rng(1)
    x = rng.uniform(-0.5, 1.5, size=(2000, 3))
    ref = S._solid_distance({"shape": "box", "lo": np.zeros(3), "hi": np.ones(3)}, x)
    assert np.allclose(srf.signed_distance(x), ref, rtol=0, atol=1e-12)
    assert abs(srf.volume - 1.0) < 1e-12


def test_stl_pillar_layers_and_clearance(tmp_path):
    spec = S.load_scene(EXAMPLES / "scene" / "pillar.toml")
    sc = S.build_scene(spec)
    srf = spec["solid"][0]["surface"]
    dr = sc["dr"]
    x, t = sc["x"], sc["type"]
    near = np.all((x >= srf.lo - 5 * dr) & (x <= srf.hi + 5 * dr), axis=1)
    d = srf.signed_distance(x[near])
    tn = t[near]
    inside = d < 0
    # the pillar's own boundary particles: inside, in their bands (the tank's floor layers lie below z = 0)
    own = inside & (x[near][:, 2] > 0)
    assert np.all(-d[own & (tn == S.WALL)] <= dr * (1 + 1e-9))
    assert np.all((-d[own & (tn == S.FICTITIOUS)] > dr) & (-d[own & (tn == S.FICTITIOUS)] <= 4 * dr * (1 + 1e-9)))
    assert not np.any(own & (tn == S.FLUID))
    assert np.all(d[tn == S.FLUID] >= 0.5 * dr * (1 - 1e-9))
    # against the analytic cylinder of the same radius
    cyl = dict(spec, solid=[{"shape": "cylinder", "center": np.array([0.3, 0.25]), "radius": 0.06,
                             "z": np.array([0.0, 0.25]), "where": "solid 1"}])
    sc2 = S.build_scene(cyl)
    for k in (S.FLUID, S.WALL, S.FICTITIOUS):
        a, b = (sc["type"] == k).sum(), (sc2["type"] == k).sum()
        assert abs(a - b) <= 0.03 * b, (k, a, b)


def scene_error(tmp_path, toml, files=None):
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text)
    (tmp_path / "s.toml").write_text(toml)
    p = subprocess.run([sys.executable, "-m", "sph3d", "scene", str(tmp_path / "s.toml"), "-o",
                        str(tmp_path / "s.data")], env=env(), capture_output=True, text=True)
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    assert "Traceback" not in p.stderr
    return p.stderr


def stl_text(p, t):
    out = ["solid s"]
    for a, b, c in t:
        out += ["facet normal 0 0 0", " outer loop"] + [" vertex %r %r %r" % tuple(p[k]) for k in (a, b, c)] + \
            [" endloop", "endfacet"]
    return "\n".join(out + ["endsolid s", ""])


BASE = """[scene]
dr = 0.05
[[fluid]]
shape = "box"
lo = [0.0, 0.0, 0.0]
hi = [0.5, 0.5, 0.5]
"""


def test_scene_errors(tmp_path):
    p = subprocess.run([sys.executable, "-m", "sph3d", "scene", str(tmp_path / "none.toml"), "-o", "x.data"],
                       env=env(), capture_output=True, text=True)
    assert p.returncode == 2 and "sph3d scene: no scene file" in p.stderr
    assert "unknown key(s) colour in [scene]" in scene_error(tmp_path, BASE.replace("dr = 0.05", "dr = 0.05\ncolour = 1"))
    assert "shape must be one of box, stl" in scene_error(tmp_path, BASE.replace('shape = "box"', 'shape = "ball"'))
    solid = '[[solid]]\nshape = "stl"\nfile = "s.stl"\n'
    p, t = cube(1.0, 1.5)
    # one triangle removed: its three edges now belong to one triangle each
    assert "not a closed surface: 3 edges belong to one triangle only" in \
        scene_error(tmp_path, BASE + solid, {"s.stl": stl_text(p, t[:-1])})
    # two cubes sharing no vertex, the second pushed into the first: each closed, together self-intersecting
    p2, t2 = cube(1.2, 1.7)
    pp, tt = np.vstack([p, p2 + [0.0, 0.05, 0.1]]), np.vstack([t, t2 + len(p)])
    assert "intersects itself" in scene_error(tmp_path, BASE + solid, {"s.stl": stl_text(pp, tt)})
    # a plate 0.1 m thick against 2.5 h = 0.15 m: built, with a warning
    p3, t3 = cube(0.0, 1.0)
    p3[:, 2] = np.where(p3[:, 2] > 0.5, 0.9, 0.8)
    p3[:, 0] += 1.0
    (tmp_path / "s.stl").write_text(stl_text(p3, t3))
    (tmp_path / "s.toml").write_text(BASE + solid)
    w = subprocess.run([sys.executable, "-m", "sph3d", "scene", str(tmp_path / "s.toml"), "-o",
                        str(tmp_path / "s.data")], env=env(), capture_output=True, text=True)
    assert w.returncode == 0, w.stderr
    # (from the lattice: at most 2 x 0.025 + sqrt(3) 0.05 = 0.1366 m)
    assert "sph3d scene: warning: solid 1 is at most 0.1366 m thick, thinner than the kernel's support 2.5 h = 0.15 m" \
        in w.stderr, w.stderr
    assert "no STL file" in scene_error(tmp_path, BASE + solid.replace("s.stl", "missing.stl"))


def test_marin_scene_file_runs_as_the_deck(tmp_path):
    """The dam break run from the scene file's data (-var data) reads the deck's water heights: 8 cm, 1.2 s
    (past the impact on the box), every H1-H4 sample of both runs within 0.1 dr. The two start from the
    same particles and densities to the data file's 12 digits, so they differ by round-off, which the
    flow amplifies; 0.1 dr is a tenth of the probe's own resolution (the spacing)."""
    dr = 0.08
    toml = (EXAMPLES / "scene" / "marin.toml").read_text().replace("dr = 0.04", "dr = %g" % dr)
    (tmp_path / "marin.toml").write_text(toml)
    p = subprocess.run([sys.executable, "-m", "sph3d", "scene", str(tmp_path / "marin.toml"), "-o",
                        str(tmp_path / "marin.data")], env=env(), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    runs = {}
    for name, extra in (("deck", {}), ("file", {"data": str(tmp_path / "marin.data")})):
        (tmp_path / name).mkdir()
        run_lmp(EXAMPLES / "dambreak" / "in.dambreak", tmp_path / name,
                vars_=dict({"edir": EXAMPLES, "dr": dr, "tend": 1.2}, **extra))
        runs[name] = np.loadtxt(tmp_path / name / "dambreak.heights")
    a, b = runs["deck"], runs["file"]
    assert a.shape == b.shape and a[-1, 0] >= 1.2 - 1e-9
    assert np.array_equal(a[:, 0], b[:, 0])
    assert np.abs(a[:, 1:] - b[:, 1:]).max() < 0.1 * dr, np.abs(a[:, 1:] - b[:, 1:]).max()
    assert a[:, 2].max() > 0.05    # the front reached H2
    log = (tmp_path / "file" / "log.lammps").read_text()
    assert "read from %s" % (tmp_path / "marin.data") in log


def test_fluid_inside_an_stl_surface(tmp_path):
    """Water inside a closed STL surface: a cube [0.1, 0.6]^3 on the scene lattice (dr = 0.05, faces on
    cell boundaries) holds exactly its (0.5/0.05)^3 = 1,000 cells, all at least dr/2 inside the surface,
    and starts hydrostatically (the bottom layer at rho0 g (0.6 - 0.125) by the inverse of Eq. 2, 1e-12)."""
    p, t = cube(0.1, 0.6)
    (tmp_path / "c.stl").write_text(stl_text(p, t))
    (tmp_path / "s.toml").write_text('[scene]\ndr = 0.05\numax = 1.0\n[[fluid]]\nshape = "stl"\nfile = "c.stl"\n')
    sc = S.build_scene(S.load_scene(tmp_path / "s.toml"))
    x = sc["x"][sc["type"] == S.FLUID]
    assert len(x) == 1000
    assert abs(sc["fluid_volume"] - 0.125) < 1e-12
    srf = S.Surface(p, t)
    assert np.all(srf.signed_distance(x) <= -0.5 * 0.05 * (1 - 1e-9))
    rho = sc["rho"][sc["type"] == S.FLUID]
    low = np.isclose(x[:, 2], 0.125)
    B = 1000.0 * 10.0 ** 2 / 7.0
    assert np.allclose(rho[low], 1000.0 * (1 + 1000.0 * 9.81 * (0.6 - 0.125) / B) ** (1 / 7), rtol=1e-12)
