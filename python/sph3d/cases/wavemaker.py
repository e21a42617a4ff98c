"""A piston wave maker (examples/wavemaker/in.wavemaker) against linear wave-maker
theory: a piston of stroke S (x = S/2 sin(omega t)) in water of depth d makes
far from it (beyond its evanescent modes) a progressive wave of height H with
Biesel's transfer function

    H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd),   omega^2 = g k tanh(kd).

The wave height is the first harmonic of the probe signal, fitted at omega over
a window from the arrival of the fully ramped wave (the end of the ramp, the
travel at the group velocity, one period more) to the return of the reflection
from the end wall (its travel at the group velocity, half a period less).

    /usr/bin/python3 -m sph3d validate wavemaker --size quick|default --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import plots
from ..run import EXAMPLES, run_deck
from . import G, key_values, sized

DECK = EXAMPLES / "wavemaker" / "in.wavemaker"

DEFAULTS = {"dr": 0.0125, "tramp": None, "Lx": 5.0, "tend": 8.0}


def wavenumber(omega, d):
    """k of omega^2 = g k tanh(k d), by Newton's method from the deep-water value."""
    k = max(omega ** 2 / G, omega / np.sqrt(G * d))
    for _ in range(50):
        f = G * k * np.tanh(k * d) - omega ** 2
        fp = G * np.tanh(k * d) + G * k * d / np.cosh(k * d) ** 2
        k -= f / fp
    return k


def biesel(kd):
    """H/S of a piston wave maker (linear theory)."""
    return 2.0 * (np.cosh(2 * kd) - 1.0) / (np.sinh(2 * kd) + 2 * kd)


def group_velocity(omega, k, d):
    return 0.5 * (omega / k) * (1.0 + 2 * k * d / np.sinh(2 * k * d))


def first_harmonic(t, y, omega):
    """Amplitude of the omega component of y(t) (least squares with a mean)."""
    A = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, *_ = np.linalg.lstsq(A, y, rcond=None)
    return float(np.hypot(c[1], c[2]))


def run_wavemaker(workdir, nprocs=2, **variables):
    v = dict(DEFAULTS, **variables)
    if v["tramp"] is None:
        v["tramp"] = v["period"]    # one period of ramp: the window must fit before the reflection
    wd = Path(workdir)
    res = run_deck(DECK, wd, variables=v, nprocs=nprocs)
    info = key_values(wd / "wavemaker.info")
    a = np.loadtxt(wd / "wavemaker.gauges", ndmin=2)
    t, xp, g1, g2, nf, behind = a.T
    w, d, S, Lx, T = info["omega"], info["wz"], info["stroke"], info["Lx"], info["period"]
    k = wavenumber(w, d)
    cg = group_velocity(w, k, d)
    theory = biesel(k * d)
    out = {"variables": v, "wall_s": res["wall_s"], "particles": res["particles"], "ranks": nprocs,
           "period_s": T, "kd": float(k * d), "wavelength_m": float(2 * np.pi / k), "group_velocity": float(cg),
           "stroke_m": S, "depth_m": d, "H_over_S_biesel": float(theory), "fluid_lost": int(nf[0] - nf.min()),
           "behind_piston_max": int(behind.max()),
           "gauges": {}, "series": {"t": t.tolist(), "g1": (g1 - g1[0]).tolist(), "g2": (g2 - g2[0]).tolist()}}
    for name, xg, g in (("xg1", info["xg1"], g1), ("xg2", info["xg2"], g2)):
        t0 = info["tramp"] + xg / cg + T
        t1 = min((2 * Lx - xg) / cg - 0.5 * T, t[-1])
        periods = (t1 - t0) / T
        if periods < 1.0:
            out["gauges"][name] = {"x_m": xg, "window_s": [t0, t1], "periods": periods, "note": "window too short"}
            continue
        # a whole number of periods in the window, from its end back
        t0 = t1 - np.floor(periods) * T
        s = (t >= t0) & (t <= t1)
        H = 2.0 * first_harmonic(t[s], g[s], w)
        out["gauges"][name] = {"x_m": xg, "window_s": [float(t0), float(t1)], "periods": float(np.floor(periods)),
                               "H_m": H, "H_over_S": H / S, "error": H / S / theory - 1.0,
                               "crest_to_trough_m": float(g[s].max() - g[s].min())}
    return out


# the runs of each size (python3 -m sph3d validate wavemaker --size SIZE)
WAVEMAKER_SIZES = {
    "quick": {"T1.0_dr0.025": {"dr": 0.025, "period": 1.0}},
    "default": {"T0.8": {"period": 0.8}, "T1.0": {"period": 1.0}, "T1.4": {"period": 1.4},
                "T1.0_dr0.025": {"dr": 0.025, "period": 1.0},
                "T1.0_dr0.0167": {"dr": 0.016666666667, "period": 1.0}},
}
validate_wavemaker = sized("wavemaker", WAVEMAKER_SIZES, run_wavemaker)


def plot_wavemaker(res, path):
    plt = plots.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    kd = np.linspace(0.2, 3.0, 200)
    ax[0].plot(kd, biesel(kd), "k-", lw=1, label="Biesel (linear theory)")
    for name, r in res["runs"].items():
        for gname, g in r["gauges"].items():
            if "H_over_S" in g:
                ax[0].plot(r["kd"], g["H_over_S"], "o", ms=5, label="%s, %s (x = %g m), dr = %g m" % (
                    name, gname, g["x_m"], r["variables"]["dr"]))
    ax[0].set_xlabel("kd")
    ax[0].set_ylabel("H/S")
    ax[0].legend(fontsize=7)
    for name, r in res["runs"].items():
        s = r["series"]
        ax[1].plot(s["t"], 1e3 * np.array(s["g1"]), lw=0.7, label=name)
    ax[1].set_xlabel("time (s)")
    ax[1].set_ylabel("elevation at xg1 (mm)")
    ax[1].legend(fontsize=7)
    fig.suptitle("SPH3D, piston wave maker, %s, %s" % (res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    plots.save(fig, path)
