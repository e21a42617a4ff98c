"""The peer of the benchmarks (LAMMPS's SPH package, built by bench/peer/build.sh):
attaching it to a LAMMPS instance, and converting SPH3D data files for it."""

import ctypes
import subprocess
from pathlib import Path

HERE = Path(__file__).resolve().parent
from sph3d._library import _address

_lib = None


def library_path():
    """Builds the peer on first use (a few seconds) and returns its path."""
    out = subprocess.run(["bash", str(HERE / "peer" / "build.sh")], check=True,
                         capture_output=True, text=True).stdout.split()
    return out[-1]


def peer_load(lmp_capsule):
    """For the deck preamble: python peer_load input 1 SELF format p here "from lammps_sph_peer import peer_load"."""
    global _lib
    if _lib is None:
        _lib = ctypes.CDLL(library_path(), mode=ctypes.RTLD_GLOBAL)
        _lib.sphpeer_attach.argtypes = [ctypes.c_void_p]
        _lib.sphpeer_attach.restype = ctypes.c_int
    _lib.sphpeer_attach(_address(lmp_capsule))


def convert_data(src, dst):
    """An SPH3D data file (atom_style sph3d: id type rho x y z) as an atom_style
    sph one (id type rho esph cv x y z), internal energy 0 and cv 1: the same
    particles, positions, velocities and densities."""
    lines = Path(src).read_text().splitlines()
    out, section = [], None
    for line in lines:
        w = line.split()
        if w and w[0] in ("Atoms", "Velocities", "Masses"):
            section = w[0]
            out.append("Atoms # sph" if section == "Atoms" else line)
            continue
        if section == "Atoms" and len(w) >= 6:
            line = " ".join(w[:3] + ["0", "1"] + w[3:])
        out.append(line)
    Path(dst).write_text("\n".join(out) + "\n")
