"""Two builds (or several commits) of SPH3D on the same dam-break window
(bench/bench.py's parts ``ab`` and ``history``).

- ab: builds A and B (two libsph3d.so) on the window at dr = 0.04 m, 1 rank,
  ROUNDS times, A B A B one after the other, or side by side (both at the same
  moment, one rank each, so that a busy host slows both alike); prints each
  round and per build the fastest and the median loop (this host's timings
  drift from minute to minute: the fastest run is the least disturbed one);
  writes WORK/ab.json, not a result of record.
- history: the library of each listed commit built in a git worktree under
  WORK/history (not in git) and run on the window REPEAT times, alternating;
  writes OUT/history.json.
"""

import statistics
import subprocess
import sys
import threading

from bench_common import ROOT, state, window, write

# the commits of the pair loop's optimisations (docs/benchmarks: history.json)
HISTORY = ["07e2e8e", "00c3014", "7d3c385", "2388cf8", "98a4893", "7b51a06", "c380b4b", "b489f24"]


def part_ab(cfg, work, out, libs, rounds=6, steps=300, side_by_side=False):
    if not libs or len(libs) != 2:
        raise SystemExit("bench ab: --libs LIB_A LIB_B (two libsph3d.so)")
    st = state(cfg, work, "default")
    runs = {"A": [], "B": []}
    for r in range(1, rounds + 1):
        def one(lab, lib):
            runs[lab].append(window("sph3d", st, work / "ab" / lab, steps, library=lib))
        if side_by_side:
            threads = [threading.Thread(target=one, args=(lab, lib)) for lab, lib in zip("AB", libs)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            a, b = runs["A"][-1], runs["B"][-1]
            print("round %d: loop A %.3f s, B %.3f s, B/A %.3f" % (r, a["loop_s"], b["loop_s"],
                                                                  b["loop_s"] / a["loop_s"]), flush=True)
        else:
            for lab, lib in zip("AB", libs):
                one(lab, lib)
                print("round %d %s %.3f s" % (r, lab, runs[lab][-1]["loop_s"]), flush=True)
    res = {"libs": dict(zip("AB", [str(x) for x in libs])), "steps": steps, "side_by_side": side_by_side}
    for lab in "AB":
        t = [x["loop_s"] for x in runs[lab]]
        res[lab] = {"loop_s": t, "fastest": min(t), "median": statistics.median(t)}
        print("%s: fastest %.3f s, median %.3f s over %d runs" % (lab, min(t), statistics.median(t), len(t)))
    write(work, "ab", res)
    return res


def _build(sha, work):
    d = work / "history" / sha
    lib = d / "build" / "libsph3d.so"
    if lib.is_file():
        return lib
    hdr = subprocess.run(["bash", str(ROOT / "tools" / "setup.sh")], capture_output=True, text=True,
                         check=True).stdout.strip().splitlines()[-1]
    subprocess.run(["git", "-C", str(ROOT), "worktree", "prune"], check=True)
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "-f", "--detach", str(d), sha], check=True,
                   capture_output=True)
    subprocess.run(["cmake", "-S", str(d), "-B", str(d / "build"), "-DLAMMPS_SOURCE_DIR=" + hdr], check=True,
                   capture_output=True)
    subprocess.run(["cmake", "--build", str(d / "build"), "-j", "2"], check=True, capture_output=True)
    return lib


def part_history(cfg, work, out, commits=None, repeat=2):
    st = state(cfg, work, "default")
    git = lambda *a: subprocess.run(["git", "-C", str(ROOT)] + list(a), capture_output=True,  # noqa: E731
                                    text=True, check=True).stdout.strip()
    shas = [git("rev-parse", "--short", c) for c in (commits or HISTORY)]
    libs = {sha: _build(sha, work) for sha in shas}
    rows = []
    for r in range(1, repeat + 1):
        for sha in shas:
            w = window("sph3d", st, work / ("history_run_%s_%d" % (sha, r)), 200, library=libs[sha], counts="no")
            rows.append({"commit": sha, "round": r, "loop_s": w["loop_s"], "steps": w["steps"],
                         "subject": git("log", "-1", "--format=%s", sha)})
            print("history: %s round %d: %.3f s for %d steps" % (sha, r, w["loop_s"], w["steps"]), file=sys.stderr)
    return write(out, "history", {"runs": rows})
