"""Reading LAMMPS dumps with MDAnalysis, and the analyses of the validation cases.

Debian's MDAnalysis 2.4 reads id, type, positions, velocities and forces of a
LAMMPS text dump (``format="LAMMPSDUMP"``), and translates positions so that the
box starts at the origin; other columns (density, neighbour counts) it ignores.
Those are written by LAMMPS itself as plain text tables (fix ave/time over
probe groups) and read with numpy: see :func:`read_ave_time`.
"""

import warnings

import numpy as np


def universe(path):
    """An MDAnalysis Universe over a LAMMPS dump with columns id type x y z [vx vy vz ...].
    Units are left as LAMMPS wrote them (convert_units=False)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import MDAnalysis as mda
        return mda.Universe(str(path), format="LAMMPSDUMP", atom_style="id type x y z",
                            convert_units=False)


def velocity_profile(u, bin_width, frame=-1, axis=2, component=0, fluid_type="1", wall_type="2"):
    """Binned velocity across a channel at one frame.

    Heights along ``axis`` are measured from the lowest wall particle (type
    ``wall_type``): MDAnalysis translates the box to the origin, but not the
    particles relative to each other. Bins of ``bin_width`` are centred on
    multiples of it (the lattice layers). Returns (bin centres, mean velocity
    component, particle count) over fluid particles (type ``fluid_type``)."""
    z, vel = particle_heights(u, frame, axis, fluid_type, wall_type)
    v = vel[:, component]
    idx = np.floor(z / bin_width + 0.5).astype(int)
    nb = idx.max() + 1
    count = np.bincount(idx, minlength=nb)
    total = np.bincount(idx, weights=v, minlength=nb)
    keep = count > 0
    return np.arange(nb)[keep] * bin_width, total[keep] / count[keep], count[keep]


def particle_heights(u, frame=-1, axis=2, fluid_type="1", wall_type="2"):
    """(height above the lowest wall, velocity) of every fluid particle at a frame."""
    u.trajectory[frame]
    types = u.atoms.types
    pos = u.atoms.positions[:, axis].astype(float)
    z0 = pos[types == wall_type].min()
    fl = types == fluid_type
    return pos[fl] - z0, u.atoms.velocities[fl].astype(float)


def error_norms(values, exact, scale):
    """L2 (root mean square) and L-infinity errors relative to ``scale``."""
    d = np.asarray(values) - np.asarray(exact)
    return float(np.sqrt(np.mean(d * d)) / scale), float(np.max(np.abs(d)) / scale)


def probe_series(u, ids, component=0):
    """Time series of positions and one velocity component of the particles ``ids``:
    arrays (frames, steps, positions[frame, probe, 3], velocity[frame, probe])."""
    sel = u.select_atoms("id " + " ".join(str(i) for i in ids))
    order = np.argsort(sel.ids)
    steps, pos, vel = [], [], []
    for ts in u.trajectory:
        steps.append(ts.data.get("step", ts.frame) if hasattr(ts, "data") else ts.frame)
        pos.append(sel.positions[order].copy())
        vel.append(sel.velocities[order, component].copy())
    return np.array(steps), np.array(pos), np.array(vel)


def read_dump_exact(path, frame=-1):
    """One frame of a LAMMPS text dump as float64 columns, sorted by id.

    MDAnalysis stores positions and velocities in float32 (relative precision
    6e-8). Checks of bit-for-bit agreement (the parallel check) need the values
    as LAMMPS printed them (%.17g), so they read the text with numpy; all other
    analyses use :func:`universe`."""
    from . import dump
    return dump.columns(dump.frame(path, frame))


def read_ave_time(path):
    """A fix ave/time file (scalar mode): (column names, array of rows)."""
    names = None
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                names = line[1:].split()
                continue
            if line.strip():
                rows.append([float(x) for x in line.split()])
    return names, np.array(rows)


def kernel_W(r, h):
    """The M5 kernel W(r, h) of pair_style sph3d (numpy, vectorised)."""
    q = np.asarray(r, dtype=float) / h
    a = np.maximum(2.5 - q, 0.0)
    b = np.maximum(1.5 - q, 0.0)
    c = np.maximum(0.5 - q, 0.0)
    return (a ** 4 - 5.0 * b ** 4 + 10.0 * c ** 4) / (20.0 * np.pi * h ** 3)


def kernel_dWdr(r, h):
    """dW/dr of the same kernel (numpy, vectorised; 0 beyond the support)."""
    q = np.asarray(r, dtype=float) / h
    a = np.maximum(2.5 - q, 0.0)
    b = np.maximum(1.5 - q, 0.0)
    c = np.maximum(0.5 - q, 0.0)
    return (-4.0 * a ** 3 + 20.0 * b ** 3 - 40.0 * c ** 3) / (20.0 * np.pi * h ** 4)


def free_surface_height(pos, vol, x0, y0, h, zlo, zhi, mode="integral"):
    """Height of the free surface on the vertical line through (x0, y0) from
    fluid particles (positions ``pos``, volumes m/rho ``vol``): the definitions
    of compute sph3d/probe's ``height`` with phi(z) = sum vol W on a grid of
    h/8: ``mode="integral"`` (its default) the wetted length zlo + int min(phi,
    1) dz from zlo - 2.5h to zhi (trapezoidal), ``mode="top"`` the highest z
    where phi >= 1/2 (grid from zlo, refined linearly). For particle sets from
    any code (the benchmarks apply it to LAMMPS's SPH package)."""
    if mode not in ("integral", "top"):
        raise ValueError("mode must be 'integral' or 'top', got %r" % (mode,))
    pos = np.asarray(pos, dtype=float)
    vol = np.asarray(vol, dtype=float)
    dz = h / 8.0
    zbot = zlo - 2.5 * h if mode == "integral" else zlo
    ngrid = int(np.ceil((zhi - zbot) / dz)) + 1
    zg = zbot + dz * np.arange(ngrid)
    rh2 = (pos[:, 0] - x0) ** 2 + (pos[:, 1] - y0) ** 2
    near = rh2 < (2.5 * h) ** 2
    if not near.any():
        return 0.0
    r = np.sqrt(rh2[near][:, None] + (zg[None, :] - pos[near, 2][:, None]) ** 2)
    phi = (vol[near][:, None] * kernel_W(r, h)).sum(axis=0)
    if mode == "integral":
        f = np.minimum(phi, 1.0)
        wet = float(np.sum(0.5 * dz * (f[:-1] + f[1:])))
        return zlo + wet if wet > 0.0 else 0.0
    wet = np.nonzero(phi >= 0.5)[0]
    if len(wet) == 0:
        return 0.0
    g = wet[-1]
    height = zbot + g * dz
    if g + 1 < ngrid:
        height += dz * (phi[g] - 0.5) / (phi[g] - phi[g + 1])
    return float(height)


def hanging_on_walls(pos, dr, walls, zfloor=0.0, near=1.5, beside=(2.0, 5.0), above=3.0):
    """Fluid particles held on vertical walls: those within ``near`` dr of a
    wall plane that sit more than ``above`` dr over the water beside them (the
    highest fluid particle between ``beside`` dr from the same wall, within
    1.5 dr along it; the floor ``zfloor`` where there is none).

    ``walls``: (axis, position, inward sign) of each vertical wall plane, e.g.
    (0, 0.0, +1) for a wall at x = 0 with the water at x > 0. Returns the
    number of such particles and a boolean mask over ``pos``."""
    pos = np.asarray(pos, dtype=float)
    mask = np.zeros(len(pos), bool)
    for axis, x0, sign in walls:
        d = sign * (pos[:, axis] - x0)              # distance from the plane into the water
        t = pos[:, 1 - axis]                        # the other horizontal coordinate
        film = np.nonzero((d >= 0.0) & (d < near * dr))[0]
        inner = (d >= beside[0] * dr) & (d < beside[1] * dr)
        ti, zi = t[inner], pos[inner, 2]
        order = np.argsort(ti)
        ti, zi = ti[order], zi[order]
        for k in film:
            lo, hi = np.searchsorted(ti, [t[k] - 1.5 * dr, t[k] + 1.5 * dr])
            level = zi[lo:hi].max() if hi > lo else zfloor
            if pos[k, 2] > level + above * dr:
                mask[k] = True
    return int(mask.sum()), mask
