"""A sloshing tank (examples/sloshing/in.sloshing) against linear potential
theory: the tank, L long and filled to depth d, moved by x_T = A sin(w t) from
rest for (nforce + 1/4) periods, then held still.

Linear theory (the tank's frame, xi in [0, L] from its wall at x = 0; the
fluid starts at rest, so the step of the tank's velocity to A w at t = 0 is an
impulse): eta(xi, t) = sum over odd n of eta_n(t) cos(k_n xi), k_n = n pi/L,
w_n^2 = g k_n tanh(k_n d), and

    eta_n'' + w_n^2 eta_n = K_n x_T'',   K_n = 4 L w_n^2 / (g n^2 pi^2)

(from the free-surface conditions eta_t = phi_z, phi_t + g eta + x_T'' xi = 0,
with xi projected on the modes). While forced, from eta_n(0) = 0 and
eta_n'(0) = K_n A w:

    eta_n = K_n A w / (w_n^2 - w^2) [w_n sin(w_n t) - w sin(w t)];

held still from t_s (x_T' = 0 there), each mode oscillates freely at w_n from
its state at t_s. The probes are fixed in the laboratory: a probe at x_p reads
xi = x_p - x_T(t).

    /usr/bin/python3 -m sph3d validate sloshing --size quick|default --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import plots
from ..run import EXAMPLES, run_deck
from . import G, key_values, sized, zero_crossing_period

DECK = EXAMPLES / "sloshing" / "in.sloshing"


def linear_elevation(t, xp, L, d, A, w, t_stop, modes=201):
    """eta at the laboratory point xp (left probe) of linear theory, above."""
    t = np.asarray(t, float)
    eta = np.zeros_like(t)
    xT = np.where(t < t_stop, A * np.sin(w * np.minimum(t, t_stop)), A * np.sin(w * t_stop))
    xi = xp - xT
    for n in range(1, modes + 1, 2):
        k = n * np.pi / L
        wn = np.sqrt(G * k * np.tanh(k * d))
        K = 4.0 * L * wn ** 2 / (G * n ** 2 * np.pi ** 2)
        c = K * A * w / (wn ** 2 - w ** 2)

        def forced(s):
            return c * (wn * np.sin(wn * s) - w * np.sin(w * s))

        def forced_rate(s):
            return c * wn * w * (np.cos(wn * s) - np.cos(w * s))
        e0, v0 = forced(t_stop), forced_rate(t_stop)
        en = np.where(t < t_stop, forced(t), e0 * np.cos(wn * (t - t_stop)) + v0 / wn * np.sin(wn * (t - t_stop)))
        eta += en * np.cos(k * xi)
    return eta


def run_sloshing(workdir, nprocs=2, **variables):
    wd = Path(workdir)
    res = run_deck(DECK, wd, variables=variables, nprocs=nprocs)
    info = key_values(wd / "sloshing.info")
    a = np.loadtxt(wd / "sloshing.gauges", ndmin=2)
    t, xt, h1, h2, nf = a.T
    L, d, A, w, w1 = info["L"], info["wz"], info["A"], info["omega"], info["omega_1"]
    t_stop = info["nrun1"] * info["dt"]
    # the antisymmetric part (h1 - h2)/2 of the two probes: linear theory's odd modes; the symmetric
    # part, zero in linear theory, holds the probes' reading of the still level and its slow drift as
    # the lattice disorders (about 0.1 dr; the floating box's level rose so too)
    eta_sph = 0.5 * (h1 - h2) - 0.5 * (h1[0] - h2[0])
    eta_lin = 0.5 * (linear_elevation(t, info["xp"], L, d, A, w, t_stop)
                     - linear_elevation(t, L - info["xp"], L, d, A, w, t_stop))
    sym = 0.5 * (h1 + h2) - 0.5 * (h1[0] + h2[0])
    forced, free = t < t_stop, t >= t_stop
    peak = float(np.abs(eta_lin[forced]).max())
    out = {"variables": variables, "wall_s": res["wall_s"], "particles": res["particles"], "ranks": nprocs,
           "omega_1": w1, "omega": w, "A": A, "t_stop": t_stop, "peak_linear_m": peak,
           "fluid_lost": int(nf[0] - nf.min()),
           "rms_forced_over_peak": float(np.sqrt(np.mean((eta_sph[forced] - eta_lin[forced]) ** 2)) / peak),
           "peak_ratio_forced": float(np.abs(eta_sph[forced]).max() / peak),
           "symmetric_part_max_m": float(np.abs(sym).max()),
           "peak_sph_m": float(np.abs(eta_sph).max()), "t_end": float(t[-1]),
           "series": {"t": t.tolist(), "sph": eta_sph.tolist(), "linear": eta_lin.tolist()}}
    # the free sloshing: its period from the antisymmetric part, and its decay
    anti = eta_sph
    if free.sum() > 10:
        per, n = zero_crossing_period(t[free], anti[free] - anti[free].mean())
        out["free_period_s"], out["free_crossings"] = per, n
        out["free_period_over_linear"] = per / (2 * np.pi / w1)
        # the decay of the free sloshing: the ratio of successive maxima of |anti|
        out["free_amplitude_first_last"] = [float(np.abs(anti[free][: len(anti[free]) // 3]).max()),
                                            float(np.abs(anti[free][-len(anti[free]) // 3:]).max())]
    return out


# the runs of each size (python3 -m sph3d validate sloshing --size SIZE)
SLOSHING_SIZES = {
    "quick": {"small_dr0.02": {"dr": 0.02, "xp": 0.075}},
    "default": {"small_dr0.02": {"dr": 0.02, "xp": 0.075},
                "small_dr0.02_continuity": {"dr": 0.02, "xp": 0.075, "wallrho": "continuity"},
                "small_dr0.0133": {"dr": 0.013333333333, "xp": 0.075},
                "small_dr0.01": {"dr": 0.01, "xp": 0.075},
                "large_dr0.0133": {"dr": 0.013333333333, "xp": 0.075, "A": 0.02, "nfree": 1, "wallh": 0.8}},
}
validate_sloshing = sized("sloshing", SLOSHING_SIZES, run_sloshing)


def plot_sloshing(res, path):
    plt = plots.pyplot()
    runs = res["runs"]
    fig, axs = plt.subplots(len(runs), 1, figsize=(10, 2.6 * len(runs)), sharex=True, squeeze=False)
    for ax, (name, r) in zip(axs[:, 0], runs.items()):
        s = r["series"]
        ax.plot(s["t"], 1e3 * np.array(s["linear"]), "k-", lw=0.8, label="linear theory")
        ax.plot(s["t"], 1e3 * np.array(s["sph"]), "C0-", lw=0.8, label="SPH3D")
        ax.axvline(r["t_stop"], color="0.6", lw=0.8, ls="--")
        ax.set_ylabel("(eta(x_p) - eta(L - x_p))/2 (mm)")
        ax.set_title("%s: A = %g m, omega = %.3f omega_1; RMS (forced) %.1f %% of the peak" % (
            name, r["A"], r["omega"] / r["omega_1"], 100 * r["rms_forced_over_peak"]), fontsize=9)
        ax.legend(fontsize=8, loc="upper right")
    axs[-1, 0].set_xlabel("time (s); dashed: the tank stops")
    fig.suptitle("SPH3D, sloshing tank, %s, %s" % (res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    plots.save(fig, path)
