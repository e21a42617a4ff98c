"""sph3d.dump, the one reader of LAMMPS text dumps (used by the cases, vtk, the
analysis and the tools): on a dump written by lmp itself, every value equals
what LAMMPS printed with %.17g, the frames stream in order with their steps and
times, a frame's rows come sorted by id (LAMMPS writes them in rank order), and
a missing or broken file is an error that says what is wrong."""

import numpy as np
import pytest

from conftest import PREAMBLE, SETUP, run_lmp
from sph3d import dump


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    wd = tmp_path_factory.mktemp("dump")
    deck = PREAMBLE + SETUP.replace("boundary f f f", "boundary p p p") + """region box block 0 0.1 0 0.1 0 0.1 units box
create_box 1 box
lattice sc 0.02 origin 0.5 0.5 0.5
create_atoms 1 box
mass 1 0.008
velocity all create 1.0 4928 dist gaussian
pair_style sph3d 0.024
pair_coeff 1 1 fluid 1000 20 7 1e-3
fix 1 all sph3d/euler
compute rho all property/atom rho
dump d all custom 5 out.dump id x y z vx c_rho
dump_modify d format float %.17g time yes
timestep 1e-4
run 10
"""
    run_lmp(deck, wd, np_=2)
    return wd / "out.dump"


def test_frames_stream_in_order(written):
    frs = list(dump.frames(written))
    assert [f["step"] for f in frs] == [0, 5, 10]
    assert [f["time"] for f in frs] == pytest.approx([0.0, 5e-4, 1e-3], rel=1e-12)
    assert all(f["n"] == 125 and f["data"].shape == (125, 6) for f in frs)
    assert frs[0]["columns"] == ["id", "x", "y", "z", "vx", "c_rho"]
    assert frs[0]["box"] == pytest.approx(np.array([[0.0, 0.1]] * 3))


def test_values_are_the_printed_ones_and_sorted_by_id(written):
    last = dump.frame(written, -1)
    assert last["step"] == 10
    c = dump.columns(last)
    assert list(c["id"]) == list(range(1, 126))
    # the text of the last frame, by id: each value read back equals float() of its text
    text = written.read_text().split("ITEM: ATOMS")[-1].splitlines()[1:]
    rows = {int(r.split()[0]): r.split() for r in text}
    for k in (1, 63, 125):
        assert [float(v) for v in rows[k]] == [c[n][k - 1] for n in last["columns"]]
    assert dump.frame(written, 0)["step"] == 0 and dump.frame(written, 1)["step"] == 5


def test_errors_say_what_is_wrong(tmp_path):
    with pytest.raises(dump.DumpError, match="no dump file"):
        list(dump.frames(tmp_path / "none.dump"))
    bad = tmp_path / "cut.dump"
    bad.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                   "ITEM: ATOMS id x\n1 0.5\n")
    with pytest.raises(dump.DumpError, match="cut short or malformed"):
        list(dump.frames(bad))
    one = tmp_path / "one.dump"
    one.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                   "ITEM: ATOMS id x\n1 0.5\n")
    assert dump.columns(dump.frame(one, 0))["x"][0] == 0.5
    with pytest.raises(dump.DumpError, match="has no frame 3"):
        dump.frame(one, 3)
    with pytest.raises(dump.DumpError, match="has no frame -2"):
        dump.frame(one, -2)
