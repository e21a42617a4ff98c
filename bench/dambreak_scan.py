#!/usr/bin/env python3
"""Why is the return wave late? The MARIN dam break run with each stabilisation
and wall option in turn (issue: artificial viscosity alpha in {0, 0.01, 0.02,
0.05}; density diffusion delta in {0, 0.05, 0.1, 0.2} in the Molteni and the
hydrostatic Fourtakas forms; free-slip walls), each with its errors against
MARIN (H2, H4, P1) and its run time.

    .venv/bin/python bench/dambreak_scan.py [--dr 0.04] [--np 2] [--only NAME ...]
        [--out docs/validation/dambreak_scan]
    .venv/bin/python bench/dambreak_scan.py --convergence 0.08 0.06 0.0275 ...
        (the default options at each dr: OUT/convergence.json, rows added to what is there)
    .venv/bin/python bench/dambreak_scan.py --integrators 0.04 0.0275 [--which euler verlet]
        (the default options with fix sph3d/euler and with fix sph3d/verlet at each dr, one after
        the other on the same host: OUT/integrators.json, rows added to what is there)

Writes OUT/scan_<dr>.json (every run's validate summary without its series),
OUT/scan_<dr>.md (the table) and OUT/scan_<dr>.png (error against run time).
A run that stops (e.g. particles lost through a wall) is recorded as failed
with the end of its log.
"""

import argparse
import json
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from sph3d import plots
from sph3d.cases.dambreak import validate_dambreak
from sph3d.validate import write_json

# name: the deck's -var options (every other option at the deck's default:
# ddiff 0.1 fourtakas, avisc 0, noslip)
OPTIONS = {
    "default": {},
    "avisc 0.01": {"avisc": 0.01},
    "avisc 0.02": {"avisc": 0.02},
    "avisc 0.05": {"avisc": 0.05},
    "ddiff 0": {"ddiff": 0.0},
    "avisc 0.02, ddiff 0": {"avisc": 0.02, "ddiff": 0.0},
    "fourtakas 0.05": {"ddiff": 0.05},
    "fourtakas 0.2": {"ddiff": 0.2},
    "molteni 0.05": {"ddiff": 0.05, "dform": "molteni"},
    "molteni 0.1": {"ddiff": 0.1, "dform": "molteni"},
    "molteni 0.2": {"ddiff": 0.2, "dform": "molteni"},
    "wall slip": {"wall": "slip"},
}


def figures(res):
    g = lambda d, k: None if d is None else d.get(k)  # noqa: E731
    return {"H2 rms 0-2.5": res["H2"]["rms_0_2.5"], "H2 rms 2.5-6": res["H2"]["rms_2.5_6"],
            "H2 lag": res["H2"]["lag_2.5_6"], "H2 arrival error": res["H2"]["arrival_error"],
            "H4 rms 0-2.5": res["H4"]["rms_0_2.5"], "H4 rms 2.5-6": res["H4"]["rms_2.5_6"],
            "H4 lag": res["H4"]["lag_2.5_6"],
            "P1 5ms peak error": res["P1"].get("peak_5ms_error"),
            "P1 5ms peak time error": res["P1"].get("peak_5ms_time_error"),
            "P1 mean 1-2.5 error": res["P1"].get("mean_1_2.5_error"),
            "P1 impulse error": res["P1"].get("impulse_0.38_0.5_error"),
            "lost": res["checks"]["fluid_count_max"] - res["checks"]["fluid_count_min"],
            "behind walls": res["checks"]["inside_walls_max"],
            "hanging": max([h["count"] for h in res["checks"]["hanging_on_walls"]] or [0]),
            "wall_s": res["wall_s"], "steps": res["steps"], "particles": res["particles"],
            "date": g(res.get("machine"), "date")}


def table(rows, dr):
    cols = ["H2 rms 0-2.5", "H2 rms 2.5-6", "H2 lag", "H2 arrival error", "H4 rms 0-2.5", "H4 rms 2.5-6", "H4 lag",
            "P1 5ms peak error", "P1 5ms peak time error", "P1 mean 1-2.5 error", "hanging", "behind walls", "wall_s"]
    out = ["| options (dr = %g m) | %s |" % (dr, " | ".join(cols)), "|---" * (len(cols) + 1) + "|"]
    for name, r in rows.items():
        if "failed" in r:
            out.append("| %s | failed: %s |" % (name, r["failed"]) + " |" * (len(cols) - 1))
            continue
        f = r["figures"]
        cells = []
        for c in cols:
            v = f[c]
            if v is None:
                cells.append("-")
            elif "error" in c and "P1" in c and "time" not in c:
                cells.append("%+.0f %%" % (100 * v))
            elif c in ("hanging", "behind walls"):
                cells.append("%d" % v)
            elif c == "wall_s":
                cells.append("%.0f" % v)
            else:
                cells.append("%+.3f" % v if ("lag" in c or "error" in c) else "%.3f" % v)
        out.append("| %s | %s |" % (name, " | ".join(cells)))
    return "\n".join(out) + "\n"


def plot(rows, path, dr):
    plt = plots.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    for name, r in rows.items():
        if "failed" in r:
            continue
        f = r["figures"]
        for a, key in ((ax[0], "H2"), (ax[1], "H4")):
            e = (f[key + " rms 2.5-6"] ** 2 + f[key + " rms 0-2.5"] ** 2) ** 0.5 / 2 ** 0.5
            a.plot(f["wall_s"], e, "o")
            a.annotate("%s (lag %+.2f s)" % (name, f[key + " lag"]), (f["wall_s"], e), fontsize=7)
    for a, key in ((ax[0], "H2"), (ax[1], "H4")):
        a.set_xlabel("run time (s), 6 s physical, 12,000 steps each (see the table: the 2026-12-15 scan shared "
                     "the cores with other jobs)", fontsize=7)
        a.set_ylabel("%s RMS error over 0-6 s (m)" % key)
        a.set_title("%s, dr = %g m" % (key, dr), fontsize=9)
    plots.save(fig, path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dr", type=float, default=0.04)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation" / "dambreak_scan"))
    ap.add_argument("--work", default=str(ROOT / "out" / "dambreak_scan"))
    ap.add_argument("--convergence", nargs="*", type=float, default=None)
    ap.add_argument("--integrators", nargs="*", type=float, default=None)
    ap.add_argument("--which", nargs="*", default=["euler", "verlet"], choices=["euler", "verlet"])
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.integrators:
        ipath = out / "integrators.json"
        rows = json.loads(ipath.read_text()) if ipath.exists() else {}
        for dr in a.integrators:
            for integ in a.which:
                extra = {"dr": dr, "snapshots": "no", "integrator": integ}
                t0 = time.time()
                try:
                    res = validate_dambreak("default", Path(a.work) / ("integ_%g_%s" % (dr, integ)), nprocs=a.np,
                                            extra=extra)
                    res.pop("_series", None)
                    row = {"options": extra, "figures": figures(res), "summary": res}
                except RuntimeError as e:
                    err = [l for l in str(e).splitlines() if "ERROR" in l] or str(e).splitlines()[-1:]
                    row = {"options": extra, "failed": err[0].strip()[:200], "wall_s": time.time() - t0}
                rows.setdefault("%g" % dr, {})[integ] = row
                print(dr, integ, json.dumps(row.get("figures", row.get("failed"))), flush=True)
                write_json(rows, ipath)
        return
    if a.convergence:
        cpath = out / "convergence.json"
        conv = json.loads(cpath.read_text()) if cpath.exists() else {}
        for dr in a.convergence:
            res = validate_dambreak("default", Path(a.work) / ("conv_%g" % dr), nprocs=a.np,
                                    extra={"dr": dr, "snapshots": "no"})
            res.pop("_series", None)
            conv["%g" % dr] = {"figures": figures(res), "summary": res}
            print(dr, json.dumps(conv["%g" % dr]["figures"]), flush=True)
            write_json(conv, cpath)
        return
    tag = ("%g" % a.dr).replace(".", "p")
    jpath = out / ("scan_%s.json" % tag)
    rows = json.loads(jpath.read_text()) if jpath.exists() else {}
    for name, opts in OPTIONS.items():
        if a.only and name not in a.only:
            continue
        extra = dict(opts, dr=a.dr, snapshots="no")
        t0 = time.time()
        try:
            res = validate_dambreak("default", Path(a.work) / tag / name.replace(" ", "_").replace(",", ""),
                                    nprocs=a.np, extra=extra)
            res.pop("_series", None)
            rows[name] = {"options": extra, "figures": figures(res), "summary": res}
        except RuntimeError as e:
            err = [l for l in str(e).splitlines() if "ERROR" in l] or str(e).splitlines()[-1:]
            rows[name] = {"options": extra, "failed": err[0].strip()[:200], "wall_s": time.time() - t0}
        print(name, json.dumps(rows[name].get("figures", rows[name].get("failed"))), flush=True)
        write_json(rows, jpath)
    (out / ("scan_%s.md" % tag)).write_text(table(rows, a.dr))
    plot(rows, out / ("scan_%s.png" % tag), a.dr)


if __name__ == "__main__":
    main()
