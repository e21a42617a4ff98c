#!/usr/bin/env python3
"""SPH3D benchmarks, side by side with LAMMPS's own SPH package (the peer).

    .venv/bin/python bench/bench.py all            # every part (make bench)
    .venv/bin/python bench/bench.py PART ...       # states throughput peer skin scaling memory poiseuille
                                                   # dambreak papercase summary; hillpaper (the hill at
                                                   # the paper's size, hours: not in all)
    .venv/bin/python bench/bench.py all --size quick --out DIR   # the tiny run of the test suite
    .venv/bin/python bench/bench.py ab --libs LIB_A LIB_B [--rounds 6 --steps 300 --side-by-side]
                                                   # two builds on the same window (bench_ab.py)
    .venv/bin/python bench/bench.py history [--commits C ...] [--repeat 2]   # make bench-history
    .venv/bin/python bench/bench.py bits --libs LIB_A LIB_B | --commits BASE [HEAD]
                                                   # two builds give the same bits (bench_bits.py)

Each part writes DIR/PART.json (and a PNG where it has a plot) with the date,
the machine (lscpu model, cores), the compiler flags and the LAMMPS version;
``summary`` (run last by ``all``) writes DIR/summary.md, the table of the
README. Runs are real lmp runs of the decks in bench/ and examples/; work files
go to out/bench/ (not in git). Timings are whole ``run`` loops as LAMMPS
reports them ("Loop time"), never the set-up.
"""


import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from bench_common import DAMBREAK, ROOT, SIZES, finish, header, parse_loop, peer, plt, run_lmp, state, window, write  # noqa: E402
from bench_ab import part_ab, part_history  # noqa: E402
from bench_bits import part_bits  # noqa: E402
from bench_accuracy import part_dambreak, part_hillpaper, part_papercase, part_poiseuille  # noqa: E402


def part_states(cfg, work, out):
    return {res: {k: (str(v) if isinstance(v, Path) else v) for k, v in state(cfg, work, res).items()}
            for res in cfg["resolutions"]}


def part_throughput(cfg, work, out):
    res = {"what": "SPH3D on the dam-break deck's physics, a window from t = %g s (flow under way), "
                   "adaptive time step, no output; 2 ranks with weighted rcb balancing (the production set-up) "
                   "and 1 rank; each with fix sph3d/euler and with fix sph3d/verlet ('... verlet')" % cfg["state_t"],
           "runs": {}}
    for name in cfg["resolutions"]:
        st = state(cfg, work, name)
        steps = cfg["window_steps"][name]
        runs = {}
        # fix sph3d/euler ("2 ranks rcb", "1 rank") and fix sph3d/verlet (the same with " verlet"), interleaved
        for label, nprocs, bal in (("2 ranks rcb", 2, "rcb"), ("1 rank", 1, "none")):
            for integ in ("euler", "verlet"):
                key = label + ("" if integ == "euler" else " verlet")
                runs[key] = window("sph3d", st, work / ("throughput_%s_%d_%s" % (name, nprocs, integ)), steps,
                                   nprocs, bal, integrator=integ)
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
    # four codes a round, interleaved: SPH3D with fix sph3d/euler (two traversals a step) and with fix
    # sph3d/verlet (one), the peer with sph/taitwater/morris and with sph/taitwater (its artificial viscosity)
    codes = {"sph3d": ("sph3d", {"adaptive": "no", "dtf": 0.2, "integrator": "euler"}),
             "sph3d_verlet": ("sph3d", {"adaptive": "no", "dtf": 0.2, "integrator": "verlet"}),
             "peer": ("peer", {"pstyle": "morris"}),
             "peer_monaghan": ("peer", {"pstyle": "monaghan", "alpha": 1.0})}
    rounds = []
    for k in range(cfg["peer_rounds"]):
        r = {name: window(code, st, work / ("peer_%s_%d" % (name, k)), steps, **extra)
             for name, (code, extra) in codes.items()}
        r["ratio"] = r["peer"]["step_ms"] / r["sph3d"]["step_ms"]
        r["ratio_verlet"] = r["peer"]["step_ms"] / r["sph3d_verlet"]["step_ms"]
        r["ratio_verlet_monaghan"] = r["peer_monaghan"]["step_ms"] / r["sph3d_verlet"]["step_ms"]
        rounds.append(r)
    own = window("sph3d", st, work / "peer_own_dt", steps)    # SPH3D at its own adaptive step
    own_v = window("sph3d", st, work / "peer_own_dt_verlet", steps, integrator="verlet")
    ratios = [r["ratio"] for r in rounds]
    mean = {name: float(np.mean([r[name]["step_ms"] for r in rounds])) for name in codes}
    pA, pB = mean["sph3d"], mean["peer"]
    per_phys = lambda w: w["loop_s"] / w["time_physical"] if w.get("time_physical") else None    # noqa: E731
    tA, tV = per_phys(own), per_phys(own_v)
    tB = np.mean([r["peer"]["loop_s"] / r["peer"]["time_physical"] for r in rounds])
    tC = np.mean([r["peer_monaghan"]["loop_s"] / r["peer_monaghan"]["time_physical"] for r in rounds])
    res = {"what": "per step on the identical dam-break particle set (state at t = %g s, dr = %g m, %d particles, "
                   "%d fluid), 1 rank, same fixed time step 0.2 h/c0 (the peer's stable one), same skin, "
                   "sort and rebuild policy, four codes a round interleaved: SPH3D with fix sph3d/euler and with "
                   "fix sph3d/verlet, the peer with sph/taitwater/morris and with sph/taitwater" % (
                       cfg["state_t"], st["dr"], st["particles"], st["fluid"]),
           "peer_library": lib,
           "settings": {name: {"code": code, **{k: str(v) for k, v in extra.items()}}
                        for name, (code, extra) in codes.items()},
           "neighbours_step0": {"sph3d_list_entries": a0.get("list_entries"),
                                "peer_lammps_neighbors": b0.get("lammps_neighbors")},
           "rounds": rounds, "ratio_per_round": ratios, "ratio_mean": float(np.mean(ratios)),
           "ratio_verlet_per_round": [r["ratio_verlet"] for r in rounds],
           "ratio_verlet_mean": float(np.mean([r["ratio_verlet"] for r in rounds])),
           "ratio_verlet_monaghan_mean": float(np.mean([r["ratio_verlet_monaghan"] for r in rounds])),
           "sph3d_step_ms": pA, "peer_step_ms": pB, "sph3d_verlet_step_ms": mean["sph3d_verlet"],
           "peer_monaghan_step_ms": mean["peer_monaghan"],
           "sph3d_own_dt": own, "sph3d_verlet_own_dt": own_v,
           "wall_s_per_physical_s": {"sph3d_adaptive": tA, "sph3d_verlet_adaptive": tV,
                                     "peer_fixed_0.2": float(tB), "peer_monaghan_fixed_0.2": float(tC)},
           "ratio_per_physical_second": (float(tB / tA) if tA else None),
           "ratio_per_physical_second_verlet": (float(min(tB, tC) / tV) if tV else None)}
    res = write(out, "peer", res)
    p = plt()
    fig, ax = p.subplots(figsize=(8, 4))
    x = np.arange(len(rounds))
    for k, (name, label) in enumerate((("sph3d", "SPH3D, fix sph3d/euler"), ("sph3d_verlet", "SPH3D, fix sph3d/verlet"),
                                       ("peer", "peer, sph/taitwater/morris"), ("peer_monaghan", "peer, sph/taitwater"))):
        ax.bar(x + 0.2 * (k - 1.5), [r[name]["step_ms"] for r in rounds], 0.2, label=label)
    finish(fig, ax, out / "peer.png", "ms per step (1 rank)",
           "identical dam-break particle set, %d particles, %s" % (st["particles"], res["machine"]["cpu"]),
           ticks=x, ticklabels=["round %d\nmorris peer / verlet = %.2f" % (k + 1, r["ratio_verlet"])
                                for k, r in enumerate(rounds)], tickfont=8)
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
    # the peak over a run, not 5 steps (issue 14): SPH3D's dam break at the paper's resolution from t = 0 on 1
    # rank, through the collapse and the impact on the box (the list's entries change as the water spreads)
    dr = cfg["resolutions"][names[1]]
    log, rss, wall = run_lmp(DAMBREAK, work / "memory_run", {"dr": dr, "tend": cfg["memory_run_tend"],
                                                             "snapshots": "no"}, nprocs=1)
    lp = parse_loop(log)
    run = {"dr": dr, "tend": cfg["memory_run_tend"], "ranks": 1, "particles": lp["atoms"], "maxrss_kib": rss,
           "bytes_per_particle": 1024.0 * rss / lp["atoms"], "wall_s": wall}
    return write(out, "memory", {"what": "peak resident memory of lmp (1 rank, 5 steps of the dam-break window), "
                                         "whole process (LAMMPS, Python, MPI libraries included) and the marginal "
                                         "cost of a particle between the two resolutions; run: the peak over "
                                         "the paper-resolution dam break from t = 0 on 1 rank",
                                 "codes": rows, "run": run})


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
        if me.get("run"):
            r = me["run"]
            lines.append("| peak memory sph3d over a run (dam break dr %.4g m, %d particles, 0-%g s, 1 rank) | "
                         "%.1f MiB = **%.0f B/particle** |" % (r["dr"], r["particles"], r["tend"],
                                                                r["maxrss_kib"] / 1024.0, r["bytes_per_particle"]))
    tp = load("throughput")
    if tp:
        for name, rr in tp["runs"].items():
            for label, w in rr["windows"].items():
                if w.get("pips_per_core"):
                    lines.append("| interactions as DualSPHysics counts them, dam break %s, %s | %.3g per s and core "
                                 "(path %s) |" % (name, label, w["pips_per_core"], w.get("simd_path", "?")))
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
         "summary": part_summary, "ab": part_ab, "history": part_history,
         "bits": part_bits}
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
    ap.add_argument("--libs", nargs=2, metavar=("LIB_A", "LIB_B"), help="ab: the two builds' libsph3d.so")
    ap.add_argument("--rounds", type=int, default=6, help="ab: rounds (A then B, or side by side)")
    ap.add_argument("--steps", type=int, default=300, help="ab: steps of the window")
    ap.add_argument("--side-by-side", action="store_true", help="ab: A and B at the same moment, a rank each")
    ap.add_argument("--commits", nargs="*", help="history: the commits (default: the pair loop's optimisations)")
    ap.add_argument("--repeat", type=int, default=2, help="history: rounds over the commits")
    ap.add_argument("--cases", nargs="*", help="bits: some of its cases only (bench_bits.CASES)")
    a = ap.parse_args(argv)
    cfg = SIZES[a.size]
    out, work = Path(a.out), Path(a.work) / a.size
    parts = ORDER if "all" in a.parts else a.parts
    for name in parts:
        t0 = time.time()
        print("bench: %s ..." % name, file=sys.stderr)
        if name == "papercase":
            part_papercase(cfg, work, out, reuse=a.reuse_validation)
        elif name == "ab":
            part_ab(cfg, work, out, a.libs, rounds=a.rounds, steps=a.steps, side_by_side=a.side_by_side)
        elif name == "bits":
            part_bits(cfg, work, out, libs=a.libs, commits=a.commits, only=a.cases)
        elif name == "history":
            part_history(cfg, work, out, commits=a.commits, repeat=a.repeat)
        else:
            PARTS[name](cfg, work, out)
        print("bench: %s done in %.0f s" % (name, time.time() - t0), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
