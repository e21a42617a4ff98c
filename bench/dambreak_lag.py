#!/usr/bin/env python3
"""Where does the return wave's lag come from? The MARIN dam break run several
times with round-off-sized differences only (the run-to-run spread), then with
each candidate cause changed alone (the numerical sound speed, h/dr, the
integrator, inviscid, free-slip walls, the boundary densities extrapolated from
the fluid's pressure instead of Eq. 13, a gate lifted at 1.5 or 3 m/s), each
against the spread. Every run
records the fluid's energy budget (kinetic + potential + elastic every 0.01 s,
in.dambreak's OUT.energy, copied beside the result).

    .venv/bin/python bench/dambreak_lag.py [--dr 0.04] [--only NAME ...] [--out docs/validation/dambreak_lag]
    .venv/bin/python bench/dambreak_lag.py --reanalyse [--dr 0.04] [--only NAME ...]   (the figures
        again from the runs' folders under --work, each run's time kept)

Writes OUT/lag_<dr>.json (every run's figures and summary; rows kept across
invocations, so a run can be added later), OUT/lag_<dr>.md (the table: the
spread, then each candidate's shift of the mean lag against it),
OUT/energy_<dr>_<run>.dat and OUT/lag_<dr>.png (the lags and the energy removed).
"""

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

sys.path.insert(0, str(HERE))    # its sibling dambreak_scan, also when sph3d.report loads this file as a module
from dambreak_scan import figures  # noqa: E402
from sph3d import plots  # noqa: E402
from sph3d.cases.dambreak import reanalyse_dambreak, validate_dambreak  # noqa: E402
from sph3d.validate import write_json  # noqa: E402

# name: (the deck's -var options, ranks); every other option at the deck's defaults
SPREAD = {
    "default": ({}, 2),
    "default, 1 rank": ({}, 1),
    "jitter 1e-9 m, seed 1": ({"jitter": 1e-9, "jseed": 1}, 2),
    "jitter 1e-9 m, seed 2": ({"jitter": 1e-9, "jseed": 2}, 2),
}
CANDIDATES = {
    "c0 15": ({"c0f": 15.0}, 2),
    "c0 20": ({"c0f": 20.0}, 2),
    "c0 30": ({"c0f": 30.0}, 2),
    "nu 0": ({"nu": 0.0}, 2),
    # the peer's dissipation (bench dambreak: sph/taitwater returns early): no density diffusion; its alpha
    "ddiff 0": ({"ddiff": 0.0}, 2),
    "avisc 0.1": ({"avisc": 0.1}, 2),
    "verlet": ({"integrator": "verlet"}, 2),
    "h 1.5 dr": ({"hdr": 1.5}, 2),
    "h 2 dr": ({"hdr": 2.0}, 2),
    "wall slip": ({"wall": "slip"}, 2),
    "wallrho extrapolate": ({"wallrho": "extrapolate"}, 2),    # the boundary pressure from the fluid's, not Eq. 13
    # the gate lifted by fix move (a fixed step under 0.4 h/c0 that pdt is a whole number of)
    "gate 1.5 m/s": ({"gatev": 1.5}, 2),
    "gate 3 m/s": ({"gatev": 3.0}, 2),
}
LAGS = ("H2 lag", "H4 lag")


def slug_of(name):
    return name.replace(" ", "_").replace(",", "").replace(".", "p").replace("/", "")


def run_figures(res):
    f = figures(res)
    f["removed 6 s"] = res["energy"]["removed_fraction"].get("6.0")
    return f


def spread(rows):
    """Mean, smallest and largest of each lag and RMS over the spread's runs that finished."""
    done = [rows[n]["figures"] for n in SPREAD if n in rows and "figures" in rows[n]]
    out = {"runs": len(done)}
    for key in LAGS + ("H2 rms 2.5-6", "H4 rms 2.5-6", "H2 rms 0-2.5", "H4 rms 0-2.5"):
        vals = [f[key] for f in done]
        if vals:
            out[key] = {"mean": sum(vals) / len(vals), "min": min(vals), "max": max(vals)}
    return out


def table(rows, dr):
    sp = spread(rows)
    cols = ["H2 lag", "H4 lag", "H2 rms 0-2.5", "H2 rms 2.5-6", "H4 rms 0-2.5", "H4 rms 2.5-6",
            "P1 5ms peak error", "P1 impulse error", "removed 6 s", "steps"]
    out = ["| run (dr = %g m) | ranks | %s | H2 / H4 lag shift against the spread |" % (dr, " | ".join(cols)),
           "|---" * (len(cols) + 3) + "|"]
    for name, r in rows.items():
        if "failed" in r:
            out.append("| %s | %d | failed: %s |" % (name, r["ranks"], r["failed"]) + " |" * len(cols))
            continue
        f = r["figures"]
        cells = []
        for c in cols:
            v = f.get(c)
            if v is None:
                cells.append("-")
            elif c.startswith("P1") or c == "removed 6 s":
                cells.append("%+.0f %%" % (100 * v) if c.startswith("P1") else "%.0f %%" % (100 * v))
            elif c == "steps":
                cells.append("{:,}".format(v))
            else:
                cells.append("%+.3f" % v if "lag" in c else "%.3f" % v)
        shift = "(spread)" if name in SPREAD else " / ".join(
            "%+.3f%s" % (f[k] - sp[k]["mean"], "" if sp[k]["min"] <= f[k] <= sp[k]["max"] else " *")
            for k in LAGS if k in sp)
        out.append("| %s | %d | %s | %s |" % (name, r["ranks"], " | ".join(cells), shift))
    lines = ["spread over %d runs: " % sp["runs"] + ", ".join(
        "%s %+.3f [%+.3f, %+.3f]" % (k, sp[k]["mean"], sp[k]["min"], sp[k]["max"]) for k in LAGS if k in sp)]
    return "\n".join(out) + "\n\n" + lines[0] + (" s; * : outside the spread's range. The runs' cost is their step "
                                                   "count (their run times, in the JSON, were taken with other work on "
                                                   "the cores)\n")


IMPACT = ("P1 5ms peak error", "P1 5ms peak time error", "P1 impulse error", "P1 mean 1-2.5 error")


def impact_table(lag_rows, scan_rows, dr):
    """The impact on P1 against each candidate: the lag study's runs (the spread, then the sound speed,
    h/dr, the integrator, the gate, ...), then the 4-cm scan's dissipation rows (artificial viscosity alpha,
    the density diffusion's form and delta; run before the impulse was recorded, so without it)."""
    out = ["| source | run (dr = %g m) | P1 5-ms peak error | P1 peak time error | P1 impulse 0.38-0.5 s error "
           "| P1 mean 1-2.5 s error |" % dr, "|---|---|---|---|---|---|"]
    for src, rows in (("lag", lag_rows), ("scan", scan_rows)):
        for name, r in rows.items():
            if src == "scan" and name == "default":
                continue    # the lag study's default is the same run's impact
            f = r.get("figures", {})
            if not all(f.get(k) is not None for k in ("P1 5ms peak error", "P1 5ms peak time error")):
                out.append("| %s | %s | %s | | | |" % (src, name, "failed" if "failed" in r else "-"))
                continue
            cells = ["%+.0f %%" % (100 * f["P1 5ms peak error"]), "%+.3f s" % f["P1 5ms peak time error"],
                     "-" if f.get("P1 impulse error") is None else "%+.0f %%" % (100 * f["P1 impulse error"]),
                     "%+.0f %%" % (100 * f["P1 mean 1-2.5 error"])]
            out.append("| %s | %s | %s |" % (src, name, " | ".join(cells)))
    return "\n".join(out) + "\n"


def plot(rows, out, tag, dr):
    """OUT/lag_<tag>.png: each run's H2 and H4 lag against the spread's range, and the share of the
    releasable energy removed over time (from the energy files beside it)."""
    plt = plots.pyplot()
    import numpy as np
    fig, ax = plt.subplots(1, 2, figsize=(13, 5))
    sp = spread(rows)
    done = [(n, r) for n, r in rows.items() if "figures" in r]
    for k, key in enumerate(LAGS):
        y = np.arange(len(done))
        ax[0].barh(y + 0.2 * (2 * k - 1), [r["figures"][key] for _, r in done], height=0.38, label=key)
        if key in sp:
            ax[0].axvspan(sp[key]["min"], sp[key]["max"], color="C%d" % k, alpha=0.15)
    ax[0].set_yticks(np.arange(len(done)))
    ax[0].set_yticklabels([n for n, _ in done], fontsize=8)
    ax[0].set_xlabel("lag of the return wave (s; bands: the spread's range)")
    ax[0].legend(fontsize=8)
    for n, r in done:
        e = out / ("energy_%s_%s.dat" % (tag, slug_of(n)))
        if not e.exists():
            continue
        a = np.loadtxt(e, comments="#")
        en = a[:, 1] + a[:, 2] + a[:, 3]
        avail = r["summary"]["energy"]["available_J"]
        ax[1].plot(a[:, 0], (en[0] - en) / avail, lw=1, label=n)
    ax[1].set_xlabel("t (s)")
    ax[1].set_ylabel("energy removed / energy the collapse can release")
    ax[1].legend(fontsize=7)
    fig.suptitle("MARIN dam break, dr = %g m: the lag's candidates (bench/dambreak_lag.py)" % dr, fontsize=10)
    plots.save(fig, out / ("lag_%s.png" % tag), dpi=90)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dr", type=float, default=0.04)
    ap.add_argument("--only", nargs="*", default=None)
    ap.add_argument("--out", default=str(ROOT / "docs" / "validation" / "dambreak_lag"))
    ap.add_argument("--work", default=str(ROOT / "out" / "dambreak_lag"))
    ap.add_argument("--reanalyse", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    tag = ("%g" % a.dr).replace(".", "p")
    jpath = out / ("lag_%s.json" % tag)
    rows = json.loads(jpath.read_text()) if jpath.exists() else {}
    if a.reanalyse:
        for name, row in rows.items():
            if "figures" in row and (not a.only or name in a.only):
                res = reanalyse_dambreak("default", Path(a.work) / tag / slug_of(name), row["figures"]["wall_s"],
                                         extra=row["options"])
                res.pop("_series", None)
                row["figures"], row["summary"] = run_figures(res), res
        write_json(rows, jpath)
        (out / ("lag_%s.md" % tag)).write_text(table(rows, a.dr))
        plot(rows, out, tag, a.dr)
        return
    for name, (opts, ranks) in {**SPREAD, **CANDIDATES}.items():
        if (a.only and name not in a.only) or (not a.only and name in rows):
            continue
        slug = slug_of(name)
        extra = dict(opts, dr=a.dr, snapshots="no")
        t0 = time.time()
        try:
            res = validate_dambreak("default", Path(a.work) / tag / slug, nprocs=ranks, extra=extra)
            res.pop("_series", None)
            rows[name] = {"options": extra, "ranks": ranks, "figures": run_figures(res), "summary": res}
            shutil.copyfile(res["files"]["energy"], out / ("energy_%s_%s.dat" % (tag, slug)))
        except RuntimeError as e:
            err = [l for l in str(e).splitlines() if "ERROR" in l] or str(e).splitlines()[-1:]
            rows[name] = {"options": extra, "ranks": ranks, "failed": err[0].strip()[:200], "wall_s": time.time() - t0}
        print(name, json.dumps(rows[name].get("figures", rows[name].get("failed"))), flush=True)
        write_json(rows, jpath)
        (out / ("lag_%s.md" % tag)).write_text(table(rows, a.dr))
    (out / ("lag_%s.md" % tag)).write_text(table(rows, a.dr))
    plot(rows, out, tag, a.dr)


if __name__ == "__main__":
    main()
