"""Shared helpers: real Debian lmp / Open MPI / python3-lammps runs, no mocks."""

import os
from pathlib import Path

import pytest

import sph3d    # installed into .venv by make setup (pyproject.toml)

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

PREAMBLE = ('python sph3d_load input 1 SELF format p here "from sph3d import sph3d_load"\n'
            'python sph3d_load invoke\n')
# the first lines of a small SPH3D deck of the tests (then the region of the box)
SETUP = "units si\natom_style sph3d\natom_modify map array\nboundary f f f\ncomm_modify vel yes\n"


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT / "python") + os.pathsep + e.get("PYTHONPATH", "")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    e.setdefault("OMP_NUM_THREADS", "1")
    return e


def run_lmp(deck, cwd, np_=1, vars_=None, check=True, timeout=900):
    """Run the stock lmp on a deck file (Path) or deck text (str) in cwd, through
    the package's one runner (sph3d.run.run_deck); a failure with check fails the test."""
    from sph3d.run import run_deck
    try:
        return run_deck(deck, cwd, vars_, nprocs=np_, progress=False, check=check, timeout=timeout,
                        echo="none", env=env())
    except RuntimeError as e:
        raise AssertionError(str(e))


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
