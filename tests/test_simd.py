"""The vector paths of pair_style sph3d's hot loops (`simd portable|avx2|avx512`,
src/SPH3D/sph3d_simd.h): each path this CPU runs gives the same lists and the
same state bit for bit (the design: the same IEEE operations on each pair in
the same order, no fused multiply-adds, sums kept sequential, compress-stores
keeping the order), on 1 and 2 ranks, with each density-diffusion form; the
path in use is what compute pair sph3d [6] and the log report; a word that
is not a path is an error naming the keyword. A path this CPU lacks is
reported as skipped, with the reason (pytest -ra lists it), never passed
silently."""

import re

import pytest

from conftest import PREAMBLE, run_lmp
from test_pair_lists import H, SKIN, brute_counts, make_data

PATHS = ("portable", "avx2", "avx512")


def cpu_paths():
    flags = open("/proc/cpuinfo").read()
    have = ["portable"]
    if re.search(r"\bavx2\b", flags):
        have.append("avx2")
    if re.search(r"\bavx512f\b", flags) and re.search(r"\bavx512vl\b", flags):
        have.append("avx512")
    return have


def deck(path, ddiff, steps):
    # a random periodic cloud (test_pair_lists) moving at about 1 m/s: the list is
    # rebuilt during the run (skin 0.05 m, 1e-3 s steps), gravity for the hydrostatic diffusion form
    return PREAMBLE + f"""
units si
atom_style sph3d
atom_modify map array
boundary p p p
comm_modify vel yes
read_data particles.data
velocity all scale 1.0
group fluid type 1
pair_style sph3d {H} intrusion ignore densitybound 0.5 none {ddiff} simd {path}
pair_coeff 1 1 fluid 1000 10 7 1e-3
pair_coeff 2 2 wall 1000 10 7
pair_coeff 3 3 fictitious 1000 10 7
neighbor {SKIN} bin
neigh_modify every 1 delay 0 check yes
fix g fluid gravity 9.81 vector 0 0 -1
fix 1 all sph3d/euler
compute pc all pair sph3d
thermo_style custom step c_pc[1] c_pc[2] c_pc[3] c_pc[6]
thermo {steps}
timestep 1e-3
run {steps}
write_data final.data
"""


def state(path):
    """id -> the Atoms and Velocities lines of a write_data file (their text: exact)."""
    out, sec = {}, None
    for line in path.read_text().splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] in ("Atoms", "Velocities"):
            sec = w[0]
            continue
        if sec and w[0].isdigit() and len(w) > 3:
            out.setdefault(int(w[0]), []).append(" ".join(w[1:]))
    return out


def run(tmp_path, path, np_=1, ddiff="", steps=30):
    wd = tmp_path / ("%s_%d_%s" % (path, np_, ddiff.replace(" ", "")))
    wd.mkdir()
    x, t = make_data(wd / "particles.data")
    run_lmp(deck(path, ddiff, steps), wd, np_=np_)
    log = (wd / "log.lammps").read_text()
    rows = []    # the thermo rows: step, pairs, entries, builds, path
    for block in re.findall(r"^\s*Step\s+c_pc\[1\]\s+c_pc\[2\]\s+c_pc\[3\]\s+c_pc\[6\]\s*\n((?:\s*[-\d.e+]+(?:\s+[-\d.e+]+){4}\s*\n)+)",
                            log, re.M):
        rows += [line.split() for line in block.strip().splitlines()]
    assert rows, log[-2000:]
    return state(wd / "final.data"), rows, log, (x, t)


def need(path):
    have = cpu_paths()
    if path not in have:
        pytest.skip("this CPU has no %s path (its widest: %s): not run here" % (path, have[-1]))


@pytest.mark.parametrize("ddiff", ["", "ddiff 0.1 ddiff_form molteni", "ddiff 0.1"])
@pytest.mark.parametrize("np_", [1, 2])
@pytest.mark.parametrize("path", PATHS[1:])
def test_every_path_gives_the_same_bits(tmp_path, path, np_, ddiff):
    need(path)
    ref, ref_rows, _, _ = run(tmp_path, "portable", np_, ddiff)
    assert len(ref) == 400
    got, rows, _, _ = run(tmp_path, path, np_, ddiff)
    assert got == ref, "path %s departs from the portable one" % path
    # the same pairs, entries and builds at the first and the last step
    assert [r[:4] for r in rows] == [r[:4] for r in ref_rows]


@pytest.mark.parametrize("path", PATHS)
def test_lists_on_every_path_match_brute_force(tmp_path, path):
    """Each path's candidate test and selection against the numpy count of
    test_pair_lists (every pair once): at step 0, before anything moves."""
    need(path)
    _, rows, _, (x, t) = run(tmp_path, path, 1, "", steps=0)
    pairs, entries = int(float(rows[0][1])), int(float(rows[0][2]))
    assert pairs == brute_counts(x, t, 2.5 * H), path
    assert entries == brute_counts(x, t, 2.5 * H + SKIN), path


@pytest.mark.parametrize("path", PATHS)
def test_path_reported(tmp_path, path):
    need(path)
    have = cpu_paths()
    _, rows, log, _ = run(tmp_path, path, 1, "", steps=0)
    assert int(float(rows[0][4])) == PATHS.index(path)
    assert "the hot loops on the %s path (this CPU's widest: %s)" % (path, have[-1]) in log


def test_auto_and_a_path_beyond_the_cpu(tmp_path, monkeypatch):
    """On a CPU without the wider units (SPH3D_SIMD_LIMIT=portable makes this one
    look so): auto takes the portable path, and asking for avx2 is an error that
    says what the CPU has."""
    make_data(tmp_path / "particles.data")
    monkeypatch.setenv("SPH3D_SIMD_LIMIT", "portable")
    run_lmp(deck("auto", "", 0), tmp_path)
    log = (tmp_path / "log.lammps").read_text()
    assert "the hot loops on the portable path (this CPU's widest: portable)" in log
    res = run_lmp(deck("avx2", "", 0), tmp_path, check=False)
    assert "pair_style sph3d: simd avx2: this CPU does not have it (its widest path: portable)" in res.output
