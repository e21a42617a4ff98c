"""fix sph3d/dt, fix sph3d/flowrate and fix sph3d/sample under mpirun give what
they give on one rank: the reductions (max |f|, sum m u) see every particle once.
Tolerance 1e-10 relative after 200 steps: only summation order differs
(measured: below 1e-13)."""

import numpy as np
import pytest

from conftest import EXAMPLES, run_lmp
from sph3d import lammps_log


def collapse_adaptive(steps):
    text = (EXAMPLES / "collapse" / "in.collapse").read_text()
    text = text.replace("variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    text = text.replace("thermo_style   custom step time c_xmax f_bal\n", "").replace("thermo         ${ndump}\n", "")
    return text.replace("run            ${nrun}",
                        "fix dt all sph3d/dt cfl 0.3\nfix samp all sph3d/sample 0.02 thermo yes\n"
                        "thermo 50\nthermo_style custom step time f_dt f_dt[4] c_xmax f_samp[3]\n"
                        "thermo_modify format float %%.15g\nrun %d" % steps)


@pytest.mark.parametrize("np_", [2, 4])
def test_dt_and_sample_ranks(tmp_path, np_):
    (tmp_path / "one").mkdir()
    (tmp_path / "many").mkdir()
    run_lmp(collapse_adaptive(200), tmp_path / "one", vars_={"dr": 0.02})
    run_lmp(collapse_adaptive(200), tmp_path / "many", np_=np_, vars_={"dr": 0.02})
    a = lammps_log.thermo(tmp_path / "one" / "log.lammps")[1]
    b = lammps_log.thermo(tmp_path / "many" / "log.lammps")[1]
    assert a.shape == b.shape and np.array_equal(a[:, 0], b[:, 0])
    assert np.max(np.abs(a - b) / np.maximum(np.abs(a), 1e-300)) < 1e-10


def test_flowrate_ranks(tmp_path):
    (tmp_path / "one").mkdir()
    (tmp_path / "two").mkdir()
    v = dict(H=1, nu=1, ub=2.0 / 3.0, tend=0.25, N=12, visc="morris", drive="flowrate")
    run_lmp(EXAMPLES / "poiseuille" / "in.poiseuille", tmp_path / "one", vars_=v)
    run_lmp(EXAMPLES / "poiseuille" / "in.poiseuille", tmp_path / "two", np_=2, vars_=v)
    a = lammps_log.thermo(tmp_path / "one" / "log.lammps")[1][-1]
    b = lammps_log.thermo(tmp_path / "two" / "log.lammps")[1][-1]
    assert a[0] == b[0]
    assert abs(a[3] - b[3]) <= 1e-10 * abs(a[3]) and abs(a[4] - b[4]) <= 1e-10 * abs(a[4])
