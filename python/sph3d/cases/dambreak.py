"""The MARIN dam break with a box (§8): examples/dambreak/in.dambreak against
the measured water heights H2, H4 and pressures P1, P2 (Kleefsman et al. 2005).

    /usr/bin/python3 -m sph3d validate dambreak --size quick|default|paper --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import analysis, dump, lammps_log, plots, provenance
from ..run import EXAMPLES, run_deck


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


def impulse(t, p, t0, t1):
    """The integral of p over [t0, t1] (Pa s; trapezoidal on the samples, the ends interpolated),
    None where the series does not cover the window."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    if t[0] > t0 or t[-1] < t1:
        return None
    m = (t > t0) & (t < t1)
    tt = np.concatenate([[t0], t[m], [t1]])
    pp = np.concatenate([[np.interp(t0, t, p)], p[m], [np.interp(t1, t, p)]])
    return float(np.sum(0.5 * (pp[1:] + pp[:-1]) * np.diff(tt)))


IMPACT = (0.38, 0.50)    # the impact on the box's face (s): the window of the impulse


def lowpass(t, p, tau):
    """p through a first-order low-pass of time constant tau (a transducer's response,
    y' = (p - y)/tau, y(t0) = p(t0)), exact for p linear between the samples."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    y = np.empty_like(p)
    y[0] = p[0]
    for k in range(1, len(p)):
        dt = t[k] - t[k - 1]
        a = np.exp(-dt / tau)
        y[k] = a * y[k - 1] + p[k] - a * p[k - 1] - (p[k] - p[k - 1]) * (tau / dt) * (1.0 - a)
    return y


def pressure_figures(t, p):
    """peak, its time, the peak of the 5-ms mean and its time, the mean over 1-2.5 s, and the
    impulse over the impact (IMPACT: the pressure's integral, which the peak's height does not
    change when the same momentum arrives in a thinner or thicker slab)."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    k = int(np.argmax(p))
    p5 = moving_mean(t, p, 0.005)
    k5 = int(np.argmax(p5))
    m = (t >= 1.0) & (t <= 2.5)
    return {"peak": float(p[k]), "peak_time": float(t[k]), "peak_5ms": float(p5[k5]),
            "peak_5ms_time": float(t[k5]), "mean_1_2.5": float(p[m].mean()) if m.any() else None,
            "impulse_0.38_0.5": impulse(t, p, *IMPACT)}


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


def hanging_counts(path, dr, wx0=1.992, Lx=3.22, Ly=1.0):
    """Fluid particles held on the tank's vertical walls (analysis.hanging_on_walls)
    in each frame of the fluid dump: [(time step, count)]."""
    out = []
    walls = [(0, 0.0, 1), (0, Lx, -1), (1, 0.0, 1), (1, Ly, -1)]
    for fr in dump.frames(path):
        c = fr["columns"]
        pos = fr["data"][:, [c.index("x"), c.index("y"), c.index("z")]]
        cnt, _ = analysis.hanging_on_walls(pos, dr, walls)
        out.append((fr["step"], cnt))
    return out


def rest_potential(volume, rho0=1000.0, g=9.81, Lx=3.22, Ly=1.0, box=(0.161, 0.403, 0.161)):
    """The potential energy (J) of the water at rest, a level layer over the tank's floor
    around the box (x length, y width, height), for the given volume (m^3)."""
    bx, by, bz = box
    foot = bx * by
    d = (volume + foot * bz) / (Lx * Ly) if volume > (Lx * Ly - foot) * bz else volume / (Lx * Ly - foot)
    inside = foot * min(d, bz) ** 2 / 2
    return rho0 * g * (Lx * Ly * d * d / 2 - inside)


def energy_figures(path, volume):
    """The fluid's energy budget from OUT.energy (time, kinetic, potential, elastic; J):
    E = K + P + elastic against its start, as a fraction of the energy the collapse can
    release (the start's potential energy less the level layer's at rest), every 0.5 s
    (the series every 0.01 s stays in the file)."""
    _, en = analysis.read_ave_time(path)
    t, k, pot, el = en[:, 0], en[:, 1], en[:, 2], en[:, 3]
    e = k + pot + el
    avail = pot[0] + el[0] - rest_potential(volume)
    marks = [0.5 * i for i in range(1, 13) if 0.5 * i <= t[-1] + 1e-9]
    lost = {"%.1f" % m: float((e[0] - np.interp(m, t, e)) / avail) for m in marks}
    return {"available_J": float(avail), "start_J": float(e[0]), "removed_fraction": lost,
            "kinetic_max_fraction": float(k.max() / avail)}


def dambreak_variables(size, extra=None):
    cfg = DAMBREAK_SIZES[size]
    variables = {"dr": cfg["dr"], "tend": cfg["tend"], "snapshots": "yes"}
    variables.update(extra or {})
    return variables


def validate_dambreak(size, workdir, nprocs=2, extra=None):
    """Run in.dambreak at a size (with the deck variables extra) in workdir/dambreak_<size> and analyse it."""
    variables = dambreak_variables(size, extra)
    wd = Path(workdir) / ("dambreak_%s" % size)
    res = run_deck(EXAMPLES / "dambreak" / "in.dambreak", wd, nprocs=nprocs, tend=float(variables["tend"]),
                   variables=variables)
    return analyse_dambreak(wd, size, variables, nprocs, res["wall_s"], res["log"])


def reanalyse_dambreak(size, workdir, wall_s, extra=None, lowpass_tau=None):
    """The figures of a run validate_dambreak(size, workdir, extra=extra) finished before (its
    folder kept), with the run time it took (wall_s); the ranks from its log."""
    wd = Path(workdir) / ("dambreak_%s" % size)
    log = wd / "log.lammps"
    return analyse_dambreak(wd, size, dambreak_variables(size, extra), lammps_log.loop(log)["ranks"], wall_s, str(log),
                            lowpass_tau=lowpass_tau)


def analyse_dambreak(wd, size, variables, nprocs, wall_s, log, lowpass_tau=None):
    """The figures of a finished run of in.dambreak in wd (run with the deck variables); with
    lowpass_tau (s) each sensor's figures also through lowpass() under its "lowpass" key (not
    part of the default figures: the transducers' response time is not in the data set)."""
    res = {"wall_s": wall_s, "log": str(log)}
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
    out = {"case": "dambreak", "size": size, "dr": dr, "ranks": nprocs, "machine": provenance.machine(),
           "tend": float(ts[-1]), "wall_s": res["wall_s"], "options": variables}
    lp = lammps_log.loop(res["log"])
    loop, procs, steps, natoms = lp["loop_s"], lp["ranks"], lp["steps"], lp["atoms"]
    out.update({"particles": natoms, "fluid_particles": int(chk[0, 1]), "steps": steps, "loop_s": loop})
    vol = lammps_log.printed(res["log"], "fluid volume ")    # the scene's print: "fluid volume V m^3, physical V m^3"
    out["fluid_volume"], out["fluid_volume_physical"] = vol[0], vol[1]
    out["height_mode"] = "integral"
    out["heights_top"] = {}
    for k, name in enumerate(HEIGHT_PROBES):
        he = measured_h.get(name)
        out[name] = height_figures(ts, hts[:, k + 1], te if he is not None else None, he)
        out["heights_top"][name] = height_figures(htop[:, 0], htop[:, k + 1], te if he is not None else None, he)
    tp = prs[:, 0]
    for k, name in enumerate(PRESSURE_PROBES):
        out[name] = pressure_figures(tp, prs[:, k + 1])
        if lowpass_tau:
            out[name]["lowpass"] = dict(pressure_figures(tp, lowpass(tp, prs[:, k + 1], lowpass_tau)), tau=lowpass_tau)
        pe = measured_p.get(name)
        if pe is not None:
            meas = pressure_figures(tpe, pe)
            out[name]["measured"] = meas
            out[name]["peak_5ms_error"] = out[name]["peak_5ms"] / meas["peak_5ms"] - 1.0
            out[name]["peak_5ms_time_error"] = out[name]["peak_5ms_time"] - meas["peak_5ms_time"]
            if meas["mean_1_2.5"] and out[name]["mean_1_2.5"] is not None:
                out[name]["mean_1_2.5_error"] = out[name]["mean_1_2.5"] / meas["mean_1_2.5"] - 1.0
            if meas["impulse_0.38_0.5"] and out[name]["impulse_0.38_0.5"] is not None:
                out[name]["impulse_0.38_0.5_error"] = out[name]["impulse_0.38_0.5"] / meas["impulse_0.38_0.5"] - 1.0
        else:
            out[name]["measured"] = None
    if (wd / "dambreak.energy").exists():
        out["energy"] = energy_figures(wd / "dambreak.energy", out["fluid_volume"])
    hang = hanging_counts(wd / "dambreak.fluid.dump", dr) if (wd / "dambreak.fluid.dump").exists() else []
    out["checks"] = {"fluid_count_min": int(chk[:, 1].min()), "fluid_count_max": int(chk[:, 1].max()),
                     "inside_walls_max": int(chk[:, 2].max()), "above_roof_max": int(chk[:, 3].max()),
                     "hanging_reservoir_max": int(chk[:, 4].max()),
                     # fix sph3d/euler's running extremes of rho/rho0 - 1 over every step (the last line: the run's)
                     "rho_dev_max": float(chk[-1, 5]) if chk.shape[1] > 5 else None,
                     "rho_dev_min": float(chk[-1, 6]) if chk.shape[1] > 6 else None,
                     "hanging_on_walls": [{"step": s_, "count": c_} for s_, c_ in hang],
                     "nan": bool(not np.all(np.isfinite(hts[:, 1:])) or not np.all(np.isfinite(prs[:, 1:])))}
    out["files"] = {"heights": str(wd / "dambreak.heights"), "heights_top": str(wd / "dambreak.heights_top"),
                    "pressures": str(wd / "dambreak.pressures"), "checks": str(wd / "dambreak.checks"),
                    "energy": str(wd / "dambreak.energy"),
                    "fluid_dump": str(wd / "dambreak.fluid.dump"), "log": res["log"],
                    "snapshots": sorted(str(p) for p in wd.glob("snap_*.png"))}
    out["_series"] = probe_series(hts, htop, prs)    # for the plot; write_json leaves it out of the summary
    return out


def probe_series(hts, htop, prs):
    """The plotted series from the probe tables (time first, then H1..H4 / P1..P8)."""
    out = {"t": hts[:, 0].tolist(), "tp": prs[:, 0].tolist()}
    for k, name in enumerate(HEIGHT_PROBES):
        out[name] = hts[:, k + 1].tolist()
        out[name + "_top"] = htop[:, k + 1].tolist()
    for k, name in enumerate(PRESSURE_PROBES[:2]):
        out[name] = prs[:, k + 1].tolist()
    return out


def series_from_files(res, base):
    """A committed summary's series, read back from the probe files it names
    (relative to base, the summary's folder)."""
    tabs = [analysis.read_ave_time(Path(base) / res["files"][k])[1] for k in ("heights", "heights_top", "pressures")]
    return probe_series(*tabs)


def plot_dambreak(res, path):
    plt = plots.pyplot()
    te, h2e, h4e = marin_heights()
    tpe, p1e, p2e = marin_pressures()
    s = res["_series"] if "_series" in res else series_from_files(res, res.get("_base", "."))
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
    plots.save(fig, path)


def headline(res, json_path, plot_path):
    """The lines `python3 -m sph3d validate dambreak` prints after its run (make demo)."""
    f = res["files"]
    fmt = lambda x, u="", p="%.3f": "-" if x is None else ((p + "%s") % (x, u))  # noqa: E731
    c = res["checks"]
    lines = [
        "MARIN dam break, dr = %.3g m, %d particles (%d fluid), %.2f s physical in %d steps, %.0f s wall on %d ranks"
        % (res["dr"], res["particles"], res["fluid_particles"], res["tend"], res["steps"], res["wall_s"], res["ranks"]),
        "  water volume %.4f m^3 (physical %.4f m^3); heights are wetted lengths (probe mode integral)"
        % (res["fluid_volume"], res["fluid_volume_physical"]),
    ]
    for name in ("H1", "H2", "H3", "H4"):
        r = res[name]
        if r["measured"] is None:
            lines.append("  %s: front arrival %s (no measurement)" % (name, fmt(r["arrival"], " s")))
        else:
            lines.append("  %s: RMS 0-2.5 s %s, 2.5-6 s %s, lag %s; arrival %s (measured %s)"
                         % (name, fmt(r["rms_0_2.5"], " m"), fmt(r["rms_2.5_6"], " m"), fmt(r["lag_2.5_6"], " s"),
                            fmt(r["arrival"], " s"), fmt(r["arrival_measured"], " s")))
    for name in ("P1", "P2"):
        r = res[name]
        m = r["measured"]
        lines.append("  %s: 5-ms peak %s at %s (measured %s at %s); mean 1-2.5 s %s (measured %s)"
                     % (name, fmt(r["peak_5ms"], " Pa", "%.0f"), fmt(r["peak_5ms_time"], " s"),
                        fmt(m["peak_5ms"], " Pa", "%.0f"), fmt(m["peak_5ms_time"], " s"),
                        fmt(r["mean_1_2.5"], " Pa", "%.0f"), fmt(m["mean_1_2.5"], " Pa", "%.0f")))
    hang = max([h["count"] for h in c["hanging_on_walls"]] or [0])
    lines += [
        "  fluid particles %d..%d, behind walls or in the box at most %d, hanging on walls at most %d, NaN: %s"
        % (c["fluid_count_min"], c["fluid_count_max"], c["inside_walls_max"], hang, c["nan"]),
        "  plot %s, summary %s" % (plot_path, json_path),
        "  probes %s, %s; snapshots %s" % (f["heights"], f["pressures"], ", ".join(f["snapshots"][:4])
                                           + (" ..." if len(f["snapshots"]) > 4 else "")),
    ]
    return "\n".join(lines)
