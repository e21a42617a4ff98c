"""Running a deck with the stock lmp (or mpirun -np N lmp): the one runner of
the package (validations, benchmarks and tests use it)."""

import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from . import lammps_log

_PKG = Path(__file__).resolve().parent
ROOT = _PKG.parent.parent
# installed (make install): the decks and their data beside the package; in a checkout: examples/
EXAMPLES = _PKG / "examples" if (_PKG / "examples" / "dambreak").is_dir() else ROOT / "examples"


def lmp_env(extra_path=None):
    """Environment in which a deck's preamble finds this package (and, given
    extra_path, modules there too)."""
    e = dict(os.environ)
    paths = [str(_PKG.parent)] + ([str(extra_path)] if extra_path else [])
    e["PYTHONPATH"] = os.pathsep.join(paths + ([e["PYTHONPATH"]] if e.get("PYTHONPATH") else []))
    e.setdefault("OMP_NUM_THREADS", "1")
    if os.geteuid() == 0:
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return e


class Killed(Exception):
    """run_deck's kill_when fired: the run was killed with SIGKILL."""


class Run:
    """What run_deck returns: returncode, output (screen text: stdout and
    stderr together), log (path), wall_s, steps (the last thermo step),
    particles (read or created), ranks, maxrss_kib (with measure=True).
    ``stdout``/``stderr`` and item access (run["wall_s"]) are for convenience."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __getitem__(self, key):
        return getattr(self, key)

    @property
    def stdout(self):
        return self.output

    stderr = ""


def run_deck(deck, workdir, variables=None, nprocs=1, tend=None, log="log.lammps", progress=True,
             stream=sys.stderr, timeout=None, check=True, measure=False, echo=None, env=None, kill_when=None):
    """Run ``deck`` (a path, or the text of a deck, written to workdir/in.deck)
    in ``workdir`` with ``-var`` pairs, on ``nprocs`` ranks. With progress,
    prints the physical time reached, the step, particle-steps per second and
    (given the end time ``tend``) an ETA. ``measure`` records the peak memory
    (/usr/bin/time). With check, a failed run (nonzero exit or an ERROR in
    the log) raises RuntimeError with the end of its output; ``timeout``
    (seconds) kills the run (SIGKILL to mpirun and every rank) and raises
    TimeoutError; ``kill_when(step)``, called at each thermo row, kills it the same
    way when it returns true and raises Killed (a fault, for the tests). Returns a Run."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    if isinstance(deck, str) and "\n" in deck:
        (workdir / "in.deck").write_text(deck)
        deck = workdir / "in.deck"
    deck = Path(deck).resolve()
    # lmp reads its input as it goes: a deck edited while it runs would be read half old, half new from
    # the offset reached (a 2-mm hill run died so at its last tenth), so the run reads a copy in workdir
    # (the decks name their shared pieces by ${edir} and run in workdir: the copy reads the same files)
    copy = (workdir / deck.name).resolve()
    if copy != deck:
        shutil.copyfile(deck, copy)
        deck = copy
    cmd = ["lmp", "-in", str(deck), "-log", str(log)] + (["-echo", echo] if echo else [])
    variables = dict(variables or {})
    # the decks include the shared pieces of examples/common
    variables.setdefault("edir", str(EXAMPLES))
    for k, v in variables.items():
        cmd += ["-var", str(k), str(v)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe", "--bind-to", "none"] + cmd
    if measure:
        cmd = ["/usr/bin/time", "-o", str(workdir / "time.txt"), "-f", "%M %e"] + cmd
    t0 = time.time()
    # a process group of its own, so that a timeout kills mpirun and every rank with it (SIGKILL)
    proc = subprocess.Popen(cmd, cwd=workdir, env=env or lmp_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, bufsize=1, start_new_session=True)
    killed = []
    timer = None
    if timeout:
        def kill():
            killed.append(True)
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        timer = threading.Timer(timeout, kill)
        timer.start()
    particles, steps_done, step0, cols, last_print = 0, 0, None, None, 0.0
    out = []
    try:
        for line in proc.stdout:
            out.append(line)
            m = lammps_log.CREATED.match(line)
            if m:
                particles += int(m.group(1))
            elif lammps_log.READ_ATOMS.match(line.rstrip("\n")):
                particles += int(line.split()[0])
            m = lammps_log.DELETED.match(line)
            if m:
                particles = int(m.group(1))
            words = line.split()
            if words[:1] == ["Step"]:
                cols = words
                continue
            if line.startswith("Loop time"):
                cols = None
                continue
            if not (cols and len(words) == len(cols)):
                continue
            try:
                vals = dict(zip(cols, map(float, words)))
            except ValueError:
                continue
            step = int(vals["Step"])
            if kill_when is not None and not killed and kill_when(step):
                killed.append("at step %d" % step)
                os.killpg(proc.pid, signal.SIGKILL)
            step0 = step if step0 is None else step0
            steps_done = max(steps_done, step)
            now = time.time()
            if progress and now - last_print > 2.0:
                last_print = now
                msg = "  step %d" % step
                if "Time" in vals:
                    msg += ", t = %.4g s" % vals["Time"]
                    if tend and vals["Time"] > 0:
                        msg += ", ETA %.0f s" % ((now - t0) * (tend / vals["Time"] - 1.0))
                msg += ", %.3g particle-steps/s" % (particles * (step - step0) / max(now - t0, 1e-9))
                print(msg, file=stream, flush=True)
        rc = proc.wait()
    except BaseException:    # Ctrl-C or an error here: the run (its own process group) must not outlive us
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        raise
    finally:
        if timer:
            timer.cancel()
    output = "".join(out)
    run = Run(returncode=rc, output=output, log=workdir / log, wall_s=time.time() - t0, steps=steps_done,
              particles=particles, ranks=nprocs, maxrss_kib=None)
    if measure and (workdir / "time.txt").is_file():
        w = (workdir / "time.txt").read_text().split()
        run.maxrss_kib = int(w[-2]) if len(w) >= 2 and w[-2].isdigit() else None
    if killed and killed[0] is not True:
        raise Killed("lmp killed %s in %s" % (killed[0], workdir))
    if killed:
        raise TimeoutError("lmp ran past its %g s in %s:\n%s" % (timeout, workdir, output[-3000:]))
    if check and (rc != 0 or "ERROR" in output):
        raise RuntimeError("lmp failed (rc=%d) in %s:\n%s" % (rc, workdir, output[-4000:]))
    return run
