"""The collapse deck (examples/collapse) gives the same particles with newton
on and off and on 1, 2 and 4 MPI ranks (4 oversubscribed on 2 cores; 2 and 4
with fix balance moving the domain boundaries, so particles migrate between
ranks). Only the order of floating-point sums differs, so after 150 steps the
largest relative difference of x, v and rho must stay below 1e-9 (measured:
~1e-13; the printed numbers report it)."""

import numpy as np
import pytest

from conftest import EXAMPLES, read_dump_last, run_lmp

DECK = EXAMPLES / "collapse" / "in.collapse"
STEPS = 150


def final_state(tmp_path, np_, newton):
    wd = tmp_path / f"np{np_}_{newton}"
    wd.mkdir()
    text = DECK.read_text().replace("variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    text = text.replace("atom_style     sph3d", "atom_style     sph3d\nnewton %s" % newton)
    text = text.replace("run            ${nrun}",
                        "undump snap\ndump fin all custom %d final.dump id type x y z vx vy vz c_rho\n"
                        "dump_modify fin format float %%.17g\nrun %d" % (STEPS, STEPS))
    run_lmp(text, wd, np_=np_, vars_={"dr": 0.02, "dumpdt": 1.0})
    return read_dump_last(wd / "final.dump")


def rel(a, b):
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return final_state(tmp_path_factory.mktemp("ref"), 1, "on")


@pytest.mark.parametrize("np_,newton", [(1, "off"), (2, "on"), (2, "off"), (4, "on")])
def test_same_result(reference, tmp_path, np_, newton):
    s = final_state(tmp_path, np_, newton)
    assert np.array_equal(s["id"], reference["id"])
    v = np.stack([s["vx"], s["vy"], s["vz"]])
    v0 = np.stack([reference["vx"], reference["vy"], reference["vz"]])
    assert np.max(np.abs(v0)) > 0.1  # the column is collapsing
    diffs = {"x": rel(np.stack([s["x"], s["y"], s["z"]]), np.stack([reference["x"], reference["y"], reference["z"]])),
             "v": rel(v, v0), "rho": rel(s["c_rho"], reference["c_rho"])}
    print("np=%d newton=%s largest relative differences after %d steps: %s" % (np_, newton, STEPS, diffs))
    assert max(diffs.values()) < 1e-9
