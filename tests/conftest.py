"""Shared helpers: real Debian lmp / Open MPI / python3-lammps runs, no mocks."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
sys.path.insert(0, str(ROOT / "python"))

import sph3d  # noqa: E402

PREAMBLE = ('python sph3d_load input 1 SELF format p here "from sph3d import sph3d_load"\n'
            'python sph3d_load invoke\n')


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT / "python") + os.pathsep + e.get("PYTHONPATH", "")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    e.setdefault("OMP_NUM_THREADS", "1")
    return e


def run_lmp(deck, cwd, np_=1, vars_=None, check=True, timeout=900):
    """Run the stock lmp on a deck file (Path) or deck text (str) in cwd."""
    cwd = Path(cwd)
    if isinstance(deck, str):
        path = cwd / "in.test"
        path.write_text(deck)
        deck = path
    cmd = ["lmp", "-in", str(deck), "-log", str(cwd / "log.lammps"), "-echo", "none"]
    for k, v in (vars_ or {}).items():
        cmd += ["-var", k, str(v)]
    if np_ > 1:
        cmd = ["mpirun", "-np", str(np_), "--oversubscribe", "--bind-to", "none"] + cmd
    p = subprocess.run(cmd, cwd=cwd, env=env(), capture_output=True, text=True, timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError("lmp failed (rc=%d):\n%s\n%s" % (p.returncode, p.stdout[-4000:], p.stderr[-4000:]))
    return p


def read_dump_last(path):
    """The last frame of a LAMMPS text dump at full precision, sorted by id."""
    from sph3d.analysis import read_dump_exact
    return read_dump_exact(path)


@pytest.fixture
def lammps_instance():
    """An in-process LAMMPS with SPH3D attached (valid input only: errors end the process)."""
    from lammps import lammps
    L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    sph3d.attach(L)
    yield L
    L.close()
