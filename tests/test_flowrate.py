"""fix sph3d/flowrate on the constant-section channel (examples/poiseuille,
H/dr = 12, morris form, 1.5 viscous times): the bulk velocity reaches U0 = 2/3
within 1 % and stays there; the converged force equals the analytic one within
5 %; F does not oscillate (its relative standard deviation over the second
half is below 1 %); and a run split by a restart ends with the same F and bulk
velocity as the unsplit run, to round-off. The channel runs with fix sph3d/euler and with fix
sph3d/verlet, to the same bounds.

The analytic force: a plane Poiseuille flow of bulk velocity U_b needs
F = 12 nu U_b / H^2. The fix measures the mean over particles, which sit on
layers z_k = k dr; for that F the mean is mean_k z_k (H - z_k) F / (2 nu), which
the deck asks to be U_b N/(N-1) (the same flux), so F is compared with
U0 / mean_k(z_k (H-z_k)/(2 nu)) (= 8.05 here, against 12 nu U_b/H^2 = 8)."""

import numpy as np
import pytest

from conftest import EXAMPLES, PREAMBLE, run_lmp
from sph3d import dump, lammps_log

N = 12
DECK = EXAMPLES / "poiseuille" / "in.poiseuille"


@pytest.mark.parametrize("integrator", ["euler", "verlet"])
def test_flowrate_channel(tmp_path, integrator):
    run_lmp(DECK, tmp_path, vars_=dict(H=1, nu=1, ub=2.0 / 3.0, tend=1.5, N=N, visc="morris", drive="flowrate",
                                       integrator=integrator))
    th = lammps_log.thermo(tmp_path / "log.lammps")[1]
    u0 = 2.0 / 3.0 * N / (N - 1)   # the fix's target: the deck's U_b N/(N-1)
    half = th[len(th) // 2:]
    assert np.all(np.abs(half[:, 4] / u0 - 1) < 0.01)
    z = np.arange(1, N) / N
    f_exact = u0 / np.mean(z * (1 - z) / 2.0)
    F = half[:, 3]
    print("F = %.4f, analytic %.4f (12 nu U0/H^2 = 8), rel std %.2e" % (F.mean(), f_exact, F.std() / F.mean()))
    assert abs(F.mean() / f_exact - 1) < 0.05
    assert F.std() / F.mean() < 0.01


def test_flowrate_restart(tmp_path):
    for d in ("whole", "split"):
        (tmp_path / d).mkdir()
    v = dict(H=1, nu=1, ub=2.0 / 3.0, tend=0.3, N=N, visc="morris", drive="flowrate", nxy=6)
    run_lmp(DECK, tmp_path / "whole", vars_=v)
    text = DECK.read_text().replace("run            ${nrun}",
                                    "run $(floor(v_nrun/2))\nwrite_restart half.restart")
    run_lmp(text, tmp_path / "split", vars_=v)
    second = PREAMBLE + """read_restart half.restart
comm_modify vel yes
group fluid type 1
neighbor 0.03 bin
neigh_modify every 1 delay 0 check yes
fix drive fluid sph3d/flowrate x $(2.0/3.0*12/11)
fix step all sph3d/euler
timestep {dt}
compute ux fluid reduce ave vx
thermo_style custom step time c_ux f_drive[1] f_drive[2]
thermo 10
run {n}
"""
    dt = 0.125 * (1.2 / N) ** 2
    a = lammps_log.thermo(tmp_path / "whole" / "log.lammps")[1][-1]
    nrun = int(a[0])
    run_lmp(second.format(dt=dt, n=nrun - nrun // 2), tmp_path / "split")
    b = lammps_log.thermo(tmp_path / "split" / "log.lammps")[1][-1]
    assert a[0] == b[0] == nrun
    assert abs(a[3] - b[3]) <= 1e-10 * abs(a[3]) and abs(a[4] - b[4]) <= 1e-12


def test_flowrate_from_python(tmp_path):
    """The same deck, preamble and all, run through the Python module (L.file)
    gives the F and bulk velocity of the lmp run, to the 8 digits thermo prints."""
    import os
    from lammps import lammps
    v = dict(H=1, nu=1, ub=2.0 / 3.0, tend=0.1, N=N, visc="morris", drive="flowrate")
    run_lmp(DECK, tmp_path, vars_=v)
    a = lammps_log.thermo(tmp_path / "log.lammps")[1][-1]
    args = ["-log", "none", "-screen", "none"]
    for k, x in v.items():
        args += ["-var", k, str(x)]
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        L = lammps(cmdargs=args)
        L.file(str(DECK))
        F, U = L.extract_fix("drive", 0, 1, 0), L.extract_fix("drive", 0, 1, 1)
        L.close()
    finally:
        os.chdir(cwd)
    assert abs(F - a[3]) <= 1e-7 * abs(a[3]) and abs(U - a[4]) <= 1e-7 * abs(a[4])


def final_state(wd, np_, extra="", before_run=""):
    text = DECK.read_text()
    assert text.count("\nrun ") == 1
    text = text.replace("\nrun ", "\n" + before_run + "run ")
    text += ("compute zz_rho all property/atom rho\ndump zz all custom 1 zz.dump id x y z vx vy vz c_zz_rho\n"
             "dump_modify zz sort id format float %.17g\nrun 0 post no\n")
    p = run_lmp(text, wd, np_=np_, vars_=dict(N=8, tend=0.5, extra="summation ordered " + extra), check=not before_run)
    return p if before_run else dump.columns(dump.frame(wd / "zz.dump", -1))


@pytest.mark.parametrize("integrator", ["euler", "verlet"])
def test_summation_ordered_is_bitwise_on_1_and_2_ranks(tmp_path, integrator):
    """With summation ordered the fix sums the bulk velocity in fixed point (per type, 2^-30 U0 a unit), so
    1 and 2 ranks give the same bits (their double sums differed by 1e-14 in 0.5 s)."""
    a = final_state(tmp_path / "one", 1)
    b = final_state(tmp_path / "two", 2)
    for c in ("id", "x", "z", "vx", "vz", "c_zz_rho"):
        assert np.array_equal(a[c], b[c]), c


def test_ordered_sum_out_of_range_is_an_error(tmp_path):
    p = final_state(tmp_path, 1, before_run="velocity fluid set 1.0e20 NULL NULL\n")
    assert p.returncode != 0
    assert "fix sph3d/flowrate: with summation ordered the bulk velocity is summed in fixed point, for at most 2^22" in p.stdout
