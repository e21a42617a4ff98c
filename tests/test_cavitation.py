"""pair_style sph3d cavitation P|none: fluid densities are held where the
equation of state (Eq. 2) gives p = P (by default the higher of water's vapour
pressure and half the EOS's limit; none: no floor).

An expanding fragment (a 5 x 5 x 5 block of fluid given the velocity
u = k (r - r_c), k = 15 /s, no walls, no gravity) is what broke the dam break
at the paper's resolution (docs/pair_sph3d.md, "Cavitation"): its edge moves
at 0.3 c0 (the dam break's spray: 8 m/s against 33), faster than the tension
can hold it, and continuity, Eq. (7), lowers its density towards
rho0 e^(-3kt) (0.41 rho0 at the run's k t = 0.3; the tension slows it: the
scheme ends near 0.51 rho0). Without the floor the lowest density must fall
below 0.8 rho0, far under rho(P) = 0.940 rho0 for P = -50 Pa
(B = rho0 c0^2/7 = 142.9 Pa); with it none may lie below rho(P) and some must
sit on it. The floor is an assignment: exact to rounding (1e-12).
"""

import re

import numpy as np

from conftest import PREAMBLE, SETUP, run_lmp

DECK = PREAMBLE + SETUP + """region box block 0 1 0 1 0 1
create_box 1 box
lattice custom 1.0 a1 0.01 0 0 a2 0 0.01 0 a3 0 0 0.01 basis 0 0 0
region blk block 0.48 0.52 0.48 0.52 0.48 0.52 units box
create_atoms 1 region blk
mass 1 1.0e-3
set type 1 sph/rho 1000.0
variable ux atom 15.0*(x-0.5)
variable uy atom 15.0*(y-0.5)
variable uz atom 15.0*(z-0.5)
velocity all set v_ux v_uy v_uz
pair_style sph3d 0.012 {extra}
pair_coeff 1 1 fluid 1000 1 7 0.0
neighbor 0.004 bin
neigh_modify every 1 delay 0 check yes
fix step all sph3d/euler
timestep 1.0e-4
compute rho all property/atom rho
compute rmin all reduce min c_rho
thermo_style custom step c_rmin
dump d all custom 200 final.dump id x y z c_rho
dump_modify d format float %.17g first no
run 200
"""


def final_rho(tmp_path, extra):
    run_lmp(DECK.format(extra=extra), tmp_path)
    from sph3d.analysis import read_dump_exact
    return read_dump_exact(tmp_path / "final.dump")["c_rho"]


def test_cavitation_floor(tmp_path):
    (tmp_path / "free").mkdir()
    (tmp_path / "cav").mkdir()
    B = 1000.0 * 1.0 ** 2 / 7.0
    P = -50.0
    floor = 1000.0 * (1.0 + P / B) ** (1.0 / 7.0)
    free = final_rho(tmp_path / "free", "cavitation none densitybound 0.05 none")    # no floor, no hard bound
    cav = final_rho(tmp_path / "cav", "cavitation %g" % P)
    # the paper's scheme: the fragment's density falls far below the floor
    assert free.min() < 0.8 * 1000.0, free.min()
    # with the floor: no density below rho(P), and the floor reached
    assert cav.min() >= floor * (1.0 - 1e-12), (cav.min(), floor)
    assert np.isclose(cav.min(), floor, rtol=1e-12, atol=0.0), (cav.min(), floor)
    # the floor is rho(P): Eq. (2) there gives P
    assert abs(B * ((floor / 1000.0) ** 7 - 1.0) - P) < 1e-9 * abs(P)
    log = (tmp_path / "cav" / "log.lammps").read_text()
    assert "cavitation at p = -50: fluid type 1 held at rho >= %.6g" % floor in log


def test_density_bound_stops_the_runaway(tmp_path):
    """Without the floor (cavitation none) and with the default densitybound (W 0.1, H 0.3) the same
    fragment first warns (once) and then stops at |rho/rho0 - 1| > 0.3 with an
    error naming the particle, the step and its density: without any bound it
    falls to about 0.5 rho0 within the run's 200 steps (the test above), so it
    crosses 0.9 and 0.7 rho0 on the way."""
    p = run_lmp(DECK.format(extra="cavitation none"), tmp_path, check=False)
    out = p.stdout + p.stderr
    assert p.returncode != 0, out[-2000:]
    assert out.count("WARNING: pair_style sph3d: at step") == 1, out[-3000:]
    assert "departs from rho0 by more than densitybound W = 0.1" in out
    m = re.search(r"ERROR on proc \d+: pair_style sph3d: fluid particle (\d+) at step (\d+), t = \S+: rho = (\S+), "
                  r"rho/rho0 - 1 = (\S+) beyond densitybound H = 0.3", out)
    assert m, out[-3000:]
    assert 0 < int(m.group(2)) < 200 and float(m.group(4)) < -0.3
    assert abs(float(m.group(3)) / 1000.0 - 1.0 - float(m.group(4))) < 1e-3


def test_default_floor_is_the_vapour_pressure_or_half_the_eos_limit(tmp_path):
    """Without the keyword the floor is P = max(-9.9e4 Pa, -B/2): water's vapour pressure against the
    atmosphere, or half the EOS's limit -B (rho -> 0) where that is higher, as the decks set it. Here
    B = 142.9 Pa, so P = -B/2 and the floor is rho0 (1/2)^(1/7) = 0.9057 rho0: the fragment reaches it."""
    B = 1000.0 / 7.0
    floor = 1000.0 * 0.5 ** (1.0 / 7.0)
    rho = final_rho(tmp_path, "densitybound 0.2 none")
    assert rho.min() >= floor * (1.0 - 1e-12) and np.isclose(rho.min(), floor, rtol=1e-12, atol=0.0)
    log = (tmp_path / "log.lammps").read_text()
    assert "cavitation at p = %.6g: fluid type 1 held at rho >= %.6g" % (-0.5 * B, floor) in log
