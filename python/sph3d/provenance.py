"""Where a number comes from: the machine, the date, the LAMMPS version, the
compiler flags of the build and the commit; recorded with every result that
the validations and benchmarks write."""

import os
import platform
import re
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent


def cpu_identity(cpuinfo="/proc/cpuinfo"):
    """The CPU's family and model numbers and the vector units SPH3D's paths use (two hosts that
    lscpu names alike, "AMD EPYC", may be Zen 2 and Zen 5: the speed differs with them)."""
    out = {"family": None, "model": None, "vector": []}
    try:
        text = Path(cpuinfo).read_text()
    except OSError:
        return out
    for key in ("cpu family", "model"):
        m = re.search(r"^%s\s*:\s*(\d+)" % key, text, re.M)
        if m:
            out["family" if key == "cpu family" else "model"] = int(m.group(1))
    m = re.search(r"^flags\s*:(.*)$", text, re.M)
    flags = set(m.group(1).split()) if m else set()
    out["vector"] = [f for f in ("sse2", "avx", "avx2", "fma", "avx512f", "avx512vl") if f in flags]
    return out


def machine():
    """CPU model (lscpu), its family, model and vector units, core count and today's date."""
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in subprocess.run(
            ["lscpu"], capture_output=True, text=True).stdout.splitlines() if l.startswith("Model name"))
    except Exception:
        cpu = platform.processor() or "unknown"
    ident = cpu_identity()
    return {"cpu": cpu, "cpu_family": ident["family"], "cpu_model": ident["model"], "cpu_vector": ident["vector"],
            "cores": os.cpu_count(), "date": time.strftime("%Y-%m-%d")}


def lammps_version():
    """The LAMMPS version SPH3D was built against (sph3d_attach refuses any other)."""
    try:
        from ._library import load_library
        return load_library().sph3d_lammps_version().decode()
    except Exception:
        return "unknown"


def compiler_flags(build=None):
    """The C++ flags of SPH3D's build (CMake's flags.make) and the compiler."""
    flags = {"sph3d": "unknown"}
    fm = Path(build or ROOT / "build") / "CMakeFiles" / "sph3d.dir" / "flags.make"
    if fm.is_file():
        m = re.search(r"^CXX_FLAGS = (.*)$", fm.read_text(), re.M)
        flags["sph3d"] = m.group(1).strip() if m else "unknown"
    try:
        flags["compiler"] = subprocess.run(["c++", "--version"], capture_output=True,
                                           text=True).stdout.splitlines()[0]
    except Exception:
        pass
    return flags


def commit():
    """The checkout's commit (with '+changes' when the tree differs), or None."""
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                             text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True).stdout.strip()
        return (rev + ("+changes" if dirty else "")) or None
    except Exception:
        return None


def header():
    """The provenance block of a result file."""
    m = machine()
    m["time"] = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    return {"machine": m, "lammps": lammps_version(), "flags": compiler_flags(), "commit": commit()}
