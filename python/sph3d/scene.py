"""Scenes from a file: tanks, solids (boxes, vertical cylinders, closed STL
surfaces) and fluid (boxes or the inside of a closed STL surface) described in
a small TOML file, turned into a LAMMPS data file (types 1 fluid, 2 wall, 3
fictitious; masses; hydrostatically consistent densities) and a deck that runs
it.

    /usr/bin/python3 -m sph3d scene SCENE.toml -o scene.data [--deck in.scene]

    from sph3d.scene import build_scene, load_scene
    sc = build_scene(load_scene("scene.toml"))

The particles follow the rules of the block decks (examples/common), so that a
scene of boxes gives the decks' particles:
- a tank, a solid box and a fluid box each fill their own lattice of whole
  cells, spacings L/round(L/dr) along each axis, the points at the cells'
  centres: a fluid box holds exactly its volume, and the wall layer of a solid
  lies half a spacing behind its faces; a solid box's outer layer is wall
  (type 2), its core fictitious (type 3); a tank's walls are its wall layer and
  three fictitious layers behind it;
- a cylinder or an STL solid takes the points of the scene lattice (spacing dr,
  origin 0) inside it by their depth d below the surface: d <= dr wall,
  dr < d <= 4 dr fictitious (the wall and three fictitious layers along the
  inward normal, the paper's §4.5; a face on a cell boundary gives depths
  0.5, 1.5, 2.5, 3.5 dr, as a box does);
- an STL fluid takes the lattice points inside it at least dr/2 from its
  surface; every fluid particle is kept at least dr/2 from every solid (as the
  hill's generator, sph3d.geometry) and off the tank's walls;
- densities: a particle under a fluid column (its x, y in a fluid cell's
  footprint; for a particle inside a tank wall, its x, y carried into the
  tank) takes rho(p), p = rho0 g (z_s - z) below the column's top z_s (the
  inverse of Eq. 2), the others rho0: the fluid and the walls under and beside
  it start consistent (docs/validation), as the decks start them. Gravity
  along -z only (without gravity: rho0 everywhere).

STL surfaces (read with meshio) must be closed (every edge shared by exactly two
triangles) and must not intersect themselves: a SceneError says which. A solid
thinner than the kernel's support 2.5 h (fluid on its two sides interacts
through it; the MARIN box at dr = 8 cm) is built with a warning.

The scene file (lengths in metres, SI):

    [scene]
    dr = 0.04                 # particle spacing
    hdr = 1.2                 # h/dr (the paper's)
    rho0 = 1000.0
    nu = 1.0e-6
    gravity = 9.81            # along -z; 0: none
    umax = 3.3                # expected largest speed: c0 = 10 umax (or give c0)
    top = 2.0                 # the simulation box's top (default: 2 x the highest object)

    [[tank]]                  # an open-topped rectangular tank: its inner faces
    lo = [0.0, 0.0, 0.0]
    hi = [3.22, 1.0, 1.0]     # hi[2]: the walls' height

    [[solid]]
    shape = "box"             # box: lo, hi | cylinder: center = [x, y], radius, z = [z0, z1] | stl: file
    lo = [0.6635, 0.295, 0.0]
    hi = [0.8245, 0.698, 0.161]

    [[fluid]]
    shape = "box"             # box: lo, hi | stl: file
    lo = [1.992, 0.0, 0.0]
    hi = [3.22, 1.0, 0.55]
"""

import math
from pathlib import Path

import numpy as np

from . import data
from .geometry import FICTITIOUS, FLUID, WALL
from .surface import SceneError, Surface  # noqa: F401  (SceneError is part of this module's interface)

SCENE_KEYS = {"dr", "hdr", "rho0", "nu", "gravity", "umax", "c0", "top", "gamma"}
SHAPE_KEYS = {"box": {"shape", "lo", "hi"}, "cylinder": {"shape", "center", "radius", "z"}, "stl": {"shape", "file"}}
TANK_KEYS = {"lo", "hi"}


# ---------------------------------------------------------------------------
# reading and checking the file

def load_scene(path):
    """The scene file as a checked dict (relative STL paths resolved against its folder)."""
    import tomllib
    path = Path(path)
    if not path.is_file():
        raise SceneError("sph3d scene: no scene file %s" % path)
    try:
        spec = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SceneError("sph3d scene: %s is not valid TOML: %s" % (path, e)) from None
    return check_scene(spec, base=path.parent)


def _vec(v, n, where):
    try:
        a = np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        raise SceneError("sph3d scene: %s must be %d numbers, got %r" % (where, n, v)) from None
    if a.shape != (n,) or not np.all(np.isfinite(a)):
        raise SceneError("sph3d scene: %s must be %d finite numbers, got %r" % (where, n, v))
    return a


def _num(v, where, positive=True):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (positive and v <= 0):
        raise SceneError("sph3d scene: %s must be a %snumber, got %r" % (where, "positive " if positive else "", v))
    return float(v)


def check_scene(spec, base=Path(".")):
    unknown = set(spec) - {"scene", "tank", "solid", "fluid"}
    if unknown:
        raise SceneError("sph3d scene: unknown section(s) %s (expected scene, tank, solid, fluid)"
                         % ", ".join(sorted(unknown)))
    s = dict(spec.get("scene", {}))
    bad = set(s) - SCENE_KEYS
    if bad:
        raise SceneError("sph3d scene: unknown key(s) %s in [scene] (expected %s)"
                         % (", ".join(sorted(bad)), ", ".join(sorted(SCENE_KEYS))))
    if "dr" not in s:
        raise SceneError("sph3d scene: [scene] needs dr (the particle spacing)")
    out = {"dr": _num(s["dr"], "[scene] dr"), "hdr": _num(s.get("hdr", 1.2), "[scene] hdr"),
           "rho0": _num(s.get("rho0", 1000.0), "[scene] rho0"), "nu": _num(s.get("nu", 1.0e-6), "[scene] nu", False),
           "gravity": _num(s.get("gravity", 9.81), "[scene] gravity", False),
           "gamma": _num(s.get("gamma", 7.0), "[scene] gamma")}
    if "c0" in s and "umax" in s:
        raise SceneError("sph3d scene: give c0 or umax in [scene], not both")
    out["c0"] = _num(s["c0"], "[scene] c0") if "c0" in s else None
    out["umax"] = _num(s["umax"], "[scene] umax") if "umax" in s else None
    out["top"] = _num(s["top"], "[scene] top", False) if "top" in s else None
    tanks = []
    for k, t in enumerate(spec.get("tank", [])):
        bad = set(t) - TANK_KEYS
        if bad:
            raise SceneError("sph3d scene: unknown key(s) %s in tank %d (expected lo, hi)" % (", ".join(sorted(bad)), k + 1))
        lo, hi = _vec(t.get("lo"), 3, "tank %d lo" % (k + 1)), _vec(t.get("hi"), 3, "tank %d hi" % (k + 1))
        if np.any(hi <= lo):
            raise SceneError("sph3d scene: tank %d needs lo < hi on every axis, got %s, %s" % (k + 1, lo, hi))
        tanks.append({"lo": lo, "hi": hi})
    if len(tanks) > 1:
        raise SceneError("sph3d scene: one tank per scene (got %d)" % len(tanks))
    out["tank"] = tanks[0] if tanks else None
    for part in ("solid", "fluid"):
        out[part] = []
        for k, o in enumerate(spec.get(part, [])):
            where = "%s %d" % (part, k + 1)
            shape = o.get("shape")
            allowed = ("box", "stl") if part == "fluid" else ("box", "cylinder", "stl")
            if shape not in allowed:
                raise SceneError("sph3d scene: %s: shape must be one of %s, got %r" % (where, ", ".join(allowed), shape))
            bad = set(o) - SHAPE_KEYS[shape]
            if bad:
                raise SceneError("sph3d scene: unknown key(s) %s in %s (a %s takes %s)"
                                 % (", ".join(sorted(bad)), where, shape, ", ".join(sorted(SHAPE_KEYS[shape]))))
            if shape == "box":
                lo, hi = _vec(o.get("lo"), 3, where + " lo"), _vec(o.get("hi"), 3, where + " hi")
                if np.any(hi <= lo):
                    raise SceneError("sph3d scene: %s needs lo < hi on every axis, got %s, %s" % (where, lo, hi))
                out[part].append({"shape": "box", "lo": lo, "hi": hi, "where": where})
            elif shape == "cylinder":
                z = _vec(o.get("z"), 2, where + " z")
                if z[1] <= z[0]:
                    raise SceneError("sph3d scene: %s needs z = [z0, z1] with z0 < z1, got %s" % (where, z))
                out[part].append({"shape": "cylinder", "center": _vec(o.get("center"), 2, where + " center"),
                                  "radius": _num(o.get("radius"), where + " radius"), "z": z, "where": where})
            else:
                f = o.get("file")
                if not isinstance(f, str):
                    raise SceneError("sph3d scene: %s needs file = \"name.stl\"" % where)
                out[part].append({"shape": "stl", "surface": Surface.read((base / f).resolve(), where), "where": where})
    if not out["fluid"]:
        raise SceneError("sph3d scene: no [[fluid]]: a scene needs water")
    return out


# ---------------------------------------------------------------------------
# building the particles

def _round(v):
    """Round half away from zero (LAMMPS's round(), which the decks use; numpy's rounds half to even)."""
    v = np.asarray(v, float)
    return np.sign(v) * np.floor(np.abs(v) + 0.5)


def _cells(lo, hi, dr):
    """The whole-cell lattice of a box: centres and spacings (L/max(1, round(L/dr)) per axis)."""
    n = np.maximum(1, _round((hi - lo) / dr)).astype(int)
    s = (hi - lo) / n
    axes = [lo[d] + (np.arange(n[d]) + 0.5) * s[d] for d in range(3)]
    g = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return g, s


def _grid(lo, hi, s, origin=(0.0, 0.0, 0.0)):
    """Lattice points origin + (i + 1/2) s within [lo, hi]."""
    axes = []
    for d in range(3):
        i0 = math.floor((lo[d] - origin[d]) / s[d] - 0.5) - 1
        i1 = math.ceil((hi[d] - origin[d]) / s[d] - 0.5) + 1
        a = origin[d] + (np.arange(i0, i1 + 1) + 0.5) * s[d]
        axes.append(a[(a >= lo[d]) & (a <= hi[d])])
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def _solid_distance(o, x):
    """Signed distance to a solid (negative inside)."""
    if o["shape"] == "box":
        lo, hi = o["lo"], o["hi"]
        q = np.maximum(lo - x, x - hi)
        out = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        return np.where(np.all(q <= 0, axis=1), q.max(axis=1), out)
    if o["shape"] == "cylinder":
        r = np.hypot(x[:, 0] - o["center"][0], x[:, 1] - o["center"][1]) - o["radius"]
        z = np.maximum(o["z"][0] - x[:, 2], x[:, 2] - o["z"][1])
        q = np.stack([r, z], axis=1)
        return np.where(np.all(q <= 0, axis=1), q.max(axis=1), np.linalg.norm(np.maximum(q, 0.0), axis=1))
    return o["surface"].signed_distance(x)


def _bounds(o, pad):
    if o["shape"] == "box":
        return o["lo"] - pad, o["hi"] + pad
    if o["shape"] == "cylinder":
        c, r = o["center"], o["radius"]
        return np.array([c[0] - r, c[1] - r, o["z"][0]]) - pad, np.array([c[0] + r, c[1] + r, o["z"][1]]) + pad
    return o["surface"].lo - pad, o["surface"].hi + pad


def build_scene(spec):
    """Particles of a checked scene: dict(x, type, rho, box, dr, cell (fluid), bcell, h, c0, ...)."""
    dr, h = spec["dr"], spec["hdr"] * spec["dr"]
    xs, tlist, warnings = [], [], []
    bcell = dr ** 3
    tank = spec["tank"]
    top_obj = max([spec["tank"]["hi"][2]] if tank else [0.0])
    for o in spec["solid"] + spec["fluid"]:
        top_obj = max(top_obj, float(_bounds(o, 0.0)[1][2]))
    ztop = spec["top"] if spec["top"] is not None else 2.0 * top_obj
    if tank:
        lo, hi = tank["lo"], tank["hi"]
        L = hi - lo
        ts = L / np.maximum(1, _round(L / dr))    # the tank's spacings (the decks' tsx, tsy, tsz)
        # the vertical spacing: the first fluid box's depth if it stands on the floor (the decks' tsz)
        fz = [f for f in spec["fluid"] if f["shape"] == "box" and abs(f["lo"][2] - lo[2]) < 1e-12]
        if fz:
            dz = fz[0]["hi"][2] - fz[0]["lo"][2]
            ts[2] = dz / max(1.0, float(_round(dz / dr)))
        else:
            ts[2] = dr
        bcell = float(np.prod(ts))
        box_lo = lo - 4 * ts
        box_hi = np.array([hi[0] + 4 * ts[0], hi[1] + 4 * ts[1], max(ztop, hi[2])])
        g = _grid(box_lo, np.array([box_hi[0], box_hi[1], hi[2]]), ts, origin=lo)
        inner = np.all((g[:, :2] >= lo[:2]) & (g[:, :2] <= hi[:2]), axis=1) & (g[:, 2] >= lo[2])
        wallblk = np.all((g >= lo - ts) & (g[:, :] <= np.array([hi[0] + ts[0], hi[1] + ts[1], np.inf])), axis=1)
        wall = wallblk & ~inner
        fict = ~wallblk
        xs += [g[wall], g[fict]]
        tlist += [np.full(wall.sum(), WALL), np.full(fict.sum(), FICTITIOUS)]
    else:
        box_lo = box_hi = None
    solids = spec["solid"]
    for o in solids:
        if o["shape"] == "box":
            g, s = _cells(o["lo"], o["hi"], dr)
            core = np.all((g > o["lo"] + s) & (g < o["hi"] - s), axis=1)
            xs += [g[~core], g[core]]
            tlist += [np.full((~core).sum(), WALL), np.full(core.sum(), FICTITIOUS)]
            thick, how = float(np.min(o["hi"] - o["lo"])), "is"
        else:
            blo, bhi = _bounds(o, 0.0)
            g = _grid(blo, bhi, np.array([dr, dr, dr]))
            d = -_solid_distance(o, g)    # depth below the surface
            keep = (d > 0) & (d <= 4 * dr + 1e-12 * dr)
            g, d = g[keep], d[keep]
            wall = d <= dr * (1 + 1e-12)
            xs += [g[wall], g[~wall]]
            tlist += [np.full(wall.sum(), WALL), np.full((~wall).sum(), FICTITIOUS)]
            # the deepest lattice point lies within sqrt(3)/2 dr of the deepest point: an upper bound
            thick, how = (2.0 * float(d.max()) if len(d) else 0.0) + math.sqrt(3.0) * dr, "is at most"
        if thick < 2.5 * h * (1 - 1e-9):
            warnings.append("%s %s %.4g m thick, thinner than the kernel's support 2.5 h = %.4g m: fluid on its "
                            "two sides would interact through it (make it thicker or dr smaller)"
                            % (o["where"], how, thick, 2.5 * h))
    # fluid
    fx, cells, halves = [], [], []
    for f in spec["fluid"]:
        if f["shape"] == "box":
            g, s = _cells(f["lo"], f["hi"], dr)
            cell = float(np.prod(s))
            halves.append(0.5 * s)
        else:
            halves.append(np.array([0.5 * dr, 0.5 * dr, 0.5 * dr]))
            srf = f["surface"]
            g = _grid(srf.lo, srf.hi, np.array([dr, dr, dr]))
            g = g[srf.signed_distance(g) <= -0.5 * dr * (1 - 1e-9)]
            cell = dr ** 3
        for o in solids:
            g = g[_solid_distance(o, g) >= 0.5 * dr * (1 - 1e-9)]
        if tank:
            g = g[np.all(g >= tank["lo"], axis=1) & np.all(g[:, :2] <= tank["hi"][:2], axis=1)]
        fx.append(g)
        cells.append(cell)
    # one fluid type, one mass: the first block's cell (those of other boxes differ by under dr/(2L))
    fluid = np.concatenate(fx) if fx else np.zeros((0, 3))
    if not len(fluid):
        raise SceneError("sph3d scene: the fluid holds no particle at dr = %g (inside solids or too thin)" % dr)
    x = np.concatenate([fluid] + xs) if xs else fluid
    t = np.concatenate([np.full(len(fluid), FLUID)] + tlist) if tlist else np.full(len(fluid), FLUID)
    # the box
    if box_lo is None:
        box_lo = x.min(axis=0) - 4 * dr
        box_hi = x.max(axis=0) + 4 * dr
        box_hi[2] = max(box_hi[2], ztop)
    # sound speed and densities
    g = spec["gravity"]
    zsurf_all = fluid[:, 2].max() + 0.5 * dr
    depth = zsurf_all - fluid[:, 2].min() + 0.5 * dr
    umax = spec["umax"] if spec["umax"] is not None else math.sqrt(2.0 * max(g, 1e-300) * depth) if g > 0 else None
    c0 = spec["c0"] if spec["c0"] is not None else (10.0 * umax if umax else None)
    if c0 is None:
        raise SceneError("sph3d scene: without gravity give c0 or umax in [scene]")
    rho = hydrostatic(x, t, fluid, dr, spec["rho0"], c0, spec["gamma"], g, half=np.max(halves, axis=0),
                      tank=tank)
    return {"x": x, "type": t, "rho": rho, "dr": dr, "h": h, "box": np.stack([box_lo, box_hi], axis=1),
            "fluid_cell": cells[0], "fluid_cells": cells, "bcell": bcell, "c0": c0, "umax": umax,
            "rho0": spec["rho0"], "nu": spec["nu"], "gravity": g, "gamma": spec["gamma"],
            "fluid_volume": float(len(fluid) * cells[0]), "warnings": warnings}


def hydrostatic(x, t, fluid, dr, rho0, c0, gamma, g, half=None, tank=None):
    """Densities of the hydrostatic start (module docstring); rho0 without gravity.

    A particle is under water where its (x, y), carried into the tank's inner
    range when it lies in a tank wall, falls in the cell of a fluid column
    (half: the fluid cells' half sizes in x, y, z): it then takes the pressure
    rho0 g (z_s - z) of that column's top z_s, the others rho0. So the walls
    under and beside the water start consistent with it, the floor in front of
    a dam does not (the decks' rule)."""
    rho = np.full(len(x), rho0)
    if g <= 0:
        return rho
    from scipy.spatial import cKDTree
    B = rho0 * c0 * c0 / gamma
    hx, hy, hz = (0.5 * dr,) * 3 if half is None else half
    key = np.floor(fluid[:, :2] / dr).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    top = np.full(inv.max() + 1, -np.inf)
    np.maximum.at(top, inv, fluid[:, 2])
    zs = top[inv] + hz    # the top of the column's highest cell
    xy = x[:, :2].copy()
    if tank is not None:
        xy = np.clip(xy, tank["lo"][:2], tank["hi"][:2])
    # Chebyshev distance in cell units: under a column when <= 1/2
    scale = np.array([1.0 / (2 * hx), 1.0 / (2 * hy)])
    d, j = cKDTree(fluid[:, :2] * scale).query(xy * scale, p=np.inf, distance_upper_bound=0.5 + 1e-9)
    under = np.isfinite(d)
    zsurf = np.where(under, zs[np.minimum(j, len(fluid) - 1)], -np.inf)
    p = np.where(under, rho0 * g * np.maximum(zsurf - x[:, 2], 0.0), 0.0)
    return rho0 * (1.0 + p / B) ** (1.0 / gamma)


# ---------------------------------------------------------------------------
# output

def write_scene_data(path, sc, title="SPH3D scene"):
    """The scene's data file (sph3d.data, 12 digits)."""
    masses = {1: sc["rho0"] * sc["fluid_cell"], 2: sc["rho0"] * sc["bcell"], 3: sc["rho0"] * sc["bcell"]}
    data.write(path, sc["box"], masses, sc["type"], sc["rho"], sc["x"],
               "%s (sph3d.scene), dr = %g, c0 = %.6g" % (title, sc["dr"], sc["c0"]))


DECK = """# SPH3D deck written by `python3 -m sph3d scene` for {data}
# ({nfluid} fluid, {nwall} wall, {nfict} fictitious particles; dr = {dr:g} m, h = {h:g} m,
# c0 = {c0:.6g} m/s = 10 x the expected largest speed {umax}). Edit freely.
python sph3d_load input 1 SELF format p here "from sph3d import sph3d_load"
python sph3d_load invoke

variable tend index 2.0
variable outdt index 0.02
units          si
atom_style     sph3d
boundary       f f f
comm_modify    vel yes
atom_modify    map array sort 200 {h:.10g}
read_data      {data}
group          fluid type 1
group          boundary type 2 3
# cavitation: {cavnote}
pair_style     sph3d {h:.10g} ddiff 0.1 ddiff_form fourtakas cavitation {pcav:.6g}
pair_coeff     1 1 fluid      {rho0:g} {c0:.10g} {gamma:g} {nu:g}
pair_coeff     2 2 wall       {rho0:g} {c0:.10g} {gamma:g}
pair_coeff     3 3 fictitious {rho0:g} {c0:.10g} {gamma:g}
neighbor       {skin:.10g} bin
neigh_modify   every 1 delay 0 check yes
{gravity}fix            step all sph3d/euler
fix            dt all sph3d/dt
comm_style     tiled
fix            bal all balance 200 1.1 rcb weight group 1 boundary 0.05
timestep       {dt0:.10g}
compute        rho all property/atom rho
dump           fl fluid custom 1000000000 scene.fluid.dump id x y z vx vy vz c_rho
dump_modify    fl sort id time yes
fix            out all sph3d/sample ${{outdt}} dump fl thermo yes
thermo_style   custom step time dt f_dt[2]
thermo         1000000000
variable       tnow equal time
fix            stop all halt 1 v_tnow >= $(v_tend-1.0e-9) error continue
run            100000000
"""


def write_deck(path, sc, data_name):
    n = {k: int((sc["type"] == v).sum()) for k, v in (("nfluid", FLUID), ("nwall", WALL), ("nfict", FICTITIOUS))}
    gravity = ("fix            grav fluid gravity %g vector 0 0 -1\n" % sc["gravity"]) if sc["gravity"] > 0 else ""
    B = sc["rho0"] * sc["c0"] ** 2 / sc["gamma"]
    if B > 2 * 9.9e4:
        pcav, note = -9.9e4, "water's vapour pressure under 1 atm (gauge), docs/pair_sph3d.md"
    else:
        pcav, note = -0.5 * B, ("-B/2: with this c0 the equation of state cannot reach the vapour pressure "
                                "(-9.9e4 Pa) without losing most of its density; the floor stops a spray "
                                "fragment's runaway (docs/pair_sph3d.md)")
    Path(path).write_text(DECK.format(data=data_name, dr=sc["dr"], h=sc["h"], c0=sc["c0"],
                                      umax=("%.4g m/s" % sc["umax"]) if sc["umax"] else "(c0 given)",
                                      rho0=sc["rho0"], gamma=sc["gamma"], nu=sc["nu"], skin=0.5 * sc["h"],
                                      gravity=gravity, dt0=0.4 * sc["h"] / sc["c0"], pcav=pcav, cavnote=note, **n))


def main_scene(args):
    """`python3 -m sph3d scene`: returns the exit status."""
    import sys
    try:
        sc = build_scene(load_scene(args.scene))
    except SceneError as e:
        print(e, file=sys.stderr)
        return 2
    for w in sc["warnings"]:
        print("sph3d scene: warning: %s" % w, file=sys.stderr)
    Path(args.output).resolve().parent.mkdir(parents=True, exist_ok=True)
    write_scene_data(args.output, sc, title=Path(args.scene).name)
    deck = args.deck or str(Path(args.output).with_name("in.scene"))
    write_deck(deck, sc, Path(args.output).name)
    c = {k: int((sc["type"] == v).sum()) for k, v in (("fluid", FLUID), ("wall", WALL), ("fictitious", FICTITIOUS))}
    print("wrote %s (%d fluid, %d wall, %d fictitious particles; fluid volume %.6g m^3) and the deck %s"
          % (args.output, c["fluid"], c["wall"], c["fictitious"], sc["fluid_volume"], deck))
    return 0
