"""Bad input ends the run with a LAMMPS error that names the style and the
argument (checked in a subprocess: errors end the process in this build),
never a crash, a NaN or a silent default."""

import struct

import pytest

from conftest import PREAMBLE, run_lmp

BASE = PREAMBLE + """units si
atom_style {atom_style}
boundary {boundary}
comm_modify vel {ghostvel}
region box block 0 {L} 0 {L} 0 {L}
create_box 2 box
create_atoms 1 single 0.5 0.5 0.5 units box
create_atoms 2 single 0.52 0.5 0.5 units box
mass * {mass}
{pair_style}
{coeffs}
{extra}
run 0
"""

GOOD = dict(atom_style="sph3d", boundary="f f f", ghostvel="yes", L=1.0, mass=1e-3,
            pair_style="pair_style sph3d 0.03",
            coeffs="pair_coeff 1 1 fluid 1000 10 7 1e-6\npair_coeff 2 2 wall 1000 10 7", extra="")

CASES = [
    # pair_style arguments
    (dict(pair_style="pair_style sph3d"), "pair_style sph3d command: expected the smoothing length h"),
    (dict(pair_style="pair_style sph3d 0"), "pair_style sph3d: smoothing length h must be > 0, got 0"),
    (dict(pair_style="pair_style sph3d -0.1"), "smoothing length h must be > 0, got -0.1"),
    (dict(pair_style="pair_style sph3d 0.03 kvisc 0"), "pair_style sph3d: kvisc must be > 0 or lattice, got 0"),
    (dict(pair_style="pair_style sph3d 0.03 eta -1"), "pair_style sph3d: eta must be > 0, got -1"),
    (dict(pair_style="pair_style sph3d 0.03 viscosity lucy"), "viscosity must be monaghan or morris, got 'lucy'"),
    (dict(pair_style="pair_style sph3d 0.03 bogus 1"), "pair_style sph3d: unknown keyword 'bogus'"),
    (dict(pair_style="pair_style sph3d 0.03 simd sse9"),
     "pair_style sph3d: simd must be auto, portable, avx2 or avx512, got 'sse9'"),
    (dict(pair_style="pair_style sph3d 0.03 summation random"), "summation must be fast or ordered, got 'random'"),
    (dict(pair_style="pair_style sph3d 0.03 background -1"), "background pressure must be >= 0, got -1"),
    (dict(pair_style="pair_style sph3d 0.03 avisc -0.1"), "pair_style sph3d: avisc alpha must be >= 0, got -0.1"),
    (dict(pair_style="pair_style sph3d 0.03 ddiff -1"), "pair_style sph3d: ddiff delta must be >= 0, got -1"),
    (dict(pair_style="pair_style sph3d 0.03 kvisc"), "pair_style sph3d: keyword 'kvisc' needs a value"),
    (dict(pair_style="pair_style sph3d 0.03 ddiff 0.1 ddiff_form antuono"),
     "pair_style sph3d: ddiff_form must be molteni or fourtakas, got 'antuono'"),
    (dict(pair_style="pair_style sph3d 0.03 wall free"), "pair_style sph3d: wall must be noslip or slip, got 'free'"),
    (dict(pair_style="pair_style sph3d 0.03 viscosity morris kvisc 16"),
     "pair_style sph3d: kvisc sets K of viscosity monaghan; viscosity morris has no K"),
    (dict(extra="change_box all triclinic"), "pair_style sph3d supports orthogonal boxes only; this box is triclinic"),
    (dict(pair_style="pair_style sph3d 0.03 walltension 1"), "pair_style sph3d: walltension must be no or yes, got '1'"),
    (dict(pair_style="pair_style sph3d 0.03 wallpull off"), "pair_style sph3d: wallpull must be yes or no, got 'off'"),
    (dict(pair_style="pair_style sph3d 0.03 wallrho mirror"), "pair_style sph3d: wallrho must be continuity or extrapolate, got 'mirror'"),
    (dict(pair_style="pair_style sph3d 0.03 cavitation 100"),
     "pair_style sph3d: cavitation pressure 100 must lie in (-14285.7, 0] for fluid type 1"),
    (dict(pair_style="pair_style sph3d 0.03 cavitation -2e4"),
     "pair_style sph3d: cavitation pressure -20000 must lie in (-14285.7, 0] for fluid type 1"),
    (dict(pair_style="pair_style sph3d 0.03 cavitation inf"), "Expected floating point parameter instead of 'inf'"),
    (dict(pair_style="pair_style sph3d 0.03 cavitation"), "pair_style sph3d: keyword 'cavitation' needs a value"),
    # pair_coeff arguments
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7"), "pair_coeff sph3d: kind fluid takes 7 arguments"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7 1e-6 3"), "pair_coeff sph3d: kind fluid takes 7 arguments"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7 1e-6\npair_coeff 2 2 wall 1000 10 7 1e-6"),
     "pair_coeff sph3d: kind wall takes 6 arguments"),
    (dict(coeffs="pair_coeff 1 1 water 1000 10 7 1e-6"), "unknown particle kind 'water'"),
    (dict(coeffs="pair_coeff 1 1 fluid 0 10 7 1e-6"), "pair_coeff sph3d: rho0 must be > 0, got 0"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 -5 7 1e-6"), "pair_coeff sph3d: c0 must be > 0, got -5"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 0 1e-6"), "pair_coeff sph3d: gamma must be > 0, got 0"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7 -1"), "pair_coeff sph3d: nu must be >= 0, got -1"),
    (dict(coeffs="pair_coeff 1 2 fluid 1000 10 7 1e-6"), "coefficients are per type, give the same type twice"),
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7 1e-6"), "pair_style sph3d: type 2 has no pair_coeff"),
    (dict(coeffs="pair_coeff 1 1 wall 1000 10 7\npair_coeff 2 2 wall 1000 10 7"), "no type is declared fluid"),
    # masses: the mass command rejects non-positive values itself
    (dict(mass="0"), "Invalid mass value"),
    (dict(mass="-1"), "Invalid mass value"),
    # cutoff against the box, per-particle state, ghost velocities
    (dict(boundary="p p p", L=0.05), "cutoff 2.5h + skin = 0.076 is not smaller than the periodic box length 0.05 in x"),
    (dict(atom_style="atomic"), "pair_style sph3d requires per-particle density and its rate: use atom_style sph3d"),
    (dict(ghostvel="no"), "pair_style sph3d needs the velocities of ghost particles: add 'comm_modify vel yes'"),
    (dict(extra="set atom 1 sph/rho -5"), "pair_style sph3d: 1 particles have a negative or non-finite density"),
    # the integrator
    (dict(extra="fix 1 all sph3d/euler 1"), "fix sph3d/euler takes no arguments after the group"),
    (dict(pair_style="pair_style zero 0.1", coeffs="pair_coeff * *", extra="fix 1 all sph3d/euler"),
     "fix sph3d/euler requires pair_style sph3d"),
    # its guards: a fluid particle past a fixed face of the box, or with a non-finite state
    (dict(extra="set atom 1 vx 1.0e4\nfix 1 all sph3d/euler\ntimestep 0.001\nrun 2"),
     "fix sph3d/euler: fluid particle 1 left the box at step 1, t = 0.001: x = (10.5, 0.5, 0.5)"),
    (dict(extra="set atom 1 vz -1.0e308\nfix 1 all sph3d/euler\ntimestep 10\nrun 2"),
     "fix sph3d/euler: fluid particle 1 has a non-finite position, velocity or density at step 1"),
    # one integrator a particle: a second fix sph3d/euler, or LAMMPS's own on the same fluid particles
    (dict(extra="fix 1 all sph3d/euler\nfix 2 all sph3d/euler"),
     "fix 2: fix 1 already integrates the densities and positions of pair_style sph3d: one SPH3D integrator a run"),
    (dict(extra="fix 1 all sph3d/euler\nfix 2 all nve"),
     "fix sph3d/euler: fix 2 (nve) also integrates 1 of its fluid particles: they would move twice a step"),
    # a moving-wall group that holds fluid particles too (fix move must move boundary particles only)
    (dict(extra="fix 1 all sph3d/euler\nfix 2 all move linear 1 0 0 units box"),
     "fix sph3d/euler: fix 2 (move) also integrates 1 of its fluid particles: they would move twice a step"),
    # the density diffusion beyond its explicit limit delta dt c0/h <= 0.42 (docs/pair_sph3d.md)
    (dict(pair_style="pair_style sph3d 0.03 ddiff 50", extra="timestep 0.003"),
     "pair_style sph3d: ddiff 50 with timestep (dt c0/h = 1) is beyond the density diffusion's explicit limit "
     "ddiff dt c0/h <= 0.422"),
    (dict(pair_style="pair_style sph3d 0.03 ddiff 2", extra="fix 1 all sph3d/dt"),
     "pair_style sph3d: ddiff 2 with fix sph3d/dt's largest step (dt c0/h = 0.4) is beyond the density diffusion's "
     "explicit limit"),
    # the adaptive time step
    (dict(extra="fix 1 all sph3d/dt cfl 0"), "fix sph3d/dt: cfl must be > 0, got 0"),
    (dict(extra="fix 1 all sph3d/dt visc -1"), "fix sph3d/dt: visc must be > 0, got -1"),
    (dict(extra="fix 1 all sph3d/dt courant 0.3"), "fix sph3d/dt: unknown keyword 'courant'"),
    (dict(extra="fix 1 all sph3d/dt force"), "fix sph3d/dt: keyword 'force' needs a value"),
    (dict(extra="fix 1 all sph3d/dt min 1e-3 max 1e-4"), "fix sph3d/dt: min 0.001 is larger than max 0.0001"),
    (dict(extra="group w type 2\nfix 1 w sph3d/dt"), "fix sph3d/dt: group w has no fluid particle"),
    (dict(pair_style="pair_style zero 0.1", coeffs="pair_coeff * *", extra="fix 1 all sph3d/dt"),
     "fix sph3d/dt requires pair_style sph3d"),
    # the flow-rate forcing
    (dict(extra="fix 1 all sph3d/flowrate x"), "fix sph3d/flowrate: expected fix ID group sph3d/flowrate"),
    (dict(extra="fix 1 all sph3d/flowrate w 1.0"), "fix sph3d/flowrate: direction must be x, y or z, got 'w'"),
    (dict(extra="fix 1 all sph3d/flowrate x 0"), "fix sph3d/flowrate: target bulk velocity U0 must be > 0, got 0"),
    (dict(extra="fix 1 all sph3d/flowrate x 1 relax 2"), "fix sph3d/flowrate: relax must be in (0, 1], got 2"),
    (dict(extra="fix 1 all sph3d/flowrate x 1 smooth 0"), "fix sph3d/flowrate: smooth must be in (0, 1], got 0"),
    (dict(extra="fix 1 all sph3d/flowrate x 1 gain 1"), "fix sph3d/flowrate: unknown keyword 'gain'"),
    (dict(extra="group w type 2\nfix 1 w sph3d/flowrate x 1"), "fix sph3d/flowrate: group w has no fluid particle"),
    (dict(extra="fix 1 all sph3d/flowrate y 1"), "fix sph3d/flowrate: the box is not periodic in y"),
    (dict(pair_style="pair_style zero 0.1", coeffs="pair_coeff * *", extra="fix 1 all sph3d/flowrate x 1"),
     "fix sph3d/flowrate requires pair_style sph3d"),
    # probes
    (dict(extra="compute p all sph3d/probe"), "compute sph3d/probe: give at least one 'height x y' or 'pressure x y z'"),
    (dict(extra="compute p all sph3d/probe height 0.5"), "compute sph3d/probe: 'height' needs x y"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5"), "compute sph3d/probe: 'pressure' needs x y z"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 zrange 1 0"), "compute sph3d/probe: zrange needs zlo < zhi"),
    (dict(extra="compute p all sph3d/probe depth 0.5 0.5"), "compute sph3d/probe: unknown keyword 'depth'"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 mode median"),
     "compute sph3d/probe: mode must be integral or top, got 'median'"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 mode"), "compute sph3d/probe: 'mode' needs integral or top"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 0.5 extrapolate linear"),
     "compute sph3d/probe: extrapolate must be hydrostatic or dynamic, got 'linear'"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 disc 0.01 1 0 0"),
     "compute sph3d/probe: 'disc' follows the 'pressure x y z' it applies to (once)"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 0.5 disc 0.01 1 0"), "compute sph3d/probe: 'disc' needs D nx ny nz"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 0.5 disc -0.01 1 0 0"),
     "compute sph3d/probe: disc diameter must be > 0, got -0.01"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 0.5 disc 0.01 0 0 0"),
     "compute sph3d/probe: disc normal must not be zero"),
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 1.5"),
     "compute sph3d/probe: pressure probe 1 at z = 1.5 is outside the box (0 to 1)"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 height -0.2 0.5"),
     "compute sph3d/probe: height probe 2 at x = -0.2 is outside the box (0 to 1)"),
    (dict(extra="lattice sc 0.01\nregion s block 0.1 0.3 0.1 0.3 0.1 0.3 units box\ncreate_atoms 2 region s\n"
                "compute p all sph3d/probe pressure 0.5 0.5 0.5 pressure 0.2 0.2 0.2\nthermo_style custom step c_p[1]"),
     "compute sph3d/probe: pressure probe 2 at (0.2, 0.2, 0.2) is inside a solid"),
    (dict(pair_style="pair_style zero 0.1", coeffs="pair_coeff * *",
          extra="compute p all sph3d/probe height 0.5 0.5\nthermo_style custom step c_p[1]"),
     "compute sph3d/probe requires pair_style sph3d"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file out.txt"), "fix sph3d/sample: keyword 'file' needs a name and values"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file out.txt x"), "fix sph3d/sample: 'file' needs values"),
    # output at physical times
    (dict(extra="fix 1 all sph3d/sample"), "fix sph3d/sample: expected fix ID group sph3d/sample T"),
    (dict(extra="fix 1 all sph3d/sample 0"), "fix sph3d/sample: interval T must be > 0, got 0"),
    (dict(extra="fix 1 all sph3d/sample 0.1 start -1"), "fix sph3d/sample: start must be >= 0, got -1"),
    (dict(extra="fix 1 all sph3d/sample 0.1 dump"), "fix sph3d/sample: keyword 'dump' needs at least one dump ID"),
    (dict(extra="fix 1 all sph3d/sample 0.1 dump nosuch"), "fix sph3d/sample: no dump with ID nosuch"),
    (dict(extra="fix 1 all sph3d/sample 0.1 thermo maybe"), "fix sph3d/sample: thermo must be yes or no, got 'maybe'"),
    (dict(extra="fix 1 all sph3d/sample 0.1 every 2"), "fix sph3d/sample: unknown keyword 'every'"),
    (dict(extra="fix 1 all sph3d/sample 0.1\nfix 2 all sph3d/dt"),
     "fix sph3d/sample 1 must be defined after fix sph3d/dt 2"),
    (dict(extra="fix 1 all sph3d/sample 0.1 start"), "fix sph3d/sample: keyword 'start' needs a value"),
    (dict(extra="fix 1 all sph3d/sample 0.1 thermo"), "fix sph3d/sample: keyword 'thermo' needs yes or no"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file /nonexistent/dir/out.txt v_x"),
     "fix sph3d/sample: cannot open file /nonexistent/dir/out.txt"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file out.txt v_nosuch"), "fix sph3d/sample: no variable nosuch"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file out.txt c_nosuch"), "fix sph3d/sample: no compute nosuch"),
    (dict(extra="compute ke all ke/atom\nfix 1 all sph3d/sample 0.1 file out.txt c_ke"),
     "fix sph3d/sample: compute ke has no global scalar or vector"),
    (dict(extra="fix 1 all sph3d/sample 0.1 file out.txt f_nosuch"), "fix sph3d/sample: no fix nosuch"),
    (dict(extra="fix n all nve\nfix 1 all sph3d/sample 0.1 file out.txt f_n"),
     "fix sph3d/sample: fix n has no global scalar or vector"),
    (dict(extra="fix g all gravity 9.8 vector 0 0 -1\nfix 1 all sph3d/sample 0.1 file out.txt f_g[1]"),
     "fix sph3d/sample: fix g has no global vector"),
    (dict(extra="fix e all sph3d/euler\nfix 1 all sph3d/sample 0.1 file out.txt f_e[3]"),
     "fix sph3d/sample: e has no element 3"),
    (dict(extra="reset_timestep 1\nfix a all ave/time 3 1 3 c_thermo_temp\n"
                "fix 1 all sph3d/sample 0.1 file out.txt f_a"),
     "fix sph3d/sample: fix a gives its values every 3 steps, not at step 1"),
    # the remaining messages of the styles
    (dict(extra="compute p all sph3d/probe pressure 0.5 0.5 0.5 extrapolate"),
     "compute sph3d/probe: 'extrapolate' needs hydrostatic or dynamic"),
    (dict(extra="compute p all sph3d/probe height 0.5 0.5 zrange 0"), "compute sph3d/probe: 'zrange' needs zlo zhi"),
    (dict(pair_style="pair_style sph3d 0.03 densitybound 0 0.3"), "pair_style sph3d: densitybound W must be > 0, got 0"),
    (dict(pair_style="pair_style sph3d 0.03 densitybound 0.1 0.05"),
     "pair_style sph3d: densitybound H must be > W = 0.1 or none, got 0.05"),
    (dict(pair_style="pair_style sph3d 0.03 densitybound 0.1"),
     "pair_style sph3d: keyword 'densitybound' needs two values (W H)"),
    (dict(pair_style="pair_style sph3d 0.03 densitybound 0.1 huge"), "Expected floating point parameter instead of 'huge'"),
    (dict(pair_style="pair_style sph3d 0.03 intrusion warn"),
     "pair_style sph3d: intrusion must be ignore or error, got 'warn'"),
    (dict(coeffs="pair_coeff 1 1"), "pair_coeff sph3d: expected I J kind rho0 c0 gamma [nu], got 2 arguments"),
    (dict(coeffs="pair_coeff 1 1 solid 1000 10 7"),
     "pair_coeff sph3d: unknown particle kind 'solid', expected fluid, wall or fictitious"),
    (dict(atom_style="hybrid sph3d sphere"), "pair_style sph3d uses per-type masses; this atom style has per-atom masses"),
    (dict(pair_style="pair_style sph3d 0.001 kvisc lattice"),
     "pair_style sph3d: kvisc lattice: no lattice neighbour within the support (h = 0.001 against the spacing 0.01"),
    # two particles at one position (checked at the run's first list build)
    (dict(extra="create_atoms 1 single 0.5 0.5 0.5 units box"),
     "pair_style sph3d: particles 1 and 3 are at the same position (0.5, 0.5, 0.5)"),
    # a fluid particle inside a wall: within 0.75 spacing of a fictitious particle
    (dict(coeffs="pair_coeff 1 1 fluid 1000 10 7 1e-6\npair_coeff 2 2 fictitious 1000 10 7", extra="set atom 2 x 0.505"),
     "pair_style sph3d: fluid particle 1 at step 0, t = 0, x = (0.5, 0.5, 0.5), u = (0, 0, 0) is inside a wall: "
     "0.5 spacings from fictitious particle 2"),
]

# every numeric argument of every style, given a word, nan and inf: LAMMPS's own
# check names the value, and its 'Last command' line the style and the argument
NUMERIC = [
    ("pair_style", "pair_style sph3d {v}"), ("pair_style", "pair_style sph3d 0.03 kvisc {v}"),
    ("pair_style", "pair_style sph3d 0.03 eta {v}"), ("pair_style", "pair_style sph3d 0.03 background {v}"),
    ("pair_style", "pair_style sph3d 0.03 avisc {v}"), ("pair_style", "pair_style sph3d 0.03 ddiff {v}"),
    ("pair_style", "pair_style sph3d 0.03 cavitation {v}"), ("pair_style", "pair_style sph3d 0.03 densitybound {v} 0.3"),
    ("pair_style", "pair_style sph3d 0.03 transport {v}"),
    ("coeffs", "pair_coeff 1 1 fluid {v} 10 7 1e-6\npair_coeff 2 2 wall 1000 10 7"),
    ("coeffs", "pair_coeff 1 1 fluid 1000 {v} 7 1e-6\npair_coeff 2 2 wall 1000 10 7"),
    ("coeffs", "pair_coeff 1 1 fluid 1000 10 {v} 1e-6\npair_coeff 2 2 wall 1000 10 7"),
    ("coeffs", "pair_coeff 1 1 fluid 1000 10 7 {v}\npair_coeff 2 2 wall 1000 10 7"),
    ("extra", "fix 1 all sph3d/dt cfl {v}"), ("extra", "fix 1 all sph3d/dt max {v}"),
    ("extra", "fix 1 all sph3d/flowrate x {v}"), ("extra", "fix 1 all sph3d/flowrate x 1 relax {v}"),
    ("extra", "fix 1 all sph3d/sample {v}"), ("extra", "fix 1 all sph3d/sample 0.1 start {v}"),
    ("extra", "compute p all sph3d/probe height {v} 0.5\nthermo_style custom step c_p[1]"),
    ("extra", "compute p all sph3d/probe pressure 0.5 0.5 {v}\nthermo_style custom step c_p[1]"),
]
for key, text in NUMERIC:
    for bad in ("abc", "nan", "inf"):
        CASES.append((dict(**{key: text.format(v=bad)}), "Expected floating point parameter instead of '%s'" % bad))


@pytest.mark.parametrize("change,message", CASES, ids=[c[1][:40] for c in CASES])
def test_error(tmp_path, change, message):
    deck = BASE.format(**dict(GOOD, **change))
    p = run_lmp(deck, tmp_path, check=False, timeout=120)    # no hang: 120 s for a 2-particle deck
    out = p.stdout + p.stderr
    assert p.returncode != 0, out[-2000:]
    assert "ERROR" in out and message in out, out[-2000:]
    assert "Segmentation" not in out and "signal" not in out.lower()
    if "Expected floating point" in message:    # LAMMPS's check: its last command names style and argument
        bad = message.split("'")[1]
        last = next(l for l in out.splitlines() if l.startswith("Last command:"))
        assert bad in last and any(w in last for w in ("sph3d", "pair_coeff")), last


def test_2d_is_refused(tmp_path):
    deck = BASE.format(**GOOD).replace("units si\n", "units si\ndimension 2\n").replace(
        "boundary f f f", "boundary f f p").replace("0 1.0 0 1.0 0 1.0", "0 1.0 0 1.0 -0.1 0.1").replace(
        "0.5 0.5 0.5", "0.5 0.5 0.0").replace("0.52 0.5 0.5", "0.52 0.5 0.0")
    p = run_lmp(deck, tmp_path, check=False)
    assert p.returncode != 0
    assert "pair_style sph3d requires a 3d simulation (dimension 3), this one is 2d" in p.stdout + p.stderr


@pytest.mark.parametrize("units", ["real", "metal", "cgs", "lj"])
def test_units_other_than_si_are_refused(tmp_path, units):
    """SPH3D applies no unit conversion (f/m is taken as an acceleration in m/s^2): any units but si is an error."""
    deck = BASE.format(**GOOD).replace("units si\n", "units %s\n" % units)
    p = run_lmp(deck, tmp_path, check=False)
    assert p.returncode != 0
    assert ("pair_style sph3d: units %s is not supported: SPH3D takes lengths, times, masses and pressures in SI "
            "and applies no unit conversion (use units si)" % units) in p.stdout + p.stderr


FLOWRATE = "fix 3 all sph3d/flowrate x 1"
PAIR_TAG = struct.pack("<ii", 0x53504833, 2)           # the pair's restart data begin: tag, format 2
FLOWRATE_TAG = struct.pack("<dd", 53504833.0, 2.0)     # fix sph3d/flowrate's
VERLET_TAG = struct.pack("<dd", 53504833.0, 1.0)       # fix sph3d/verlet's


def restart_file(tmp_path, extra="", integ="euler"):
    """A restart file of the base deck (with a fix of extra), written by this SPH3D."""
    deck = BASE.format(**dict(GOOD, boundary="p p p", extra=extra + "\nfix 1 all sph3d/" + integ)).replace(
        "run 0", "run 0\nwrite_restart r.bin")
    run_lmp(deck, tmp_path)
    return tmp_path / "r.bin"


def read_back(tmp_path, extra="", integ="euler"):
    deck = PREAMBLE + "read_restart r.bin\ncomm_modify vel yes\n%s\nfix 1 all sph3d/%s\nrun 0\n" % (extra, integ)
    return run_lmp(deck, tmp_path, check=False)


def test_restart_reads_back(tmp_path):
    restart_file(tmp_path, FLOWRATE)
    p = read_back(tmp_path, FLOWRATE)
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]
    restart_file(tmp_path, integ="verlet")
    p = read_back(tmp_path, integ="verlet")
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]


@pytest.mark.parametrize("extra,old,new,message", [
    # the pair data without the tag, as an untagged file (before 2026-12-22) begins: with h
    ("", PAIR_TAG, struct.pack("<d", 0.03), "pair_style sph3d: this restart file's pair data carry no SPH3D format tag"),
    ("", PAIR_TAG, struct.pack("<ii", 0x53504833, 7),
     "pair_style sph3d: this restart file's pair data are of format 7, this SPH3D reads format 2"),
    (FLOWRATE, FLOWRATE_TAG, struct.pack("<dd", 0.0, 0.0),
     "fix sph3d/flowrate: this restart file's state of fix 3 is not of format 2"),
    ("verlet", VERLET_TAG, struct.pack("<dd", 53504833.0, 9.0),
     "fix sph3d/verlet: this restart file's state of fix 1 is not of format 1"),
], ids=["untagged", "pair format 7", "flowrate untagged", "verlet format 9"])
def test_restart_of_another_format_is_refused(tmp_path, extra, old, new, message):
    """A restart whose data do not carry this SPH3D's tag and format is a clear error, not settings read out
    of place (the file is a real one of this SPH3D with its tag edited)."""
    integ, extra = ("verlet", "") if extra == "verlet" else ("euler", extra)    # "verlet": fix 1 is sph3d/verlet
    path = restart_file(tmp_path, extra, integ)
    data = path.read_bytes()
    assert data.count(old) == 1
    path.write_bytes(data.replace(old, new))
    p = read_back(tmp_path, extra, integ)
    assert p.returncode != 0
    assert message in p.stdout + p.stderr


def test_good_deck_runs(tmp_path):
    # the base deck itself is valid: each case above fails for its own reason
    p = run_lmp(BASE.format(**GOOD), tmp_path, check=False)
    assert p.returncode == 0, (p.stdout + p.stderr)[-2000:]


# misconfigurations that run but deserve a word: a WARNING naming the style,
# and the run goes on (GOOD: spacing (1e-3/1000)^(1/3) = 0.01 against h = 0.03)
WARNINGS = [
    (dict(), "pair_style sph3d: h = 0.03 is 3 times the spacing (m/rho0)^(1/3) = 0.01 of fluid type 1"),
    (dict(), "pair_style sph3d: no fix sph3d/euler or sph3d/verlet: the densities are not integrated"),
    (dict(extra="group f type 1\nfix 1 f sph3d/euler"),
     "fix sph3d/euler: 1 wall or fictitious particles are not in group f: their densities stay fixed"),
    (dict(pair_style="pair_style sph3d 0.03 ddiff 0.5"),
     "pair_style sph3d: ddiff 0.5 is beyond the usual 0.05-0.2"),
]


@pytest.mark.parametrize("change,message", WARNINGS, ids=[c[1][:40] for c in WARNINGS])
def test_warning(tmp_path, change, message):
    deck = BASE.format(**dict(GOOD, **change))
    p = run_lmp(deck, tmp_path, check=False)
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-2000:]
    assert "WARNING" in out and message in out, out[-2000:]


def test_no_warning_when_configured(tmp_path):
    """The same deck with h = 1.2 dr and every particle under fix sph3d/euler: none of the warnings above."""
    deck = BASE.format(**dict(GOOD, pair_style="pair_style sph3d 0.012", extra="fix 1 all sph3d/euler"))
    p = run_lmp(deck, tmp_path, check=False)
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-2000:]
    assert "WARNING" not in out, out[-2000:]
