"""The package's one runner (sph3d.run.run_deck) and one log reader
(sph3d.lammps_log) on real lmp runs: the Run it returns, the thermo tables of
a log with two runs, a deck's print, the memory and wall-time lines, a failed deck (raised with check, returned without), a
run killed at its timeout, and a deck file edited while it runs."""

import threading
import time

import numpy as np
import pytest

from conftest import PREAMBLE, SETUP
from sph3d import lammps_log
from sph3d.run import run_deck

# 27 fluid particles at rest, two runs of 20 and 30 steps, thermo every 10
DECK = PREAMBLE + SETUP + """region box block 0 1 0 1 0 1
create_box 1 box
lattice sc 0.1 origin 0.5 0.5 0.5
region blk block 0.3 0.6 0.3 0.6 0.3 0.6 units box
create_atoms 1 region blk
mass 1 1.0
pair_style sph3d 0.12
pair_coeff 1 1 fluid 1000 10 7 1.0e-6
fix step all sph3d/euler
timestep 1.0e-4
thermo_style custom step time atoms
thermo 10
print "fluid volume $(count(all)*1e-3:%.6f) m^3, of 1.0e-3 m^3 each"
run ${n1}
run 30
"""


def test_run_and_log(tmp_path):
    r = run_deck(DECK, tmp_path, {"n1": 20}, progress=False)
    assert r.returncode == 0 and r.ranks == 1
    assert r.particles == 27                      # "Created 27 atoms"
    assert r.steps == 50                          # the last thermo step of the two runs
    assert r.log == tmp_path / "log.lammps" and r.log.is_file()
    tables = lammps_log.thermo_tables(r.log)
    assert [list(t[1][:, 0]) for t in tables] == [[0, 10, 20], [20, 30, 40, 50]]
    cols, rows = lammps_log.thermo(r.log)         # both runs, concatenated
    assert cols == ["Step", "Time", "Atoms"] and rows.shape == (7, 3)
    assert np.allclose(lammps_log.column(r.log, "Time", run=-1), 1.0e-4 * np.array([20, 30, 40, 50]))
    lp = lammps_log.loop(r.log.read_text())       # the text works as well as the path
    assert (lp["steps"], lp["atoms"], lp["ranks"]) == (30, 27, 1)
    assert lp["loop_s"] > 0 and "Pair" in lp["timers"]
    # a deck's print, LAMMPS's memory line and its total wall time (the whole process: at least the loop)
    assert lammps_log.printed(r.log, "fluid volume ") == [0.027, 1.0e-3]
    mem = lammps_log.memory_mbytes(r.log)
    assert len(mem) == 3 and 0 < mem[0] <= mem[1] <= mem[2]
    assert lammps_log.total_wall_s(r.log) >= int(lp["loop_s"])
    assert lammps_log.atoms_read(r.log) is None     # no read_data here
    with pytest.raises(ValueError):
        lammps_log.printed(r.log, "no such print")


def test_failed_deck(tmp_path):
    bad = DECK.replace("pair_style sph3d 0.12", "pair_style sph3d 0.12 nonsense 1")
    with pytest.raises(RuntimeError, match="unknown keyword 'nonsense'"):
        run_deck(bad, tmp_path / "a", {"n1": 20}, progress=False)
    r = run_deck(bad, tmp_path / "b", {"n1": 20}, progress=False, check=False)
    assert r.returncode != 0 and "ERROR" in r.output


def test_timeout_kills(tmp_path):
    t0 = time.time()
    with pytest.raises(TimeoutError, match="ran past"):
        run_deck(DECK, tmp_path, {"n1": 100000000}, progress=False, timeout=5)
    assert time.time() - t0 < 60      # killed at 5 s, not run to its end (hours)


def test_deck_edited_during_the_run_is_not_read(tmp_path):
    """run_deck runs a copy of a deck file: lmp reads its input as it goes, so
    an edit of the file while a run is on would otherwise be read from the
    offset it had reached. The deck sleeps 3 s at its start, its print lies
    past the first 8 KiB (beyond what lmp's stdio reads ahead), and the file
    is rewritten a second into the sleep: the run prints what was there when it
    started. Run on the file itself, it prints the edit."""
    pad = "".join("# padding line %04d, past the input's read-ahead buffer ..........\n" % i for i in range(160))
    src = tmp_path / "src" / "in.edit"
    src.parent.mkdir()
    src.write_text(PREAMBLE + "shell sleep 3\n" + pad + 'print "WORD before"\n')
    assert len(src.read_bytes()) > 8192
    timer = threading.Timer(1.0, lambda: src.write_text(
        PREAMBLE + "shell sleep 3\n" + pad + 'print "WORD after"\n'))
    timer.start()
    try:
        r = run_deck(src, tmp_path / "run", progress=False)
    finally:
        timer.join()
    text = r.log.read_text()
    assert "WORD before" in text and "WORD after" not in text
    assert (tmp_path / "run" / "in.edit").read_text().endswith('print "WORD before"\n')
