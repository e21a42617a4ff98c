"""`make install DESTDIR=staging` gives a package that works outside the
checkout: from a temporary folder, with only the staged package on the
Python path, `python3 -m sph3d --help` lists the commands, `validate dambreak
--size quick` finds the installed deck, its common pieces and the MARIN data
and runs (8 cm, 1.2 s: the front must reach H2, nothing lost), and `vtk`
converts that run's fluid dump. The staged package must not fall back on the
checkout: its examples path is the staged one (checked)."""

import json
import os
import subprocess
import sys

from conftest import ROOT


def test_install_into_staging_root(tmp_path):
    stage = tmp_path / "stage"
    p = subprocess.run(["make", "-s", "install", "DESTDIR=%s" % stage], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    pkgroot = stage / "usr" / "local" / "lib" / "python3" / "dist-packages"
    assert (pkgroot / "sph3d" / "libsph3d.so").is_file()
    assert (pkgroot / "sph3d" / "examples" / "dambreak" / "in.dambreak").is_file()
    assert (pkgroot / "sph3d" / "examples" / "common" / "tank_walls.lmp").is_file()
    assert (pkgroot / "sph3d" / "examples" / "hill" / "reference" / "reference.json").is_file()
    e = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SPH3D_LIBRARY")}
    e.update(PYTHONPATH=str(pkgroot), OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
             OMP_NUM_THREADS="1")
    work = tmp_path / "elsewhere"
    work.mkdir()
    run = lambda *a: subprocess.run([sys.executable, *a], cwd=work, env=e, capture_output=True, text=True)  # noqa
    h = run("-m", "sph3d", "--help")
    assert h.returncode == 0 and "validate" in h.stdout and "vtk" in h.stdout, h.stdout + h.stderr
    w = run("-c", "import sph3d.run as r, sph3d._library as l; print(r.EXAMPLES); print(l.library_path())")
    assert w.returncode == 0, w.stderr
    ex, lib = w.stdout.split()
    assert ex == str(pkgroot / "sph3d" / "examples") and lib == str(pkgroot / "sph3d" / "libsph3d.so"), w.stdout
    v = run("-m", "sph3d", "validate", "dambreak", "--size", "quick", "--np", "1", "--json", "s.json",
            "--plot", "s.png", "--workdir", "runs")
    assert v.returncode == 0, v.stdout[-2000:] + v.stderr[-2000:]
    res = json.loads((work / "s.json").read_text())
    assert res["H2"]["arrival"] is not None
    assert res["checks"]["fluid_count_min"] == res["checks"]["fluid_count_max"]
    dump = next((work / "runs").rglob("dambreak.fluid.dump"))
    c = run("-m", "sph3d", "vtk", str(dump), "vtk")
    assert c.returncode == 0, c.stderr
    assert any((work / "vtk").glob("*.pvd")) and any((work / "vtk").glob("*.vtu"))
