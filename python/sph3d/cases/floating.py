"""A floating box (examples/floating/in.floating): a fix rigid body of wall +
fictitious particles pushed by the SPH forces, released off its equilibrium.

Measured: the draft at rest (the equilibrium of a fitted damped heave, below
the water level beside the box read by height probes) against Archimedes,
rho_b/rho0 H; the heave period against the hydrostatic estimate (with the
tank's own level rise: the restoring force is rho g A_b A_t/(A_t - A_b) per
metre, no added mass); the decay; fluid inside the box; a box denser than
water resting on the floor.

    /usr/bin/python3 -m sph3d validate floating --size quick|default --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import plots
from ..run import EXAMPLES, run_deck
from . import G, key_values, sized

DECK = EXAMPLES / "floating" / "in.floating"


def heave_fit(t, y):
    """Least-squares fit y = y_eq + exp(-lam t) (a cos w t + b sin w t): returns
    (y_eq, amplitude at t[0], lam, period, rms residual). numpy only: for each
    (w, lam) of a grid the other three are linear; the grid is refined twice
    around its best point."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    tt = t - t[0]
    spec = np.abs(np.fft.rfft(y - y.mean()))
    freqs = np.fft.rfftfreq(len(y), d=(t[-1] - t[0]) / (len(t) - 1))
    w0 = 2 * np.pi * freqs[1 + np.argmax(spec[1:])]
    best = None
    wlo, whi, llo, lhi = 0.5 * w0, 1.5 * w0, 0.0, 3.0
    for _ in range(3):
        for w in np.linspace(wlo, whi, 41):
            for lam in np.linspace(llo, lhi, 31):
                e = np.exp(-lam * tt)
                A = np.column_stack([np.ones_like(tt), e * np.cos(w * tt), e * np.sin(w * tt)])
                coef, *_ = np.linalg.lstsq(A, y, rcond=None)
                res = float(np.sqrt(np.mean((A @ coef - y) ** 2)))
                if best is None or res < best[0]:
                    best = (res, w, lam, coef)
        _, w, lam, _ = best
        dw, dl = (whi - wlo) / 20, (lhi - llo) / 15
        wlo, whi, llo, lhi = w - dw, w + dw, max(lam - dl, 0.0), lam + dl
    res, w, lam, coef = best
    return {"eq": float(coef[0]), "amplitude": float(np.hypot(coef[1], coef[2])), "decay_per_s": float(lam),
            "period_s": float(2 * np.pi / w), "rms_residual": res}


def run_floating(workdir, nprocs=2, fit_from=0.5, **variables):
    """One run of the deck; its heave history and the fit of it after fit_from seconds."""
    wd = Path(workdir)
    res = run_deck(DECK, wd, variables=variables, nprocs=nprocs)
    info = key_values(wd / "floating.info")
    a = np.loadtxt(wd / "floating.heave", ndmin=2)
    t, zc, level, draft, vz, tilt, inside = a.T
    bLx, bLy, bLz = info["bLx"], info["bLy"], info["bLz"]
    A_b, A_t = bLx * bLy, info["Lx"] * info["Ly"]
    M, deq = info["mass"], info["deq"]
    k = 1000.0 * G * A_b * A_t / (A_t - A_b)    # the restoring force per metre of heave, the tank's level rise with it
    out = {"variables": variables, "wall_s": res["wall_s"], "steps": res["steps"], "particles": res["particles"],
           "log": str(res["log"]),
           "mass_kg": M, "sides_m": [bLx, bLy, bLz], "draft_archimedes_m": deq, "draft_start_m": info["d0"],
           "period_hydrostatic_s": float(2 * np.pi * np.sqrt(M / k)),
           "period_open_water_s": float(2 * np.pi * np.sqrt(M / (1000.0 * G * A_b))),
           "fluid_inside_max": int(inside.max()), "tilt_max_m": float(tilt.max()),
           "series": {"t": t.tolist(), "draft": draft.tolist(), "zc": zc.tolist()}}
    out.update(_rest(t, zc, draft, vz, fit_from, info["rhob"], deq, bLz, out["period_hydrostatic_s"]))
    if (wd / "floating.heave2").is_file():    # bodies 2: the second box of the same fix rigid
        info2 = key_values(wd / "floating.info2")
        t2, zc2, _, draft2, vz2, tilt2, inside2 = np.loadtxt(wd / "floating.heave2", ndmin=2).T
        M2, deq2 = info2["mass"], info2["deq"]
        second = {"mass_kg": M2, "draft_archimedes_m": deq2, "draft_start_m": info2["d0"],
                  "fluid_inside_max": int(inside2.max()), "tilt_max_m": float(tilt2.max()),
                  "series": {"t": t2.tolist(), "draft": draft2.tolist(), "zc": zc2.tolist()}}
        second.update(_rest(t2, zc2, draft2, vz2, fit_from, info2["rhob"], deq2, info2["bLz"],
                            float(2 * np.pi * np.sqrt(M2 / k))))
        out["second_body"] = second
    return out


def _rest(t, zc, draft, vz, fit_from, rhob, deq, bLz, period_hydrostatic):
    """Where a body comes to rest: a floating one's heave fitted after fit_from (its equilibrium draft
    against Archimedes'), a sinking one's bottom and speed over the last 0.5 s."""
    s = t >= fit_from
    if rhob < 1000.0:
        fit = heave_fit(t[s], draft[s])
        return {"fit": fit, "draft_error_over_H": (fit["eq"] - deq) / bLz,
                "period_over_hydrostatic": fit["period_s"] / period_hydrostatic,
                # the added mass that would give the measured period with the hydrostatic stiffness
                "added_mass_over_M": (fit["period_s"] / period_hydrostatic) ** 2 - 1.0}
    last = t >= t[-1] - 0.5
    bottom = zc[last] - 0.5 * bLz
    return {"rest_bottom_m": [float(bottom.min()), float(bottom.max())],
            "rest_speed_max": float(np.abs(vz[last]).max())}


# the runs of each size (python3 -m sph3d validate floating --size SIZE)
FLOATING_SIZES = {
    "quick": {"dr0.025": {"dr": 0.025, "tend": 4.0}},
    "default": {"dr0.025": {"dr": 0.025, "tend": 6.0},
                "dr0.025_continuity": {"dr": 0.025, "tend": 6.0, "wallrho": "continuity"},
                "dr0.01875": {"dr": 0.01875, "tend": 6.0},
                "dense_dr0.025": {"dr": 0.025, "tend": 2.0, "rhob": 1500.0}},
}
validate_floating = sized("floating", FLOATING_SIZES, run_floating)


def plot_floating(res, path):
    plt = plots.pyplot()
    fig, ax = plt.subplots(figsize=(10, 5))
    for name, r in res["runs"].items():
        s = r["series"]
        if "fit" in r:
            ax.plot(s["t"], np.array(s["draft"]) / r["sides_m"][2], lw=0.8, label="%s: draft/H, eq. %.4f" % (
                name, r["fit"]["eq"] / r["sides_m"][2]))
    ax.axhline(0.5, color="k", lw=0.8, ls="--", label="Archimedes 0.5")
    ax.axhspan(0.48, 0.52, color="0.9", label="target: within 2 % of H")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("draft / box height")
    ax.legend(fontsize=8)
    fig.suptitle("SPH3D, floating box (rho_b = 500), %s, %s" % (res["machine"]["date"], res["machine"]["cpu"]),
                 fontsize=10)
    plots.save(fig, path)
