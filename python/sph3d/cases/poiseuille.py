"""The paper's 3-D channel (§6): examples/poiseuille/in.poiseuille against the
analytic steady profile and the series of the start-up, over a resolution
series.

    /usr/bin/python3 -m sph3d validate poiseuille --size quick|default|paper --json F --plot F
"""

import time
from pathlib import Path

import numpy as np

from .. import analysis, lammps_log, plots, provenance, reference
from ..run import EXAMPLES, run_deck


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


def poiseuille_steady(workdir, N, form, NU, nprocs=1, tend=None, variables=None):
    """Flow-rate-driven channel at H/dr = N: errors of the last profile. With the
    bulk velocity held from the start, the slowest mode of the approach to the
    parabola decays in about H^2/(80 nu): 0.1 H^2/nu leaves e^-8 of it."""
    tend = tend or 0.1 * H * H / NU
    wd = Path(workdir) / ("steady_%s_N%d" % (form, N))
    res = run_deck(EXAMPLES / "poiseuille" / "in.poiseuille", wd, nprocs=nprocs, tend=tend,
                   variables={"N": N, **form_variables(form), "tend": tend, "dumpdt": tend / 10, "nu": NU,
                              **(variables or {})})
    u = analysis.universe(wd / "poiseuille.dump")
    z, v = analysis.particle_heights(u, frame=-1)
    exact = reference.poiseuille_steady(z, H, reference.poiseuille_force(UB, H, NU), NU)
    umax = 1.5 * UB
    l2, linf = analysis.error_norms(v[:, 0], exact, umax)
    # how far from steady: change of the profile over the last tenth of the run
    zp, vp = analysis.particle_heights(u, frame=-2)
    change = float(np.sqrt(np.mean((vp[:, 0] - v[:, 0]) ** 2)) / umax)
    th = lammps_log.thermo(res["log"])[1]
    tail = th[int(0.8 * len(th)):]
    F = float(np.mean(tail[:, 3]))
    F_exact = reference.poiseuille_force(UB, H, NU)
    zc, vc, _ = analysis.velocity_profile(u, H / N)
    lp = lammps_log.loop(res["log"])
    loop, procs, steps, natoms = lp["loop_s"], lp["ranks"], lp["steps"], lp["atoms"]
    return {"N": N, "form": form, "l2": l2, "linf": linf, "force": F, "force_exact": F_exact,
            "force_error": F / F_exact - 1.0, "steady_change": change, "wall_s": res["wall_s"],
            "loop_s": loop, "steps": steps, "particles": natoms, "ranks": procs,
            "profile_z": zc.tolist(), "profile_u": vc.tolist()}


def poiseuille_transient(workdir, N, form, NU, nprocs=1, variables=None):
    """Constant force from rest: L2 error against the series solution at
    t = 0.1, 0.5, 1, 2 viscous times (H/pi)^2/nu."""
    tv = reference.viscous_time(H, NU)
    wd = Path(workdir) / ("transient_%s_N%d" % (form, N))
    res = run_deck(EXAMPLES / "poiseuille" / "in.poiseuille", wd, nprocs=nprocs, tend=2 * tv,
                   variables={"N": N, **form_variables(form), "drive": "force", "tend": 2 * tv,
                              "dumpdt": 0.1 * tv, "nu": NU, **(variables or {})})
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
    lp = lammps_log.loop(res["log"])
    loop, procs, steps, natoms = lp["loop_s"], lp["ranks"], lp["steps"], lp["atoms"]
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


def validate_poiseuille(size, workdir, nprocs=1, forms=FORMS, extra=None):
    cfg = POISEUILLE_SIZES[size]
    forms = tuple(forms)
    t0 = time.time()
    NU = cfg["nu"]
    steady = {f: [poiseuille_steady(workdir, N, f, NU, nprocs, variables=extra) for N in cfg["N"]] for f in forms}
    transient = {f: poiseuille_transient(workdir, cfg["transient_N"], f, NU, nprocs, variables=extra) for f in forms}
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
        "case": "poiseuille", "size": size, "ranks": nprocs, "machine": provenance.machine(),
        "H": H, "nu": NU, "ub": UB, "Re": UB * H / NU, "resolutions": cfg["N"],
        "transient_N": cfg["transient_N"], "viscous_time": reference.viscous_time(H, NU),
        "particles": finest["particles"], "steps": finest["steps"],
        "wall_s": time.time() - t0,
        "forms": list(forms), "extra": dict(extra or {}), "summary": summary, "steady": steady, "transient": transient,
    }


def plot_poiseuille(res, path):
    NU = res["nu"]
    plt = plots.pyplot()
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
    plots.save(fig, path, dpi=110)
