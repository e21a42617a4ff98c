#!/usr/bin/env python3
"""SPH3D stability map (make stress): runs one knob at a time away from the
defaults, over five cases, and records for each cell whether it finished, when
it failed and how, the largest |rho/rho0 - 1| of the fluid, fluid particles
behind a wall, the largest speed against c0 and the kinetic energy.

    .venv/bin/python bench/stability.py [--set full|quick] [--np 2] [--out docs/stability]

Cases (bench/in.stability unless said): the tank at rest (20 s), the column
collapse (1 s), a hard impact (a 0.1 m block onto the floor at 5 m/s, 0.05 s),
the MARIN dam break at 4 cm (6 s, examples/dambreak) and the coarse channel at
Re = 200 (H/dr = 12, examples/poiseuille). Knobs: the CFL and force
coefficients of Eq. (10), c0/U_max, h/dr, an initial random jitter of the
fluid, the stabilisation (none, artificial viscosity, the two density
diffusions). Cells run side by side, one rank each. Writes map.json, map.png.
"""

import argparse
import concurrent.futures as cf
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from sph3d import lammps_log, plots, provenance
from sph3d.cases import dambreak, poiseuille
from sph3d.run import EXAMPLES, run_deck

DECK = HERE / "in.stability"
DEFAULTS = {"cfl": 0.4, "fcoef": 0.25, "c0fac": 10, "hfac": 1.2, "jitter": 0.0, "stab": "fourtakas",
            "integrator": "euler"}
SWEEPS = {"cfl": [0.2, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0], "fcoef": [0.5], "c0fac": [5, 20], "hfac": [1.0, 1.5, 2.0],
          "jitter": [0.05, 0.1, 0.2], "stab": ["none", "avisc", "molteni"]}
# what each case runs: its resolution and end time, and the knobs it sweeps
SETS = {
    "full": {
        "rest": {"dr": 0.025, "tend": 20.0, "knobs": ["cfl", "c0fac", "jitter", "stab"]},
        "collapse": {"dr": 0.01, "tend": 1.0, "knobs": list(SWEEPS)},
        "impact": {"dr": 0.01, "tend": 0.05, "knobs": list(SWEEPS)},
        "dambreak": {"dr": 0.04, "tend": 6.0, "knobs": ["cfl"], "values": {"cfl": [0.8, 1.0, 1.5]}},
        # (the CFL range is 0.2-1.0; 1.5-3 find where the scheme stops being stable)
        "channel": {"N": 12, "knobs": ["cfl", "hfac"], "values": {"cfl": [0.8, 1.0, 1.5, 2.0], "hfac": [1.5]}},
    },
    # the test suite's subset (tests/test_stability.py): seconds, not minutes
    "quick": {
        "rest": {"dr": 0.05, "tend": 1.0, "knobs": ["cfl"], "values": {"cfl": [1.0]}},
        "impact": {"dr": 0.025, "tend": 0.05, "knobs": ["cfl"], "values": {"cfl": [1.0]}},
    },
}


def acoustic_cfl_limit(hfac, nk=25):
    """The CFL coefficient C = dt c0/h above which the linearised scheme at rest
    on a simple cubic lattice is unstable: Eqs. (7)-(8) about rho0 give, for a
    density wave exp(i k.r), omega(k) = c0 |g(k)|, g(k) = sum_b V_b sin(k.r_b)
    grad w(r_b), and the symplectic Euler of fix sph3d/euler is stable while
    omega dt < 2: C_max = 2 / (h max_k |g(k)|) over the Brillouin zone."""
    n = int(math.ceil(2.5 * hfac))
    g = np.arange(-n, n + 1, dtype=float)
    R = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)    # dr = 1
    r = np.linalg.norm(R, axis=1)
    keep = (r > 0) & (r < 2.5 * hfac)
    R, r = R[keep], r[keep]
    q = r / hfac
    dw = (-4 * np.maximum(2.5 - q, 0) ** 3 + 20 * np.maximum(1.5 - q, 0) ** 3 - 40 * np.maximum(0.5 - q, 0) ** 3)
    gw = (dw / (20 * math.pi * hfac ** 4) / r)[:, None] * R
    ks = np.linspace(0.0, math.pi, nk)
    K = np.stack(np.meshgrid(ks, ks, ks, indexing="ij"), -1).reshape(-1, 3)
    best = max(float(np.linalg.norm(np.sin(K[i:i + 500] @ R.T) @ gw, axis=1).max()) for i in range(0, len(K), 500))
    return 2.0 / (hfac * best)


def cells(setname):
    out = []
    for case, c in SETS[setname].items():
        out.append((case, "default", {}))
        for k in c["knobs"]:
            for v in c.get("values", {}).get(k, SWEEPS[k]):
                out.append((case, "%s=%s" % (k, v), {k: v}))
    return out


def run_box_case(case, cfg, knobs, wd):
    v = dict(DEFAULTS, **knobs)
    v.update({"case": case, "dr": cfg["dr"], "tend": cfg["tend"], "thermodt": cfg["tend"] / 200})
    scene = {"vimp": 5.0, "zfall": 0.05}    # bench/in.stability's defaults (the impact's speed and fall)
    stamp = wd / "stamp.json"
    if stamp.is_file() and json.loads(stamp.read_text()) == v and (wd / "log.lammps").is_file():
        # this cell ran before with the same knobs: read its log again (make stress resumes so)
        text = (wd / "log.lammps").read_text()
        ok = "Total wall time" in text and "ERROR" not in text
        rec = {"returncode": 0 if ok else 1, "wall_s": json.loads((wd / "wall.json").read_text())}
    else:
        r = run_deck(DECK, wd, v, progress=False, check=False)
        text = r.output
        rec = {"returncode": r.returncode, "wall_s": r.wall_s}
        (wd / "wall.json").write_text(json.dumps(r.wall_s))
        stamp.write_text(json.dumps(v))
    try:
        cols, rows = lammps_log.thermo(text)
    except ValueError:
        cols, rows = None, np.zeros((0, 8))
    if len(rows):
        col = lambda n: rows[:, cols.index(n)]  # noqa: E731
        t, ke = col("Time"), col("v_ke")
        rec.update({"t_end": float(t[-1]), "max_drho": float(np.nanmax(col("c_drmax"))),
                    "max_v_over_c0": float(np.nanmax(col("c_vmax"))), "behind_max": int(np.nanmax(col("v_behind"))),
                    "fluid_lost": int(col("v_nfluid")[0] - col("v_nfluid")[-1]),
                    "ke_max": float(np.nanmax(ke)), "ke_end": float(ke[-1]), "steps": int(rows[-1, 0])})
        # the step taken against the CFL bound h/c0 (fix sph3d/dt: the force criterion may take over)
        umax = (math.sqrt(scene["vimp"] ** 2 + 2 * 9.81 * scene["zfall"]) if case == "impact"
                else math.sqrt(2 * 9.81 * 0.2))    # the water's depth (rest) or column height (collapse), 0.2 m
        h_over_c0 = v["hfac"] * cfg["dr"] / (v["c0fac"] * umax)
        dts = col("Dt")[1:] if len(rows) > 1 else col("Dt")
        rec.update({"dt_min": float(dts.min()), "dt_max": float(dts.max()),
                    "cfl_effective_min": float(dts.min() / h_over_c0),
                    "cfl_effective_max": float(dts.max() / h_over_c0)})
        q = max(1, len(rows) // 4)    # first and last quarters of the samples
        rec["drho_first_quarter"] = float(np.max(col("c_drmax")[:q]))
        rec["drho_last_quarter"] = float(np.max(col("c_drmax")[-q:]))
        rec["ke_first_quarter"] = float(np.max(ke[1:q + 1])) if len(ke) > 1 else float(ke[0])
        rec["ke_last_quarter"] = float(np.max(ke[-q:]))
    rec["finished"] = bool(rec["returncode"] == 0 and rec.get("t_end", 0) >= 0.999 * cfg["tend"]
                           and all(math.isfinite(rec.get(k, 0.0)) for k in ("max_drho", "ke_end")))
    err = [l for l in text.splitlines() if l.startswith("ERROR")]
    rec["error"] = err[0][:300] if err else None
    return rec


def run_dambreak(cfg, knobs, wd):
    v = {"cfl": DEFAULTS["cfl"], "fcoef": DEFAULTS["fcoef"], "integrator": DEFAULTS["integrator"]}
    v.update(knobs)
    try:
        res = dambreak.validate_dambreak("default", wd, nprocs=1, extra=dict(v, dr=cfg["dr"], tend=cfg["tend"]))
    except RuntimeError as e:
        msg = [l for l in str(e).splitlines() if l.startswith("ERROR")]
        return {"finished": False, "error": (msg[0] if msg else str(e)[-300:])[:300]}
    c = res["checks"]
    return {"finished": not c["nan"] and c["fluid_count_min"] == c["fluid_count_max"], "wall_s": res["wall_s"],
            "t_end": res["tend"], "steps": res["steps"], "behind_max": c["inside_walls_max"],
            "fluid_lost": c["fluid_count_max"] - c["fluid_count_min"],
            "rms_H2_0_2.5": res["H2"]["rms_0_2.5"], "rms_H4_0_2.5": res["H4"]["rms_0_2.5"], "error": None}


def run_channel(cfg, knobs, wd):
    v = {"cfl": DEFAULTS["cfl"], "hfac": DEFAULTS["hfac"], "integrator": DEFAULTS["integrator"]}
    v.update(knobs)
    try:
        r = poiseuille.poiseuille_steady(wd, cfg["N"], "monaghan", 0.01, variables=v)
    except RuntimeError as e:
        msg = [l for l in str(e).splitlines() if l.startswith("ERROR")]
        return {"finished": False, "error": (msg[0] if msg else str(e)[-300:])[:300]}
    return {"finished": bool(np.isfinite(r["l2"])), "wall_s": r["wall_s"], "steps": r["steps"], "l2": r["l2"],
            "force_error": r["force_error"], "steady_change": r["steady_change"], "error": None}


def run_cell(setname, case, label, knobs, work):
    cfg = SETS[setname][case]
    wd = work / case / label.replace("=", "_")
    cached = wd / "cell.json"
    key = {"case": case, "cfg": {k: v for k, v in cfg.items() if k not in ("knobs", "values")}, "knobs": knobs,
           "defaults": DEFAULTS}
    if cached.is_file():    # this cell ran before with the same settings (make stress resumes so)
        old = json.loads(cached.read_text())
        if old.get("key") == json.loads(json.dumps(key)):
            return old["record"]
    t0 = time.time()
    if case == "dambreak":
        rec = run_dambreak(cfg, knobs, wd)
    elif case == "channel":
        rec = run_channel(cfg, knobs, wd)
    else:
        rec = run_box_case(case, cfg, knobs, wd)
    rec.update({"case": case, "label": label, "knobs": knobs, "seconds": time.time() - t0})
    print("stability: %-9s %-14s %s %s" % (case, label, "finished" if rec["finished"] else "FAILED",
                                           rec.get("error") or ""), file=sys.stderr, flush=True)
    wd.mkdir(parents=True, exist_ok=True)
    cached.write_text(json.dumps({"key": key, "record": rec}, default=str))
    return rec


def table(res, path):
    """map.md: a row per cell, as measured."""
    rows = ["| case | cell | finished | t reached (s) | max abs(rho/rho0-1) | behind a wall | lost | max u/c0 | "
            "KE first/last quarter | dt/(h/c0) min-max | other | error |", "|" + "---|" * 12]
    for c in res["cells"]:
        f = lambda k, fmt="%.3g": (fmt % c[k]) if c.get(k) is not None else "-"  # noqa: E731
        ke = ("%.3g / %.3g" % (c["ke_first_quarter"], c["ke_last_quarter"])) if "ke_first_quarter" in c else "-"
        other = ", ".join("%s %.3g" % (k, c[k]) for k in ("l2", "force_error", "rms_H2_0_2.5", "rms_H4_0_2.5")
                          if c.get(k) is not None)
        err = (c.get("error") or "").replace("|", "/")
        err = err[err.find("sph3d"):][:110] if "sph3d" in err else err[:110]
        cfl = ("%.2f-%.2f" % (c["cfl_effective_min"], c["cfl_effective_max"])) if "cfl_effective_min" in c else "-"
        rows.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            c["case"], c["label"], "yes" if c["finished"] else "**no**", f("t_end"), f("max_drho"),
            f("behind_max", "%d"), f("fluid_lost", "%d"), f("max_v_over_c0"), ke, cfl, other or "-", err or "-"))
    Path(path).write_text("\n".join(rows) + "\n")


def plot(res, path):
    plt = plots.pyplot()
    cases = list(dict.fromkeys(c["case"] for c in res["cells"]))
    labels = list(dict.fromkeys(c["label"] for c in res["cells"]))
    fig, ax = plt.subplots(figsize=(1.2 + 0.55 * len(labels), 1.4 + 0.55 * len(cases)))
    grid = np.full((len(cases), len(labels)), np.nan)
    for c in res["cells"]:
        i, j = cases.index(c["case"]), labels.index(c["label"])
        grid[i, j] = c.get("max_drho", np.nan) if c["finished"] else -1
        if c["finished"]:
            txt = "%.3f" % c["max_drho"] if "max_drho" in c else "ok"
        else:
            txt = "fail\n%.3g s" % c["t_end"] if "t_end" in c else "fail"
        dark = c["finished"] and c.get("max_drho", 0.0) > 0.06
        ax.text(j, i, txt, ha="center", va="center", fontsize=6, color="white" if dark else "black")
    show = np.where(grid < 0, np.nan, grid)
    ax.imshow(np.ma.masked_invalid(show), cmap="viridis_r", vmin=0, vmax=0.1, aspect="auto")
    for c in res["cells"]:
        if not c["finished"]:
            i, j = cases.index(c["case"]), labels.index(c["label"])
            ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, color="tomato"))
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=7)
    ax.set_yticks(range(len(cases)))
    ax.set_yticklabels(cases, fontsize=8)
    ax.set_title("SPH3D stability map: max |rho/rho0 - 1| of the fluid (red: failed), one knob away from "
                 "the defaults, %s" % res["machine"]["date"], fontsize=8)
    plots.save(fig, path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", default="full", choices=list(SETS))
    ap.add_argument("--np", type=int, default=2, help="cells run side by side")
    ap.add_argument("--out", default=str(ROOT / "docs" / "stability"))
    ap.add_argument("--work", default=str(ROOT / "out" / "stability"))
    ap.add_argument("--integrator", default="euler", choices=["euler", "verlet"],
                    help="the time step of every cell (verlet: the map's files are map_verlet.*)")
    a = ap.parse_args()
    DEFAULTS["integrator"] = a.integrator
    stem = "map" if a.integrator == "euler" else "map_" + a.integrator
    out, work = Path(a.out), Path(a.work) / a.set / a.integrator
    out.mkdir(parents=True, exist_ok=True)
    todo = cells(a.set)
    t0 = time.time()
    with cf.ThreadPoolExecutor(max_workers=a.np) as ex:
        futs = [ex.submit(run_cell, a.set, case, label, knobs, work) for case, label, knobs in todo]
        recs = [f.result() for f in futs]
    theory = {"acoustic_cfl_limit": {str(hf): acoustic_cfl_limit(hf) for hf in [1.0, 1.2, 1.5, 2.0]},
              "what": "C_max = 2/(h max_k |g(k)|): the linearised scheme at rest on a cubic lattice, "
                      "symplectic Euler (bench/stability.py acoustic_cfl_limit)"}
    res = dict(provenance.header(), set=a.set, defaults=DEFAULTS, cases=SETS[a.set], cells=recs,
               wall_s=time.time() - t0, examples=str(EXAMPLES), theory=theory)
    (out / (stem + ".json")).write_text(json.dumps(res, indent=1, default=str) + "\n")
    plot(res, out / (stem + ".png"))
    table(res, out / (stem + ".md"))
    print("stability: %d cells, %d failed, %.0f s; wrote %s" % (
        len(recs), sum(not r["finished"] for r in recs), res["wall_s"], out / (stem + ".json")), file=sys.stderr)


if __name__ == "__main__":
    main()
