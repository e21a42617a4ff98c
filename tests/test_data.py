"""sph3d.data, the package's one writer and reader of data files: a file it writes
is read back by LAMMPS's read_data (atom_style sph3d) with the same particles,
types, masses and densities, and by sph3d.data.read with the same numbers to the
digits written (12 significant: half a unit of the 12th digit, relative 5e-12 at most); inconsistent input is refused."""

import numpy as np
import pytest

from sph3d import data

BOX = ((-0.1, 0.2), (0.0, 0.15), (-0.05, 0.3))
MASSES = {1: 1.25e-4, 2: 1.0e-3, 3: 1.0e-3}


def particles(n=40, seed=3):
    rng = np.random.default_rng(seed)
    lo, hi = np.array(BOX)[:, 0], np.array(BOX)[:, 1]
    x = lo + (hi - lo) * rng.uniform(0.05, 0.95, (n, 3))
    t = rng.integers(1, 4, n)
    rho = 1000.0 + 20.0 * rng.standard_normal(n)
    return t, rho, x


def test_written_file_reads_back_in_lammps_and_python(lammps_instance, tmp_path):
    t, rho, x = particles()
    path = tmp_path / "p.data"
    data.write(path, BOX, MASSES, t, rho, x, "test particles")
    d = data.read(path)
    assert np.array_equal(d["id"], np.arange(1, len(t) + 1)) and np.array_equal(d["type"], t)
    assert d["masses"] == pytest.approx(MASSES, rel=5e-12)
    assert np.allclose(d["box"], BOX, rtol=5e-12, atol=0)
    assert np.allclose(d["rho"], rho, rtol=5e-12, atol=0) and np.allclose(d["x"], x, rtol=5e-12, atol=0)
    L = lammps_instance
    L.commands_string(f"""
units si
atom_style sph3d
atom_modify map array
read_data {path}
""")
    n = L.get_natoms()
    assert n == len(t)
    order = np.argsort(L.numpy.extract_atom("id")[:n])
    assert np.array_equal(np.array(L.numpy.extract_atom("type")[:n])[order], t)
    assert np.array_equal(np.array(L.numpy.extract_atom("rho")[:n])[order], d["rho"])
    assert np.array_equal(np.array(L.numpy.extract_atom("x")[:n])[order], d["x"])
    assert np.array_equal(np.array(L.numpy.extract_atom("mass")[1:4]), [d["masses"][k] for k in (1, 2, 3)])


def test_inconsistent_input_is_refused(tmp_path):
    t, rho, x = particles(5)
    with pytest.raises(ValueError, match="5 types, 4 densities"):
        data.write(tmp_path / "a.data", BOX, MASSES, t, rho[:4], x, "bad")
    with pytest.raises(ValueError, match="masses for types"):
        data.write(tmp_path / "b.data", BOX, {1: 1.0, 3: 1.0}, t, rho, x, "bad")
