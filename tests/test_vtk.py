"""sph3d.vtk: LAMMPS dumps to ParaView files, read back with meshio.

A real lmp run (a small water column falling under gravity, the adaptive step
of fix sph3d/dt, so physical time is not step x dt) dumps every column the
decks dump, with `dump_modify time yes`. The .vtu files must give back the
dump's positions and columns exactly (meshio writes float64 in binary: no
rounding, so the check is equality), the .pvd the dump's physical times (to
the 17 digits both print), and the pressure Eq. (2) of the density to 1e-12.
Bad input: a missing file, a file that is not a dump, a dump without
positions and --eos without a density column each end with a message.
"""

import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import PREAMBLE, SETUP, env, run_lmp

DECK = PREAMBLE + SETUP + """region box block 0 0.3 0 0.3 0 0.3
create_box 1 box
lattice custom 1.0 a1 0.02 0 0 a2 0 0.02 0 a3 0 0 0.02 basis 0.5 0.5 0.5
region blk block 0.06 0.2 0.06 0.2 0.06 0.2 units box
create_atoms 1 region blk
mass 1 8.0e-3
set type 1 sph/rho 1000.0
pair_style sph3d 0.024
pair_coeff 1 1 fluid 1000 10 7 1.0e-6
neighbor 0.005 bin
neigh_modify every 1 delay 0 check yes
fix g all gravity 9.81 vector 0 0 -1
fix step all sph3d/euler
fix dt all sph3d/dt
timestep 1.0e-4
compute rho all property/atom rho
dump d all custom 25 col.dump id type x y z vx vy vz c_rho
dump_modify d time yes format float %.17g
run 100
"""


def dump_frames(path):
    from sph3d.vtk import read_frames
    return list(read_frames(path))


def test_vtk_round_trip(tmp_path):
    import meshio
    run_lmp(DECK, tmp_path)
    out = tmp_path / "vtk"
    p = subprocess.run([sys.executable, "-m", "sph3d", "vtk", str(tmp_path / "col.dump"), str(out),
                        "--eos", "1000", "10", "7"], env=env(), capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    frames = dump_frames(tmp_path / "col.dump")
    assert len(frames) == 5
    pvd = (out / "col_dump.pvd").read_text()
    entries = re.findall(r'timestep="([^"]+)" part="0" file="([^"]+)"', pvd)
    assert len(entries) == len(frames)
    times = [f["time"] for f in frames]
    # the adaptive step: the physical times are not step x the first step
    assert not np.allclose(times, [f["step"] * 1.0e-4 for f in frames], rtol=1e-6, atol=0)
    for fr, (t, name) in zip(frames, entries):
        assert float(t) == fr["time"]
        m = meshio.read(out / name)
        cols = fr["columns"]
        a = fr["data"]
        xyz = np.column_stack([a[:, cols.index(c)] for c in ("x", "y", "z")])
        assert np.array_equal(m.points, xyz)
        for k, c in enumerate(cols):
            assert np.array_equal(np.asarray(m.point_data[c], dtype=float), a[:, k]), c
        v = np.column_stack([a[:, cols.index(c)] for c in ("vx", "vy", "vz")])
        assert np.array_equal(m.point_data["velocity"], v)
        rho = a[:, cols.index("c_rho")]
        assert np.array_equal(m.point_data["density"], rho)
        p_ref = 1000.0 * 100.0 / 7.0 * ((rho / 1000.0) ** 7 - 1.0)
        assert np.allclose(m.point_data["pressure"], p_ref, rtol=1e-12, atol=1e-12 * 1000.0 * 100.0 / 7.0)
        assert len(m.cells[0].data) == len(xyz)
    # the water fell: the last frame's velocities are not all zero
    assert np.abs(frames[-1]["data"][:, frames[-1]["columns"].index("vz")]).max() > 1e-3


@pytest.mark.parametrize("content,columns,message", [
    (None, None, "sph3d vtk: no dump file"),
    ("hello\n", None, "is not a LAMMPS text dump"),
    ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
     "ITEM: ATOMS id vx\n1 0.5\n", None, "the dump has no positions"),
    ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
     "ITEM: ATOMS id x y z\n1 0.5 0.5 0.5\n", "--eos", "--eos needs a density column"),
    ("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
     "ITEM: ATOMS id x y z\n1 0.5 0.5 0.5\n", None, "is cut short or malformed"),
])
def test_vtk_bad_input(tmp_path, content, columns, message):
    path = tmp_path / "bad.dump"
    if content is not None:
        path.write_text(content)
    cmd = [sys.executable, "-m", "sph3d", "vtk", str(path), str(tmp_path / "out")]
    if columns == "--eos":
        cmd += ["--eos", "1000", "10", "7"]
    p = subprocess.run(cmd, env=env(), capture_output=True, text=True)
    assert p.returncode == 2, (p.returncode, p.stderr)
    assert message in p.stderr, p.stderr
    assert "Traceback" not in p.stderr
