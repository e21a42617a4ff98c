"""Particles for walls of any shape: wall particles with three layers of
fictitious particles behind them along the wall normal (the paper's §4.5), and
fluid particles on a lattice that keeps clear of the walls, written as a
LAMMPS data file for ``read_data``.

By default the conventions are those of the block decks (examples/common): the
physical wall surface lies half a spacing in front of the wall layer, so the
layers sit at depths (k + 1/2) dr behind it (k = 0: wall, type 2; k = 1, 2, 3:
fictitious, type 3), each layer sampled at arc-length spacing dr; fluid
particles sit on the lattice ((i + 1/2) dr, ...) of the fluid region and are
kept where their distance from every wall is at least ``clearance`` dr (1/2 by
default: a flat wall through a lattice plane then gives the block decks'
particles). The fluid's volume then fills the container exactly (what a free
surface needs), but the no-slip plane of these walls is the wall layer (the
particles at rest; the channel's exact parabola, docs/validation),
half a spacing outside the surface. ``wall_depth=0`` puts the wall layer on
the surface (the paper's "wall particles" on the wall, layers at depths k dr)
and keeps the fluid a spacing from it: the no-slip plane on the surface, for
wall-bounded viscous flows (the periodic hill).

A wall is given as a 2-D profile z = f(x) (or a polyline) of the x-z plane,
extruded along y, with the solid on one side (``solid="below"`` or
``"above"``): the periodic hill's floor and flat roof. ``Profile.distance``
is its signed distance (positive in the fluid), so the same generator takes
any signed distance function for the fluid test.

    >>> from sph3d import geometry
    >>> floor = geometry.Profile.from_function(geometry.hill_floor, 0.0, 0.252, periodic=True)
    >>> roof = geometry.Profile.flat(3.035 * 0.028, 0.0, 0.252, solid="above", periodic=True)
    >>> scene = geometry.channel_scene([floor, roof], 0.252, 0.016, 0.002)
    >>> geometry.write_data("hill.data", scene, rho0=1000.0)
"""

import math

import numpy as np

from . import data

WALL, FICTITIOUS, FLUID = 2, 3, 1


class GeometryError(ValueError):
    """A wall or a scene that cannot be built (the message says why)."""


# ---------------------------------------------------------------------------
# the periodic hill (ERCOFTAC; Almeida et al. 1993), shared/data/hill/README.md

HILL_H = 0.028                    # hill height (m)
HILL_L = 9 * HILL_H               # one period (m)
HILL_TOP = 3.035 * HILL_H         # the flat top wall above the floor between the hills (m)
_HILL = [  # x range (mm), a, b, c, d of y = a + b x + c x^2 + d x^3 (mm)
    (0.0, 9.0, 28.0, 0.0, 6.775070969851e-03, -2.124527775800e-03),
    (9.0, 14.0, 2.507355893131e+01, 9.754803562315e-01, -1.016116352781e-01, 1.889794677828e-03),
    (14.0, 20.0, 2.579601052357e+01, 8.206693007457e-01, -9.055370274339e-02, 1.626510569859e-03),
    (20.0, 30.0, 4.046435022819e+01, -1.379581654948e+00, 1.945884504128e-02, -2.070318932190e-04),
    (30.0, 40.0, 1.792461334664e+01, 8.743920332081e-01, -5.567361123058e-02, 6.277731764683e-04),
    (40.0, 54.0, 5.639011190988e+01, -2.010520359035e+00, 1.644919857549e-02, 2.674976141766e-05),
]


def hill_floor(x):
    """The hill's floor height z (m) at x (m, from a crest), periodic over 9 H:
    the polynomial pieces for 0 <= x <= 54 mm, flat 0 to 198 mm, the mirror image
    to 252 mm; the first piece is capped at 28 mm and the last clipped at 0."""
    xm = np.mod(np.asarray(x, dtype=float) * 1000.0, 252.0)
    xm = np.where(xm > 126.0, 252.0 - xm, xm)
    y = np.zeros_like(xm)
    for lo, hi, a, b, c, d in _HILL:
        m = (xm >= lo) & (xm <= hi)
        y = np.where(m, a + b * xm + c * xm ** 2 + d * xm ** 3, y)
    y = np.where(xm <= 9.0, np.minimum(y, 28.0), y)
    y = np.where((xm >= 40.0) & (xm <= 54.0), np.maximum(y, 0.0), y)
    y = np.where(xm > 54.0, 0.0, y)
    return y / 1000.0


# ---------------------------------------------------------------------------
# walls as profiles of the x-z plane

def _segments_intersect(p, wraps):
    """Whether any two non-adjacent segments of the polyline p (n x 2) cross;
    ``wraps``: the last segment meets the first (closed or periodic), so that
    pair counts as adjacent."""
    n = len(p) - 1
    a0, a1 = p[:-1], p[1:]
    for i in range(n):
        b0, b1 = a0[i + 2:], a1[i + 2:]
        if len(b0) == 0:
            continue
        if i == 0 and wraps:
            b0, b1 = b0[:-1], b1[:-1]
        d = a1[i] - a0[i]
        e = b1 - b0
        den = d[0] * e[:, 1] - d[1] * e[:, 0]
        w = b0 - a0[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / den
            t = (w[:, 0] * d[1] - w[:, 1] * d[0]) / den
        if np.any((den != 0) & (s > 0) & (s < 1) & (t > 0) & (t < 1)):
            return True
    return False


class Profile:
    """A wall of the x-z plane, extruded along y: a polyline (x_k, z_k) that
    does not cross itself, the solid on the ``solid`` side of it: "below" (to
    the right of the direction of travel, i.e. under a floor drawn towards
    +x), "above" (to the left: over a roof drawn towards +x), or for a closed
    curve (``closed=True``, drawn counter-clockwise) "inside" or "outside".
    ``periodic``: the polyline spans one period of the periodic x direction."""

    def __init__(self, points, solid="below", periodic=False, period=None, closed=False):
        p = np.asarray(points, dtype=float)
        if p.ndim != 2 or p.shape[1] != 2 or len(p) < 2:
            raise GeometryError("a profile needs at least 2 points (x, z), got shape %s" % (p.shape,))
        if not np.all(np.isfinite(p)):
            raise GeometryError("a profile's points must be finite numbers")
        if np.any(np.hypot(*np.diff(p, axis=0).T) == 0.0):
            raise GeometryError("a profile has two equal consecutive points")
        if closed:
            if solid not in ("inside", "outside"):
                raise GeometryError("the solid of a closed profile must be 'inside' or 'outside', got %r" % (solid,))
            area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
            if area < 0:       # clockwise: reverse, so that inside is on the left
                p = p[::-1].copy()
            p = np.vstack([p, p[:1]])
            solid = "above" if solid == "inside" else "below"    # inside = left of travel
        elif solid not in ("below", "above"):
            raise GeometryError("solid must be 'below' or 'above', got %r" % (solid,))
        if _segments_intersect(p, periodic or closed):
            raise GeometryError("the profile crosses itself")
        self.closed = closed
        self.p = p
        self.solid = solid
        self.periodic = periodic
        self.period = period if period is not None else (p[-1, 0] - p[0, 0] if periodic else None)

    @classmethod
    def from_function(cls, f, x0, x1, solid="below", periodic=False, n=4001):
        x = np.linspace(x0, x1, n)
        return cls(np.c_[x, f(x)], solid=solid, periodic=periodic, period=(x1 - x0) if periodic else None)

    @classmethod
    def circle(cls, xc, zc, radius, solid="inside", n=2000):
        """A circle of the x-z plane (a cylinder along y)."""
        th = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
        return cls(np.c_[xc + radius * np.cos(th), zc + radius * np.sin(th)], solid=solid, closed=True)

    @classmethod
    def flat(cls, z, x0, x1, solid="below", periodic=False):
        return cls([[x0, z], [x1, z]], solid=solid, periodic=periodic, period=(x1 - x0) if periodic else None)

    def _images(self):
        if not self.periodic:
            return [self.p]
        L = self.period
        return [self.p + [k * L, 0.0] for k in (-1, 0, 1)]

    def distance(self, x, z):
        """Signed distance of the points (x, z) from the wall: positive on the
        fluid side, negative in the solid (vectorised over points)."""
        x = np.atleast_1d(np.asarray(x, float))
        z = np.atleast_1d(np.asarray(z, float))
        best = np.full(x.shape, np.inf)
        sign = np.zeros(x.shape)
        for p in self._images():
            a, b = p[:-1], p[1:]
            d = b - a
            L2 = (d ** 2).sum(1)
            for chunk in range(0, len(x), 4096):
                xs, zs = x[chunk:chunk + 4096, None], z[chunk:chunk + 4096, None]
                t = np.clip(((xs - a[:, 0]) * d[:, 0] + (zs - a[:, 1]) * d[:, 1]) / L2, 0.0, 1.0)
                px, pz = a[:, 0] + t * d[:, 0], a[:, 1] + t * d[:, 1]
                r2 = (xs - px) ** 2 + (zs - pz) ** 2
                k = np.argmin(r2, axis=1)
                r = np.sqrt(r2[np.arange(len(k)), k])
                # side: cross product of the segment direction with the offset
                cr = d[k, 0] * (zs[:, 0] - a[k, 1]) - d[k, 1] * (xs[:, 0] - a[k, 0])
                # at a vertex the nearest point is shared by two segments: use
                # the pseudo-normal (the sum of both) there
                tk = t[np.arange(len(k)), k]
                at_end = (tk >= 1.0) & (k + 1 < len(d))
                at_start = (tk <= 0.0) & (k > 0)
                kk = np.where(at_end, k + 1, np.where(at_start, k - 1, k))
                cr2 = d[kk, 0] * (zs[:, 0] - a[kk, 1]) - d[kk, 1] * (xs[:, 0] - a[kk, 0])
                s = np.where(at_end | at_start, np.sign(cr + cr2 * (np.abs(cr2) > 0)), np.sign(cr))
                s = np.where(s == 0, np.sign(cr2), s)
                sl = slice(chunk, chunk + 4096)
                better = r < best[sl]
                best[sl] = np.where(better, r, best[sl])
                sign[sl] = np.where(better, s, sign[sl])
        # fluid side: above a floor (solid below) is the left of travel towards +x (cross > 0)
        fluid_sign = 1.0 if self.solid == "below" else -1.0
        return best * np.where(sign == 0, 1.0, sign) * fluid_sign

    def layer(self, depth, dr):
        """Points at arc-length spacing about dr on the curve at ``depth``
        behind the wall surface (inside the solid), as (x, z). Points of the
        offset that come closer than depth to another part of the wall (where
        the offset folds, behind a convex corner) are dropped; where the
        offset stretches (behind a concave corner) it is resampled, so no gap
        wider than dr opens."""
        p = self.p[:-1] if self.closed else self.p
        d = np.gradient(p, axis=0)
        if self.closed:
            d = 0.5 * (np.roll(p, -1, axis=0) - np.roll(p, 1, axis=0))
        elif self.periodic and len(p) > 2:
            d[0] = d[-1] = (p[1] - p[0]) + (p[-1] - p[-2])
        t = d / np.hypot(d[:, 0], d[:, 1])[:, None]
        n_fluid = np.c_[-t[:, 1], t[:, 0]] * (1.0 if self.solid == "below" else -1.0)
        q = p - depth * n_fluid
        keep = self.distance(q[:, 0], q[:, 1]) < -depth + 0.05 * dr    # folded points come much closer
        q = q[keep]
        if len(q) < 2:
            return np.zeros((0, 2))
        seg = np.hypot(*np.diff(q, axis=0).T)
        # a dropped stretch leaves a jump: the curve is resampled piece by piece
        pieces = np.split(np.arange(len(q)), np.nonzero(seg > 4 * np.median(seg) + dr)[0] + 1)
        out = []
        for idx in pieces:
            if len(idx) < 2:
                continue
            qq = q[idx]
            s = np.r_[0.0, np.cumsum(np.hypot(*np.diff(qq, axis=0).T))]
            if (self.periodic or self.closed) and len(pieces) == 1:
                shift = [self.period, 0.0] if self.periodic else [0.0, 0.0]
                L = s[-1] + np.hypot(*(qq[0] + shift - qq[-1]))
                m = max(1, int(round(L / dr)))
                ss = (np.arange(m) + 0.5) * L / m
                if self.closed:    # the closing stretch, from the last point back to the first
                    qq = np.vstack([qq, qq[:1]])
                    s = np.r_[s, L]
                ss = ss[ss <= s[-1]]
            else:
                m = max(1, int(round(s[-1] / dr)))
                ss = (np.arange(m) + 0.5) * s[-1] / m
            out.append(np.c_[np.interp(ss, s, qq[:, 0]), np.interp(ss, s, qq[:, 1])])
        return np.vstack(out) if out else np.zeros((0, 2))


# ---------------------------------------------------------------------------
# scenes

def _check_dr(dr):
    if not (isinstance(dr, (int, float)) and math.isfinite(dr) and dr > 0):
        raise GeometryError("the particle spacing dr must be a positive number, got %r" % (dr,))


def span_rows(span, dr):
    """Rows across a periodic span: span must be a whole number of spacings."""
    _check_dr(dr)
    n = span / dr
    if not (span > 0) or abs(n - round(n)) > 1e-6 * max(1.0, n):
        raise GeometryError("the span %g is not a multiple of dr = %g (%.6g spacings)" % (span, dr, n))
    return int(round(n))


def channel_scene(walls, length, span, dr, clearance=None, layers=3, zcells=None, wall_depth=0.5):
    """Wall, fictitious and fluid particles of a channel periodic in x (one
    period ``length``) and y (``span``, a multiple of dr) bounded by the
    profiles ``walls`` (a floor with solid below, a roof with solid above).
    Fluid cells are dr x dr x dz with dz = dr, or with ``zcells=(z0, z1)``
    dz = (z1 - z0)/round((z1 - z0)/dr) and cell faces on z0 and z1 (e.g. a
    flat floor and a flat roof: the fluid then fills the height exactly);
    ``zcells=(z0, z1, n)``: n cells of (z1 - z0)/n.
    Returns a dict with ``x`` (N x 3), ``type`` (1 fluid, 2 wall, 3
    fictitious), ``layer`` (-1 fluid, 0..layers), ``box``, ``dr`` and
    ``cell`` (the fluid cell's sizes). ``wall_depth``: the wall layer's depth
    behind the surface in dr (1/2: the block decks; 0: on the surface), the
    fictitious layers a spacing apart behind it; ``clearance``: the fluid's
    least distance from the surface in dr (default 1 - wall_depth: a spacing
    from the wall layer)."""
    _check_dr(dr)
    if not (isinstance(wall_depth, (int, float)) and 0.0 <= wall_depth <= 1.0):
        raise GeometryError("wall_depth must be a number of spacings in [0, 1], got %r" % (wall_depth,))
    if clearance is None:
        clearance = 1.0 - wall_depth
    ny = span_rows(span, dr)
    nx = length / dr
    if abs(nx - round(nx)) > 1e-6 * max(1.0, nx):
        raise GeometryError("the period %g is not a multiple of dr = %g (%.6g spacings)" % (length, dr, nx))
    nx = int(round(nx))
    ys = (np.arange(ny) + 0.5) * dr
    pts, typ, lay = [], [], []
    zmin, zmax = np.inf, -np.inf
    for w in walls:
        for k in range(layers + 1):
            q = w.layer((k + wall_depth) * dr, dr)
            q = q[(q[:, 0] >= 0.0) & (q[:, 0] < length)] if not w.periodic else np.c_[np.mod(q[:, 0], length), q[:, 1]]
            X = np.repeat(q[:, 0], ny)
            Z = np.repeat(q[:, 1], ny)
            Y = np.tile(ys, len(q))
            pts.append(np.c_[X, Y, Z])
            typ.append(np.full(len(X), WALL if k == 0 else FICTITIOUS))
            lay.append(np.full(len(X), k))
            if len(Z):
                zmin, zmax = min(zmin, Z.min()), max(zmax, Z.max())
    # fluid on the lattice of the channel's cells, clear of every wall
    if zcells is None:
        dz, z0 = dr, 0.0
    else:
        z0, z1 = zcells[:2]
        if not (z1 > z0):
            raise GeometryError("zcells needs z0 < z1, got %r" % (zcells,))
        ncell = int(zcells[2]) if len(zcells) > 2 else max(1, int(math.floor((z1 - z0) / dr + 0.5)))
        dz = (z1 - z0) / ncell
    xs = (np.arange(nx) + 0.5) * dr
    nz0, nz1 = int(math.floor((zmin - z0) / dz)), int(math.ceil((zmax - z0) / dz))
    zs = z0 + (np.arange(nz0, nz1) + 0.5) * dz
    XX, ZZ = np.meshgrid(xs, zs, indexing="ij")
    XX, ZZ = XX.ravel(), ZZ.ravel()
    ok = np.ones(len(XX), bool)
    for w in walls:
        ok &= w.distance(XX, ZZ) >= clearance * min(dr, dz) - 1e-9 * dr
    XX, ZZ = XX[ok], ZZ[ok]
    X = np.repeat(XX, ny)
    Z = np.repeat(ZZ, ny)
    Y = np.tile(ys, len(XX))
    pts.insert(0, np.c_[X, Y, Z])
    typ.insert(0, np.full(len(X), FLUID))
    lay.insert(0, np.full(len(X), -1))
    x = np.vstack(pts)
    box = [[0.0, length], [0.0, span], [zmin - 0.5 * dr, zmax + 0.5 * dr]]
    return {"x": x, "type": np.concatenate(typ), "layer": np.concatenate(lay), "box": box, "dr": dr,
            "cell": (dr, dr, dz), "periodic": (True, True, False)}


def counts(scene):
    t = scene["type"]
    return {"fluid": int((t == FLUID).sum()), "wall": int((t == WALL).sum()),
            "fictitious": int((t == FICTITIOUS).sum()), "total": int(len(t))}


def write_data(path, scene, rho0=1000.0, rho=None, title="SPH3D scene"):
    """A LAMMPS data file for atom_style sph3d (sph3d.data, 10 digits): masses rho0 x the
    fluid's cell volume (type 1) and rho0 dr^3 (types 2, 3), densities ``rho`` (default rho0)."""
    t, dr = scene["type"], scene["dr"]
    r = np.full(len(t), rho0) if rho is None else np.asarray(rho, float)
    cell = scene.get("cell", (dr, dr, dr))
    masses = {1: rho0 * cell[0] * cell[1] * cell[2], 2: rho0 * dr ** 3, 3: rho0 * dr ** 3}
    data.write(path, scene["box"], masses, t, r, scene["x"], "%s (sph3d.geometry), dr = %g" % (title, dr), digits=10)


def hill_scene(dr, span, wall_depth=0.0, clearance=None):
    """The periodic hill's particles (shared/data/hill/README.md): the hill floor
    and the flat roof at 3.035 H, one period 9 H in x, ``span`` in y (both
    multiples of dr), fluid cells fitted to the height between the flat floor
    and the roof: with wall_depth 1/2 their faces on the floor and the roof,
    with 0 (wall layers on them) their centres a spacing dz from each, dz =
    3.035 H / round(3.035 H / dr) in both cases.

    ``clearance`` (in dr; channel_scene's): with wall_depth 0 by default 1/2,
    half a spacing from the wall layer. A flat wall through the lattice keeps
    its first fluid layer a whole spacing off (the lattice has no point nearer
    than that), the fluid's cells' faces half a spacing off. Where the floor
    slopes across the lattice the fluid's distances from it are spread evenly,
    so the fluid's edge is on average the clearance itself: 1/2 puts it where
    the flat wall has it. With 1 (what channel_scene gives wall_depth 0, and
    the hill's scene until 2026-12-21) the sloped faces' first layer held half
    the flat floor's particles per wall area (0.45-0.59 against 0.98 per dr^2
    within 1.5 dr, the 2-mm run's last frame), the fluid's edge half a spacing
    further out: docs/validation, the hill."""
    floor = Profile.from_function(hill_floor, 0.0, HILL_L, solid="below", periodic=True)
    roof = Profile.flat(HILL_TOP, 0.0, HILL_L, solid="above", periodic=True)
    if wall_depth not in (0.0, 0.5):    # the cells fit the height a whole number of times for these two
        raise GeometryError("the hill's wall_depth must be 0 or 0.5 spacings, got %r" % (wall_depth,))
    if clearance is None:
        clearance = 0.5 if wall_depth == 0.0 else 1.0 - wall_depth
    if not (isinstance(clearance, (int, float)) and math.isfinite(clearance) and 0.0 < clearance <= 1.0):
        raise GeometryError("the hill's clearance must be a number of spacings in (0, 1], got %r" % (clearance,))
    n = max(1, int(math.floor(HILL_TOP / dr + 0.5)))
    dz = HILL_TOP / n
    off = (0.5 - wall_depth) * dz     # cells of dz from -off to the roof + off: n + 1 of them with wall_depth 0
    ncell = n + int(round(2 * off / dz))
    return channel_scene([floor, roof], HILL_L, span, dr, zcells=(-off, HILL_TOP + off, ncell), wall_depth=wall_depth,
                         clearance=clearance)


def hill_data(dr, span, path, rho0=1000.0, wall_depth=0.0, clearance=0.0):
    """Write the periodic hill's data file (called by examples/hill/in.hill
    through LAMMPS's python command on every rank: each writes its own copy and
    renames it over ``path``, so a reader never sees a partial file).
    clearance 0: hill_scene's default."""
    import os
    import tempfile
    sc = hill_scene(float(dr), float(span), float(wall_depth), None if float(clearance) == 0.0 else float(clearance))
    fd, tmp = tempfile.mkstemp(prefix=".hill-", suffix=".data", dir=os.path.dirname(os.path.abspath(path)))
    os.close(fd)
    write_data(tmp, sc, rho0=float(rho0), title="periodic hill, span %g" % float(span))
    os.replace(tmp, path)
    return 0
