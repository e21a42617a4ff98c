"""Faults. A run killed with SIGKILL at a random moment and resumed from its
last restart file reaches the final state of the run never interrupted, bit
for bit (summation ordered), on 1 and 2 ranks; a tiny case on 8 ranks, most of
them holding no particle, gives the 1-rank answer bit for bit.

The case: a water column collapsing in a periodic slab (the paper's
serial/parallel check, examples/parallel_check, coarser), with the adaptive
time step (fix sph3d/dt: its step is recomputed at the restart's setup from
the restored state, so it must come out the same)."""

import random

import numpy as np
import pytest

from conftest import PREAMBLE, run_lmp
from sph3d.analysis import read_dump_exact
from sph3d.run import Killed, run_deck

SCENE = """variable dr equal 0.04
variable c0 equal 10.0*sqrt(2*9.81*0.4)
variable h equal 1.2*${dr}
variable B equal 1000*${c0}^2/7
units si
atom_style sph3d
boundary f p f
comm_modify vel yes
atom_modify map array
processors ${px} 1 ${pz}
lattice sc ${dr} origin 0.0 0.5 0.0
region box block $(-3.5*v_dr) $(0.8+3.5*v_dr) 0 $(6*v_dr) $(-3.5*v_dr) ${ztop} units box
create_box 3 box
region inner block $(0.5*v_dr) $(0.8-0.5*v_dr) INF INF $(0.5*v_dr) INF units box side out
region wallblk block $(-0.5*v_dr) $(0.8+0.5*v_dr) INF INF $(-0.5*v_dr) INF units box
region wall intersect 2 wallblk inner
region notwall block $(-0.5*v_dr) $(0.8+0.5*v_dr) INF INF $(-0.5*v_dr) INF units box side out
region tank block INF INF INF INF INF 0.6 units box
region fict intersect 2 notwall tank
create_atoms 2 region wall
create_atoms 3 region fict
region column block $(0.5*v_dr) 0.2 INF INF $(0.5*v_dr) 0.4 units box
create_atoms 1 region column
mass * $(1000*v_dr^3)
reset_atom_ids sort yes
group fluid type 1
variable rhoh atom 1000*(1+(type==1)*(z<0.4)*1000*9.81*(0.4-z)/${B})^(1/7)
set group all sph/rho v_rhoh
pair_style sph3d ${h} summation ordered cavitation $(-0.5*v_B)
pair_coeff 1 1 fluid 1000 ${c0} 7 1.0e-6
pair_coeff 2 2 wall 1000 ${c0} 7
pair_coeff 3 3 fictitious 1000 ${c0} 7
"""
STEPS = 1500
# what a resumed run must define again (fixes and neighbour settings are not in a restart file)
DYNAMICS = """neighbor $(0.3*v_h) bin
neigh_modify every 1 delay 0 check yes
comm_modify vel yes
fix grav fluid gravity 9.81 vector 0 0 -1
fix step all sph3d/euler
fix dt all sph3d/dt
thermo 50
thermo_style custom step time dt
thermo_modify flush yes
compute rho all property/atom rho
dump fin all custom %d final.dump id x y z vx vy vz c_rho
dump_modify fin sort id format float %%.17g
""" % STEPS
FINAL = ""


def full_run(**v):
    return PREAMBLE + SCENE + DYNAMICS + "timestep $(0.4*v_h/v_c0)\nrestart 50 r.*.rst\nrun %d\n" % STEPS + FINAL


def resumed_run(restart):
    return PREAMBLE + "variable h equal 1.2*0.04\nread_restart %s\n" % restart + DYNAMICS + \
        "restart 50 r2.*.rst\nrun %d upto\n" % STEPS + FINAL


def state(d):
    a = read_dump_exact(d / "final.dump")
    return np.stack([a["x"], a["y"], a["z"], a["vx"], a["vy"], a["vz"], a["c_rho"]], 1)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_sigkill_and_resume_is_bitwise(tmp_path, nprocs):
    grid = {"px": 1 if nprocs == 1 else 2, "pz": 1, "ztop": 0.6}
    run_deck(full_run(), tmp_path / "ref", grid, nprocs=nprocs, progress=False)
    # the killed run: SIGKILL to mpirun and every rank once it reports a random step
    kill_at = random.Random().randrange(200, STEPS - 200, 50)
    wd = tmp_path / "killed"
    with pytest.raises(Killed):
        run_deck(full_run(), wd, grid, nprocs=nprocs, progress=False, kill_when=lambda step: step >= kill_at)
    files = sorted(wd.glob("r.*.rst"), key=lambda p: int(p.name.split(".")[1]))
    assert files, "killed at step %d before its first restart file" % kill_at
    last = int(files[-1].name.split(".")[1])
    print("killed at step %d; resumed from step %d of %d" % (kill_at, last, STEPS))
    assert 0 < last < STEPS
    # the newest file may be cut short by the kill: resume from the newest that reads, as a user would
    for f in reversed(files):
        r = run_deck(resumed_run(f.name), wd, {}, nprocs=nprocs, progress=False, check=False, log="resume.log")
        if r.returncode == 0:
            break
    assert r.returncode == 0, r.output[-3000:]
    a, b = state(tmp_path / "ref"), state(wd)
    assert a.shape == b.shape and np.array_equal(a, b), np.max(np.abs(a - b))


def test_eight_ranks_most_empty_give_the_serial_answer(tmp_path):
    deck = PREAMBLE + SCENE + DYNAMICS + "timestep $(0.4*v_h/v_c0)\nrun 300\n" + FINAL
    run_lmp(deck, tmp_path / "one", vars_={"px": 1, "pz": 1, "ztop": 2.0})
    eight = run_lmp(deck, tmp_path / "eight", np_=8, vars_={"px": 1, "pz": 8, "ztop": 2.0})
    # z slabs of 0.26 m from -0.14 to 2.0: the particles (z < 0.6) lie in the lowest three
    assert "1 by 1 by 8 MPI processor grid" in eight.stdout
    a, b = state(tmp_path / "one"), state(tmp_path / "eight")
    assert a.shape == b.shape and np.array_equal(a, b), np.max(np.abs(a - b))
