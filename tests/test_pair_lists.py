"""The pair lists of pair_style sph3d: its own fluid-centred half list (newton
on, the default) and LAMMPS's lists (newton off, summation ordered, or user
exclusions that involve fluid types). ``compute pair sph3d`` reports the pairs
within the support and the list entries; both are compared with a brute-force
numpy count over the same random particles, on 1 and 3 ranks (every pair of the
system must be listed exactly once, whatever the decomposition: exact integer
equality)."""

import re

import numpy as np
import pytest

from conftest import PREAMBLE, run_lmp

H = 0.1
SKIN = 0.05
L = 1.6                     # periodic box: 2.5h + skin = 0.3 is well below L/2
TYPES = (1, 1, 1, 2, 3)     # 3/5 fluid, 1/5 wall, 1/5 fictitious


def make_data(path, n=400, seed=3):
    rng = np.random.default_rng(seed)
    x = rng.uniform(0.0, L, size=(n, 3))
    t = rng.choice(TYPES, size=n)
    rho = rng.uniform(990.0, 1010.0, size=n)
    v = rng.normal(0.0, 0.1, size=(n, 3)) * (t == 1)[:, None]
    lines = ["random SPH3D particles", "", "%d atoms" % n, "3 atom types", "",
             "0 %g xlo xhi" % L, "0 %g ylo yhi" % L, "0 %g zlo zhi" % L, "", "Masses", "",
             "1 1.0", "2 1.0", "3 1.0", "", "Atoms # sph3d", ""]
    lines += ["%d %d %.17g %.17g %.17g %.17g" % (k + 1, t[k], rho[k], *x[k]) for k in range(n)]
    lines += ["", "Velocities", ""]
    lines += ["%d %.17g %.17g %.17g" % (k + 1, *v[k]) for k in range(n)]
    path.write_text("\n".join(lines) + "\n")
    return x, t


def brute_counts(x, t, cut, exclude_11=False):
    d = x[:, None, :] - x[None, :, :]
    d -= L * np.round(d / L)
    r2 = (d ** 2).sum(-1)
    fluid = t == 1
    i, j = np.triu_indices(len(x), 1)
    keep = (fluid[i] | fluid[j]) & (r2[i, j] < cut * cut)
    if exclude_11:
        keep &= ~(fluid[i] & fluid[j])
    return int(keep.sum())


def deck(newton="on", extra_neigh="", summation="fast"):
    return PREAMBLE + f"""
units si
atom_style sph3d
atom_modify map array
newton {newton}
boundary p p p
comm_modify vel yes
read_data particles.data
pair_style sph3d {H} summation {summation} intrusion ignore    # a random cloud: fluid amid fictitious particles
pair_coeff 1 1 fluid 1000 10 7 1e-3
pair_coeff 2 2 wall 1000 10 7
pair_coeff 3 3 fictitious 1000 10 7
neighbor {SKIN} bin
{extra_neigh}
fix 1 all sph3d/euler
compute pc all pair sph3d
thermo_style custom step c_pc[1] c_pc[2] c_pc[3] c_pc[5]
run 0
"""


def counts(tmp_path, np_, **kw):
    run_lmp(deck(**kw), tmp_path, np_=np_)
    log = (tmp_path / "log.lammps").read_text()
    m = re.search(r"^\s*Step\s+c_pc\[1\]\s+c_pc\[2\]\s+c_pc\[3\]\s+c_pc\[5\]\s*\n\s*0\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)",
                  log, re.M)
    assert m, log[-2000:]
    # pairs within the support, list entries, own-list builds, and DualSPHysics's count (both sides of a pair)
    return tuple(int(float(m.group(k))) for k in (1, 2, 3, 4))


@pytest.mark.parametrize("np_", [1, 3])
def test_own_list_lists_every_pair_once(tmp_path, np_):
    x, t = make_data(tmp_path / "particles.data")
    pairs, entries, builds, pips = counts(tmp_path, np_)
    assert pairs == brute_counts(x, t, 2.5 * H)
    assert pips == 2 * pairs
    assert entries == brute_counts(x, t, 2.5 * H + SKIN)
    assert builds >= 1    # the own list was used (LAMMPS's lists never count here)


@pytest.mark.parametrize("np_", [1, 3])
def test_lammps_lists_give_the_same_pairs(tmp_path, np_):
    """newton off and summation ordered use LAMMPS's lists (with the boundary
    pairs excluded): the same pairs within the support. The ordered full list
    meets each pair from both sides (and counts it twice)."""
    x, t = make_data(tmp_path / "particles.data")
    expect = brute_counts(x, t, 2.5 * H)
    pairs_off, _, builds_off, pips_off = counts(tmp_path, np_, newton="off")
    pairs_ord, _, builds_ord, pips_ord = counts(tmp_path, np_, summation="ordered")
    # each pair from both sides, whether it was computed once, twice (newton off across owners) or from each side
    assert pips_off == pips_ord == 2 * expect
    assert builds_off == 0 and builds_ord == 0
    assert pairs_ord == 2 * expect
    # newton off: a pair with a ghost (a periodic image, or across ranks) is
    # computed by both owners
    assert pairs_off >= expect


def test_user_exclusion_of_fluid_pairs_is_honoured(tmp_path):
    """An exclusion the own list cannot honour (fluid-fluid here) switches the
    style to LAMMPS's lists, which apply it: no fluid-fluid pair is computed."""
    x, t = make_data(tmp_path / "particles.data")
    pairs, _, builds, _ = counts(tmp_path, 1, extra_neigh="neigh_modify exclude type 1 1")
    assert builds == 0
    assert pairs == brute_counts(x, t, 2.5 * H, exclude_11=True)
