"""The command-line scripts of bench/ and tools/ import the package as installed (pyproject.toml, make
setup's .venv): each starts and prints its usage, and none puts python/ on sys.path itself. A script whose
import of sph3d is broken (a function moved to another module, the package not installed) fails here."""

import subprocess
import sys

import pytest

from conftest import ROOT

SCRIPTS = ["bench/bench.py", "bench/stability.py", "bench/dambreak_lag.py", "bench/integrators.py",
           "bench/dambreak_scan.py", "bench/hill_scan.py", "bench/disorder_channel.py", "bench/scaling_model.py",
           "tools/hill_reference.py", "tools/shear_stress.py", "tools/viscous_operator.py",
           "tools/wall_corrugation.py"]


@pytest.mark.parametrize("script", SCRIPTS)
def test_the_script_starts_and_prints_its_usage(script):
    p = subprocess.run([sys.executable, "-W", "ignore", str(ROOT / script), "--help"], capture_output=True,
                       text=True, timeout=120, cwd=ROOT / "tests")
    assert p.returncode == 0 and "usage" in p.stdout.lower(), p.stdout[-1500:] + p.stderr[-1500:]


def test_every_script_is_listed_and_none_puts_the_package_on_sys_path():
    found = sorted(str(p.relative_to(ROOT)) for d in ("bench", "tools") for p in (ROOT / d).glob("*.py")
                   if "__main__" in p.read_text())
    assert set(found) <= set(SCRIPTS), set(found) - set(SCRIPTS)
    for d in ("bench", "tools"):
        for p in (ROOT / d).glob("*.py"):
            text = p.read_text()
            assert 'ROOT / "python"' not in text and '/ "python"))' not in text, p


def test_the_package_is_the_checkouts(tmp_path):
    """From another folder, with no PYTHONPATH: the interpreter of make test imports this checkout's sph3d."""
    env = {"PATH": "/usr/bin:/bin"}
    p = subprocess.run([sys.executable, "-c", "import sph3d; print(sph3d.__file__)"], capture_output=True,
                       text=True, timeout=60, cwd=tmp_path, env=env)
    assert p.returncode == 0 and p.stdout.strip() == str(ROOT / "python" / "sph3d" / "__init__.py"), p.stderr
