"""Validation cases: each runs real decks with the stock lmp, compares with a
reference and returns a JSON-ready summary; ``plot_*`` draws it as a PNG.

    /usr/bin/python3 -m sph3d validate poiseuille --size quick --json p.json --plot p.png
    /usr/bin/python3 -m sph3d validate parallel --size quick --json q.json --plot q.png
"""

import json
import math
import platform
import re
import subprocess
import time
from pathlib import Path

import numpy as np

from . import analysis, reference
from .run import EXAMPLES, run_deck

# ---------------------------------------------------------------------------
# the paper's channel (§6)

H, UB = 2.0, 1.0
POISEUILLE_SIZES = {
    # resolutions H/dr of the convergence study, the transient check, and the
    # viscosity: the paper's Re = 200 (nu = 0.01) for default and paper; the
    # quick size runs the same channel at Re = 20 (nu = 0.1), which reaches its
    # steady state in 10 times fewer steps (and is less noisy at coarse dr)
    "quick": {"N": [8, 12, 16], "transient_N": 12, "nu": 0.1},
    "default": {"N": [12, 24, 48], "transient_N": 24, "nu": 0.01},
    "paper": {"N": [24, 48, 96], "transient_N": 48, "nu": 0.01},
}
FORMS = ("monaghan", "morris")    # also "lattice": monaghan with kvisc lattice


def form_variables(form):
    """The deck variables of a viscous form: monaghan (K = 20), morris, lattice."""
    if form == "lattice":
        return {"visc": "monaghan", "kvisc": "lattice"}
    return {"visc": form}


def machine():
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in subprocess.run(
            ["lscpu"], capture_output=True, text=True).stdout.splitlines() if l.startswith("Model name"))
    except Exception:
        cpu = platform.processor() or "unknown"
    import os
    return {"cpu": cpu, "cores": os.cpu_count(), "date": time.strftime("%Y-%m-%d")}


def _thermo(log):
    lines = Path(log).read_text().splitlines()
    rows = []
    for i, l in enumerate(lines):
        if l.split()[:2] == ["Step", "Time"]:
            for r in lines[i + 1:]:
                if r.startswith("Loop"):
                    break
                try:
                    rows.append([float(x) for x in r.split()])
                except ValueError:
                    break
    return np.array(rows)


def _loop_time(log):
    m = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                   Path(log).read_text())
    t, p, s, n = m[-1]
    return float(t), int(p), int(s), int(n)


def poiseuille_steady(workdir, N, form, NU, nprocs=1, tend=None):
    """Flow-rate-driven channel at H/dr = N: errors of the last profile. With the
    bulk velocity held from the start, the slowest mode of the approach to the
    parabola decays in about H^2/(80 nu): 0.1 H^2/nu leaves e^-8 of it."""
    tend = tend or 0.1 * H * H / NU
    wd = Path(workdir) / ("steady_%s_N%d" % (form, N))
    res = run_deck(EXAMPLES / "poiseuille" / "in.poiseuille", wd, nprocs=nprocs, tend=tend,
                   variables={"N": N, **form_variables(form), "tend": tend, "dumpdt": tend / 10, "nu": NU})
    u = analysis.universe(wd / "poiseuille.dump")
    z, v = analysis.particle_heights(u, frame=-1)
    exact = reference.poiseuille_steady(z, H, reference.poiseuille_force(UB, H, NU), NU)
    umax = 1.5 * UB
    l2, linf = analysis.error_norms(v[:, 0], exact, umax)
    # how far from steady: change of the profile over the last tenth of the run
    zp, vp = analysis.particle_heights(u, frame=-2)
    change = float(np.sqrt(np.mean((vp[:, 0] - v[:, 0]) ** 2)) / umax)
    th = _thermo(res["log"])
    tail = th[int(0.8 * len(th)):]
    F = float(np.mean(tail[:, 3]))
    F_exact = reference.poiseuille_force(UB, H, NU)
    zc, vc, _ = analysis.velocity_profile(u, H / N)
    loop, procs, steps, natoms = _loop_time(res["log"])
    return {"N": N, "form": form, "l2": l2, "linf": linf, "force": F, "force_exact": F_exact,
            "force_error": F / F_exact - 1.0, "steady_change": change, "wall_s": res["wall_s"],
            "loop_s": loop, "steps": steps, "particles": natoms, "ranks": procs,
            "profile_z": zc.tolist(), "profile_u": vc.tolist()}


def poiseuille_transient(workdir, N, form, NU, nprocs=1):
    """Constant force from rest: L2 error against the series solution at
    t = 0.1, 0.5, 1, 2 viscous times (H/pi)^2/nu."""
    tv = reference.viscous_time(H, NU)
    wd = Path(workdir) / ("transient_%s_N%d" % (form, N))
    res = run_deck(EXAMPLES / "poiseuille" / "in.poiseuille", wd, nprocs=nprocs, tend=2 * tv,
                   variables={"N": N, **form_variables(form), "drive": "force", "tend": 2 * tv,
                              "dumpdt": 0.1 * tv, "nu": NU})
    u = analysis.universe(wd / "poiseuille.dump")
    F = reference.poiseuille_force(UB, H, NU)
    umax = 1.5 * UB
    out = []
    for k in (1, 5, 10, 20):
        z, v = analysis.particle_heights(u, frame=k)
        ex = reference.poiseuille_startup(z, k * 0.1 * tv, H, F, NU)
        l2, linf = analysis.error_norms(v[:, 0], ex, umax)
        zc, vc, _ = analysis.velocity_profile(u, H / N, frame=k)
        out.append({"t_over_tv": 0.1 * k, "t": 0.1 * k * tv, "l2": l2, "linf": linf,
                    "profile_z": zc.tolist(), "profile_u": vc.tolist()})
    loop, procs, steps, natoms = _loop_time(res["log"])
    return {"N": N, "form": form, "samples": out, "wall_s": res["wall_s"], "steps": steps,
            "particles": natoms}


def observed_order(Ns, errs):
    """Least-squares slope of log(error) against log(dr) = -log(N)."""
    x = -np.log(np.asarray(Ns, float))
    y = np.log(np.asarray(errs, float))
    return float(np.polyfit(x, y, 1)[0])


def steady_orders(runs, tol=1e-3):
    """Observed orders of the L2 error between consecutive resolutions that are
    both steady (steady_change < tol, in u_max): [{N1, N2, order}]."""
    out = []
    for a, b in zip(runs, runs[1:]):
        if a["steady_change"] < tol and b["steady_change"] < tol:
            out.append({"N1": a["N"], "N2": b["N"],
                        "order": float(np.log(a["l2"] / b["l2"]) / np.log(b["N"] / a["N"]))})
    return out


def validate_poiseuille(size, workdir, nprocs=1, forms=FORMS):
    cfg = POISEUILLE_SIZES[size]
    forms = tuple(forms)
    t0 = time.time()
    NU = cfg["nu"]
    steady = {f: [poiseuille_steady(workdir, N, f, NU, nprocs) for N in cfg["N"]] for f in forms}
    transient = {f: poiseuille_transient(workdir, cfg["transient_N"], f, NU, nprocs) for f in forms}
    summary = {}
    for f in forms:
        s = steady[f]
        summary[f] = {
            "l2": [r["l2"] for r in s], "linf": [r["linf"] for r in s],
            "force_error": [r["force_error"] for r in s],
            "observed_order_l2": observed_order(cfg["N"], [r["l2"] for r in s]),
            # orders only between consecutive steady runs (profile change over the last tenth < 1e-3 u_max)
            "pairwise_orders_steady": steady_orders(s),
            "transient_l2": [x["l2"] for x in transient[f]["samples"]],
        }
    finest = steady[forms[0]][-1]
    return {
        "case": "poiseuille", "size": size, "ranks": nprocs, "machine": machine(),
        "H": H, "nu": NU, "ub": UB, "Re": UB * H / NU, "resolutions": cfg["N"],
        "transient_N": cfg["transient_N"], "viscous_time": reference.viscous_time(H, NU),
        "particles": finest["particles"], "steps": finest["steps"],
        "wall_s": time.time() - t0,
        "forms": list(forms), "summary": summary, "steady": steady, "transient": transient,
    }


def plot_poiseuille(res, path):
    NU = res["nu"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5))
    zz = np.linspace(0, H, 201)
    F = reference.poiseuille_force(UB, H, NU)
    a = ax[0, 0]
    a.plot(reference.poiseuille_steady(zz, H, F, NU), zz, "k-", label="analytic")
    forms = res["forms"]
    for f, mk in zip(forms, ("o", "s", "^")):
        r = res["steady"][f][-1]
        a.plot(r["profile_u"], r["profile_z"], mk, mfc="none", label="SPH3D %s, H/dr=%d" % (f, r["N"]))
    a.set_xlabel("u (m/s)"); a.set_ylabel("z (m)"); a.set_title("steady profile, flow-rate forcing"); a.legend(fontsize=8)
    a = ax[0, 1]
    tv = res["viscous_time"]
    tf = "morris" if "morris" in forms else forms[0]
    for k, s in enumerate(res["transient"][tf]["samples"]):
        c = "C%d" % k
        a.plot(reference.poiseuille_startup(zz, s["t"], H, F, NU), zz, "-", color=c)
        a.plot(s["profile_u"], s["profile_z"], "o", mfc="none", color=c, label="t = %.1f t_v" % s["t_over_tv"])
    a.set_xlabel("u (m/s)"); a.set_title("start-up (%s, H/dr=%d): series (lines)" % (tf, res["transient_N"]))
    a.legend(fontsize=8)
    a = ax[1, 0]
    for f, mk in zip(forms, ("o", "s", "^")):
        Ns = [r["N"] for r in res["steady"][f]]
        a.loglog(Ns, [r["l2"] for r in res["steady"][f]], mk + "-",
                 label="%s, order %.2f" % (f, res["summary"][f]["observed_order_l2"]))
    a.set_xlabel("H/dr"); a.set_ylabel("L2 error / u_max"); a.set_title("convergence"); a.legend(fontsize=8)
    a = ax[1, 1]
    for f, mk in zip(forms, ("o", "s", "^")):
        a.loglog([r["loop_s"] for r in res["steady"][f]], [r["l2"] for r in res["steady"][f]], mk + "-", label=f)
        for r in res["steady"][f]:
            a.annotate("%d" % r["N"], (r["loop_s"], r["l2"]), fontsize=7)
    a.set_xlabel("run time (s, %d rank)" % res["ranks"]); a.set_ylabel("L2 error / u_max")
    a.set_title("error against run time"); a.legend(fontsize=8)
    fig.suptitle("SPH3D, 3-D channel Re = %g, %s, %s" % (res["Re"], res["machine"]["date"], res["machine"]["cpu"]),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ---------------------------------------------------------------------------
# the parallel check (§5.4)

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
        loop, procs, steps, natoms = _loop_time(r["log"])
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
    return {"case": "parallel", "size": size, "ranks": nprocs, "machine": machine(),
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
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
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
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


CASES = {"poiseuille": (validate_poiseuille, plot_poiseuille),
         "parallel": (validate_parallel, plot_parallel)}


def write_json(res, path):
    def conv(o):
        if isinstance(o, Path):
            return str(o)
        if isinstance(o, (np.floating, np.integer)):
            return o.item()
        raise TypeError(type(o))
    Path(path).write_text(json.dumps(res, indent=1, default=conv))


# ---------------------------------------------------------------------------
# the MARIN dam break with a box (§8)

DAMBREAK_SIZES = {"quick": {"dr": 0.08, "tend": 1.2}, "default": {"dr": 0.04, "tend": 6.0},
                  "paper": {"dr": 0.55 / 30, "tend": 6.0}}
MARIN_CSV = EXAMPLES / "dambreak" / "marin_water_height_H2_H4.csv"


def marin_heights():
    """Measured H2, H4 (Kleefsman et al. 2005, as distributed by SPHERIC): t, H2, H4."""
    a = np.loadtxt(MARIN_CSV, delimiter=",", comments="#", skiprows=4)
    return a[:, 0], a[:, 1], a[:, 2]


def arrival_time(t, h, threshold=0.02):
    i = np.argmax(h > threshold)
    return float(t[i]) if h[i] > threshold else None


def rms_window(ts, hs, te, he, t0, t1):
    m = (ts >= t0) & (ts <= t1)
    if m.sum() < 2:
        return None
    return float(np.sqrt(np.mean((hs[m] - np.interp(ts[m], te, he)) ** 2)))


def best_lag(ts, hs, te, he, t0, t1, maxlag=1.0, step=0.005):
    """The lag L (s) minimising the RMS of sim(t) - exp(t - L) over [t0, t1]:
    positive when the simulation is late."""
    m = (ts >= t0) & (ts <= t1)
    if m.sum() < 10:
        return None, None
    lags = np.arange(-maxlag, maxlag + step / 2, step)
    errs = [np.sqrt(np.mean((hs[m] - np.interp(ts[m] - L, te, he)) ** 2)) for L in lags]
    k = int(np.argmin(errs))
    return float(lags[k]), float(errs[k])


HEIGHT_PROBES = ("H1", "H2", "H3", "H4")
PRESSURE_PROBES = ("P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8")
MARIN_P_CSV = EXAMPLES / "dambreak" / "marin_pressure_P1_P2.csv"


def marin_pressures():
    """Measured P1, P2 on the box face (as distributed: dry sensors read -30 to -50 Pa): t, P1, P2."""
    a = np.loadtxt(MARIN_P_CSV, delimiter=",", comments="#", skiprows=4)
    return a[:, 0], a[:, 1], a[:, 2]


def moving_mean(t, p, width):
    """The mean of p over [t - width/2, t + width/2] at each sample (trapezoidal
    on the samples' own times), as a sensor integrating over ``width`` reads."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    c = np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))])
    lo = np.clip(t - 0.5 * width, t[0], t[-1])
    hi = np.clip(t + 0.5 * width, t[0], t[-1])
    span = hi - lo
    out = np.interp(hi, t, c) - np.interp(lo, t, c)
    return np.where(span > 0, out / np.where(span > 0, span, 1.0), p)


def pressure_figures(t, p):
    """peak, its time, the peak of the 5-ms mean and its time, the mean over 1-2.5 s."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    k = int(np.argmax(p))
    p5 = moving_mean(t, p, 0.005)
    k5 = int(np.argmax(p5))
    m = (t >= 1.0) & (t <= 2.5)
    return {"peak": float(p[k]), "peak_time": float(t[k]), "peak_5ms": float(p5[k5]),
            "peak_5ms_time": float(t[k5]), "mean_1_2.5": float(p[m].mean()) if m.any() else None}


def height_figures(ts, hs, te=None, he=None):
    out = {"arrival": arrival_time(ts, hs)}
    if te is None:
        out.update({"rms_0_2.5": None, "rms_2.5_6": None, "lag_2.5_6": None, "measured": None})
        return out
    lag, lag_rms = best_lag(ts, hs, te, he, 2.5, 6.0)
    out.update({"rms_0_2.5": rms_window(ts, hs, te, he, 0.0, 2.5),
                "rms_2.5_6": rms_window(ts, hs, te, he, 2.5, 6.0),
                "lag_2.5_6": lag, "rms_2.5_6_aligned": lag_rms,
                "measured": {"arrival": arrival_time(te, he)}})
    out["arrival_measured"] = out["measured"]["arrival"]
    out["arrival_error"] = (None if out["arrival"] is None or out["arrival_measured"] is None
                            else out["arrival"] - out["arrival_measured"])
    return out


def hanging_counts(dump, dr, wx0=1.992, Lx=3.22, Ly=1.0):
    """Fluid particles held on the tank's vertical walls (analysis.hanging_on_walls)
    in each frame of the fluid dump: [(time step, count)]."""
    out = []
    lines = Path(dump).read_text().splitlines()
    heads = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    for i0 in heads:
        step = int(lines[i0 - 7])
        n = int(lines[i0 - 5])
        cols = lines[i0].split()[2:]
        a = np.array([l.split() for l in lines[i0 + 1:i0 + 1 + n]], dtype=float)
        pos = a[:, [cols.index("x"), cols.index("y"), cols.index("z")]]
        walls = [(0, 0.0, 1), (0, Lx, -1), (1, 0.0, 1), (1, Ly, -1)]
        cnt, _ = analysis.hanging_on_walls(pos, dr, walls)
        out.append((step, cnt))
    return out


def validate_dambreak(size, workdir, nprocs=2, extra=None):
    cfg = DAMBREAK_SIZES[size]
    wd = Path(workdir) / ("dambreak_%s" % size)
    variables = {"dr": cfg["dr"], "tend": cfg["tend"], "snapshots": "yes"}
    variables.update(extra or {})
    res = run_deck(EXAMPLES / "dambreak" / "in.dambreak", wd, nprocs=nprocs, tend=cfg["tend"], variables=variables)
    _, hts = analysis.read_ave_time(wd / "dambreak.heights")
    _, htop = analysis.read_ave_time(wd / "dambreak.heights_top")
    _, prs = analysis.read_ave_time(wd / "dambreak.pressures")
    _, chk = analysis.read_ave_time(wd / "dambreak.checks")
    te, h2e, h4e = marin_heights()
    tpe, p1e, p2e = marin_pressures()
    measured_h = {"H2": h2e, "H4": h4e}
    measured_p = {"P1": p1e, "P2": p2e}
    ts = hts[:, 0]
    dr = float(variables["dr"])
    out = {"case": "dambreak", "size": size, "dr": dr, "ranks": nprocs, "machine": machine(),
           "tend": float(ts[-1]), "wall_s": res["wall_s"], "steps": res["steps"], "options": variables}
    loop, procs, steps, natoms = _loop_time(res["log"])
    out.update({"particles": natoms, "fluid_particles": int(chk[0, 1]), "steps": steps, "loop_s": loop})
    m = re.search(r"fluid volume ([0-9.eE+-]+) m\^3, physical ([0-9.eE+-]+) m\^3", Path(res["log"]).read_text())
    out["fluid_volume"], out["fluid_volume_physical"] = float(m.group(1)), float(m.group(2))
    out["height_mode"] = "integral"
    out["heights_top"] = {}
    for k, name in enumerate(HEIGHT_PROBES):
        he = measured_h.get(name)
        out[name] = height_figures(ts, hts[:, k + 1], te if he is not None else None, he)
        out["heights_top"][name] = height_figures(htop[:, 0], htop[:, k + 1], te if he is not None else None, he)
    tp = prs[:, 0]
    for k, name in enumerate(PRESSURE_PROBES):
        out[name] = pressure_figures(tp, prs[:, k + 1])
        pe = measured_p.get(name)
        if pe is not None:
            meas = pressure_figures(tpe, pe)
            out[name]["measured"] = meas
            out[name]["peak_5ms_error"] = out[name]["peak_5ms"] / meas["peak_5ms"] - 1.0
            out[name]["peak_5ms_time_error"] = out[name]["peak_5ms_time"] - meas["peak_5ms_time"]
            if meas["mean_1_2.5"] and out[name]["mean_1_2.5"] is not None:
                out[name]["mean_1_2.5_error"] = out[name]["mean_1_2.5"] / meas["mean_1_2.5"] - 1.0
        else:
            out[name]["measured"] = None
    hang = hanging_counts(wd / "dambreak.fluid.dump", dr) if (wd / "dambreak.fluid.dump").exists() else []
    out["checks"] = {"fluid_count_min": int(chk[:, 1].min()), "fluid_count_max": int(chk[:, 1].max()),
                     "inside_walls_max": int(chk[:, 2].max()), "above_roof_max": int(chk[:, 3].max()),
                     "hanging_reservoir_max": int(chk[:, 4].max()),
                     "hanging_on_walls": [{"step": s_, "count": c_} for s_, c_ in hang],
                     "nan": bool(not np.all(np.isfinite(hts[:, 1:])) or not np.all(np.isfinite(prs[:, 1:])))}
    out["files"] = {"heights": str(wd / "dambreak.heights"), "heights_top": str(wd / "dambreak.heights_top"),
                    "pressures": str(wd / "dambreak.pressures"), "checks": str(wd / "dambreak.checks"),
                    "fluid_dump": str(wd / "dambreak.fluid.dump"), "log": res["log"],
                    "snapshots": sorted(str(p) for p in wd.glob("snap_*.png"))}
    out["series"] = {"t": ts.tolist()}
    for k, name in enumerate(HEIGHT_PROBES):
        out["series"][name] = hts[:, k + 1].tolist()
        out["series"][name + "_top"] = htop[:, k + 1].tolist()
    out["series"]["tp"] = tp.tolist()
    for k, name in enumerate(PRESSURE_PROBES[:2]):
        out["series"][name] = prs[:, k + 1].tolist()
    return out


def plot_dambreak(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    te, h2e, h4e = marin_heights()
    tpe, p1e, p2e = marin_pressures()
    s = res["series"]
    fig, ax = plt.subplots(4, 1, figsize=(10, 12), sharex=True)
    xmax = max(6.0, res["tend"]) if res["tend"] > 1 else res["tend"] + 0.2
    for a, name, he in ((ax[0], "H4", h4e), (ax[1], "H2", h2e)):
        a.plot(te, he, "k-", lw=1, label="experiment (MARIN)")
        a.plot(s["t"], s[name], "C0-", lw=1.3, label="SPH3D, wetted length (mode integral), dr = %.3g m" % res["dr"])
        a.plot(s["t"], s[name + "_top"], "C1-", lw=0.7, alpha=0.7, label="SPH3D, mode top")
        r = res[name]
        txt = "RMS 0-2.5 s: %s m" % ("%.3f" % r["rms_0_2.5"] if r["rms_0_2.5"] is not None else "-")
        if r["rms_2.5_6"] is not None:
            txt += ", 2.5-6 s: %.3f m, lag %+.2f s" % (r["rms_2.5_6"], r["lag_2.5_6"])
        a.set_title("water height at %s   (%s)" % (name, txt), fontsize=9)
        a.set_ylabel("height (m)")
        a.legend(fontsize=8)
    for a, name, pe in ((ax[2], "P1", p1e), (ax[3], "P2", p2e)):
        a.plot(tpe, pe, "k-", lw=0.8, label="experiment (MARIN)")
        a.plot(s["tp"], s[name], "C0-", lw=0.8, label="SPH3D at the wall, dr = %.3g m" % res["dr"])
        r = res[name]
        a.set_title("pressure at %s   (5-ms peak %.0f Pa at %.3f s, measured %.0f Pa at %.3f s; mean 1-2.5 s %s Pa, "
                    "measured %.0f Pa)" % (name, r["peak_5ms"], r["peak_5ms_time"], r["measured"]["peak_5ms"],
                                          r["measured"]["peak_5ms_time"],
                                          "-" if r["mean_1_2.5"] is None else "%.0f" % r["mean_1_2.5"],
                                          r["measured"]["mean_1_2.5"]), fontsize=8)
        a.set_ylabel("pressure (Pa)")
        top = 2.5 * r["measured"]["peak_5ms"]
        if max(s[name]) > top:    # the impact spike of the weakly compressible water: clipped, marked
            a.set_ylim(-0.5 * r["measured"]["peak_5ms"], top)
            a.annotate("SPH3D impact spike to %.0f kPa (clipped)" % (max(s[name]) / 1000),
                       (s["tp"][int(np.argmax(s[name]))], 0.95 * top), fontsize=8, color="C0")
        a.legend(fontsize=8)
    for a in ax:
        a.set_xlim(0, xmax)
    ax[-1].set_xlabel("time (s)")
    fig.suptitle("SPH3D, MARIN dam break with a box, %d particles, %s, %s" % (
        res["particles"], res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


CASES["dambreak"] = (validate_dambreak, plot_dambreak)


# ---------------------------------------------------------------------------
# water at rest in a tank (examples/tank): the wall sensors, the hydrostatic
# start and the density diffusion's hydrostatic consistency

TANK_SIZES = {"quick": {"dr": 0.02, "tend": 2.0, "startup_tend": 1.0},
              "default": {"dr": 0.02, "tend": 10.0, "startup_tend": 2.0},
              "paper": {"dr": 0.01, "tend": 10.0, "startup_tend": 2.0}}
TANK_D = 0.3
# the runs: the default options, the Molteni diffusion, and the start-up
# transient with the walls started at rho0 or hydrostatically, with and without diffusion
TANK_RUNS = {"default": {}, "molteni": {"dform": "molteni"},
             "walls_rho0": {"walls_hydro": 0, "startup": True},
             "walls_rho0_no_ddiff": {"walls_hydro": 0, "ddiff": 0.0, "startup": True},
             "walls_hydro_no_ddiff": {"ddiff": 0.0, "startup": True}}


def validate_tank(size, workdir, nprocs=2):
    cfg = TANK_SIZES[size]
    exact = 1000.0 * 9.81 * TANK_D * np.array([1.0, 0.5, 0.5, 1.0])    # floor, side wall, interior, corner
    out = {"case": "tank", "size": size, "dr": cfg["dr"], "depth": TANK_D, "ranks": nprocs, "machine": machine(),
           "sensors": ["floor centre", "side wall x = 0 at mid-depth", "interior at mid-depth", "floor corner"],
           "exact_Pa": exact.tolist(), "runs": {}}
    for name, opts in TANK_RUNS.items():
        opts = dict(opts)
        tend = cfg["startup_tend"] if opts.pop("startup", False) else cfg["tend"]
        wd = Path(workdir) / ("tank_%s_%s" % (size, name))
        res = run_deck(EXAMPLES / "tank" / "in.tank", wd, nprocs=nprocs, tend=tend,
                       variables=dict(opts, dr=cfg["dr"], tend=tend))
        a = np.loadtxt(wd / "tank.pressures", ndmin=2)
        rel = a[:, 1:5] / exact - 1.0
        n = len(a) // 10 * 10
        win = rel[:n, 0].reshape(-1, 10).mean(axis=1) if n else rel[:, 0]
        half = a[:, 0] >= 0.5 * a[-1, 0]
        out["runs"][name] = {
            "options": opts, "tend": float(a[-1, 0]), "wall_s": res["wall_s"], "steps": res["steps"],
            "floor_rel_samples": [float(rel[:, 0].min()), float(rel[:, 0].max())],
            "floor_rel_0.1s_means": [float(win.min()), float(win.max())],
            "floor_rel_end": float(rel[-1, 0]),
            "sensors_rel_max": [float(np.abs(rel[:, k]).max()) for k in range(4)],
            "sensors_rel_mean_second_half": [float(rel[half, k].mean()) for k in range(4)],
            "ke_max": float(a[:, 5].max()), "ke_max_time": float(a[np.argmax(a[:, 5]), 0]),
            "ke_end": float(a[-1, 5]), "speed_max": float(a[:, 6].max()),
            "series": {"t": a[:, 0].tolist(), "floor": a[:, 1].tolist(), "ke": a[:, 5].tolist()}}
    return out


def plot_tank(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for name, r in res["runs"].items():
        s = r["series"]
        ax[0].plot(s["t"], np.array(s["floor"]) / res["exact_Pa"][0], lw=0.8, label=name)
        ax[1].semilogy(s["t"], np.maximum(s["ke"], 1e-12), lw=0.8, label=name)
    ax[0].axhspan(0.98, 1.02, color="0.9")
    ax[0].set_ylabel("floor pressure / rho0 g d")
    ax[0].set_ylim(0.5, 1.5)
    ax[1].set_ylabel("fluid kinetic energy (J)")
    ax[1].set_xlabel("time (s)")
    ax[0].legend(fontsize=8)
    fig.suptitle("SPH3D, water at rest, %.2f m deep, dr = %g m, %s, %s" % (
        res["depth"], res["dr"], res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


CASES["tank"] = (validate_tank, plot_tank)

from .cases import hill as _hill  # noqa: E402

CASES["hill"] = (_hill.validate_hill, _hill.plot_hill)
