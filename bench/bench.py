#!/usr/bin/env python3
"""SPH3D benchmarks, side by side with LAMMPS's own SPH package (the peer).

    /usr/bin/python3 bench/bench.py all            # every part (make bench)
    /usr/bin/python3 bench/bench.py PART ...       # states throughput peer skin scaling memory poiseuille
                                                   # dambreak papercase summary; hillpaper (the hill at
                                                   # the paper's size, hours: not in all)
    /usr/bin/python3 bench/bench.py all --size quick --out DIR   # the tiny run of the test suite

Each part writes DIR/PART.json (and a PNG where it has a plot) with the date,
the machine (lscpu model, cores), the compiler flags and the LAMMPS version;
``summary`` (run last by ``all``) writes DIR/summary.md, the table of the
README. Runs are real lmp runs of the decks in bench/ and examples/; work files
go to out/bench/ (not in git). Timings are whole ``run`` loops as LAMMPS
reports them ("Loop time"), never the set-up.
"""

import argparse
import json
import math
import os
import re
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(HERE))

from sph3d import analysis, lammps_log, provenance, reference  # noqa: E402
from sph3d.run import EXAMPLES, lmp_env, run_deck  # noqa: E402
from sph3d.cases.dambreak import arrival_time, marin_heights, rms_window  # noqa: E402
import lammps_sph_peer as peer  # noqa: E402

DAMBREAK = EXAMPLES / "dambreak" / "in.dambreak"
H_CHANNEL, UB = 2.0, 1.0
H2_XY, H4_XY = (0.992, 0.5), (2.638, 0.5)

# what each size runs: "full" is make bench, "quick" the regression guard of make test
SIZES = {
    "full": {
        "resolutions": {"default": 0.04, "paper": 0.55 / 30},
        "state_t": 0.2,                      # the windows start here: the column is collapsing
        "window_steps": {"default": 200, "paper": 60},
        "peer_rounds": 2, "peer_steps": 200,
        "skins": [0.15, 0.3, 0.5, 0.8],
        "scaling": "paper", "scaling_steps": 60,
        "channel_N": [8, 12, 16, 24], "channel_nu": 0.1, "channel_tend": 32.0,
        "dambreak_dr": [0.08, 0.06, 0.05, 0.04], "dambreak_tend": 6.0,
        # the peer keeps its particles in the tank only with dt = 0.05 h/c0 (at 0.2 it lost
        # all of them by 1.6 s, at 0.1 a sixth by 1.5 s at dr = 0.04); 0.04 would take 20 min
        "peer_dambreak_dr": [0.08, 0.06, 0.05], "peer_dambreak_dtf": 0.05,
        "papercase": "paper",                # the paper's full case: validate dambreak --size paper
    },
    "quick": {
        "resolutions": {"default": 0.08, "paper": 0.07},
        "state_t": 0.02,
        "window_steps": {"default": 20, "paper": 20},
        "peer_rounds": 1, "peer_steps": 20,
        "skins": [0.3, 0.5],
        "scaling": "paper", "scaling_steps": 20,
        "channel_N": [6, 8, 10], "channel_nu": 0.1, "channel_tend": 0.5,
        "dambreak_dr": [0.08, 0.07, 0.06], "dambreak_tend": 0.1,
        "peer_dambreak_dr": [0.08, 0.07, 0.06], "peer_dambreak_dtf": 0.05,
        "papercase": "quick",
    },
}


# ---------------------------------------------------------------------------
# running lmp and reading its log

def header():
    """The provenance of a result (sph3d.provenance), with the peer's compiler flags."""
    h = provenance.header()
    try:
        h["flags"]["peer"] = (Path(peer.library_path()).parent / "flags").read_text().strip()
    except Exception:
        h["flags"]["peer"] = "unknown"
    return h


def run_lmp(deck, wd, variables, nprocs=1, timeout=None):
    """Runs a deck in wd through the package's runner; returns (log text, peak
    resident memory in KiB of the largest process, wall seconds)."""
    r = run_deck(deck, wd, variables, nprocs=nprocs, progress=False, timeout=timeout, measure=True,
                 env=lmp_env(extra_path=HERE))
    return Path(r.log).read_text(), r.maxrss_kib, r.wall_s


parse_loop = lammps_log.loop    # the last run of a log: loop time, timers, thermo


def count_types(data):
    """Particles per type in a data file."""
    counts, section = {}, None
    for line in Path(data).read_text().splitlines():
        w = line.split()
        if w and w[0] in ("Atoms", "Velocities", "Masses"):
            section = w[0]
            continue
        if section == "Atoms" and len(w) >= 6:
            counts[int(w[1])] = counts.get(int(w[1]), 0) + 1
    return counts


def write(out, name, res):
    out.mkdir(parents=True, exist_ok=True)
    res = dict(header(), **res)
    (out / (name + ".json")).write_text(json.dumps(res, indent=1) + "\n")
    print("bench: wrote %s" % (out / (name + ".json")), file=sys.stderr)
    return res


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p


def finish(fig, ax, path, ylabel, title, ticks=None, ticklabels=None, tickfont=7, legend=True):
    """The common end of every plot of the benchmarks: labels, title, legend, PNG."""
    if ticklabels is not None:
        ax.set_xticks(ticks if ticks is not None else range(len(ticklabels)))
        ax.set_xticklabels(ticklabels, fontsize=tickfont)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    if legend:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


# ---------------------------------------------------------------------------
# states: the dam break at t = state_t, for SPH3D and converted for the peer

def state(cfg, work, res):
    dr = cfg["resolutions"][res]
    wd = work / ("state_%s" % res)
    data = wd / "sph3d.data"
    pdata = wd / "peer.data"
    stamp = wd / "stamp.json"
    want = {"dr": dr, "t": cfg["state_t"]}
    if not (data.is_file() and pdata.is_file() and stamp.is_file() and json.loads(stamp.read_text()) == want):
        print("bench: dam-break state at t = %g s, dr = %.5g m" % (cfg["state_t"], dr), file=sys.stderr)
        run_lmp(HERE / "in.state", wd, {"deck": DAMBREAK, "dr": dr, "tend": cfg["state_t"],
                                        "state": data.name, "out": "state"}, nprocs=2)
        peer.convert_data(data, pdata)
        stamp.write_text(json.dumps(want))
    counts = count_types(data)
    return {"dr": dr, "sph3d": data, "peer": pdata, "particles": sum(counts.values()), "fluid": counts.get(1, 0)}


def part_states(cfg, work, out):
    return {res: {k: (str(v) if isinstance(v, Path) else v) for k, v in state(cfg, work, res).items()}
            for res in cfg["resolutions"]}


# ---------------------------------------------------------------------------
# windows of the dam break

def window(code, st, wd, steps, nprocs=1, balance="none", **extra):
    deck = HERE / ("in.window_%s" % code)
    variables = {"data": st[code], "dr": st["dr"], "steps": steps, "balance": balance}
    variables.update(extra)
    log, rss, wall = run_lmp(deck, wd, variables, nprocs=nprocs)
    r = parse_loop(log)
    r.update({"code": code, "maxrss_kib": rss, "fluid": st["fluid"], "options": {k: str(v) for k, v in
                                                                                 variables.items() if k != "data"}})
    r["step_ms"] = 1e3 * r["loop_s"] / max(r["steps"], 1)
    r["fluid_steps_per_s"] = st["fluid"] * r["steps"] / r["loop_s"] if r["loop_s"] > 0 else None
    cols, rows = r.pop("thermo_cols"), r.pop("thermo")
    if code == "sph3d" and cols and "c_pc[1]" in cols and rows:
        a = np.array(rows)
        ip, ie, ib, it = (cols.index("c_pc[%d]" % k) for k in (1, 2, 3, 4))
        r["pairs_in_support"] = float(np.mean(a[:, ip]))
        r["list_entries"] = float(a[-1, ie])
        r["list_builds"] = int(a[-1, ib] - a[0, ib]) if len(a) > 1 else int(a[-1, ib])
        r["list_build_s_per_rank"] = float(a[-1, it] - (a[0, it] if len(a) > 1 else 0.0)) / r["ranks"]
        r["pair_interactions_per_s"] = (r["pairs_in_support"] * r["steps"] / r["loop_s"]
                                        if r["loop_s"] > 0 else None)
        r["time_physical"] = float(a[-1, cols.index("Time")] - a[0, cols.index("Time")])
    elif rows and cols and "Time" in cols:
        a = np.array(rows)
        r["time_physical"] = float(a[-1, cols.index("Time")] - a[0, cols.index("Time")])
        r["list_builds"] = r["lammps_builds"]
    return r


def part_throughput(cfg, work, out):
    res = {"what": "SPH3D on the dam-break deck's physics, a window from t = %g s (flow under way), "
                   "adaptive time step, no output; 2 ranks with weighted rcb balancing (the production set-up) "
                   "and 1 rank" % cfg["state_t"], "runs": {}}
    for name in cfg["resolutions"]:
        st = state(cfg, work, name)
        steps = cfg["window_steps"][name]
        runs = {}
        for label, nprocs, bal in (("2 ranks rcb", 2, "rcb"), ("1 rank", 1, "none")):
            runs[label] = window("sph3d", st, work / ("throughput_%s_%d" % (name, nprocs)), steps, nprocs, bal)
        res["runs"][name] = {"dr": st["dr"], "particles": st["particles"], "fluid": st["fluid"], "windows": runs}
    res = write(out, "throughput", res)
    p = plt()
    fig, ax = p.subplots(figsize=(8, 4))
    labels, bottoms = [], None
    secs = ("Pair", "Neigh", "Comm", "Modify", "Other")
    bars = []
    for name, rr in res["runs"].items():
        for label, w in rr["windows"].items():
            labels.append("%s\n%s\n%d particles" % (name, label, rr["particles"]))
            bars.append([1e3 * w["timers"].get(s, 0.0) / w["steps"] for s in secs])
    bars = np.array(bars)
    bottoms = np.zeros(len(labels))
    for k, s in enumerate(secs):
        ax.bar(range(len(labels)), bars[:, k], bottom=bottoms, label=s)
        bottoms += bars[:, k]
    finish(fig, ax, out / "throughput.png", "ms per step",
           "SPH3D dam-break step, LAMMPS timer breakdown (Modify holds Eq. 7 and the list build)",
           ticklabels=labels)
    return res


# ---------------------------------------------------------------------------
# the peer, A/B/A/B on the identical particle set

def part_peer(cfg, work, out):
    st = state(cfg, work, "default")
    steps = cfg["peer_steps"]
    lib = peer.library_path()
    # the same neighbours: both codes' lists at step 0 of the same state
    a0 = window("sph3d", st, work / "peer_n_sph3d", 0, adaptive="no", dtf=0.2)
    b0 = window("peer", st, work / "peer_n_peer", 0)
    rounds = []
    for k in range(cfg["peer_rounds"]):
        a = window("sph3d", st, work / ("peer_A%d" % k), steps, adaptive="no", dtf=0.2)
        b = window("peer", st, work / ("peer_B%d" % k), steps)
        rounds.append({"sph3d": a, "peer": b, "ratio": b["step_ms"] / a["step_ms"]})
    own = window("sph3d", st, work / "peer_own_dt", steps)    # SPH3D at its own adaptive step
    ratios = [r["ratio"] for r in rounds]
    pA = np.mean([r["sph3d"]["step_ms"] for r in rounds])
    pB = np.mean([r["peer"]["step_ms"] for r in rounds])
    tA = own["loop_s"] / own["time_physical"] if own.get("time_physical") else None
    tB = np.mean([r["peer"]["loop_s"] / r["peer"]["time_physical"] for r in rounds])
    res = {"what": "per step on the identical dam-break particle set (state at t = %g s, dr = %g m, %d particles, "
                   "%d fluid), 1 rank, same fixed time step 0.2 h/c0 (the peer's stable one), same skin, "
                   "sort and rebuild policy, alternating A (SPH3D) / B (peer)" % (cfg["state_t"], st["dr"],
                                                                                st["particles"], st["fluid"]),
           "peer_library": lib,
           "neighbours_step0": {"sph3d_list_entries": a0.get("list_entries"),
                                "peer_lammps_neighbors": b0.get("lammps_neighbors")},
           "rounds": rounds, "ratio_per_round": ratios, "ratio_mean": float(np.mean(ratios)),
           "sph3d_step_ms": float(pA), "peer_step_ms": float(pB),
           "sph3d_own_dt": own,
           "wall_s_per_physical_s": {"sph3d_adaptive": tA, "peer_fixed_0.2": float(tB)},
           "ratio_per_physical_second": (float(tB / tA) if tA else None)}
    res = write(out, "peer", res)
    p = plt()
    fig, ax = p.subplots(figsize=(7, 4))
    x = np.arange(len(rounds))
    ax.bar(x - 0.2, [r["sph3d"]["step_ms"] for r in rounds], 0.4, label="SPH3D")
    ax.bar(x + 0.2, [r["peer"]["step_ms"] for r in rounds], 0.4, label="LAMMPS SPH package")
    finish(fig, ax, out / "peer.png", "ms per step (1 rank)",
           "identical dam-break particle set, %d particles, %s" % (st["particles"], res["machine"]["cpu"]),
           ticks=x, ticklabels=["round %d\npeer/SPH3D = %.2f" % (k + 1, r) for k, r in enumerate(ratios)],
           tickfont=8)
    return res


# ---------------------------------------------------------------------------
# the neighbour skin

def part_skin(cfg, work, out):
    st = state(cfg, work, "default")
    rows = []
    for s in cfg["skins"]:
        w = window("sph3d", st, work / ("skin_%g" % s), cfg["window_steps"]["default"], skin=s)
        rows.append({"skin_h": s, "step_ms": w["step_ms"], "builds": w.get("list_builds"),
                     "list_entries": w.get("list_entries"), "list_build_s": w.get("list_build_s_per_rank"),
                     "timers": w["timers"], "steps": w["steps"]})
    best = min(rows, key=lambda r: r["step_ms"])
    return write(out, "skin", {"what": "SPH3D dam-break window (dr = %g m, 1 rank) against the neighbour skin "
                                       "(in units of h; the decks use 0.5)" % st["dr"],
                               "runs": rows, "best_skin_h": best["skin_h"]})


# ---------------------------------------------------------------------------
# scaling

def part_scaling(cfg, work, out):
    name = cfg["scaling"]
    st = state(cfg, work, name)
    steps = cfg["scaling_steps"]
    ncores = os.cpu_count() or 1
    runs = []
    for nprocs, bal, bw in ((1, "none", 0.05), (2, "none", 0.05), (2, "rcb", 1.0), (2, "rcb", 0.05),
                            (4, "rcb", 0.05)):
        w = window("sph3d", st, work / ("scaling_%d_%s_%g" % (nprocs, bal, bw)), steps, nprocs, bal, bweight=bw)
        w["label"] = "%d rank%s%s%s" % (nprocs, "s" if nprocs > 1 else "",
                                        "" if bal != "rcb" else (", rcb by count" if bw == 1.0 else
                                                                 ", rcb weighted"),
                                        ", oversubscribed (%d cores)" % ncores if nprocs > ncores else "")
        w["oversubscribed"] = nprocs > ncores
        runs.append(w)
    t1 = runs[0]["step_ms"]
    for w in runs:
        w["speedup"] = t1 / w["step_ms"]
        w["efficiency"] = w["speedup"] / w["ranks"]
    res = write(out, "scaling", {"what": "SPH3D dam-break window at the %s resolution (dr = %.5g m, %d particles, "
                                         "%d fluid), %d steps" % (name, st["dr"], st["particles"], st["fluid"],
                                                                 steps),
                                 "cores": ncores, "runs": runs})
    p = plt()
    fig, ax = p.subplots(figsize=(7, 4))
    ax.bar(range(len(runs)), [w["speedup"] for w in runs], color=["C0", "C1", "C3", "C2", "C7"])
    for k, w in enumerate(runs):
        ax.text(k, w["speedup"], "%.2f\n(eff. %.0f%%)" % (w["speedup"], 100 * w["efficiency"]),
                ha="center", va="bottom", fontsize=8)
    ax.set_ylim(0, max(w["speedup"] for w in runs) * 1.3)
    finish(fig, ax, out / "scaling.png", "speed-up over 1 rank",
           "SPH3D scaling, %s resolution, %d particles" % (name, st["particles"]),
           ticklabels=[w["label"] for w in runs], legend=False)
    return res


# ---------------------------------------------------------------------------
# memory

def part_memory(cfg, work, out):
    rows = {}
    for name in cfg["resolutions"]:
        st = state(cfg, work, name)
        for code in ("sph3d", "peer"):
            w = window(code, st, work / ("memory_%s_%s" % (name, code)), 5,
                       **({"adaptive": "no", "dtf": 0.2} if code == "sph3d" else {}))
            rows.setdefault(code, {})[name] = {"particles": st["particles"], "maxrss_kib": w["maxrss_kib"],
                                               "kib_per_particle": w["maxrss_kib"] / st["particles"]}
    names = list(cfg["resolutions"])
    for code, r in rows.items():
        a, b = r[names[0]], r[names[1]]
        r["marginal_bytes_per_particle"] = (1024.0 * (b["maxrss_kib"] - a["maxrss_kib"]) /
                                            (b["particles"] - a["particles"]))
    return write(out, "memory", {"what": "peak resident memory of lmp (1 rank, 5 steps of the dam-break window), "
                                         "whole process (LAMMPS, Python, MPI libraries included) and the marginal "
                                         "cost of a particle between the two resolutions", "codes": rows})


# ---------------------------------------------------------------------------
# error against run time: the channel

def channel_error(dump):
    u = analysis.universe(dump)
    z, v = analysis.particle_heights(u, frame=-1)
    exact = reference.poiseuille_steady(z, H_CHANNEL, reference.poiseuille_force(UB, H_CHANNEL, NU_CH[0]), NU_CH[0])
    l2, linf = analysis.error_norms(v[:, 0], exact, 1.5 * UB)
    return l2, linf


NU_CH = [0.1]


def part_poiseuille(cfg, work, out):
    NU_CH[0] = nu = cfg["channel_nu"]
    tend = cfg["channel_tend"]
    series = {}
    for label, deck, extra in (("SPH3D (paper's viscous form)", EXAMPLES / "poiseuille" / "in.poiseuille",
                                {"drive": "force", "visc": "monaghan"}),
                               ("SPH3D (viscosity morris)", EXAMPLES / "poiseuille" / "in.poiseuille",
                                {"drive": "force", "visc": "morris"}),
                               ("LAMMPS SPH package", HERE / "in.poiseuille_peer", {})):
        rows = []
        for N in cfg["channel_N"]:
            wd = work / ("channel_%s_N%d" % (re.sub(r"\W+", "_", label), N))
            v = {"N": N, "nu": nu, "tend": tend}
            if "drive" in extra:
                v.update(extra)
                v["dumpdt"] = tend
            log, rss, wall = run_lmp(deck, wd, v)
            r = parse_loop(log)
            l2, linf = channel_error(wd / "poiseuille.dump")
            rows.append({"N": N, "loop_s": r["loop_s"], "steps": r["steps"], "particles": r["atoms"],
                         "l2": l2, "linf": linf})
        series[label] = rows
    res = write(out, "error_runtime_poiseuille",
                {"what": "channel (H = 2, periodic 8 x 8 dr in x, y), constant body force F = 12 nu ub/H^2 from rest, "
                         "nu = %g (Re = %g), %g s (steady within 0.1 %%), 1 rank; L2 of u/u_max over the fluid "
                         "particles against u = F z (H - z)/(2 nu)" % (nu, UB * H_CHANNEL / nu, tend),
                 "series": series})
    p = plt()
    fig, ax = p.subplots(figsize=(7, 4.5))
    for label, rows in series.items():
        ax.loglog([r["loop_s"] for r in rows], [r["l2"] for r in rows], "o-", label=label)
        for r in rows:
            ax.annotate("%d" % r["N"], (r["loop_s"], r["l2"]), fontsize=7)
    ax.set_xlabel("run time (s, 1 rank)")
    finish(fig, ax, out / "error_runtime_poiseuille.png", "L2 error of u / u_max", "channel flow: error against run time (labels: H/dr)")
    return res


# ---------------------------------------------------------------------------
# error against run time: the dam break

def peer_heights(path, dr):
    """H2, H4 series from the peer's dump of the particles near the two lines."""
    h = 1.2 * dr
    m = 1000.0 * dr ** 3
    ts, h2, h4 = [], [], []
    with open(path) as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
            n = int(lines[k + 3])
            cols = lines[k + 8].split()[2:]
            a = np.array([[float(x) for x in l.split()] for l in lines[k + 9:k + 9 + n]]).reshape(-1, len(cols))
            ts.append(step)
            if n:
                pos = a[:, [cols.index("x"), cols.index("y"), cols.index("z")]]
                vol = m / a[:, cols.index("c_rho")]
            else:
                pos, vol = np.zeros((0, 3)), np.zeros(0)
            h2.append(analysis.free_surface_height(pos, vol, H2_XY[0], H2_XY[1], h, 0.0, 1.2))
            h4.append(analysis.free_surface_height(pos, vol, H4_XY[0], H4_XY[1], h, 0.0, 1.2))
            k += 9 + n
        else:
            k += 1
    return np.array(ts), np.array(h2), np.array(h4)


def dambreak_scores(ts, h2, h4, tend):
    te, h2e, h4e = marin_heights()
    s = {"rms_H2": rms_window(ts, h2, te, h2e, 0.0, tend), "rms_H4": rms_window(ts, h4, te, h4e, 0.0, tend),
         "arrival_H2": arrival_time(ts, h2)}
    s["rms"] = 0.5 * (s["rms_H2"] + s["rms_H4"]) if s["rms_H2"] is not None and s["rms_H4"] is not None else None
    return s


def part_dambreak(cfg, work, out):
    tend = cfg["dambreak_tend"]
    ncores = os.cpu_count() or 1
    nprocs = min(2, ncores)
    rows_a, rows_b = [], []
    for dr in cfg["dambreak_dr"]:
        wd = work / ("dambreak_sph3d_%g" % dr)
        log, rss, wall = run_lmp(DAMBREAK, wd, {"dr": dr, "tend": tend}, nprocs=nprocs)
        r = parse_loop(log)
        names, hts = analysis.read_ave_time(wd / "dambreak.heights")
        _, chk = analysis.read_ave_time(wd / "dambreak.checks")
        sc = dambreak_scores(hts[:, 0], hts[:, 2], hts[:, 4], tend)
        rows_a.append(dict(sc, dr=dr, loop_s=r["loop_s"], steps=r["steps"], particles=r["atoms"], ranks=nprocs,
                           fluid_lost=int(chk[0, 1] - chk[:, 1].min())))
    dtf = cfg["peer_dambreak_dtf"]
    for dr in cfg["peer_dambreak_dr"]:
        # the peer from SPH3D's initial particles (one step in)
        sd = work / ("dambreak_init_%g" % dr)
        if not (sd / "peer.data").is_file():
            run_lmp(HERE / "in.state", sd, {"deck": DAMBREAK, "dr": dr, "tend": 0.0, "state": "sph3d.data",
                                            "out": "init"})
            peer.convert_data(sd / "sph3d.data", sd / "peer.data")
        wd = work / ("dambreak_peer_%g" % dr)
        log, rss, wall = run_lmp(HERE / "in.dambreak_peer", wd, {"data": sd / "peer.data", "dr": dr, "tend": tend,
                                                                 "dtf": dtf}, nprocs=nprocs)
        r = parse_loop(log)
        steps, h2, h4 = peer_heights(wd / "peer.near", dr)
        dt = dtf * 1.2 * dr / (10.0 * math.sqrt(2 * 9.81 * 0.55))
        sc = dambreak_scores(steps * dt, h2, h4, tend)
        th = np.array(r["thermo"])
        lost = int(th[0, 2] - th[:, 2].min()) if len(th) else None
        rows_b.append(dict(sc, dr=dr, loop_s=r["loop_s"], steps=r["steps"], particles=r["atoms"], ranks=nprocs,
                           fluid_lost=lost, dtf=dtf))
    res = write(out, "error_runtime_dambreak",
                {"what": "MARIN dam break, %g s, %d ranks (weighted rcb balancing); error = mean of the H2 and H4 "
                         "RMS against the experiment over 0-%g s (heights by compute sph3d/probe's definition for "
                         "both codes); SPH3D at its adaptive step, the peer at %g h/c0" % (tend, nprocs, tend, dtf),
                 "series": {"SPH3D": rows_a, "LAMMPS SPH package": rows_b}})
    p = plt()
    fig, ax = p.subplots(figsize=(7, 4.5))
    for label, rows in res["series"].items():
        pts = [(r["loop_s"], r["rms"], r["dr"]) for r in rows if r["rms"] is not None]
        ax.loglog([a for a, b, c in pts], [b for a, b, c in pts], "o-", label=label)
        for a, b, c in pts:
            ax.annotate("%g" % c, (a, b), fontsize=7)
    ax.set_xlabel("run time (s, %d ranks)" % nprocs)
    finish(fig, ax, out / "error_runtime_dambreak.png", "RMS of H2, H4 against MARIN (m)", "dam break: error against run time (labels: dr in m)")
    return res


# ---------------------------------------------------------------------------
# the paper's full case: 6 s at dr = 55/30 cm on 2 ranks (about 30 min here)

def papercase_summary(v):
    """The figures of a validate_dambreak result (sph3d.cases.dambreak), with LAMMPS's
    own memory accounting of the run from its log."""
    log = Path(v["files"]["log"]).read_text()
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes", log)
    out = {k: v[k] for k in ("size", "dr", "ranks", "tend", "wall_s", "loop_s", "steps", "particles",
                             "fluid_particles", "H2", "H4", "checks")}
    out["lammps_memory_mbytes_per_rank_max"] = float(mem[-1][2]) if mem else None
    out["wall_minutes"] = v["wall_s"] / 60.0
    out["ms_per_step"] = 1e3 * v["loop_s"] / v["steps"]
    return out


def part_papercase(cfg, work, out, reuse=None):
    from sph3d.cases.dambreak import validate_dambreak
    if reuse:    # a validate_dambreak JSON already run (python3 -m sph3d validate dambreak --size paper --json F)
        v = json.loads(Path(reuse).read_text())
    else:
        v = validate_dambreak(cfg["papercase"], work, nprocs=min(2, os.cpu_count() or 1))
    return write(out, "papercase", dict(papercase_summary(v), what="the MARIN dam break of examples/dambreak at "
                                        "the given dr for tend, by sph3d.cases.dambreak.validate_dambreak (probes, "
                                        "checks and snapshots included), 2 ranks"))


def part_hillpaper(cfg, work, out):
    """The periodic hill at the paper's size (dr = 1 mm, 16 mm span, 700 s; the paper: 48 CPU hours on 16
    processors), by sph3d.cases.hill.validate_hill, 2 ranks: its run time and figures. Not in `all`: an
    estimated 3 to 4 hours here (about 1.7e10 particle-steps at the 1.6e6 per second of the default size)."""
    from sph3d.cases.hill import validate_hill
    v = validate_hill("paper", work, nprocs=min(2, os.cpu_count() or 1))
    keep = {k: v[k] for k in ("dr", "span", "particles", "fluid_particles", "steps", "ranks", "wall_s", "tend",
                              "separation_xH", "reattachment_xH", "bulk_error", "steady_change",
                              "station_rms_mean_over_Ub", "station_rms_max_over_Ub", "lost", "reference")}
    return write(out, "hillpaper", dict(keep, what="the periodic hill of examples/hill at the paper's size, "
                                        "by sph3d.cases.hill.validate_hill, 2 ranks"))


# ---------------------------------------------------------------------------
# the summary table

def part_summary(cfg, work, out):
    def load(name):
        f = out / (name + ".json")
        return json.loads(f.read_text()) if f.is_file() else None

    lines = ["| measure | value |", "|---|---|"]
    t = load("throughput")
    if t:
        for name, rr in t["runs"].items():
            for label, w in rr["windows"].items():
                lines.append("| dam break %s (dr %.4g m, %d particles, %d fluid), %s | %.1f ms/step, %.3g fluid "
                             "particle-steps/s, %.3g pair interactions/s |" % (
                                 name, rr["dr"], rr["particles"], rr["fluid"], label, w["step_ms"],
                                 w["fluid_steps_per_s"], w.get("pair_interactions_per_s", float("nan"))))
    pr = load("peer")
    if pr:
        lines.append("| per step vs LAMMPS SPH package, identical particle set, 1 rank, same dt | SPH3D %.1f ms, "
                     "peer %.1f ms: **%.2fx** (rounds: %s) |" % (pr["sph3d_step_ms"], pr["peer_step_ms"],
                                                                 pr["ratio_mean"], ", ".join(
                                                                     "%.2f" % r for r in pr["ratio_per_round"])))
        if pr.get("ratio_per_physical_second"):
            lines.append("| per physical second (SPH3D adaptive dt, peer at its stable 0.2 h/c0) | **%.2fx** |"
                         % pr["ratio_per_physical_second"])
    sc = load("scaling")
    if sc:
        lines.append("| scaling (%s) | %s |" % (sc["what"].split("(")[0].strip(), "; ".join(
            "%s: %.2fx (eff. %.0f %%)" % (w["label"], w["speedup"], 100 * w["efficiency"]) for w in sc["runs"])))
    me = load("memory")
    if me:
        for code, r in me["codes"].items():
            lines.append("| peak memory %s | %s; marginal %.0f B/particle |" % (code, "; ".join(
                "%s %.0f MiB = %.2f KiB/particle" % (k, v["maxrss_kib"] / 1024.0, v["kib_per_particle"])
                for k, v in r.items() if isinstance(v, dict)), r["marginal_bytes_per_particle"]))
    sk = load("skin")
    if sk:
        lines.append("| skin (h) | %s; best %.2g |" % (", ".join("%.2g: %.1f ms" % (r["skin_h"], r["step_ms"])
                                                             for r in sk["runs"]), sk["best_skin_h"]))
    pc = load("papercase")
    if pc:
        lines.append("| the dam break at dr %.4g m (%d particles), %g s, %d ranks | %.1f min wall (%d steps, %.1f ms/step); "
                     "H2/H4 RMS 0-2.5 s %.3f/%.3f m |" % (pc["dr"], pc["particles"], pc["tend"], pc["ranks"],
                                                          pc["wall_minutes"], pc["steps"], pc["ms_per_step"],
                                                          pc["H2"]["rms_0_2.5"] or float("nan"),
                                                          pc["H4"]["rms_0_2.5"] or float("nan")))
    for name in ("error_runtime_poiseuille", "error_runtime_dambreak"):
        e = load(name)
        if e:
            for label, rows in e["series"].items():
                key = "l2" if "poiseuille" in name else "rms"
                lines.append("| %s, %s | %s |" % (name.replace("error_runtime_", "error vs run time, "), label,
                                                  "; ".join("%s %s: %s in %.1f s" % (
                                                      "N" if "N" in r else "dr", r.get("N", r.get("dr")),
                                                      ("%.3g" % r[key]) if r[key] is not None else "n/a",
                                                      r["loop_s"]) for r in rows)))
    h = header()
    txt = ("# SPH3D benchmark summary\n\nWritten %s from the JSON files beside it (each records when and "
           "where it was measured: here %s, %s cores, LAMMPS %s).\n\n" % (
        h["machine"]["time"], h["machine"]["cpu"], h["machine"]["cores"], h["lammps"]) + "\n".join(lines) + "\n")
    (out / "summary.md").write_text(txt)
    print(txt)
    return {"table": lines}


PARTS = {"states": part_states, "throughput": part_throughput, "peer": part_peer, "skin": part_skin,
         "scaling": part_scaling, "memory": part_memory, "poiseuille": part_poiseuille,
         "dambreak": part_dambreak, "papercase": part_papercase, "hillpaper": part_hillpaper,
         "summary": part_summary}
ORDER = ["states", "peer", "throughput", "skin", "scaling", "memory", "poiseuille", "dambreak", "papercase",
         "summary"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("parts", nargs="+", choices=sorted(PARTS) + ["all"])
    ap.add_argument("--size", choices=sorted(SIZES), default="full")
    ap.add_argument("--out", default=str(ROOT / "docs" / "benchmarks"))
    ap.add_argument("--work", default=str(ROOT / "out" / "bench"))
    ap.add_argument("--reuse-validation", metavar="JSON",
                    help="papercase: take the figures of a validate dambreak JSON already run instead of running it")
    a = ap.parse_args(argv)
    cfg = SIZES[a.size]
    out, work = Path(a.out), Path(a.work) / a.size
    parts = ORDER if "all" in a.parts else a.parts
    for name in parts:
        t0 = time.time()
        print("bench: %s ..." % name, file=sys.stderr)
        if name == "papercase":
            part_papercase(cfg, work, out, reuse=a.reuse_validation)
        else:
            PARTS[name](cfg, work, out)
        print("bench: %s done in %.0f s" % (name, time.time() - t0), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
