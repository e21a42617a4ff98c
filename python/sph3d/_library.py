"""Finding libsph3d.so and attaching it to a LAMMPS instance."""

import ctypes
import os
from pathlib import Path

_HERE = Path(__file__).resolve().parent
_lib = None


def library_path():
    """Path of libsph3d.so: $SPH3D_LIBRARY, else beside this package (installed),
    else the build/ folder of the checkout this package lives in."""
    env = os.environ.get("SPH3D_LIBRARY")
    candidates = [Path(env)] if env else []
    candidates += [_HERE / "libsph3d.so", _HERE.parent.parent / "build" / "libsph3d.so"]
    for c in candidates:
        if c.is_file():
            return c
    raise FileNotFoundError(
        "libsph3d.so not found (looked at: %s); build it with 'make build' or set SPH3D_LIBRARY"
        % ", ".join(str(c) for c in candidates))


def load_library():
    """The loaded library (ctypes.CDLL), loaded once."""
    global _lib
    if _lib is None:
        lib = ctypes.CDLL(str(library_path()), mode=ctypes.RTLD_GLOBAL)
        lib.sph3d_attach.argtypes = [ctypes.c_void_p]
        lib.sph3d_attach.restype = ctypes.c_int
        for name in ("sph3d_kernel_w", "sph3d_kernel_dw", "sph3d_kernel_d2w"):
            getattr(lib, name).argtypes = [ctypes.c_double]
            getattr(lib, name).restype = ctypes.c_double
        for name in ("sph3d_kernel_W", "sph3d_kernel_dWdr"):
            getattr(lib, name).argtypes = [ctypes.c_double, ctypes.c_double]
            getattr(lib, name).restype = ctypes.c_double
        lib.sph3d_kernel_support.restype = ctypes.c_double
        lib.sph3d_lammps_version.restype = ctypes.c_char_p
        _lib = lib
    return _lib


def _address(lmp):
    """The LAMMPS* of a lammps object, a PyCapsule (python ... SELF) or an int."""
    if hasattr(lmp, "lmp"):            # lammps.lammps instance
        lmp = lmp.lmp
    if isinstance(lmp, ctypes.c_void_p):
        return lmp.value
    if isinstance(lmp, int):
        return lmp
    if type(lmp).__name__ == "PyCapsule":
        get = ctypes.pythonapi.PyCapsule_GetPointer
        get.restype = ctypes.c_void_p
        get.argtypes = [ctypes.py_object, ctypes.c_char_p]
        return get(lmp, None)
    raise TypeError("sph3d.attach: expected a lammps instance, a PyCapsule or an address, got %r" % (lmp,))


def attach(lmp):
    """Register atom_style sph3d, pair_style sph3d and the sph3d fixes with this
    LAMMPS instance. Harmless when called again. Returns the number of styles."""
    addr = _address(lmp)
    if not addr:
        raise ValueError("sph3d.attach: null LAMMPS handle")
    return load_library().sph3d_attach(addr)


def sph3d_load(lmp_capsule):
    """For the deck preamble: python sph3d_load input 1 SELF format p here "from sph3d import sph3d_load"."""
    attach(lmp_capsule)


KERNEL_SUPPORT = 2.5


def kernel_w(q):
    """Dimensionless M5 shape w(q)."""
    return load_library().sph3d_kernel_w(q)


def kernel_dw(q):
    return load_library().sph3d_kernel_dw(q)


def kernel_d2w(q):
    return load_library().sph3d_kernel_d2w(q)


def kernel_W(r, h):
    """3-D kernel W(r, h) as used by pair_style sph3d."""
    return load_library().sph3d_kernel_W(r, h)


def kernel_dWdr(r, h):
    return load_library().sph3d_kernel_dWdr(r, h)
