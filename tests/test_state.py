"""Per-particle SPH state: density from data files and `set`, rho0 for particles
created without one, dump output, numpy access, and restart files (a run split
by write_restart / read_restart equals the unsplit run bit for bit: rho, x and v
are stored exactly and pair sph3d's settings come back from the file)."""

import numpy as np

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


def test_restart_continues_exactly(tmp_path):
    for d in ("whole", "split"):
        (tmp_path / d).mkdir()
    dt = 0.4 * 1.2 * 0.02 / (10.0 * (2 * 9.81 * 0.2) ** 0.5)
    whole = collapse(60) + "\n" + AFTER.replace("fix            grav fluid gravity 9.81 vector 0 0 -1\n", "") \
        .replace("fix            step all sph3d/euler\n", "").replace("compute        rho all property/atom rho\n", "") \
        .format(dt=dt, n=60)
    run_lmp(whole, tmp_path / "whole", vars_={"dr": 0.02})
    run_lmp(collapse(60) + "\nwrite_restart half.restart\n", tmp_path / "split", vars_={"dr": 0.02})
    second = PREAMBLE + "read_restart half.restart\ncomm_modify vel yes\ngroup fluid type 1\n" + \
        "neighbor $(0.3*1.2*0.02) bin\nneigh_modify every 1 delay 0 check yes\n" + AFTER.format(dt=dt, n=60)
    run_lmp(second, tmp_path / "split")
    a = read_dump_last(tmp_path / "whole" / "final.dump")
    b = read_dump_last(tmp_path / "split" / "final.dump")
    assert np.max(np.abs(a["vx"])) > 0.01
    for c in ("x", "y", "z", "vx", "vy", "vz", "c_rho"):
        assert np.array_equal(a[c], b[c]), c
