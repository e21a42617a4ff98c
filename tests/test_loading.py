"""The four ways of loading SPH3D: the stock lmp with the deck preamble, mpirun,
Python (sph3d.attach), and the lammpsplugin_init entry point of `plugin load`.
The same deck (examples/collapse, 50 steps, dr = 2 cm) must give the same
particles every way (to 1e-12 relative: the same code, the same sums)."""

import ctypes
import subprocess

import numpy as np

from conftest import EXAMPLES, ROOT, env, read_dump_last, run_lmp

STEPS = 50


def deck_text(outname):
    text = (EXAMPLES / "collapse" / "in.collapse").read_text().replace(
        "variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    return text.replace("run            ${nrun}",
                        "undump snap\ndump fin all custom %d %s id type x y z vx vy vz c_rho\n"
                        "dump_modify fin format float %%.17g\nrun %d" % (STEPS, outname, STEPS))


def test_stock_lmp_serial_and_mpirun(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    run_lmp(deck_text("out.dump"), tmp_path / "a", vars_={"dr": 0.02})
    p = run_lmp(deck_text("out.dump"), tmp_path / "b", np_=2, vars_={"dr": 0.02})
    assert "2 MPI tasks" in (tmp_path / "b" / "log.lammps").read_text()
    a = read_dump_last(tmp_path / "a" / "out.dump")
    b = read_dump_last(tmp_path / "b" / "out.dump")
    assert np.max(np.abs(a["vx"])) > 0.01
    for c in ("x", "z", "vx", "vz", "c_rho"):
        assert np.allclose(a[c], b[c], rtol=1e-12, atol=1e-12 * np.max(np.abs(a[c])))


PYRUN = r"""
from lammps import lammps
import sph3d
L = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "dr", "0.02"])
assert sph3d.attach(L) > 0
assert sph3d.attach(L) > 0          # twice is harmless
lines = open(%(deck)r).read().splitlines()
body = "\n".join(l for l in lines if not l.startswith("python sph3d_load"))
L.commands_string(body)
rho = sph3d.density(L)
n = L.extract_global("nlocal")
assert rho.shape[0] >= n and rho[:n].min() > 900.0
print("OK", n)
"""


def test_python_attach_gives_same_run(tmp_path):
    (tmp_path / "py").mkdir()
    (tmp_path / "lmp").mkdir()
    deck = tmp_path / "py" / "in.deck"
    deck.write_text(deck_text("out.dump"))
    script = PYRUN % {"deck": str(deck)}
    p = subprocess.run(["/usr/bin/python3", "-c", script], cwd=tmp_path / "py", env=env(),
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0 and "OK" in p.stdout, p.stdout + p.stderr
    run_lmp(deck_text("out.dump"), tmp_path / "lmp", vars_={"dr": 0.02})
    a = read_dump_last(tmp_path / "py" / "out.dump")
    b = read_dump_last(tmp_path / "lmp" / "out.dump")
    for c in ("x", "z", "vx", "vz", "c_rho"):
        assert np.array_equal(a[c], b[c])


def test_preamble_twice_is_harmless(tmp_path):
    from conftest import PREAMBLE
    deck = PREAMBLE + PREAMBLE + """units si
atom_style sph3d
region box block 0 1 0 1 0 1
create_box 1 box
print "attached twice"
"""
    p = run_lmp(deck, tmp_path)
    assert "attached twice" in p.stdout


class _Plugin(ctypes.Structure):
    _fields_ = [("version", ctypes.c_char_p), ("style", ctypes.c_char_p), ("name", ctypes.c_char_p),
                ("info", ctypes.c_char_p), ("author", ctypes.c_char_p), ("creator", ctypes.c_void_p),
                ("handle", ctypes.c_void_p)]


def test_plugin_entry_point(lammps_instance):
    """lammpsplugin_init registers the pair and fix styles through the callback
    that the PLUGIN package passes (here: a recorder), with the LAMMPS version,
    and adds atom_style sph3d to the instance, which then accepts it."""
    import sph3d
    lib = sph3d.load_library()
    seen = []
    REG = ctypes.CFUNCTYPE(None, ctypes.POINTER(_Plugin), ctypes.c_void_p)

    @REG
    def register(p, lmp):
        seen.append((p.contents.style.decode(), p.contents.name.decode(), p.contents.version.decode(),
                     bool(p.contents.creator)))

    lib.lammpsplugin_init.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    lib.lammpsplugin_init(lammps_instance.lmp, None, ctypes.cast(register, ctypes.c_void_p))
    names = {(s, n) for s, n, _, _ in seen}
    assert {("pair", "sph3d"), ("fix", "sph3d/euler"), ("fix", "sph3d/dt"), ("fix", "sph3d/flowrate"),
            ("fix", "sph3d/sample"), ("compute", "sph3d/probe")} <= names
    assert all(v == lib.sph3d_lammps_version().decode() == "29 Sep 2021" for _, _, v, _ in seen)
    assert all(c for *_, c in seen)
    lammps_instance.command("atom_style sph3d")
    assert lammps_instance.extract_setting("dimension") == 3
