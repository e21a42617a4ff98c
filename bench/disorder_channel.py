#!/usr/bin/env python3
"""The channel on disordered particles: how much of its shear stress the
pressure term of Eq. (8) carries once the particles have left the lattice.

examples/poiseuille (H/dr = 24, flow-rate forcing, K = 20) from its lattice and
from a disordered start (-var jitter 0.25: every fluid particle moved by up to
dr/4 along each axis), at Re = 50 (nu = 0.04, 60 s = 0.6 H^2/nu) with c0 and
the density diffusion varied, and at the paper's Re = 200 (120 s = 0.3
H^2/nu). For each run, from its last frame and the held force F of its last
fifth (as validate poiseuille): F over the exact 12 nu U_b/H^2; a parabola through every fluid
particle's u(z), whose curvature gives nu_eff = -F/(2 a) (the viscosity the
profile acts with) and whose zeros give the no-slip planes (in dr, negative
below the floor / above the roof: slip); the particles' velocity noise (w rms);
and tools/shear_stress.py's split of the shear stress across the planes 5, 7,
17 and 19 dr between the pressure and the viscous terms (mean over the last 5
frames and the 4 planes), with the part of the pressure term that the fluid's
mean pressure carries (every particle's pressure replaced by the mean). Writes OUT/disorder.json and OUT/disorder.md.

    .venv/bin/python bench/disorder_channel.py [--out docs/validation/poiseuille] [--workdir DIR] [--jobs 2]
                                               [--reanalyse]
"""

import argparse
import json
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT / "tools"))

from sph3d import lammps_log, provenance  # noqa: E402
from sph3d.run import EXAMPLES, run_deck  # noqa: E402
import shear_stress  # noqa: E402

H, UB, N = 2.0, 1.0, 24
DR = H / N
REANALYSE = False
RUNS = [
    # name, variables
    ("Re 50, lattice", {"nu": 0.04, "tend": 60}),
    ("Re 50, disordered", {"nu": 0.04, "tend": 60, "jitter": 0.25}),
    ("Re 50, disordered, c0 = 5 u_max", {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 5}),
    ("Re 50, disordered, c0 = 20 u_max", {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20}),
    ("Re 50, disordered, ddiff 0.05", {"nu": 0.04, "tend": 60, "jitter": 0.25, "extra": "ddiff 0.05"}),
    ("Re 50, disordered, ddiff 0.2", {"nu": 0.04, "tend": 60, "jitter": 0.25, "extra": "ddiff 0.2"}),
    # the hill's settings: c0 = 20 U_b there, 15 times its largest bin velocity; ddiff 0.05
    ("Re 50, disordered, c0 = 20 u_max, ddiff 0.05", {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20,
                                                      "extra": "ddiff 0.05"}),
    ("Re 50, disordered, c0 = 20 u_max, ddiff 0.2", {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20,
                                                     "extra": "ddiff 0.2"}),
    ("Re 200, lattice, to 0.1 H^2/nu (validate poiseuille's run)", {"nu": 0.01, "tend": 40}),
    ("Re 200, lattice, to 0.3 H^2/nu", {"nu": 0.01, "tend": 120}),
    ("Re 200, disordered", {"nu": 0.01, "tend": 120, "jitter": 0.25}),
]


# 2026-12-20: pair_style sph3d transport P_b (the transport velocity), P_b as a fraction of
# rho0 c0^2 (c0 = cfac x 1.5 U_b); with the plain scheme's rows it is compared with. `--transport` runs
# these and writes OUT/transport.json and OUT/transport.md
TRANSPORT_RUNS = [
    ("Re 50, disordered", {"nu": 0.04, "tend": 60, "jitter": 0.25}),
    ("Re 50, disordered, transport 0.005 rho0 c0^2", {"nu": 0.04, "tend": 60, "jitter": 0.25,
                                                     "extra": "transport 1125"}),
    ("Re 50, disordered, transport 0.02 rho0 c0^2", {"nu": 0.04, "tend": 60, "jitter": 0.25,
                                                    "extra": "transport 4500"}),
    ("Re 50, disordered, transport 0.1 rho0 c0^2", {"nu": 0.04, "tend": 60, "jitter": 0.25,
                                                   "extra": "transport 22500"}),
    ("Re 50, disordered, transport 1 rho0 c0^2", {"nu": 0.04, "tend": 60, "jitter": 0.25,
                                                 "extra": "transport 225000"}),
    ("Re 50, disordered, c0 = 20 u_max, ddiff 0.2", {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20,
                                                     "extra": "ddiff 0.2"}),
    ("Re 50, disordered, c0 = 20 u_max, ddiff 0.2, transport 0.005 rho0 c0^2",
     {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20, "extra": "ddiff 0.2 transport 4500"}),
    ("Re 50, disordered, c0 = 20 u_max, ddiff 0.2, transport 0.02 rho0 c0^2",
     {"nu": 0.04, "tend": 60, "jitter": 0.25, "cfac": 20, "extra": "ddiff 0.2 transport 18000"}),
]


def profile_rms(fr):
    """The RMS over the 23 layers k dr (k = 1..23) of the layer-mean u of the last 3 frames against
    the exact 6 U_b z (H - z)/H^2 (walls at z = 0 and H, the wall layers)."""
    prof = []
    for _, a in fr[-3:]:
        fl = a[:, 1] == 1
        k = np.clip(np.round(a[fl, 4] / DR).astype(int), 1, N - 1)
        prof.append([a[fl, 5][k == j].mean() for j in range(1, N)])
    z = np.arange(1, N) * DR
    return float(np.sqrt(np.mean((np.mean(prof, axis=0) - 6.0 * UB * z * (H - z) / H ** 2) ** 2)))


def analyse(name, var, wd, wall_s):
    nu = var["nu"]
    cfac = var.get("cfac", 10)
    c0 = cfac * 1.5 * UB
    th_cols, th = lammps_log.thermo(wd / "log.lammps")
    F = float(np.mean(th[int(0.8 * len(th)):, th_cols.index("f_drive[1]")]))    # as validate poiseuille
    F_exact = 12.0 * nu * UB / H ** 2
    fr = shear_stress.frames(wd / "poiseuille.dump", 5)
    _, a = fr[-1]
    fl = a[:, 1] == 1
    z, u, w = a[fl, 4], a[fl, 5], a[fl, 7]
    zw = a[a[:, 1] == 2, 4]
    z0 = zw.min()                  # the floor's wall layer
    q = np.polyfit(z - z0, u, 2)
    roots = np.sort(np.roots(q).real)
    split = shear_stress.split(fr, lambda x: x[:, 1] == 1, None, [z0 + c * DR for c in (5, 7, 17, 19)], DR,
                               1.2 * DR, nu, c0, 1000.0 * DR ** 3, (2, 4, slice(5, 8), 8))
    sp = np.mean([v[0][0] for v in split.values()])
    sv = np.mean([v[0][1] for v in split.values()])
    spm = np.mean([v[0][2] for v in split.values()])
    pm = np.mean([v[0][3] for v in split.values()])
    dev = (z - z0) / DR - np.round((z - z0) / DR)
    return {"name": name, "variables": var, "Re": UB * H / nu, "c0_over_umax": cfac,
            "force_over_exact": F / F_exact, "nu_eff_over_nu": -F / (2.0 * q[0]) / nu,
            "noslip_floor_dr": roots[0] / DR, "noslip_roof_dr": (H - roots[1]) / DR,
            "w_rms_over_Ub": float(np.std(w)) / UB, "layer_offset_rms_dr": float(np.std(dev)),
            "pressure_term_stress": float(sp), "viscous_term_stress": float(sv),
            "pressure_term_stress_mean_p_part": float(spm), "mean_pressure_Pa": float(pm),
            "mean_pressure_over_rho0_Ub2": float(pm) / (1000.0 * UB ** 2), "loop_s": wall_s,
            "profile_rms_vs_exact_over_Ub": profile_rms(fr) / UB}


def one(args):
    name, var, root = args
    wd = root / name.replace(" ", "_").replace(",", "").replace("/", "").replace("^", "").replace("=", "")
    if not REANALYSE:
        run_deck(EXAMPLES / "poiseuille" / "in.poiseuille", wd, variables={"N": N, **var}, nprocs=1,
                 tend=var["tend"], progress=False, check=False)
    try:
        return analyse(name, var, wd, lammps_log.loop(wd / "log.lammps")["loop_s"])
    except Exception as e:    # a run that stopped (a blow-up): recorded with the end of its log
        tail = (wd / "log.lammps").read_text()[-400:] if (wd / "log.lammps").exists() else str(e)[-400:]
        return {"name": name, "variables": var, "failed": tail}


def table(rows):
    out = ["| run | F / exact | nu_eff / nu | no-slip planes (dr outside floor / roof) | w rms (U_b) | "
           "layer offset rms (dr) | shear stress: pressure term / viscous term (rho0 nu dU/dz) | "
           "the mean pressure's part of the pressure term | mean pressure (rho0 U_b^2) | profile RMS vs exact (U_b) |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "failed" in r:
            out.append(f"| {r['name']} | stopped: {' '.join(r['failed'].split())[-160:]} ||||||||||")
            continue
        prof = "%.4f" % r["profile_rms_vs_exact_over_Ub"] if "profile_rms_vs_exact_over_Ub" in r else "-"
        out.append(f"| {r['name']} | {r['force_over_exact']:.3f} | {r['nu_eff_over_nu']:.3f} | "
                   f"{-r['noslip_floor_dr']:+.2f} / {-r['noslip_roof_dr']:+.2f} | {r['w_rms_over_Ub']:.4f} | "
                   f"{r['layer_offset_rms_dr']:.3f} | {r['pressure_term_stress']:+.3f} / "
                   f"{r['viscous_term_stress']:.3f} | {r['pressure_term_stress_mean_p_part']:+.3f} | "
                   f"{r['mean_pressure_over_rho0_Ub2']:+.4f} | {prof} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation" / "poiseuille"))
    ap.add_argument("--workdir", default="/tmp/sph3d-disorder")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reanalyse", action="store_true", help="the runs in WORKDIR again, without running them")
    ap.add_argument("--transport", action="store_true", help="the transport-velocity runs (TRANSPORT_RUNS), "
                    "written to OUT/transport.json and OUT/transport.md")
    a = ap.parse_args()
    global REANALYSE
    REANALYSE = a.reanalyse
    root = Path(a.workdir)
    with ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(one, [(n, v, root) for n, v in (TRANSPORT_RUNS if a.transport else RUNS)]))
    cpu = provenance.machine()["cpu"]
    res = {"case": "poiseuille on disordered particles", "N": N, "date": time.strftime("%Y-%m-%d"),
           "machine": f"{cpu}, {a.jobs} runs at a time on 1 rank each", "runs": rows}
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    stem, title = ("transport", "with the transport velocity ") if a.transport else ("disorder", "")
    (out / f"{stem}.json").write_text(json.dumps(res, indent=1) + "\n")
    (out / f"{stem}.md").write_text(f"# The channel on disordered particles {title}({res['date']}, "
                                    f"bench/disorder_channel.py{' --transport' if a.transport else ''})\n\n" + table(rows))
    print(table(rows))


if __name__ == "__main__":
    main()
