"""SPH3D: 3-D weakly compressible SPH styles for the LAMMPS that Debian ships.

Attach the styles to a LAMMPS instance, then use them in commands::

    from lammps import lammps
    import sph3d
    L = lammps(cmdargs=["-log", "none"])
    sph3d.attach(L)
    L.command("atom_style sph3d")

A deck run by the stock ``lmp`` attaches them with its first two lines::

    python sph3d_load input 1 SELF format p here "from sph3d import sph3d_load"
    python sph3d_load invoke
"""

from ._library import (attach, kernel_dw, kernel_d2w, kernel_dWdr, kernel_w, kernel_W,
                       library_path, load_library, sph3d_load, KERNEL_SUPPORT)
from .state import density, density_rate

__all__ = ["attach", "sph3d_load", "library_path", "load_library", "kernel_w", "kernel_dw",
           "kernel_d2w", "kernel_W", "kernel_dWdr", "KERNEL_SUPPORT", "density", "density_rate"]
__version__ = "0.1.0"
