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

Submodules: ``sph3d.run`` (run a deck with lmp/mpirun, with progress),
``sph3d.analysis`` (LAMMPS dumps through MDAnalysis), ``sph3d.reference``
(analytic channel solutions), ``sph3d.validate`` and the command line
``/usr/bin/python3 -m sph3d validate CASE ...``.
"""

from ._library import (attach, kernel_dw, kernel_d2w, kernel_dWdr, kernel_w, kernel_W,
                       library_path, load_library, sph3d_load, KERNEL_SUPPORT)
from .state import density, density_rate
from .run import run_deck

__all__ = ["attach", "sph3d_load", "library_path", "load_library", "kernel_w", "kernel_dw",
           "kernel_d2w", "kernel_W", "kernel_dWdr", "KERNEL_SUPPORT", "density", "density_rate",
           "run_deck"]
__version__ = "0.1.0"
