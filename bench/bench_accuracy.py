"""The benchmarks of accuracy against run time (bench/bench.py parts poiseuille,
dambreak, papercase, hillpaper): SPH3D and the peer on the same cases."""

import json
import math
import os
import re
from pathlib import Path

import numpy as np

from bench_common import (DAMBREAK, H2_XY, H4_XY, H_CHANNEL, HERE, UB, finish, parse_loop, peer, plt,  # noqa: E402
                          run_lmp, write)
from sph3d import analysis, dump, lammps_log, reference  # noqa: E402
from sph3d.run import EXAMPLES  # noqa: E402
from sph3d.cases.dambreak import arrival_time, best_lag, marin_heights, rms_window  # noqa: E402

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
    for fr in dump.frames(path, who="bench dambreak"):
        c = dump.columns(fr)
        pos, vol = np.column_stack([c["x"], c["y"], c["z"]]), m / c["c_rho"]
        ts.append(fr["step"])
        h2.append(analysis.free_surface_height(pos, vol, H2_XY[0], H2_XY[1], h, 0.0, 1.2))
        h4.append(analysis.free_surface_height(pos, vol, H4_XY[0], H4_XY[1], h, 0.0, 1.2))
    return np.array(ts), np.array(h2), np.array(h4)


def dambreak_scores(ts, h2, h4, tend):
    """The mean H2/H4 RMS over 0-tend, H2's arrival and, where the run reaches 6 s, each gauge's return-wave
    lag (the shift minimising the RMS over 2.5-6 s, as sph3d.cases.dambreak measures SPH3D's own runs)."""
    te, h2e, h4e = marin_heights()
    s = {"rms_H2": rms_window(ts, h2, te, h2e, 0.0, tend), "rms_H4": rms_window(ts, h4, te, h4e, 0.0, tend),
         "arrival_H2": arrival_time(ts, h2)}
    for name, h, he in (("H2", h2, h2e), ("H4", h4, h4e)):
        s["lag_" + name] = best_lag(np.asarray(ts), np.asarray(h), te, he, 2.5, 6.0)[0] if tend >= 6.0 else None
    s["rms"] = 0.5 * (s["rms_H2"] + s["rms_H4"]) if s["rms_H2"] is not None and s["rms_H4"] is not None else None
    return s


def peer_dambreak(cfg, work, dr, tend, nprocs, pstyle, alpha, dtf):
    """One dam-break run of the peer from SPH3D's initial particles (one step in): its scores, run time and
    the fluid it lost (its count, thermo, against its start)."""
    sd = work / ("dambreak_init_%g" % dr)
    if not (sd / "peer.data").is_file():
        run_lmp(HERE / "in.state", sd, {"deck": DAMBREAK, "dr": dr, "tend": 0.0, "state": "sph3d.data",
                                        "out": "init"})
        peer.convert_data(sd / "sph3d.data", sd / "peer.data")
    wd = work / ("dambreak_peer_%s_a%g_dtf%g_%g" % (pstyle, alpha, dtf, dr))
    log, rss, wall = run_lmp(HERE / "in.dambreak_peer", wd, {"data": sd / "peer.data", "dr": dr, "tend": tend,
                                                             "dtf": dtf, "pstyle": pstyle, "alpha": alpha},
                             nprocs=nprocs)
    r = parse_loop(log)
    steps, h2, h4 = peer_heights(wd / "peer.near", dr)
    dt = dtf * 1.2 * dr / (10.0 * math.sqrt(2 * 9.81 * 0.55))
    sc = dambreak_scores(steps * dt, h2, h4, tend)
    th = np.array(r["thermo"])
    lost = int(th[0, 2] - th[:, 2].min()) if len(th) else None
    return dict(sc, dr=dr, loop_s=r["loop_s"], steps=r["steps"], particles=r["atoms"], ranks=nprocs,
                fluid_lost=lost, fluid_start=int(th[0, 2]) if len(th) else None, dtf=dtf,
                pair_style="sph/taitwater" if pstyle == "monaghan" else "sph/taitwater/morris",
                alpha=alpha if pstyle == "monaghan" else None)


def kept(r, share):
    """Whether a peer run kept its fluid: lost no more than share of it (counts from its thermo)."""
    return r["fluid_lost"] is not None and r["rms"] is not None and r["fluid_lost"] <= share * r["fluid_start"]


def peer_at_its_best(cfg, work, tend, nprocs):
    """The peer's setting (sph/taitwater's alpha and its step) by its own measure, at the coarsest dr: each
    alpha of the scan at the largest step of the scan with which it keeps its fluid (loses no more than
    cfg["peer_kept_share"] of it); of those, the lowest mean H2/H4 RMS; where none keeps it, the run that
    lost the least. Returns (the chosen row, the scan's rows)."""
    dr = max(cfg["peer_dambreak_dr"])
    rows = []
    for alpha in cfg["peer_alpha_scan"]:
        for dtf in sorted(cfg["peer_dtf_scan"], reverse=True):
            r = peer_dambreak(cfg, work, dr, tend, nprocs, "monaghan", alpha, dtf)
            rows.append(r)
            if kept(r, cfg["peer_kept_share"]):
                break
    good = [r for r in rows if kept(r, cfg["peer_kept_share"])]
    best = min(good, key=lambda r: r["rms"]) if good else min(rows, key=lambda r: (r["fluid_lost"], r["rms"] or 1e9))
    return best, rows


def part_dambreak(cfg, work, out):
    tend = cfg["dambreak_tend"]
    ncores = os.cpu_count() or 1
    nprocs = min(2, ncores)
    series = {}
    for integrator in ("euler", "verlet"):
        rows = []
        for dr in cfg["dambreak_dr"]:
            wd = work / ("dambreak_sph3d_%s_%g" % (integrator, dr))
            log, rss, wall = run_lmp(DAMBREAK, wd, {"dr": dr, "tend": tend, "integrator": integrator},
                                     nprocs=nprocs)
            r = parse_loop(log)
            names, hts = analysis.read_ave_time(wd / "dambreak.heights")
            _, chk = analysis.read_ave_time(wd / "dambreak.checks")
            sc = dambreak_scores(hts[:, 0], hts[:, 2], hts[:, 4], tend)
            rows.append(dict(sc, dr=dr, loop_s=r["loop_s"], steps=r["steps"], particles=r["atoms"], ranks=nprocs,
                             fluid_lost=int(chk[0, 1] - chk[:, 1].min()), fluid_start=int(chk[0, 1])))
        series["SPH3D (fix sph3d/%s)" % integrator] = rows
    best, scan = peer_at_its_best(cfg, work, tend, nprocs)
    alpha, dtf = best["alpha"], best["dtf"]
    rows_b = []
    for dr in cfg["peer_dambreak_dr"]:
        rows_b.append(best if dr == best["dr"] else peer_dambreak(cfg, work, dr, tend, nprocs, "monaghan", alpha,
                                                                  dtf))
    series["LAMMPS SPH package (sph/taitwater)"] = rows_b
    res = write(out, "error_runtime_dambreak",
                {"what": "MARIN dam break, %g s, %d ranks (weighted rcb balancing); error = mean of the H2 and H4 "
                         "RMS against the experiment over 0-%g s (heights by compute sph3d/probe's definition for "
                         "both codes); SPH3D with the deck's defaults at its adaptive step, with each integrator; "
                         "the peer with pair sph/taitwater (Monaghan's artificial viscosity) at the alpha and fixed "
                         "step h/c0 of peer_scan (at dr %g: for each alpha the largest step of %s keeping its "
                         "fluid, no more than %g of it lost, then the lowest error; where none keeps it, the "
                         "least lost)" % (tend, nprocs, tend, max(cfg["peer_dambreak_dr"]), cfg["peer_dtf_scan"],
                                          cfg["peer_kept_share"]),
                 "peer_setting": {"pair_style": "sph/taitwater", "alpha": alpha, "dtf": dtf,
                                  "kept_share": cfg["peer_kept_share"],
                                  "kept": kept(best, cfg["peer_kept_share"]),
                                  "integrator": "fix sph (velocity Verlet), fix sph/stationary walls"},
                 "peer_scan": scan, "series": series})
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
    mem = lammps_log.memory_mbytes(Path(v["files"]["log"]))
    out = {k: v[k] for k in ("size", "dr", "ranks", "tend", "wall_s", "loop_s", "steps", "particles",
                             "fluid_particles", "H2", "H4", "checks")}
    out["lammps_memory_mbytes_per_rank_max"] = mem[2] if mem else None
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
                              "separation_xH", "reattachment_xH", "bulk_error", "steady_change", "steady_noise_floor",
                              "station_rms_mean_over_Ub", "station_rms_max_over_Ub", "lost", "reference")}
    return write(out, "hillpaper", dict(keep, what="the periodic hill of examples/hill at the paper's size, "
                                        "by sph3d.cases.hill.validate_hill, 2 ranks"))
