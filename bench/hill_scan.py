#!/usr/bin/env python3
"""The periodic hill against its Eulerian reference at several resolutions and
viscous forms: the convergence with dr and the error against run time
(issue: three resolutions; K = 20, kvisc lattice and morris).

    .venv/bin/python bench/hill_scan.py [--np 2] [--only NAME ...] [--out docs/validation/hill]

Each run is `validate hill --size default` with the run's deck variables
(1,500 s, 4 rows across the span, every other option the deck's). Writes
OUT/scan.json (every run's summary without its field and profiles: those stay
in WORKDIR/<run>/hill.json with the picture hill.png), OUT/scan.md (the table)
and OUT/scan.png (station RMS against run time), and OUT/convergence.png (the
rows of in.hill's defaults at each dr; their table is rendered into
docs/validation/hill.md by `python3 -m sph3d report`). Rows are added to what
is there.
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from sph3d import plots
from sph3d.cases.hill import plot_hill, reanalyse_hill, validate_hill
from sph3d.validate import write_json

# the runs before 2026-12-16: the wall layers half a spacing behind the floor and the roof (the
# block decks' layout) and the fluid-mean velocity held at 1.2869e-3 m/s (U_b x 2.035 H over the hill
# polynomial's mean height)
OLD = {"walldepth": 0.5, "umean": 1.2869e-3, "wallpull": "yes"}
RUNS = {
    # (taildt 0: the runs before the tail dump, averaging the last tenth's frames every outdt = 25 s)
    # without density diffusion (the deck's default until 2026-12-16)
    "dr 3.5 mm, K 20": {"dr": 0.0035, "ddiff": 0.0, "taildt": 0.0, **OLD},
    "dr 2.52 mm, K 20": {"dr": 0.00252, "ddiff": 0.0, "taildt": 0.0, **OLD},    # 100 spacings over the period
    "dr 2 mm, K 20": {"dr": 0.002, "ddiff": 0.0, "taildt": 0.0, **OLD},
    "dr 3.5 mm, kvisc lattice": {"dr": 0.0035, "kvisc": "lattice", "ddiff": 0.0, "taildt": 0.0, **OLD},
    "dr 3.5 mm, morris": {"dr": 0.0035, "visc": "morris", "ddiff": 0.0, "taildt": 0.0, **OLD},
    # issue 11: density diffusion (Molteni form: no gravity in the hill), the deck's default since 2026-12-16
    "dr 3.5 mm, K 20, ddiff 0.1": {"dr": 0.0035, "ddiff": 0.1, "taildt": 0.0, **OLD},
    "dr 2 mm, K 20, ddiff 0.1": {"dr": 0.002, "ddiff": 0.1, "taildt": 0.0, **OLD},
    # 2026-12-16: the boundary densities from the fluid's pressure (wallrho extrapolate, made for moving
    # walls): no drift of the wall densities from the pressure next to them, which the hill's near-wall
    # velocity was sensitive to (docs/pair_sph3d.md, walltension)
    "dr 3.5 mm, K 20, ddiff 0.1, wallrho extrapolate": {"dr": 0.0035, "ddiff": 0.1, "pextra": "wallrho extrapolate",
                                                        "taildt": 0.0, **OLD},
    "dr 2 mm, K 20, ddiff 0.2": {"dr": 0.002, "ddiff": 0.2, "taildt": 0.0, **OLD},
    "dr 2 mm, K 20, ddiff 0.05": {"dr": 0.002, "ddiff": 0.05, "taildt": 0.0, **OLD},
    # 2026-12-16: the deck's defaults (ddiff 0.05) with the last tenth sampled every 2 s
    # (76 frames: the averages and the steady check with their noise floor), at 2 and 1.5 mm
    "dr 2 mm, K 20, ddiff 0.05, tail 2 s": {"dr": 0.002, "ddiff": 0.05, "taildt": 2.0, **OLD},
    "dr 1.5 mm, K 20, ddiff 0.05, tail 2 s": {"dr": 0.0015, "ddiff": 0.05, "taildt": 2.0, **OLD},
    # 2026-12-16: the wall layers on the floor and the roof (in.hill's walldepth 0, its default
    # since): the no-slip plane of these walls is the wall layer, which the runs above had half a spacing
    # outside the reference's walls; the held mean from the particles' volume
    "dr 2 mm, walls on the surface, tail 2 s": {"dr": 0.002, "ddiff": 0.05, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "yes"},
    # a background pressure of 0.05 Pa (0.27 rho0 c0^2 / 7; about 5 rho0 (2 U_b)^2, several times the
    # largest dynamic pressure drop): the absolute pressure stays positive, so no wall pulls fluid onto it
    # (the run above held four particles, one per span row, at rest 0.82 dr off the crest for its whole tail)
    "dr 2 mm, walls on the surface, background 0.05 Pa, tail 2 s": {"dr": 0.002, "ddiff": 0.05, "taildt": 2.0,
                                                                     "walldepth": 0.0, "clearance": 1.0, "wallpull": "yes",
                                                                     "pextra": "background 0.05"},
    # the wall pushes but never pulls (pair_style sph3d wallpull no): the attraction that held them without
    # the background pressure's added drag
    # (in.hill's defaults since: walldepth 0, wallpull no)
    "dr 2 mm, walls on the surface, wallpull no, tail 2 s": {"dr": 0.002, "ddiff": 0.05, "taildt": 2.0,
                                                             "walldepth": 0.0, "clearance": 1.0, "pextra": "wallpull no"},
    # (1.5 mm: started twice on 2026-12-16 and stopped for time, at 280 s and 700 s; the next run of the plan)
    "dr 1.5 mm, walls on the surface, wallpull no, tail 2 s": {"dr": 0.0015, "ddiff": 0.05, "taildt": 2.0,
                                                               "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 3.5 mm, walls on the surface, wallpull no, tail 2 s": {"dr": 0.0035, "ddiff": 0.05, "taildt": 2.0,
                                                               "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 2.52 mm, walls on the surface, wallpull no, tail 2 s": {"dr": 0.00252, "ddiff": 0.05, "taildt": 2.0,
                                                                "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    # 2026-12-16: wallpull no is a wall-only floor, so in the low pressure behind the crest the
    # fluid next to the floor feels its fluid neighbours' pull with nothing from the wall to balance it
    # (2|p|/rho0^2 x m |sum of grad W over the wall side|, about 4e-4 m/s^2 at |p| = 1e-3 Pa by
    # tools/wall_corrugation.py, 100 times the driving gradient). A background pressure shifts every pressure alike; the reference's pressure range
    # is 2.1e-3 Pa (OpenFOAM's 252x128 field), so 0.005 Pa keeps it positive with 1/10 of the 0.05 Pa above
    "dr 2 mm, walls on the surface, background 0.005 Pa, tail 2 s": {"dr": 0.002, "ddiff": 0.05, "taildt": 2.0,
                                                                      "walldepth": 0.0, "clearance": 1.0, "wallpull": "yes",
                                                                      "pextra": "background 0.005"},
    # (that run: no pairs, but one row across the span held at rest 1.02 dr off the floor at x/H = 0.36 for
    # its whole tail, the first sign change; beyond it the near-floor velocity turns at 0.5 and 4.32; its
    # first 5 minutes ran at half speed, the host's: 1,648 s is not a speed figure): the
    # wall lattice's tangential corrugation of its push grows with the absolute pressure, so the least
    # background that keeps the pressure positive: 0.002 Pa (the reference's pressure lies within -1.3e-3 and
    # +0.8e-3 Pa of its mean), with and without the floor of wallpull no against the noise's excursions
    "dr 2 mm, walls on the surface, background 0.002 Pa, wallpull no, tail 2 s": {
        "dr": 0.002, "ddiff": 0.05, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "pextra": "background 0.002"},
    # (results: with wallpull no the bubble is the same as without the background, 0.91 / 3.78 H, so the
    # floor's missing wall pull is not what shortens it; with wallpull yes three particles were held at
    # rest 0.90-1.08 dr off the crest again: 0.002 Pa does not keep every pair's p_a + p_b positive there.
    # in.hill's defaults unchanged: wallpull no, no background)
    "dr 2 mm, walls on the surface, background 0.002 Pa, tail 2 s": {
        "dr": 0.002, "ddiff": 0.05, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "yes", "pextra": "background 0.002"},
    # the bubble does not converge to the reference's: at 1.5 mm it is 2 mm's (0.87 / 3.74 H against 0.89 /
    # 3.88; the reference at the probe's height 0.63 / 4.30). Shorter and later is what a larger viscosity
    # gives; a sensitivity diagnostic, not a candidate (figures against the Re = 50 reference): nu 9 % lower
    "dr 2 mm, walls on the surface, wallpull no, Re 55 diagnostic, tail 2 s": {
        "dr": 0.002, "ddiff": 0.05, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "Re": 55},
    # 2026-12-16: the excess is the pressure term's. On the channel started from disordered
    # particles (in.poiseuille -var jitter 0.25, Re 50, c0 = 20 u_max, ddiff 0.05: the hill's settings) the
    # pressure term of Eq. (8) carries a shear stress of 0.12-0.16 rho nu dU/dz that the lattice does not
    # (tools/shear_stress.py); the density diffusion damps it (0.06-0.09 at ddiff 0.2). The tail dump
    # carries rho from 2026-12-16 on, for the same split on the hill
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.2, tail 2 s": {
        "dr": 0.002, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.1, tail 2 s": {
        "dr": 0.002, "ddiff": 0.1, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    # the channel's pressure-term stress falls with c0 too (c0 = 5, 10, 20 u_max: +0.5, +14, +22 % drag at
    # ddiff 0); the paper's criterion c0 >= 10 U_max allows 0.027 m/s here (15 U_b; the largest bin velocity
    # is 1.36 U_b), and twice the diffusion
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.2, c0 0.027, tail 2 s": {
        "dr": 0.002, "ddiff": 0.2, "c0": 0.027, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.4, tail 2 s": {
        "dr": 0.002, "ddiff": 0.4, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    # 2026-12-20: ddiff 0.2 the deck's default (0.4 no better, less steady); its convergence
    # with dr (the 2-mm row is the one above)
    "dr 3.5 mm, walls on the surface, wallpull no, ddiff 0.2, tail 2 s": {
        "dr": 0.0035, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 2.52 mm, walls on the surface, wallpull no, ddiff 0.2, tail 2 s": {
        "dr": 0.00252, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    "dr 1.5 mm, walls on the surface, wallpull no, ddiff 0.2, tail 2 s": {
        "dr": 0.0015, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no"},
    # (results: the stations 0.037 / 0.027 / 0.022 / 0.025 U_b from 3.5 to 1.5 mm, the coarser two not steady;
    # the bubble's rear at 4.0 H at 2 and 1.5 mm: docs/validation)
    # 2026-12-20: the transport velocity (pair_style sph3d transport P_b), P_b = 0.005 rho0 c0^2
    # = 0.0065 Pa: the strength that on the disordered channel at c0 = 20 u_max and ddiff 0.2 lowered the
    # pressure term's stress (0.072 -> 0.045) without spoiling the profile (0.02 rho0 c0^2 spoiled it;
    # docs/validation/poiseuille/transport.md)
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.2, transport 0.0065 Pa, tail 2 s": {
        "dr": 0.002, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "pextra": "transport 0.0065"},
    # its convergence with dr (the same P_b: c0 is 0.036 m/s at every dr)
    "dr 3.5 mm, walls on the surface, wallpull no, ddiff 0.2, transport 0.0065 Pa, tail 2 s": {
        "dr": 0.0035, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "pextra": "transport 0.0065"},
    "dr 2.52 mm, walls on the surface, wallpull no, ddiff 0.2, transport 0.0065 Pa, tail 2 s": {
        "dr": 0.00252, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "pextra": "transport 0.0065"},
    "dr 1.5 mm, walls on the surface, wallpull no, ddiff 0.2, transport 0.0065 Pa, tail 2 s": {
        "dr": 0.0015, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "clearance": 1.0, "wallpull": "no", "pextra": "transport 0.0065"},
    # 2026-12-21: the fluid half a spacing from the wall layers (clearance 0.5; in.hill's
    # default since, the rows above have the former 1): on the sloped faces the first layer
    # within 1.5 dr of the floor held 0.45-0.59 particles per dr^2 of wall against 0.98 on the flat floor
    # (the 2-mm transport run's last frame), the fluid's edge there half a spacing further out
    "dr 2 mm, walls on the surface, wallpull no, ddiff 0.2, clearance 0.5, tail 2 s": {
        "dr": 0.002, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "wallpull": "no", "clearance": 0.5},
    "dr 3.5 mm, walls on the surface, wallpull no, ddiff 0.2, clearance 0.5, tail 2 s": {
        "dr": 0.0035, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "wallpull": "no", "clearance": 0.5},
    "dr 2.52 mm, walls on the surface, wallpull no, ddiff 0.2, clearance 0.5, tail 2 s": {
        "dr": 0.00252, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "wallpull": "no", "clearance": 0.5},
    "dr 1.5 mm, walls on the surface, wallpull no, ddiff 0.2, clearance 0.5, tail 2 s": {
        "dr": 0.0015, "ddiff": 0.2, "taildt": 2.0, "walldepth": 0.0, "wallpull": "no", "clearance": 0.5},
}


def slug(name):
    return name.replace(" ", "").replace(",", "_").replace(".", "p")


def brief(res):
    return {k: res.get(k) for k in ("dr", "span", "particles", "fluid_particles", "steps", "ranks", "wall_s", "tend",
                                "options", "separation_xH", "reattachment_xH", "bulk_error", "bulk_error_max",
                                "separation_probe_xH", "reattachment_probe_xH", "near_floor",
                                "separation_halves_xH", "reattachment_halves_xH",
                                "crest_bulk_over_Ub", "steady_change", "steady_change_frames", "steady_noise_floor",
                                "station_rms_mean_over_Ub", "station_rms_max_over_Ub", "lost", "reference")} | {
        "roof_noslip_dr": res.get("roof_noslip_dr"), "drag_over_reference": res.get("drag_over_reference"),
        "stations": [{k: s[k] for k in ("xH", "rms_over_Ub", "max_over_Ub", "span_spread_over_Ub")}
                     for s in res["stations"]]}


def fmt(v, p="%.2f"):
    """A figure for a table, '-' where there is none."""
    return "-" if v is None else p % v


def table(rows):
    out = ["| run | particles | steps | run time (s) | station RMS mean / max (U_b) "
           "| separation / reattachment (x/H), first layer | the same, at the wall (the two layers extrapolated) "
           "| bulk error | steady change / its noise floor (U_b) | no-slip plane above the roof (dr) |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in rows.items():
        if "failed" in r:
            out.append("| %s | failed: %s ||||||||" % (name, r["failed"]))
            continue
        # rows analysed before 2026-12-21 have the first layer's sign changes as separation_xH and no wall value
        two = r.get("near_floor") is not None
        first = (r["separation_probe_xH"], r["reattachment_probe_xH"]) if two else (r["separation_xH"], r["reattachment_xH"])
        rf = r["reference"]
        out.append("| %s | %d | %d | %.0f | %.3f / %.3f | %s / %s (ref. there %s / %s) | %s / %s (ref. %.2f / %.2f) "
                   "| %.1e | %.4f / %s | %s |" % (
            name, r["particles"], r["steps"], r["wall_s"], r["station_rms_mean_over_Ub"], r["station_rms_max_over_Ub"],
            fmt(first[0], "%.2f"), fmt(first[1], "%.2f"), fmt(rf.get("separation_at_probe_height_xH"), "%.2f"),
            fmt(rf.get("reattachment_at_probe_height_xH"), "%.2f"),
            fmt(r["separation_xH"] if two else None, "%.2f"), fmt(r["reattachment_xH"] if two else None, "%.2f"),
            rf["separation_xH"], rf["reattachment_xH"], r["bulk_error"], r["steady_change"],
            fmt(r.get("steady_noise_floor"), "%.4f"), fmt(r.get("roof_noslip_dr"), "%.2f")))
    return "\n".join(out) + "\n"


def plot(rows, path):
    plt = plots.pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, r in rows.items():
        if "failed" in r:
            continue
        ranks0 = next(r["ranks"] for r in rows.values() if "failed" not in r)
        ax.loglog(r["wall_s"], r["station_rms_mean_over_Ub"], "o")
        ax.annotate(name + ("" if r["ranks"] == ranks0 else " [%d rank%s]" % (r["ranks"], "s" * (r["ranks"] > 1))),
                    (r["wall_s"], r["station_rms_mean_over_Ub"]), fontsize=7)
    ax.axhline(0.03, color="k", ls="--", lw=0.8)
    ax.set_xlabel("run time (s), on %d ranks unless marked" % next(r["ranks"] for r in rows.values()
                                                                    if "failed" not in r))
    ax.set_ylabel("mean station RMS of u - u_ref (U_b)")
    ax.set_title("periodic hill, 1,500 s, against OpenFOAM (dashed: the 3 % target)", fontsize=9)
    plots.save(fig, path)


# the rows of in.hill's defaults at each dr (the convergence with dr, and the error against run time)
CURRENT = ", walls on the surface, wallpull no, ddiff 0.2, clearance 0.5, tail 2 s"


def convergence(rows, path_png):
    """The rows of in.hill's defaults (names ending CURRENT): a figure of the stations' error and the
    bubble's against dr and run time (their table: docs/validation/hill.md, rendered by sph3d.report)."""
    cur = sorted(((r["dr"], name, r) for name, r in rows.items() if name.endswith(CURRENT) and "failed" not in r),
                 key=lambda t: -t[0])
    if not cur:
        return
    plt = plots.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    drs = np.array([c[0] for c in cur]) * 1e3
    mean = [c[2]["station_rms_mean_over_Ub"] for c in cur]
    mx = [c[2]["station_rms_max_over_Ub"] for c in cur]
    ax[0].loglog(drs, mean, "o-", label="mean over the stations")
    ax[0].loglog(drs, mx, "s--", label="largest")
    ax[0].axhline(0.03, color="k", ls=":", lw=0.8)
    ax[0].set_xlabel("dr (mm)")
    ax[0].set_ylabel("station RMS of u - u_ref (U_b)")
    ax[0].legend(fontsize=8)
    ax[1].loglog([c[2]["wall_s"] for c in cur], mean, "o-")
    for c in cur:
        ax[1].annotate("%g mm" % (c[0] * 1e3), (c[2]["wall_s"], c[2]["station_rms_mean_over_Ub"]), fontsize=8)
    ax[1].axhline(0.03, color="k", ls=":", lw=0.8)
    ax[1].set_xlabel("run time (s, %d ranks)" % cur[0][2]["ranks"])
    ax[1].set_ylabel("mean station RMS (U_b)")
    ref = cur[0][2]["reference"]
    for key, k, c_ in (("separation_xH", "separation", "C0"), ("reattachment_xH", "reattachment", "C1")):
        ax[2].plot(drs, [np.nan if c[2][key] is None else c[2][key] - ref[key] for c in cur], "o-", color=c_,
                   label=k + " at the wall")
    ax[2].axhspan(-0.1, 0.1, color="C0", alpha=0.1)
    ax[2].axhspan(-0.3, 0.3, color="C1", alpha=0.07)
    ax[2].axhline(0, color="k", lw=0.5)
    ax[2].set_xlabel("dr (mm)")
    ax[2].set_ylabel("SPH - reference (x/H)")
    ax[2].legend(fontsize=8)
    fig.suptitle("periodic hill, in.hill's defaults, 1,500 s, against OpenFOAM (dotted: the 3 % target; bands: "
                 "the bubble's targets)", fontsize=9)
    plots.save(fig, path_png)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation" / "hill"))
    ap.add_argument("--workdir", default=str(ROOT / "out" / "hill_scan"))
    ap.add_argument("--analyse", default=None, help="analyse the runs done before under this folder (the "
                    "workdir of that scan: <folder>/<run's slug>/hill_default) instead of running them")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "scan.json"
    rows = json.loads(path.read_text()) if path.exists() else {}
    rows = {k: v for k, v in rows.items() if k in RUNS}    # rows of runs no longer in the plan are dropped
    for name, var in RUNS.items():
        if a.only and name not in a.only:
            continue
        t0 = time.time()
        try:
            if a.analyse:    # a run done before: its folder a.analyse/<slug>/hill_default
                res = reanalyse_hill("default", Path(a.analyse) / slug(name), extra=dict(var))
            else:
                res = validate_hill("default", Path(a.workdir) / slug(name), nprocs=a.np, extra=dict(var))
        except Exception as e:    # a run that stops is recorded, with the end of its message
            rows[name] = {"failed": str(e)[-300:], "options": var}
            print("%s: failed after %.0f s" % (name, time.time() - t0), flush=True)
        else:
            # each run's own summary and picture stay with the run (the scan file holds its row)
            write_json(res, Path(a.workdir) / slug(name) / "hill.json")
            plot_hill(res, Path(a.workdir) / slug(name) / "hill.png")
            rows[name] = brief(res)
            print("%s: %.0f s, station RMS mean %.3f U_b" % (name, res["wall_s"], res["station_rms_mean_over_Ub"]),
                  flush=True)
        path.write_text(json.dumps(rows, indent=1))
        (out / "scan.md").write_text(table(rows))
        plot(rows, out / "scan.png")
    convergence(rows, out / "convergence.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
