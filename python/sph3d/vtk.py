"""LAMMPS text dumps to ParaView: one .vtu file of points per frame and a .pvd
time index, written with meshio (Debian's python3-meshio).

    /usr/bin/python3 -m sph3d vtk DUMP OUTDIR [--eos RHO0 C0 GAMMA] [--every N]

    from sph3d.vtk import dump_to_vtk
    dump_to_vtk("dambreak.fluid.dump", "vtk", eos=(1000.0, 32.8, 7.0))

Every dumped column is carried as point data under its dump name (vx vy vz
also as the vector "velocity"; c_rho, rho or density also as "density"); with
eos = (rho0, c0, gamma) a "pressure" from the density by Eq. (2) of the paper,
p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1). Positions come from x y z, the
unwrapped xu yu zu or the scaled xs ys zs (with the frame's box). The times of
the .pvd are the physical times when the dump carries them (`dump_modify ID
time yes`, which the SPH3D decks set: with an adaptive step the step number is
not a time), else the step numbers.
"""

from pathlib import Path

import numpy as np

from .dump import DumpError, frames    # noqa: F401  (DumpError: the CLI catches it from here)

DENSITY_NAMES = ("c_rho", "rho", "density")


def read_frames(path):
    """Yield the frames of a LAMMPS text dump (sph3d.dump.frames; errors say 'sph3d vtk')."""
    return frames(path, who="sph3d vtk")


def positions(frame):
    cols, a = frame["columns"], frame["data"]
    for names in (("x", "y", "z"), ("xu", "yu", "zu")):
        if all(c in cols for c in names):
            return np.column_stack([a[:, cols.index(c)] for c in names])
    if all(c in cols for c in ("xs", "ys", "zs")):
        box = frame.get("box")
        lo, L = box[:, 0], box[:, 1] - box[:, 0]
        return np.column_stack([lo[d] + L[d] * a[:, cols.index(c)] for d, c in enumerate(("xs", "ys", "zs"))])
    raise DumpError("sph3d vtk: the dump has no positions (columns x y z, xu yu zu or xs ys zs; it has %s)"
                    % " ".join(cols))


def frame_mesh(frame, eos=None):
    """A meshio.Mesh of one frame: points, one vertex cell each, every column as point data."""
    import meshio
    cols, a = frame["columns"], frame["data"]
    pts = positions(frame)
    n = len(pts)
    data = {c: a[:, k].copy() for k, c in enumerate(cols)}
    for c in ("id", "type", "mol", "proc"):
        if c in data:
            data[c] = data[c].astype(np.int64)
    if all(c in cols for c in ("vx", "vy", "vz")):
        data["velocity"] = np.column_stack([a[:, cols.index(c)] for c in ("vx", "vy", "vz")])
    dens = next((c for c in DENSITY_NAMES if c in cols), None)
    if dens is not None:
        data["density"] = a[:, cols.index(dens)].copy()
    if eos is not None:
        if dens is None:
            raise DumpError("sph3d vtk: --eos needs a density column (%s)" % ", ".join(DENSITY_NAMES))
        rho0, c0, gamma = (float(v) for v in eos)
        if not (rho0 > 0 and c0 > 0 and gamma > 0):
            raise DumpError("sph3d vtk: --eos needs rho0, c0, gamma > 0, got %g %g %g" % (rho0, c0, gamma))
        data["pressure"] = rho0 * c0 * c0 / gamma * ((data["density"] / rho0) ** gamma - 1.0)
    return meshio.Mesh(pts, [("vertex", np.arange(n, dtype=np.int64).reshape(n, 1))], point_data=data)


def dump_to_vtk(dump, outdir, eos=None, every=1):
    """Convert every `every`-th frame of `dump` into OUTDIR/<stem>_<k>.vtu and
    OUTDIR/<stem>.pvd; returns the .pvd path and the list of (time, file)."""
    import meshio
    if every < 1:
        raise DumpError("sph3d vtk: every must be >= 1, got %d" % every)
    dump = Path(dump)
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    stem = dump.name.replace(".", "_")
    written = []
    for k, fr in enumerate(read_frames(dump)):
        if k % every:
            continue
        name = "%s_%06d.vtu" % (stem, len(written))
        meshio.write(out / name, frame_mesh(fr, eos), file_format="vtu")
        written.append((fr.get("time", float(fr["step"])), name))
    if not written:
        raise DumpError("sph3d vtk: %s holds no frame" % dump)
    pvd = out / ("%s.pvd" % stem)
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "  <Collection>"]
    lines += ['    <DataSet timestep="%.17g" part="0" file="%s"/>' % (t, f) for t, f in written]
    lines += ["  </Collection>", "</VTKFile>", ""]
    pvd.write_text("\n".join(lines))
    return pvd, written
