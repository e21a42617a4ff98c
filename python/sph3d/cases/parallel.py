"""Serial against parallel (§5.4): examples/parallel_check/in.parallel on 1, 2
and N ranks, summation ordered (bit for bit) and fast (round-off).

    /usr/bin/python3 -m sph3d validate parallel --size quick|default|paper --np N --json F --plot F
"""

import time
from pathlib import Path

import numpy as np

from .. import analysis, lammps_log, plots, provenance
from ..run import EXAMPLES, run_deck


PARALLEL_SIZES = {"quick": {"dr": 0.02}, "default": {"dr": 0.01}, "paper": {"dr": 0.005}}


def _probes(path):
    names, a = analysis.read_ave_time(path)
    return a


def validate_parallel(size, workdir, nprocs=4):
    """Serial against parallel (§5.4). Two summation modes of pair_style sph3d:
    ``ordered`` (each particle sums its neighbours in atom-ID order: the same
    floating-point operations on any number of ranks) must agree bit for bit;
    ``fast`` (the default, half neighbour lists) agrees to round-off, which the
    free-surface flow then amplifies: the step-by-step growth is reported.
    Speed-ups are of the fast mode, 1 -> 2 ranks with and without fix balance."""
    cfg = PARALLEL_SIZES[size]
    deck = EXAMPLES / "parallel_check" / "in.parallel"
    plan = [("fast", 1, "no"), ("fast", 2, "yes"), ("fast", 2, "no"),
            ("ordered", 1, "no"), ("ordered", 2, "yes"), ("ordered", nprocs, "yes")]
    runs = {}
    t0 = time.time()
    for mode, np_, bal in plan:
        label = "%s_np%d_%s" % (mode, np_, "balance" if bal == "yes" else "static")
        if label in runs:
            continue
        wd = Path(workdir) / label
        r = run_deck(deck, wd, nprocs=np_, progress=False,
                     variables={"dr": cfg["dr"], "balance": bal, "summation": mode})
        lp = lammps_log.loop(r["log"])
        loop, procs, steps, natoms = lp["loop_s"], lp["ranks"], lp["steps"], lp["atoms"]
        runs[label] = {"dir": wd, "mode": mode, "ranks": np_, "balance": bal, "loop_s": loop,
                       "wall_s": r["wall_s"], "steps": steps, "particles": natoms}

    def rel(a, b):
        scale = np.max(np.abs(b))
        return float(np.max(np.abs(a - b)) / scale) if scale > 0 else float(np.max(np.abs(a - b)))

    def final_frame(d):
        # full precision: MDAnalysis keeps float32, too coarse to show round-off
        a = analysis.read_dump_exact(d / "parallel.dump")
        return np.stack([a["x"], a["y"], a["z"]], 1), np.stack([a["vx"], a["vy"], a["vz"]], 1)

    out = {}
    for label, r in runs.items():
        ref = runs["%s_np1_static" % r["mode"]]
        if r is ref:
            continue
        p0, p = _probes(ref["dir"] / "parallel.probes"), _probes(r["dir"] / "parallel.probes")
        f0, f = _probes(ref["dir"] / "parallel.field"), _probes(r["dir"] / "parallel.field")
        x0, v0 = final_frame(ref["dir"])
        x1, v1 = final_frame(r["dir"])
        # probe columns: step, then (vx, vz, rho, neighbours) for each of 6 probes
        col = lambda o: [1 + 4 * k + o for k in range(6)]  # noqa: E731
        vel = col(0) + col(1)
        probe = {"velocity": rel(p[:, vel], p0[:, vel]), "density": rel(p[:, col(2)], p0[:, col(2)]),
                 "neighbours": rel(p[:, col(3)], p0[:, col(3)])}
        growth = (np.max(np.abs(p[:, vel] - p0[:, vel]), axis=1) / np.max(np.abs(p0[:, vel]))).tolist()
        out[label] = {
            "mode": r["mode"], "ranks": r["ranks"], "balance": r["balance"], "probes": probe,
            "field": {"position": rel(x1, x0), "velocity": rel(v1, v0),
                      "density_sum": rel(f[:, 1], f0[:, 1]), "neighbour_sum": rel(f[:, 2], f0[:, 2])},
            "growth_steps": p[:, 0].tolist(), "growth_velocity": growth, "loop_s": r["loop_s"],
            "speedup": ref["loop_s"] / r["loop_s"],
        }
    ordered = [v for v in out.values() if v["mode"] == "ordered"]
    fast = out["fast_np2_balance"]
    return {"case": "parallel", "size": size, "ranks": nprocs, "machine": provenance.machine(),
            "geometry": "2-D dam break extruded in y: tank 0.8 m long with walls at x = 0, 0.8 and z = 0, "
                        "water column 0.2 m x 0.4 m at x = 0, periodic width 12 dr, "
                        "wall + 3 fictitious layers",
            "dr": cfg["dr"], "particles": runs["fast_np1_static"]["particles"],
            "steps": runs["fast_np1_static"]["steps"], "wall_s": time.time() - t0,
            # per-particle values; the field sums are reductions over ranks, whose
            # order (and so last bits) depends on the decomposition
            "ordered_largest_difference": max(max(max(v["probes"].values()), v["field"]["position"],
                                                  v["field"]["velocity"]) for v in ordered),
            "ordered_field_sum_difference": max(v["field"]["density_sum"] for v in ordered),
            "fast_probe_difference": max(fast["probes"].values()),
            "speedup_np2_balance": out["fast_np2_balance"]["speedup"],
            "speedup_np2_static": out["fast_np2_static"]["speedup"],
            "serial_loop_s": runs["fast_np1_static"]["loop_s"],
            "oversubscribed": nprocs > (__import__("os").cpu_count() or 1), "runs": out}


def plot_parallel(res, path):
    plt = plots.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, r in res["runs"].items():
        g = np.maximum(np.array(r["growth_velocity"]), 1e-18)
        ax[0].semilogy(r["growth_steps"], g, label="%s (0 shown as 1e-18)" % label if r["mode"] == "ordered"
                       else label)
    ax[0].set_xlabel("step"); ax[0].set_ylabel("max |u_N - u_1| / max |u_1| (probes)")
    ax[0].set_title("serial vs parallel, probe velocities"); ax[0].legend(fontsize=7)
    labels = [l for l in res["runs"] if res["runs"][l]["mode"] == "fast"]
    ax[1].bar([l.replace("fast_", "") for l in labels], [res["runs"][l]["speedup"] for l in labels])
    ax[1].set_ylabel("speed-up over 1 rank (loop time)")
    ax[1].set_title("%d particles, %s cores" % (res["particles"], res["machine"]["cores"]))
    fig.suptitle("SPH3D parallel check, %s, %s" % (res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    plots.save(fig, path, dpi=110)
