"""Two-, three- and four-particle configurations: forces and density rates of
pair_style sph3d equal an independent evaluation of Eqs. (2), (7), (8)
(tests/sph_reference.py) to 1e-12 relative to the largest value: the two only
differ by summation order and pow() vs products, i.e. by a few ulps."""

import numpy as np
import pytest

from sph_reference import forces

H = 0.03
TYPES = {1: ("fluid", 1000.0, 10.0, 7.0, 1.0e-3, 2.7e-5),
         2: ("fluid", 1100.0, 12.0, 7.0, 4.0e-3, 3.1e-5),
         3: ("wall", 1000.0, 10.0, 7.0, 0.0, 2.9e-5),
         4: ("fictitious", 1000.0, 11.0, 3.0, 0.0, 2.5e-5)}

CASES = {
    "two fluid": [(1, (0.0, 0.0, 0.0), (0.1, -0.2, 0.05), 1003.0),
                  (2, (0.021, 0.013, -0.008), (-0.3, 0.1, 0.0), 1098.0)],
    "three with wall": [(1, (0.0, 0.0, 0.0), (0.1, -0.2, 0.05), 1003.0),
                        (1, (0.017, -0.011, 0.02), (0.0, 0.4, -0.1), 996.0),
                        (3, (0.01, 0.0, -0.025), (0.0, 0.0, 0.0), 1010.0)],
    # two boundary particles within the support of each other, moving apart:
    # their pair must contribute nothing (never computed)
    "four with wall pair": [(1, (0.0, 0.0, 0.03), (0.2, 0.0, -0.3), 1001.0),
                            (2, (0.02, 0.01, 0.035), (0.0, 0.1, 0.0), 1099.0),
                            (3, (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), 1005.0),
                            (4, (0.012, 0.0, -0.01), (-0.5, 0.0, 0.0), 1002.0)],
}


def run_case(L, parts, form, with_fix, newton, summation="fast", extra=""):
    cmds = f"""
units si
atom_style sph3d
atom_modify map array
newton {newton}
boundary f f f
comm_modify vel yes
region box block -0.2 0.2 -0.2 0.2 -0.2 0.2
create_box 4 box
"""
    for k, (t, x, v, rho) in enumerate(parts, 1):
        cmds += f"create_atoms {t} single {x[0]} {x[1]} {x[2]} units box\n"
        cmds += f"set atom {k} vx {v[0]} vy {v[1]} vz {v[2]} sph/rho {rho}\n"
    for t, (kind, rho0, c0, g, nu, m) in TYPES.items():
        cmds += f"mass {t} {m}\n"
    # intrusion ignore: a random cloud, fluid particles amid fictitious ones
    cmds += f"pair_style sph3d {H} viscosity {form} summation {summation} intrusion ignore {extra}\n"
    for t, (kind, rho0, c0, g, nu, m) in TYPES.items():
        extra = f" {nu}" if kind == "fluid" else ""
        cmds += f"pair_coeff {t} {t} {kind} {rho0} {c0} {g}{extra}\n"
    if with_fix:
        cmds += "fix 1 all sph3d/euler\n"
    cmds += "run 0\n"
    L.commands_string(cmds)
    n = L.get_natoms()
    ids = L.numpy.extract_atom("id")[:n]
    order = np.argsort(ids)
    f = np.array(L.numpy.extract_atom("f")[:n])[order]
    drho = np.array(L.numpy.extract_atom("drho")[:n])[order]
    return f, drho


def reference(parts, **kw):
    """tests/sph_reference.forces for a case's particles and the TYPES table."""
    per = lambda k: {t: TYPES[t][k] for t in TYPES}  # noqa: E731
    fluid = {t: TYPES[t][0] == "fluid" for t in TYPES}
    x, v = np.array([p[1] for p in parts]), np.array([p[2] for p in parts])
    rho, types = np.array([p[3] for p in parts]), [p[0] for p in parts]
    return forces(x, v, rho, types, per(5), fluid, per(1), per(2), per(3), per(4), H, **kw)


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("form", ["monaghan", "morris"])
@pytest.mark.parametrize("with_fix,newton,summation", [(False, "on", "fast"), (True, "on", "fast"),
                                                       (True, "off", "fast"), (False, "on", "ordered"),
                                                       (True, "on", "ordered")])
def test_small_configurations(lammps_instance, case, form, with_fix, newton, summation):
    parts = CASES[case]
    f, drho = run_case(lammps_instance, parts, form, with_fix, newton, summation)
    fr, dr = reference(parts, form=form)
    assert np.max(np.abs(fr)) > 0 and np.max(np.abs(dr)) > 0
    assert np.max(np.abs(f - fr)) <= 1e-12 * np.max(np.abs(fr))
    assert np.max(np.abs(drho - dr)) <= 1e-12 * np.max(np.abs(dr))
    if case == "four with wall pair":
        # the boundary particles' drho comes from fluid neighbours only
        assert dr[2] != 0.0 and dr[3] != 0.0


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("alpha,delta", [(0.05, 0.0), (0.0, 0.1), (0.05, 0.1)])
@pytest.mark.parametrize("with_fix,summation", [(False, "fast"), (True, "fast"), (True, "ordered")])
def test_stabilisation_terms(lammps_instance, case, alpha, delta, with_fix, summation):
    """pair_style sph3d avisc/ddiff against the same reference with those terms."""
    parts = CASES[case]
    f, drho = run_case(lammps_instance, parts, "monaghan", with_fix, "on", summation,
                       extra="avisc %g ddiff %g" % (alpha, delta))
    fr, dr = reference(parts, alpha=alpha, delta=delta)
    f0, d0 = reference(parts)
    # the options change the answer (so the comparison below tests them) ...
    if alpha > 0:
        assert np.max(np.abs(fr - f0)) > 1e-6 * np.max(np.abs(f0))
    if delta > 0 and case != "four with wall pair":
        assert np.max(np.abs(dr - d0)) > 1e-6 * np.max(np.abs(d0))
    # ... and equal the reference to round-off
    assert np.max(np.abs(f - fr)) <= 1e-12 * np.max(np.abs(fr))
    assert np.max(np.abs(drho - dr)) <= 1e-12 * np.max(np.abs(dr))


# below rho0 (negative pressures): one fluid particle pulled by the wall, the other pushed
TENSION = [(1, (0.0, 0.0, 0.0), (0.1, -0.2, 0.05), 990.0),
           (1, (0.017, -0.011, 0.02), (0.0, 0.4, -0.1), 1012.0),
           (3, (0.01, 0.0, -0.025), (0.0, 0.0, 0.0), 995.0)]


@pytest.mark.parametrize("with_fix,summation", [(False, "fast"), (True, "fast"), (True, "ordered")])
def test_wallpull_no(lammps_instance, with_fix, summation):
    """wallpull no: a fluid-boundary pair's pressure term with p_a + p_b floored
    at 0 (the wall pushes, never pulls); the fluid-fluid pair as before."""
    f, drho = run_case(lammps_instance, TENSION, "monaghan", with_fix, "on", summation, extra="wallpull no")
    fr, dr = reference(TENSION, nopull=True)
    f0, _ = reference(TENSION)
    assert np.max(np.abs(fr - f0)) > 1e-3 * np.max(np.abs(f0))      # the floor acts on this case
    assert np.max(np.abs(f - fr)) <= 1e-12 * np.max(np.abs(fr))
    assert np.max(np.abs(drho - dr)) <= 1e-12 * np.max(np.abs(dr))


@pytest.mark.parametrize("form", ["ddiff_form fourtakas", ""])
@pytest.mark.parametrize("case", ["two fluid", "three with wall"])
@pytest.mark.parametrize("with_fix,summation", [(False, "fast"), (True, "fast"), (True, "ordered")])
def test_hydrostatic_diffusion(lammps_instance, case, with_fix, summation, form):
    """ddiff_form fourtakas: the gravity of the deck's fix gravity (tilted here, so
    that every component counts) enters the diffusion as the reference says; with a
    fix gravity it is also the form taken when ddiff_form is not given."""
    parts = CASES[case]
    g = np.array([1.0, -2.0, -9.0])
    # fix gravity takes a magnitude and a direction; its vector is their product (to round-off)
    fixline = "fix g all gravity %.17g vector %.17g %.17g %.17g" % (np.linalg.norm(g), *(g / np.linalg.norm(g)))
    f, drho = run_case(lammps_instance, parts, "monaghan", with_fix, "on", summation,
                       extra="ddiff 0.1 %s\n" % form + fixline)
    dr_h = reference(parts, delta=0.1, gravity=g)[1]
    dr_m = reference(parts, delta=0.1)[1]
    assert np.max(np.abs(dr_h - dr_m)) > 1e-6 * np.max(np.abs(dr_m))    # gravity changes the rates
    assert np.max(np.abs(drho - dr_h)) <= 1e-12 * np.max(np.abs(dr_h))
