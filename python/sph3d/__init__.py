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

Submodules: ``sph3d.run`` (the one runner: a deck with lmp/mpirun, with
progress), ``sph3d.lammps_log`` (the one log reader: thermo tables, loop
times), ``sph3d.provenance`` (machine, date, versions, flags of a result),
``sph3d.analysis`` (LAMMPS dumps through MDAnalysis), ``sph3d.reference``
(analytic channel solutions), ``sph3d.cases`` (a module per validation case,
each with its constants), ``sph3d.validate`` (their table) and the command
line ``/usr/bin/python3 -m sph3d validate CASE ...``; ``sph3d.scene`` and
``sph3d.vtk`` (scenes from a TOML file, dumps to ParaView).
"""

from ._library import (attach, kernel_dw, kernel_d2w, kernel_dWdr, kernel_w, kernel_W,
                       library_path, load_library, sph3d_load, KERNEL_SUPPORT)
from .state import density, density_rate
from .run import run_deck

__all__ = ["attach", "sph3d_load", "library_path", "load_library", "kernel_w", "kernel_dw",
           "kernel_d2w", "kernel_W", "kernel_dWdr", "KERNEL_SUPPORT", "density", "density_rate",
           "run_deck"]
__version__ = "0.1.0"
