"""Per-particle SPH state: density from data files and `set`, rho0 for particles
created without one, dump output, numpy access, and restart files (a run split
by write_restart / read_restart equals the unsplit run bit for bit: rho, x and v
are stored exactly and pair sph3d's settings come back from the file)."""

import numpy as np
import pytest

from conftest import EXAMPLES, PREAMBLE, read_dump_last, run_lmp


def test_data_file_and_defaults(lammps_instance, tmp_path):
    L = lammps_instance
    (tmp_path / "data.sph").write_text("""SPH3D test data

3 atoms
2 atom types
-1 1 xlo xhi
-1 1 ylo yhi
-1 1 zlo zhi

Masses

1 0.001
2 0.002

Atoms # sph3d

1 1 1001.5 0.0 0.0 0.0
2 1 0.0 0.02 0.0 0.0
3 2 998.25 0.0 0.02 0.0

Velocities

1 0.1 0.0 0.0
2 0.0 0.0 0.0
3 0.0 0.0 0.0
""")
    L.commands_string(f"""
units si
atom_style sph3d
atom_modify map array
comm_modify vel yes
read_data {tmp_path}/data.sph
pair_style sph3d 0.03
pair_coeff 1 1 fluid 1000 10 7 1e-6
pair_coeff 2 2 wall 1010 10 7
run 0
""")
    ids = L.numpy.extract_atom("id")[:3]
    rho = np.array(L.numpy.extract_atom("rho")[:3])[np.argsort(ids)]
    # 0 in the data file means "not given": pair sph3d sets that particle to its type's rho0
    assert rho.tolist() == [1001.5, 1000.0, 998.25]
    drho = np.array(L.numpy.extract_atom("drho")[:3])[np.argsort(ids)]
    assert drho[1] != 0.0  # particle 1 moves towards 2: continuity gives a rate
    L.command("set atom 2 sph/rho 1003.0")
    assert np.array(L.numpy.extract_atom("rho")[:3])[np.argsort(ids)][1] == 1003.0


def collapse(steps):
    text = (EXAMPLES / "collapse" / "in.collapse").read_text().replace(
        "variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    return text.replace("fix            bal all balance 200 1.1 shift x 10 1.05\n", "").replace(
        "thermo_style   custom step time c_xmax f_bal", "thermo_style   custom step time c_xmax").replace(
        "run            ${nrun}", "undump snap\nrun %d" % steps)


AFTER = """
fix            grav fluid gravity 9.81 vector 0 0 -1
fix            step all sph3d/euler
timestep       {dt}
compute        rho all property/atom rho
dump           fin all custom {n} final.dump id type x y z vx vy vz c_rho
dump_modify    fin format float %.17g first no
run            {n}
"""


@pytest.mark.parametrize("integrator", ["euler", "verlet"])
def test_restart_continues_exactly(tmp_path, integrator):
    # two runs in one deck and a run split by a restart file agree bit for bit; fix sph3d/verlet
    # keeps f^n and drho^n of its predicted step from one run to the next and in the restart file
    # (setup recomputes them from u^n and rho^n: without them the second half would differ)
    for d in ("whole", "split"):
        (tmp_path / d).mkdir()
    dt = 0.4 * 1.2 * 0.02 / (10.0 * (2 * 9.81 * 0.2) ** 0.5)
    fix = "fix            step all sph3d/%s\n" % integrator
    first = collapse(60).replace("fix            step all sph3d/${integrator}\n", fix)
    assert fix in first
    after = AFTER.replace("fix            step all sph3d/euler\n", fix)
    whole = first + "\n" + after.replace("fix            grav fluid gravity 9.81 vector 0 0 -1\n", "") \
        .replace(fix, "").replace("compute        rho all property/atom rho\n", "") \
        .format(dt=dt, n=60)
    run_lmp(whole, tmp_path / "whole", vars_={"dr": 0.02})
    run_lmp(first + "\nwrite_restart half.restart\n", tmp_path / "split", vars_={"dr": 0.02})
    second = PREAMBLE + "read_restart half.restart\ncomm_modify vel yes\ngroup fluid type 1\n" + \
        "neighbor $(0.3*1.2*0.02) bin\nneigh_modify every 1 delay 0 check yes\n" + after.format(dt=dt, n=60)
    run_lmp(second, tmp_path / "split")
    a = read_dump_last(tmp_path / "whole" / "final.dump")
    b = read_dump_last(tmp_path / "split" / "final.dump")
    assert np.max(np.abs(a["vx"])) > 0.01
    for c in ("x", "y", "z", "vx", "vy", "vz", "c_rho"):
        assert np.array_equal(a[c], b[c]), c


def test_verlet_continues_its_step_across_runs(tmp_path):
    # run 120 against run 60 + run 60: the second run's setup rebuilds the lists (another summation
    # order: round-off, growing over the 60 steps) and recomputes f and drho from u^n and rho^n; fix
    # sph3d/verlet's step must use the f^n and drho^n of its own predicted step instead. Keeping
    # them, max |dx| is at round-off's scale (8e-17 m measured on 2026-12-22); recomputing them
    # (the fix made to ignore what it kept) gave 1.9e-6 m: the (u* - u^n) terms, O(dt^2 |a|) a step.
    # The bound, 1e-10 m, is 1e6 round-offs of a 0.2-m scene and 1e-4 of the error it guards against.
    fix = "fix            step all sph3d/verlet\n"
    dt = 0.4 * 1.2 * 0.02 / (10.0 * (2 * 9.81 * 0.2) ** 0.5)
    base = collapse(60).replace("fix            step all sph3d/${integrator}\n", fix)
    assert fix in base
    tail = "\ncompute rho2 all property/atom rho\ndump fin all custom {n} final.dump id type x y z vx vy vz c_rho2\n" \
           "dump_modify fin format float %.17g first no\n"
    for d, runs in (("one", "run 120\n"), ("two", "run 60\nrun 60\n")):
        (tmp_path / d).mkdir()
        deck = base.replace("\nrun 60", "\n" + tail.format(n=120 if d == "one" else 60) + runs.rstrip("\n"))
        run_lmp(deck, tmp_path / d, vars_={"dr": 0.02})
    a = read_dump_last(tmp_path / "one" / "final.dump")
    b = read_dump_last(tmp_path / "two" / "final.dump")
    dx = max(np.max(np.abs(a[c] - b[c])) for c in ("x", "y", "z"))
    assert np.max(np.abs(a["vx"])) > 0.01
    assert dx < 1e-10, dx
