"""The virial of pair_style sph3d, as LAMMPS's compute pressure reads it.

- On the small configurations of test_pair_small (no periodic images), the
  virial pressure equals sum_i x_i . f_i / (3 V) from the independent numpy
  forces (for pair forces f_ji = -f_ij that sum is the pairs' r_ij . f_ij,
  central or not: the Morris form's viscous force is not central), to 1e-12.
- A periodic simple cubic lattice at rest at a uniform density rho != rho0
  reads, from the virial alone, the EOS pressure p(rho) of Eq. (2) times
  (rho0/rho)^2 S/3, S = -sum_b dr^3 W'(r_b) r_b over the lattice neighbours:
  the SPH pressure term's sum r . grad W, which is exactly -3 in the continuum
  (integration by parts). On the lattice at h/dr = 1.2 S/3 differs from 1 by
  its lattice error only, and the virial must equal that to 1e-10; with
  mass = rho0 dr^3 the factor (rho0/rho)^2 is the particles' volume m/rho
  against the lattice cell's.
- With newton on the global virial is LAMMPS's F.r sum (init_style), so it
  holds every force the pair puts in f, the transport term's too; the same
  holds per pair on the ordered list (a free cluster, both summations)."""

import itertools

import numpy as np
import pytest

from sph_reference import SIGMA3, dw
from test_pair_small import CASES, TYPES, reference, run_case

BOX = 0.4 ** 3    # run_case's box


def virial_pressure(L):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR
    return L.numpy.extract_compute("pv", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("form", ["monaghan", "morris"])
def test_virial_of_small_configurations(lammps_instance, case, form):
    parts = CASES[case]
    run_case(lammps_instance, parts, form, True, "on",
             extra="\ncompute pv all pressure NULL virial\nthermo_style custom step c_pv")
    fr, _ = reference(parts, form=form)
    x = np.array([p[1] for p in parts])
    want = np.sum(x * fr) / (3.0 * BOX)
    got = virial_pressure(lammps_instance)
    assert want != 0.0
    assert abs(got - want) <= 1e-12 * np.max(np.abs(x * fr)) / (3.0 * BOX), (got, want)


def test_box_at_rest_reads_the_eos_pressure(lammps_instance):
    dr, hfac, rho0, c0, gamma, rho = 0.01, 1.2, 1000.0, 10.0, 7.0, 1005.0
    h = hfac * dr
    L = lammps_instance
    L.commands_string(f"""
units si
atom_style sph3d
atom_modify map array
boundary p p p
comm_modify vel yes
lattice sc {dr} origin 0.5 0.5 0.5
region box block 0 0.1 0 0.1 0 0.1 units box
create_box 1 box
create_atoms 1 box
mass 1 {rho0 * dr ** 3}
set group all sph/rho {rho}
pair_style sph3d {h}
pair_coeff 1 1 fluid {rho0} {c0} {gamma} 1e-3
compute pv all pressure NULL virial
thermo_style custom step c_pv
run 0
""")
    n = int(np.ceil(2.5 * hfac))
    S = 0.0
    for i, j, k in itertools.product(range(-n, n + 1), repeat=3):
        r = dr * np.sqrt(i * i + j * j + k * k)
        if 0 < r < 2.5 * h:
            S -= dr ** 3 * SIGMA3 * dw(r / h) / h ** 4 * r
    B = rho0 * c0 ** 2 / gamma
    p = B * ((rho / rho0) ** gamma - 1.0)
    want = p * (rho0 / rho) ** 2 * S / 3.0
    print("S/3 = %.10f, p = %.6g Pa, virial pressure %.10g Pa, predicted %.10g Pa" % (
        S / 3, p, virial_pressure(L), want))
    assert abs(S / 3.0 - 1.0) < 0.05            # the lattice sum is near its continuum value
    assert virial_pressure(L) == pytest.approx(want, rel=1e-10)


@pytest.mark.parametrize("summation", ["fast", "ordered"])
def test_virial_holds_every_force_of_the_pair(lammps_instance, summation):
    """A free stirred cluster with the transport velocity on (its term is a pair force along u, not
    central): after a few steps the virial pressure equals sum_i x_i . f_i / (3 V) over the forces
    LAMMPS holds (no other fix adds any; no periodic images, so the sum is the pairs' r_ij . f_ij).
    With summation ordered the virial is tallied per pair: before the transport term was tallied
    there too, the ordered case failed here (the term was in f but not in the virial); with newton on
    LAMMPS's F.r sum takes every force in f. Tolerance 1e-10 of sum |x . f|: summation order only."""
    L = lammps_instance
    dr, h, side = 0.01, 0.012, 0.06
    L.commands_string(f"""
units si
atom_style sph3d
atom_modify map array
boundary f f f
comm_modify vel yes
region box block -0.2 0.2 -0.2 0.2 -0.2 0.2 units box
create_box 1 box
lattice sc {dr} origin 0.5 0.5 0.5
region cube block 0 {side} 0 {side} 0 {side} units box
create_atoms 1 region cube
mass 1 {1000.0 * dr ** 3}
set group all sph/rho 1003.0
velocity all create 1.0 4411 dist gaussian loop geom
displace_atoms all random {0.2 * dr} {0.2 * dr} {0.2 * dr} 8121 units box
pair_style sph3d {h} transport 2000 summation {summation}
pair_coeff 1 1 fluid 1000.0 10.0 7 1.0e-4
neighbor {0.3 * h} bin
fix 1 all sph3d/euler
timestep {0.4 * h / 10.0}
compute pv all pressure NULL virial
thermo_style custom step c_pv
thermo 5
run 5
""")
    n = L.get_natoms()
    x = np.array(L.numpy.extract_atom("x")[:n])
    f = np.array(L.numpy.extract_atom("f")[:n])
    want = np.sum(x * f) / (3.0 * BOX)
    got = virial_pressure(L)
    scale = np.sum(np.abs(x * f)) / (3.0 * BOX)
    assert abs(got - want) <= 1e-10 * scale, (got, want, scale)
