"""The tables of the docs, one renderer per table: each takes the records
(sph3d.report.Records: the runs of record named in docs/results.json) and
returns Markdown. sph3d.report puts them between the markers of the pages."""

import math

from .report_bench import (bench_script, t_bench_error, t_bench_history, t_bench_memory, t_bench_papercase,
                           t_bench_peer, t_bench_scaling, t_bench_throughput, t_dambreak_integrators,
                           t_dambreak_peer_lag)
from .report_format import f, pct, source, table, where


# ---------------------------------------------------------------- validation

def steady_orders(steady, limit=1e-3):
    """Convergence orders of L2 between consecutive resolutions that are both steady."""
    out = []
    for a, b in zip(steady, steady[1:]):
        if a["steady_change"] < limit and b["steady_change"] < limit:
            out.append((a["N"], b["N"], math.log(a["l2"] / b["l2"]) / math.log(b["N"] / a["N"])))
    return out


def t_poiseuille_default(rec):
    m, g, lat = (rec[k]["steady"][n][0:] for k, n in (("poiseuille_monaghan", "monaghan"),
                                                       ("poiseuille_morris", "morris"),
                                                       ("poiseuille_lattice", "lattice")))
    rows = []
    for a, b, c in zip(m, g, lat):
        rows.append(["%d" % a["N"], "{:,}".format(a["particles"]), "{:,}".format(a["steps"]),
                     "%.0f / %.0f / %.0f" % (a["wall_s"], b["wall_s"], c["wall_s"]),
                     "%s / %s / %s" % (pct(a["l2"], "%.2f"), pct(b["l2"], "%.2f"), pct(c["l2"], "%.2f")),
                     "%s / %s / %s" % (pct(a["force_error"]), pct(b["force_error"]), pct(c["force_error"])),
                     "%.1e / %.1e / %.1e" % (a["steady_change"], b["steady_change"], c["steady_change"])])
    txt = table(["H/δr", "particles", "steps", "run time (s)", "L2 / u_max", "force − 12νU_b/H²",
                 "steady change (u_max)"], rows)
    orders = []
    for label, s in (("K = 20", m), ("morris", g), ("kvisc lattice", lat)):
        o = steady_orders(s)
        orders.append("%s: %s" % (label, ", ".join("%d→%d %.2f" % x for x in o) if o else "no steady pair"))
    txt += ("\n\nEach cell: the paper's form with K = 20 / `viscosity morris` / `kvisc lattice`. Order of L2 "
            "between resolutions both steady (change below 1e-3 u_max): " + "; ".join(orders) + ".")
    return txt + source(rec, "poiseuille_monaghan", "poiseuille_morris", "poiseuille_lattice")


def t_poiseuille_quick(rec):
    q = rec["poiseuille_quick"]
    rows = []
    for form in ("monaghan", "morris"):
        s = q["summary"][form]
        rows.append([form, " / ".join(pct(x, "%.2f") for x in s["l2"]), f(s["observed_order_l2"], "%.2f"),
                     " / ".join(pct(x) for x in s["force_error"]),
                     pct(max(s["transient_l2"]), "%.2f")])
    return table(["form", "L2 at H/δr = %s" % " / ".join(str(n) for n in q["resolutions"]), "order",
                  "force error", "start-up L2, largest"], rows) + source(rec, "poiseuille_quick")


def t_parallel(rec):
    p = rec["parallel"]
    rows = [["serial, fast", "reference", "", "", "", f(p["serial_loop_s"], "%.1f"), "1"]]
    for k, r in p["runs"].items():
        rows.append(["%s, %d ranks, balance %s" % (r["mode"], r["ranks"], r["balance"]),
                     f(r["probes"]["velocity"], "%.1e"), f(r["probes"]["density"], "%.1e"),
                     f(r["probes"]["neighbours"], "%.1e"), f(r["field"]["position"], "%.1e"),
                     f(r["loop_s"], "%.1f"), f(r["speedup"], "%.2f")])
    return table(["run", "probe velocity", "probe density", "probe neighbours", "positions", "loop (s)",
                  "speed-up (over 1 rank of its mode)"], rows) + source(rec, "parallel")


def t_tank(rec):
    t = rec["tank"]
    rows = []
    for k, r in t["runs"].items():
        lo, hi = r["floor_rel_0.1s_means"]
        slo, shi = r["floor_rel_samples"]
        rows.append([k, f(r["tend"], "%.0f s"), "%s … %s" % (pct(slo), pct(shi)), "%s … %s" % (pct(lo), pct(hi)),
                     pct(r["floor_rel_end"]), f(r["speed_max"], "%.3f m/s"), f(r["wall_s"], "%.0f s")])
    return table(["run", "time", "floor, 0.01-s samples", "floor, 0.1-s means", "floor at the end",
                  "largest speed", "run time"], rows) + source(rec, "tank")


def hill_rows(rec):
    suffix = rec.index["hill_rows_suffix"]
    rows = [(r["dr"], r) for n, r in rec["hill_scan"].items() if n.endswith(suffix) and "failed" not in r]
    return [r for _, r in sorted(rows, key=lambda t: -t[0])]


def hill_record(rec):
    want = rec.index["hill_record_dr_mm"]
    return next(r for r in hill_rows(rec) if abs(r["dr"] * 1e3 - want) < 1e-9)


def t_hill_convergence(rec):
    rows = []
    rows_ = hill_rows(rec)
    for r in rows_:
        rf = r["reference"]
        rows.append(["%.2f mm" % (r["dr"] * 1e3), "{:,}".format(r["particles"]), "%.0f" % r["wall_s"],
                     "%.4f / %.4f" % (r["station_rms_mean_over_Ub"], r["station_rms_max_over_Ub"]),
                     "%d of 10" % sum(s["rms_over_Ub"] <= 0.03 for s in r["stations"]),
                     "%s / %s" % (f(r["separation_xH"], "%.2f"), f(r["reattachment_xH"], "%.2f")),
                     "%+.2f / %+.2f" % (rf["separation_extrapolated_xH"] - rf["separation_xH"],
                                        rf["reattachment_extrapolated_xH"] - rf["reattachment_xH"]),
                     "%.4f / %.4f" % (r["steady_change"], r["steady_noise_floor"]),
                     "%.1e" % r["bulk_error"], "%.3f" % r["drag_over_reference"]])
    rf = rows_[0]["reference"]
    return table(["δr", "particles", "run time (s, %d ranks)" % rows_[0]["ranks"], "stations RMS mean / max (U_b)",
                  "stations within 0.03 U_b", "separation / reattachment at the wall (x/H; ref. %.2f / %.2f)"
                  % (rf["separation_xH"], rf["reattachment_xH"]),
                  "estimator's bias on the reference (x/H)", "steady change / noise floor (U_b)", "bulk error",
                  "drag / ref."], rows) + source(rec, "hill_scan")


def t_hill_stations(rec):
    r = hill_record(rec)
    rows = [["%g" % s["xH"], "%.4f" % s["rms_over_Ub"], "%.4f" % s["max_over_Ub"], "%.4f" % s["span_spread_over_Ub"]]
            for s in r["stations"]]
    return table(["x/H", "RMS (U_b)", "largest (U_b)", "spread across the span (U_b)"], rows) + \
        "\n\n*δr = %.2f mm, from `docs/%s`.*" % (r["dr"] * 1e3, rec.name("hill_scan"))


DB_COLS = (("dambreak", "4 cm, 2 ranks"), ("dambreak_paper_1rank", "1.83 cm, 1 rank"),
           ("dambreak_paper_2rank", "1.83 cm, 2 ranks"))


def dambreak_rows(runs):
    """Rows of the dam-break figures for a list of summaries."""
    g = lambda key, p="%.3f": [f(r[key[0]].get(key[1]), p) for r in runs]   # noqa: E731
    rows = [["particles (fluid)"] + ["{:,} ({:,})".format(r["particles"], r["fluid_particles"]) for r in runs],
            ["steps, run time"] + ["{:,}, {:,.0f} s".format(r["steps"], r["wall_s"]) for r in runs]]
    for h in ("H2", "H4"):
        rows += [[h + " RMS 0–2.5 s (m)"] + g((h, "rms_0_2.5")), [h + " RMS 2.5–6 s (m)"] + g((h, "rms_2.5_6")),
                 [h + " return-wave lag (s)"] + g((h, "lag_2.5_6"), "%+.3f")]
    rows.append(["H2 front arrival − measured (s)"] + g(("H2", "arrival_error"), "%+.3f"))
    for p in ("P1", "P2"):
        rows += [[p + " 5-ms peak / measured"] + [f(r[p]["peak_5ms"] / r[p]["measured"]["peak_5ms"], "%.2f")
                                                  for r in runs],
                 [p + " mean 1–2.5 s − measured"] + [pct(r[p].get("mean_1_2.5_error")) for r in runs]]
    rows += [["largest compression ρ/ρ₀ − 1"] + [pct(r["checks"].get("rho_dev_max")) for r in runs],
             ["fluid lost / behind walls"] + ["%d / %d" % (r["checks"]["fluid_count_max"] - r["checks"]["fluid_count_min"],
                                                   r["checks"]["inside_walls_max"]) for r in runs]]
    return rows


def t_dambreak_record(rec):
    runs = [rec[k] for k, _ in DB_COLS]
    head = ["figure"] + ["%s (%s)" % (lab, rec[k]["machine"]["date"]) for k, lab in DB_COLS]
    return table(head, dambreak_rows(runs)) + source(rec, *(k for k, _ in DB_COLS))


def t_dambreak_convergence(rec):
    c = rec["dambreak_convergence"]
    keys = sorted(c, key=lambda k: -float(k))
    runs = [c[k]["summary"] for k in keys]
    head = ["figure"] + ["δr = %g cm" % (100 * float(k)) for k in keys]
    return table(head, dambreak_rows(runs)) + source(rec, "dambreak_convergence")


def t_dambreak_scan(rec):
    s = rec["dambreak_scan"]
    rows = []
    for k, r in s.items():
        if "failed" in r:
            rows.append([k, "stopped: " + r["failed"][-80:].replace("|", "/")] + [""] * 8)
            continue
        x = r["figures"]
        rows.append([k, f(x["H2 rms 0-2.5"]), f(x["H2 rms 2.5-6"]), f(x["H2 lag"], "%+.3f"), f(x["H4 rms 2.5-6"]),
                     f(x["H4 lag"], "%+.3f"), f(x["P1 5ms peak error"] + 1, "%.2f"), pct(x["P1 mean 1-2.5 error"]),
                     "%d / %d / %d" % (x["lost"], x["behind walls"], x["hanging"]), f(x["wall_s"], "%.0f")])
    return table(["option (alone, δr = 4 cm)", "H2 RMS 0–2.5", "H2 RMS 2.5–6", "H2 lag (s)", "H4 RMS 2.5–6",
                  "H4 lag (s)", "P1 5-ms peak / measured", "P1 mean 1–2.5 s", "lost / behind / hanging",
                  "run time (s)"], rows) + source(rec, "dambreak_scan")


def t_floating(rec):
    rows = []
    for k, r in rec["floating"]["runs"].items():
        rows.append([k, "%g" % r["variables"]["dr"], "%g" % r.get("variables", {}).get("rhob", 500.0),
                     pct(r.get("draft_error_over_H")), f(r.get("fit", {}).get("period_s"), "%.3f s"),
                     f(r.get("period_over_hydrostatic"), "%.2f"),
                     f(max(abs(x) for x in r["rest_bottom_m"]) / r["variables"]["dr"], "%.3f") if "rest_bottom_m" in r else "-",
                     r["fluid_inside_max"], f(r["wall_s"], "%.0f s")])
    return table(["run", "δr (m)", "body density (kg/m³)", "draft − Archimedes (of the height)", "heave period",
                  "period / hydrostatic estimate", "rest on the floor (δr)", "fluid inside", "run time"], rows) + \
        source(rec, "floating")


def t_sloshing(rec):
    rows = []
    for k, r in rec["sloshing"]["runs"].items():
        rows.append([k, "%.4g" % r["variables"]["dr"], "%g" % r["A"], pct(r["rms_forced_over_peak"], "%.1f"),
                     f(r["peak_ratio_forced"], "%.2f"), f(r["free_period_over_linear"], "%.3f"), r["fluid_lost"],
                     f(r["wall_s"], "%.0f s")])
    return table(["run", "δr (m)", "stroke A (m)", "forced: RMS − linear theory (of its peak)",
                  "forced peak / linear", "free period / 2π/ω₁", "lost", "run time"], rows) + source(rec, "sloshing")


def cylinder_runs(rec):
    """The cylinder's runs of record (the default size's, then the finer ones'), as (record, name, run)."""
    return [(k, name, r) for k in ("cylinder", "cylinder_fine") if k in rec.index["records"]
            for name, r in rec[k]["runs"].items()]


def t_cylinder(rec):
    rows = []
    for _, k, r in cylinder_runs(rec):
        if "cd" in r:    # steady (2D-1)
            got = "c_D %.3f (%s), c_L %.3f, Δp %.4f (%s); drift of c_D %+.3f" % (
                r["cd"], pct(r["cd_error"]), r["cl"], r["dp"], pct(r["dp_error"]), r["cd_drift"])
            if "p_front" in r:
                got += "; probes front / back %.0f / %.0f Pa" % (r["p_front"], r["p_back"])
        else:            # periodic (2D-2)
            got = "c_D,max %.3f (%s), c_L,max %.3f, St %.3f (%s) from c_L's spectrum (± %.3f), %.3f from its %d zero " \
                "crossings" % (r["cd_max"], pct(r["cd_max_error"]), r["cl_max"], r["st_spectrum"], pct(r["st_spectrum_error"]),
                               r["st_spectrum_resolution"], r["st"], r["crossings"])
        rows.append([k, "%.0f" % r["Re"], "%.0f" % r["D_over_dr"], r.get("cylinder_wall", "lattice"), got,
                     "%.2f–%.2f s" % tuple(r["window"]), pct(r["mass_out_over_in"], "%+.2f"), r["lost"],
                     f(r["wall_s"], "%.0f s") + ("" if r.get("ranks", 2) == 2 else ", %d rank(s)" % r["ranks"])])
    keys = [k for k in ("cylinder", "cylinder_fine") if k in rec.index["records"]]
    return table(["run", "Re", "D/δr", "cylinder's wall", "figures (against the benchmark's)", "window",
                  "mass out / in − 1", "lost", "run time"], rows) + source(rec, *keys)


def t_cylinder_walls(rec):
    rows = [[name, pct(r["cd_error"]), pct(r["dp_error"]), "%+.3f" % r["cd_drift"], "%.3f" % r["cd_std"], r["lost"],
             f(r["wall_s"], "%.0f s")] for name, r in rec["cylinder_walls"]["runs"].items()]
    return table(["cylinder's wall (Re = 20, D/δr = 10, 6 s, 1 rank)", "c_D", "Δp", "drift of c_D",
                  "c_D's deviation", "lost", "run time"], rows) + source(rec, "cylinder_walls")


def t_wavemaker(rec):
    rows = []
    for k, r in rec["wavemaker"]["runs"].items():
        for gname, g in r["gauges"].items():
            rows.append([k, "%.4g" % r["variables"]["dr"], "%g" % r["period_s"], "%g" % g["x_m"],
                         f(r["H_over_S_biesel"], "%.3f"), f(g["H_over_S"], "%.3f"), pct(g["error"]),
                         "%g" % g["periods"], r["behind_piston_max"], f(r["wall_s"], "%.0f s")])
    return table(["run", "δr (m)", "T (s)", "gauge x (m)", "Biesel H/S", "SPH3D H/S", "error", "periods",
                  "behind the piston", "run time"], rows) + source(rec, "wavemaker")


def t_stability(rec, key="stability"):
    s = rec[key]
    by = {}
    for c in s["cells"]:
        by.setdefault(c["case"], []).append(c)
    rows = []
    for case, cells in by.items():
        d = next(c for c in cells if c["label"] == "default")
        failed = [c["label"] for c in cells if not c.get("finished")]
        cfl = sorted((float(c["label"].split("=")[1]), bool(c.get("finished"))) for c in cells
                     if c["label"].startswith("cfl="))
        below = [v for k, (v, ok) in enumerate(cfl) if all(o for _, o in cfl[:k + 1])]
        rows.append([case, len(cells), "yes" if d.get("finished") else "**no**", pct(d.get("max_drho")),
                     f(max(below), "%.1f") if below else "-", ", ".join(failed) or "none"])
    return table(["case", "cells", "defaults finish", "defaults: largest ρ/ρ₀ − 1",
                  "largest CFL with every smaller one finished",
                  "cells that did not finish"], rows) + source(rec, key)


def t_stability_verlet(rec):
    return t_stability(rec, "stability_verlet")


def t_readme_validation(rec):
    p, g = rec["poiseuille_monaghan"]["steady"]["monaghan"][-1], rec["poiseuille_morris"]["steady"]["morris"][-1]
    t = rec["tank"]["runs"]["default"]
    hr = hill_record(rec)
    db, d2 = rec["dambreak"], rec["dambreak_paper_2rank"]
    fl = rec["floating"]["runs"]
    sl = rec["sloshing"]["runs"]
    wm = rec["wavemaker"]["runs"]["T1.0"]["gauges"]["xg1"]
    par = rec["parallel"]
    cy = cylinder_runs(rec)
    cy20 = max((r for _, k, r in cy if k.startswith("re20")), key=lambda r: r["D_over_dr"])
    cy100 = max((r for _, k, r in cy if k.startswith("re100")), key=lambda r: r["D_over_dr"])
    rows = [
        ["channel, Re = 200 (§6)", "H/δr = %d" % p["N"], "steady L2 / u_max: %s (K = 20), %s (morris)"
         % (pct(p["l2"], "%.2f"), pct(g["l2"], "%.2f")), "≤ 1 %", where(rec["poiseuille_monaghan"]["machine"])],
        ["serial vs parallel (§5.4)", "δr = 1 cm", "ordered: largest difference of 2 and 4 ranks from 1: %g; "
         "2 ranks %.2f× (fast, rcb)" % (par["ordered_largest_difference"], par["speedup_np2_balance"]),
         "0 (bit for bit)", where(par["machine"])],
        ["tank at rest, 10 s", "δr = 2 cm", "floor 0.1-s means %s … %s of ρ₀gd" % tuple(pct(x) for x in t["floor_rel_0.1s_means"]),
         "within 2 %", where(rec["tank"]["machine"])],
        ["periodic hill, Re = 50 (§7)", "δr = %g mm" % (hr["dr"] * 1e3),
         "stations %.4f U_b mean, %.4f largest; separation %.2f H, reattachment %.2f H (ref. %.2f / %.2f)"
         % (hr["station_rms_mean_over_Ub"], hr["station_rms_max_over_Ub"], hr["separation_xH"], hr["reattachment_xH"],
            hr["reference"]["separation_xH"], hr["reference"]["reattachment_xH"]),
         "each station ≤ 0.03 U_b; ±0.1 H / ±0.3 H", where(hr["machine"])],
        ["MARIN dam break (§8)", "δr = 4 cm", "H2/H4 RMS 2.5–6 s %.3f / %.3f m, return wave %+.2f / %+.2f s"
         % (db["H2"]["rms_2.5_6"], db["H4"]["rms_2.5_6"], db["H2"]["lag_2.5_6"], db["H4"]["lag_2.5_6"]), "—",
         where(db["machine"])],
        ["MARIN dam break (§8)", "δr = 1.83 cm, 2 ranks", "H2/H4 RMS 0–2.5 s %.3f / %.3f m; P1 5-ms peak %.1f× measured; "
         "largest compression %s" % (d2["H2"]["rms_0_2.5"], d2["H4"]["rms_0_2.5"],
                                     d2["P1"]["peak_5ms"] / d2["P1"]["measured"]["peak_5ms"], pct(d2["checks"]["rho_dev_max"])),
         "—", where(d2["machine"])],
        ["floating box, ρ = ρ₀/2", "δr = 1.875 cm", "draft %s of its height from Archimedes'"
         % pct(fl["dr0.01875"]["draft_error_over_H"]), "within 2 %", where(rec["floating"]["machine"])],
        ["sloshing at 0.9 ω₁", "δr = 1 cm", "RMS %s of the peak from linear theory; free period %.3f × linear"
         % (pct(sl["small_dr0.01"]["rms_forced_over_peak"], "%.1f"), sl["small_dr0.01"]["free_period_over_linear"]),
         "15 %; 3 %", where(rec["sloshing"]["machine"])],
        ["piston wave maker, T = 1 s", "δr = 1.25 cm", "H/S at 1 m %s from Biesel" % pct(wm["error"]), "—",
         where(rec["wavemaker"]["machine"])],
        ["flow past a cylinder, Re = 20 / 100 (open boundaries)", "D/δr = %.0f / %.0f" % (cy20["D_over_dr"], cy100["D_over_dr"]),
         "c_D %s, Δp %s from the benchmark's; St %s (spectrum), c_D,max %s" % (
             pct(cy20["cd_error"]), pct(cy20["dp_error"]), pct(cy100["st_spectrum_error"]), pct(cy100["cd_max_error"])),
         "±2 %, ±5 %; ±3 %, ±5 %", where(rec["cylinder_fine" if "cylinder_fine" in rec.index["records"]
                                         else "cylinder"]["machine"])],
    ]
    return table(["case", "size", "figure of record", "target", "measured"], rows) + \
        "\n\n*Rendered from the runs of record named in `docs/results.json`.*"


TABLES = {
    "poiseuille-default": t_poiseuille_default, "poiseuille-quick": t_poiseuille_quick,
    "parallel": t_parallel, "tank": t_tank, "hill-convergence": t_hill_convergence, "hill-stations": t_hill_stations,
    "dambreak-record": t_dambreak_record, "dambreak-convergence": t_dambreak_convergence,
    "dambreak-scan": t_dambreak_scan, "floating": t_floating, "sloshing": t_sloshing, "wavemaker": t_wavemaker,
    "cylinder": t_cylinder, "cylinder-walls": t_cylinder_walls,
    "stability": t_stability, "stability-verlet": t_stability_verlet, "bench-peer": t_bench_peer, "dambreak-integrators": t_dambreak_integrators,
    "dambreak-lag": bench_script("dambreak_lag", "table", "dambreak_lag", args=(0.04,)),
    "dambreak-lag-0275": bench_script("dambreak_lag", "table", "dambreak_lag_0275", args=(0.0275,)),
    "dambreak-impact": bench_script("dambreak_lag", "impact_table", "dambreak_lag", "dambreak_scan", args=(0.04,)),
    "integrators-quick": bench_script("integrators", "table", "integrators_quick"),
    "bench-throughput": t_bench_throughput,
    "bench-memory": t_bench_memory, "bench-scaling": t_bench_scaling, "bench-papercase": t_bench_papercase,
    "bench-error": t_bench_error, "dambreak-peer-lag": t_dambreak_peer_lag, "bench-history": t_bench_history, "readme-validation": t_readme_validation,
}
