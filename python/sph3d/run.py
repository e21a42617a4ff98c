"""Running a deck with the stock lmp (or mpirun -np N lmp), with progress."""

import os
import re
import subprocess
import sys
import time
from pathlib import Path

_PKG = Path(__file__).resolve().parent
ROOT = _PKG.parent.parent
# installed (make install): the decks and their data beside the package; in a checkout: examples/
EXAMPLES = _PKG / "examples" if (_PKG / "examples" / "dambreak").is_dir() else ROOT / "examples"


def lmp_env():
    """Environment in which a deck's preamble finds this package."""
    e = dict(os.environ)
    here = str(Path(__file__).resolve().parent.parent)
    e["PYTHONPATH"] = here + (os.pathsep + e["PYTHONPATH"] if e.get("PYTHONPATH") else "")
    e.setdefault("OMP_NUM_THREADS", "1")
    if os.geteuid() == 0:
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return e


def run_deck(deck, workdir, variables=None, nprocs=1, tend=None, log="log.lammps", progress=True,
             stream=sys.stderr, timeout=None):
    """Run ``deck`` in ``workdir`` with ``-var`` pairs. While it runs, prints the
    physical time reached, the step, particle-steps per second and (given the
    end time ``tend``) an ETA. Returns a dict: wall_s, steps, particles, ranks,
    log (path), returncode. Raises RuntimeError with the log's end on failure."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    deck = Path(deck).resolve()
    cmd = ["lmp", "-in", str(deck), "-log", log]
    variables = dict(variables or {})
    # decks under examples/ include the shared pieces of examples/common
    variables.setdefault("edir", str(deck.parent.parent))
    for k, v in variables.items():
        cmd += ["-var", str(k), str(v)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    t0 = time.time()
    proc = subprocess.Popen(cmd, cwd=workdir, env=lmp_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, bufsize=1)
    particles = 0
    cols = None
    steps_done = 0
    step0 = None
    last_print = 0.0
    tail = []
    for line in proc.stdout:
        tail = (tail + [line])[-60:]
        m = re.match(r"\s*Created (\d+) atoms", line)
        if m:
            particles += int(m.group(1))
        elif re.match(r"^\s+(\d+) atoms$", line.rstrip("\n")):    # read_data: "  N atoms"
            particles += int(line.split()[0])
        words = line.split()
        if words[:1] == ["Step"]:
            cols = words
            continue
        if line.startswith("Loop time"):
            cols = None
            continue
        if cols and len(words) == len(cols):
            try:
                vals = dict(zip(cols, map(float, words)))
            except ValueError:
                continue
            step = int(vals["Step"])
            step0 = step if step0 is None else step0
            steps_done = max(steps_done, step)
            now = time.time()
            if progress and (now - last_print > 2.0):
                last_print = now
                rate = particles * (step - step0) / max(now - t0, 1e-9)
                msg = "  step %d" % step
                if "Time" in vals:
                    msg += ", t = %.4g s" % vals["Time"]
                    if tend and vals["Time"] > 0:
                        msg += ", ETA %.0f s" % ((now - t0) * (tend / vals["Time"] - 1.0))
                msg += ", %.3g particle-steps/s" % rate
                print(msg, file=stream, flush=True)
    rc = proc.wait(timeout=timeout)
    wall = time.time() - t0
    if rc != 0:
        raise RuntimeError("lmp failed (rc=%d) in %s:\n%s" % (rc, workdir, "".join(tail[-25:])))
    return {"wall_s": wall, "steps": steps_done, "particles": particles, "ranks": nprocs,
            "log": str(workdir / log), "returncode": rc}
