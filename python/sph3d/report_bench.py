"""The benchmarks' tables of the docs (docs/benchmarks and the dam break's integrator and
lag records), one renderer per table, as in sph3d.report_tables (whose TABLES names them)."""

from .report_format import f, pct, source, table, where


def host(d):
    m = d["machine"]
    return "%s, %s, commit %s" % (m["date"], m["cpu"], d.get("commit", "?"))


def vector_of(d):
    """'AVX2, family 25 model 1' where the record says (older records name the CPU only)."""
    m = d["machine"]
    if m.get("cpu_family") is None:
        return "-"
    v = m.get("cpu_vector", [])
    return "%s, family %s model %s" % ("AVX-512" if "avx512f" in v else "AVX2" if "avx2" in v else "SSE2",
                                       m["cpu_family"], m["cpu_model"])


def t_bench_peer(rec):
    rows = []
    for k in ("bench_peer_verlet", "bench_peer", "bench_peer_xeon"):
        p = rec[k]
        v = p.get("sph3d_verlet_step_ms")
        rows.append([host(p), vector_of(p), f(p["sph3d_step_ms"], "%.1f ms"), f(v, "%.1f ms"),
                     f(p["peer_step_ms"], "%.1f ms"), f(p.get("peer_monaghan_step_ms"), "%.1f ms"),
                     f(p["ratio_mean"], "%.2f×") + " (rounds %s)" % ", ".join("%.2f" % x for x in p["ratio_per_round"]),
                     (f(p["ratio_verlet_mean"], "%.2f×") + " (rounds %s)" % ", ".join(
                         "%.2f" % x for x in p["ratio_verlet_per_round"])) if v else "-",
                     f(p.get("ratio_verlet_monaghan_mean"), "%.2f×"),
                     f(p["ratio_per_physical_second"], "%.2f×") + " / " + f(p.get("ratio_per_physical_second_verlet"),
                                                                               "%.2f×"),
                     p["sph3d_own_dt"].get("simd_path", "?")])
    return table(["measured", "CPU", "SPH3D Euler per step", "SPH3D Verlet per step", "peer (morris) per step",
                  "peer (sph/taitwater) per step", "peer (morris) / Euler", "peer (morris) / Verlet",
                  "peer (sph/taitwater) / Verlet", "per physical second, Euler / Verlet", "SPH3D vector path"],
                 rows) + \
        "\n\n*The peers: LAMMPS's SPH package, `pair_style sph/taitwater/morris` (Morris's viscosity) and " \
        "`sph/taitwater` (Monaghan's artificial viscosity, α = 1.0 as the package's docs), both at 0.2 h/c₀ (the " \
        "largest of 0.4, 0.2, 0.1 at which the morris peer kept its fluid; not measured for sph/taitwater); " \
        "\"per physical second\" runs SPH3D at its own adaptive step against the faster peer. From %s.*" % ", ".join(
            "`docs/%s`" % rec.name(k) for k in ("bench_peer_verlet", "bench_peer", "bench_peer_xeon"))


def t_dambreak_integrators(rec):
    rows = []
    d = rec["dambreak_integrators"]
    for dr in sorted(d, key=float, reverse=True):
        for integ in ("euler", "verlet"):
            r = d[dr].get(integ)
            if r is None:
                continue
            if "failed" in r:
                rows.append(["%.4g m" % float(dr), integ, "**failed**: " + r["failed"].replace("|", "/")[:90]] +
                            ["-"] * 10)
                continue
            g, sm = r["figures"], r["summary"]
            rows.append(["%.4g m" % float(dr), integ, "{:,}".format(sm["steps"]), "%.0f s" % sm["loop_s"],
                         f(g["H2 rms 0-2.5"], "%.3f m"), f(g["H2 rms 2.5-6"], "%.3f m"), f(g["H2 lag"], "%.2f s"),
                         f(g["H4 rms 0-2.5"], "%.3f m"), f(g["H4 rms 2.5-6"], "%.3f m"), f(g["H4 lag"], "%.2f s"),
                         f(g["P1 5ms peak error"] + 1, "%.2f"), pct(g["P1 mean 1-2.5 error"]),
                         "%d / %d" % (g["lost"], g["behind walls"])])
    return table(["δr", "integrator", "steps", "loop (2 ranks)", "H2 RMS 0–2.5 s", "H2 RMS 2.5–6 s", "H2 lag",
                  "H4 RMS 0–2.5 s", "H4 RMS 2.5–6 s", "H4 lag", "P1 5-ms peak / measured", "P1 mean 1–2.5 s",
                  "lost / behind walls"], rows) + \
        source(rec, "dambreak_integrators")


def bench_script(script, fn, *keys, args=()):
    """A table that a script of bench/ renders: bench/SCRIPT.py's fn(rec[key] ..., *args)."""
    def render(rec):
        import importlib.util
        spec = importlib.util.spec_from_file_location("sph3d_bench_" + script, rec.root / "bench" / (script + ".py"))
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return getattr(mod, fn)(*[rec[k] for k in keys], *args).rstrip("\n") + source(rec, *keys)
    return render


def t_bench_throughput(rec):
    rows = []
    for k in ("bench_throughput_verlet", "bench_throughput", "bench_throughput_xeon"):
        t = rec[k]
        for size, r in t["runs"].items():
            for integ, suffix in (("Euler", ""), ("Verlet", " verlet")):
                if "1 rank" + suffix not in r["windows"]:
                    continue
                w1, w2 = r["windows"]["1 rank" + suffix], r["windows"]["2 ranks rcb" + suffix]
                rows.append([host(t), "%s (δr %.4g m, %s particles)" % (size, r["dr"], "{:,}".format(r["particles"])),
                             integ, f(w1["step_ms"], "%.1f ms"), f(w2["step_ms"], "%.1f ms"),
                             f(w1["step_ms"] / w2["step_ms"], "%.2f×"), "%.3g" % w1["pips_per_core"],
                             w1.get("simd_path", "?")])
    return table(["measured", "window", "integrator", "1 rank", "2 ranks (weighted rcb)", "2 over 1",
                  "interactions per s and core, 1 rank", "path"], rows) + \
        "\n\n*From %s.*" % ", ".join("`docs/%s`" % rec.name(k) for k in ("bench_throughput_verlet", "bench_throughput",
                                                                       "bench_throughput_xeon"))


def t_bench_memory(rec):
    rows = []
    for k in ("bench_memory", "bench_memory_xeon"):
        m = rec[k]
        for code in ("sph3d", "peer"):
            c = m["codes"][code]
            rows.append([host(m), code, "%.0f B" % (1024 * c["paper"]["kib_per_particle"]),
                         "%.0f B" % c["marginal_bytes_per_particle"],
                         "%.0f B" % m["run"]["bytes_per_particle"] if code == "sph3d" else "-"])
    return table(["measured", "code", "peak / particle, paper's δr, 5 steps", "marginal / particle",
                  "peak / particle over 1 s of the run"], rows) + \
        "\n\n*From `docs/%s`, `docs/%s`.*" % (rec.name("bench_memory"), rec.name("bench_memory_xeon"))


def t_bench_scaling(rec):
    s = rec["bench_scaling"]
    base = s["runs"][0]["loop_s"]
    rows = [[r["ranks"], r["options"]["balance"], r["options"].get("bweight", "-"), f(r["loop_s"], "%.2f s"),
             f(base / r["loop_s"], "%.2f×")] for r in s["runs"]]
    return table(["ranks", "balance", "boundary weight", "60 steps", "over 1 rank"], rows) + \
        "\n\n*Paper's δr (263,860 particles) on %s; 4 ranks oversubscribe the 2 cores; from `docs/%s`.*" % (
            host(s), rec.name("bench_scaling"))


def t_bench_papercase(rec):
    p = rec["bench_papercase"]
    return table(["measured", "ranks", "steps", "wall", "ms per step", "H2 / H4 RMS 0–2.5 s (m)", "largest compression"],
                 [[host(p), p["ranks"], "{:,}".format(p["steps"]), "%.1f min" % p["wall_minutes"],
                   "%.1f" % p["ms_per_step"], "%.3f / %.3f" % (p["H2"]["rms_0_2.5"], p["H4"]["rms_0_2.5"]),
                   pct(p["checks"]["rho_dev_max"])]]) + \
        "\n\n*From `docs/%s`; `make test` ran beside it for part of the run, so its wall time is an upper " \
        "bound.*" % rec.name("bench_papercase")


def t_bench_error(rec):
    rows = []
    for k, what in (("bench_error_dambreak", "dam break, mean H2/H4 RMS 0–6 s (m)"),
                    ("bench_error_poiseuille", "channel, L2 / u_max")):
        e = rec[k]
        for code, pts in e["series"].items():
            key = "dr" if "dr" in pts[0] else "N"
            rows.append([what, code, "; ".join("%s %g: %.3g in %.0f s" % (key, p[key], p["rms" if "rms" in p else "l2"],
                                                                           p["loop_s"]) for p in pts),
                         where(e["machine"])])
    ps = rec["bench_error_dambreak"].get("peer_setting")
    if ps:
        scan = rec["bench_error_dambreak"]["peer_scan"]
        peer = ("The dam break's peer: `pair_style %s` at α = %g and a fixed step %g h/c₀, %s (α %s, each at the "
                "largest step of %s h/c₀ that kept its fluid, at most %g %% of it lost, at δr %g m); the fluid it "
                "lost at each δr: %s; the channel's peer `sph/taitwater/morris` (a laminar viscosity). " % (
                    ps["pair_style"], ps["alpha"], ps["dtf"],
                    "the lowest error of its scan that kept its fluid" if ps["kept"] else
                    "of its scan the run that lost the least fluid (none kept it)",
                    ", ".join("%g" % a for a in sorted({r["alpha"] for r in scan})),
                    ", ".join("%g" % d for d in sorted({r["dtf"] for r in scan}, reverse=True)),
                    100 * ps["kept_share"], scan[0]["dr"],
                    ", ".join("%.1f %% at %g m" % (100.0 * r["fluid_lost"] / r["fluid_start"], r["dr"])
                              for r in rec["bench_error_dambreak"]["series"]["LAMMPS SPH package (sph/taitwater)"])))
    else:
        peer = "The peer ran `sph/taitwater/morris` only (no artificial viscosity), which loses fluid through the " \
               "dam break's walls. "
    return table(["case", "code", "error in run time", "measured"], rows) + \
        "\n\n*%sFrom `docs/%s`, `docs/%s`.*" % (peer, rec.name("bench_error_dambreak"),
                                               rec.name("bench_error_poiseuille"))


def t_dambreak_peer_lag(rec):
    """The return wave's lag of each code of the error-against-run-time benchmark, by δr (the same measure
    as SPH3D's own records: the shift minimising the RMS over 2.5-6 s)."""
    e = rec["bench_error_dambreak"]
    rows = []
    for code, pts in e["series"].items():
        for p in pts:
            if p.get("lag_H2") is None:
                continue
            rows.append([code, "%g" % p["dr"], "%+.3f" % p["lag_H2"], "%+.3f" % p["lag_H4"], f(p["rms"]),
                         "%.1f %%" % (100.0 * p["fluid_lost"] / p["fluid_start"]) if p.get("fluid_start") else
                         "%d" % p["fluid_lost"]])
    if not rows:
        return "*The benchmark's record has no lags (it ran before they were recorded, or short of 6 s).*" + \
            source(rec, "bench_error_dambreak")
    return table(["code", "δr (m)", "H2 lag (s)", "H4 lag (s)", "mean H2/H4 RMS 0–6 s (m)", "fluid lost"], rows) + \
        source(rec, "bench_error_dambreak")


def t_bench_history(rec):
    h = rec["bench_history"]
    by = {}
    for r in (h["runs"] if isinstance(h, dict) else h):    # bench.py history writes {"runs": [...]}
        by.setdefault(r["commit"], []).append(r["loop_s"])
    first = min(next(iter(by.values())))
    rows = [[c, " / ".join("%.2f" % x for x in v), f(min(v), "%.2f"), f(first / min(v), "%.2f×")] for c, v in by.items()]
    return table(["commit", "window (s), rounds", "fastest", "over the first"], rows) + \
        "\n\n*Interleaved rounds of `make bench-history`; from `docs/%s`.*" % rec.name("bench_history")
