"""An isolated fluid blob (no walls, no gravity, random velocities) conserves
total momentum: the pair forces are antisymmetric, so the change per step is
round-off only, with fix sph3d/euler and with fix sph3d/verlet (its two half kicks are each
antisymmetric). Tolerance 1e-12 of the momentum scale sum(m |u|) after 1000
steps (measured: ~1e-15)."""

import numpy as np
import pytest

from conftest import SETUP


@pytest.mark.parametrize("form,summation,integrator", [("monaghan", "fast", "euler"), ("morris", "fast", "euler"),
                                                       ("monaghan", "ordered", "euler"), ("monaghan", "fast", "verlet"),
                                                       ("morris", "ordered", "verlet")])
def test_blob_momentum(lammps_instance, form, summation, integrator):
    L = lammps_instance
    L.commands_string(SETUP + f"""region box block -1 1 -1 1 -1 1
create_box 1 box
lattice sc 0.01
region blob sphere 0 0 0 0.05 units box
create_atoms 1 region blob
mass 1 1.0e-3
velocity all create 1.0 4928459 dist gaussian loop geom
set group all sph/rho 1000
displace_atoms all random 0.001 0.001 0.001 12345 units box
pair_style sph3d 0.012 viscosity {form} summation {summation}
pair_coeff 1 1 fluid 1000 10 7 1.0e-3
fix 1 all sph3d/{integrator}
timestep 2.0e-4
""")
    n = L.get_natoms()

    def momentum():
        v = np.array(L.numpy.extract_atom("v")[:n])
        return 1.0e-3 * v.sum(axis=0), 1.0e-3 * np.abs(v).sum()

    p0, scale = momentum()
    x0 = np.array(L.numpy.extract_atom("x")[:n])
    L.command("run 1000")
    p1, _ = momentum()
    x1 = np.array(L.numpy.extract_atom("x")[:n])
    assert np.max(np.abs(x1 - x0)) > 0.01  # the particles really moved (more than a spacing)
    assert np.max(np.abs(p1 - p0)) <= 1e-12 * scale
