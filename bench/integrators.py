#!/usr/bin/env python3
"""The two integrators side by side on the validation cases at equal dr: each
case's quick size (python3 -m sph3d validate CASE --size quick) run with fix
sph3d/euler and with fix sph3d/verlet (-var integrator), one after the other on
the same host, and each case's figures of record against their targets: the
channel's L2 error and wall force (both viscous forms), the tank at rest's
sensors, the floating box's draft, the sloshing tank's forced response and free
period, the wave maker's wave height. (The dam break's pair is
bench/dambreak_scan.py --integrators; the hill's is not run here: hours.)

    .venv/bin/python bench/integrators.py [--only CASE ...] [--np 2] [--out docs/validation/integrators]

Writes OUT/quick.json (each case's two summaries; cases kept across
invocations, so one can be rerun alone) and OUT/quick.md (the table).
"""

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from sph3d.validate import CASES, write_json

ORDER = ("poiseuille", "tank", "floating", "sloshing", "wavemaker")
INTEGRATORS = ("euler", "verlet")


def pct(x):
    return "-" if x is None else "%+.1f %%" % (100 * x)


def figures(case, res):
    """(label, value) rows of a case's summary: the figures its page judges it by."""
    out = []
    if case == "poiseuille":
        for form, s in res["summary"].items():
            out.append(("%s L2 / u_max, H/dr = %d" % (form, res["resolutions"][-1]), "%.2f %%" % (100 * s["l2"][-1])))
            out.append(("%s wall force error" % form, pct(s["force_error"][-1])))
            out.append(("%s start-up L2 / u_max, largest of 0.1-2 t_v" % form, "%.2f %%" % (100 * max(s["transient_l2"]))))
    elif case == "tank":
        r = res["runs"]["default"]
        lo, hi = r["floor_rel_0.1s_means"]
        out.append(("floor sensor, 0.1-s means (of rho0 g d)", "%s .. %s" % (pct(lo), pct(hi))))
        out.append(("sensors' second-half means, largest", pct(max(r["sensors_rel_mean_second_half"], key=abs))))
    elif case == "floating":
        for name, r in res["runs"].items():
            if "draft_error_over_H" in r:
                out.append(("%s draft - Archimedes (of H)" % name, pct(r["draft_error_over_H"])))
            out.append(("%s fluid inside" % name, "%d" % r["fluid_inside_max"]))
    elif case == "sloshing":
        for name, r in res["runs"].items():
            out.append(("%s forced RMS / linear peak" % name, pct(r["rms_forced_over_peak"])))
            out.append(("%s free period / linear" % name, "%.3f" % r["free_period_over_linear"]))
    elif case == "wavemaker":
        for name, r in res["runs"].items():
            for g, v in r["gauges"].items():
                out.append(("%s H/S at x = %g m against Biesel" % (name, v["x_m"]), pct(v["error"])))
    return out


def run_time(res):
    if "wall_s" in res:
        return res["wall_s"]
    return sum(r.get("wall_s", 0.0) for r in res.get("runs", {}).values())


def table(rec):
    out = ["| case | figure (quick size) | fix sph3d/euler | fix sph3d/verlet |", "|---|---|---|---|"]
    for case in ORDER:
        if case not in rec:
            continue
        pair = rec[case]
        rows = {k: dict(figures(case, pair[k])) for k in INTEGRATORS if k in pair and "failed" not in pair[k]}
        ok = next(k for k in INTEGRATORS if k in rows) if rows else None
        for label, _ in (figures(case, pair[ok]) if ok else []):
            out.append("| %s | %s | %s | %s |" % (case, label, rows.get("euler", {}).get(label, "-"),
                                                  rows.get("verlet", {}).get(label, "-")))
        for k in INTEGRATORS:
            if "failed" in pair.get(k, {}):
                cells = ["-", "-"]
                # the error line to its particle's step and time (the JSON keeps all of it)
                msg = pair[k]["failed"].split(": x = ")[0].split("ERROR on proc ")[-1].split(": ", 1)[-1]
                cells[INTEGRATORS.index(k)] = "stopped: " + msg.replace("|", "/")
                out.append("| %s | the runs | %s | %s |" % (case, cells[0], cells[1]))
        out.append("| %s | run time (s, the runs one after the other) | %.0f | %.0f |"
                   % (case, run_time(pair["euler"]), run_time(pair.get("verlet", {}))))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=None, choices=ORDER)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation" / "integrators"))
    ap.add_argument("--work", default=str(ROOT / "out" / "integrators"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "quick.json"
    rec = json.loads(path.read_text()) if path.is_file() else {}
    for case in ORDER:
        if a.only and case not in a.only:
            continue
        pair = {}
        for integ in INTEGRATORS:
            print("integrators: %s with fix sph3d/%s" % (case, integ), file=sys.stderr, flush=True)
            t0 = time.time()
            try:
                res = CASES[case].run("quick", Path(a.work) / case / integ, a.np, extra={"integrator": integ})
            except RuntimeError as e:    # a run that stopped: its error line is the result
                err = [ln for ln in str(e).splitlines() if "ERROR" in ln]
                pair[integ] = {"failed": (err[0] if err else str(e).splitlines()[0])[:400],
                               "wall_s": time.time() - t0}
                continue
            pair[integ] = json.loads(json.dumps({k: v for k, v in res.items() if not k.startswith("_")},
                                                default=str))
        rec[case] = pair
        write_json(rec, path)
        (out / "quick.md").write_text(table(rec))
    print(table(rec))


if __name__ == "__main__":
    main()
