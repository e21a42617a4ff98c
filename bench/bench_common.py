"""The shared pieces of the benchmarks (bench/bench.py): the sizes, running
lmp (through sph3d.run), the states the windows start from, writing and plotting."""

import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from sph3d import data as data_file, lammps_log, plots, provenance
from sph3d.run import EXAMPLES, lmp_env, run_deck
import lammps_sph_peer as peer

DAMBREAK = EXAMPLES / "dambreak" / "in.dambreak"
H_CHANNEL, UB = 2.0, 1.0
H2_XY, H4_XY = (0.992, 0.5), (2.638, 0.5)

# what each size runs: "full" is make bench, "quick" the regression guard of make test
SIZES = {
    "full": {
        "resolutions": {"default": 0.04, "paper": 0.55 / 30},
        "state_t": 0.2,                      # the windows start here: the column is collapsing
        "window_steps": {"default": 200, "paper": 60},
        "peer_rounds": 3, "peer_steps": 200,
        "skins": [0.15, 0.3, 0.5, 0.8],
        "memory_run_tend": 1.0,             # the 1-rank run whose peak memory is the per-particle figure
        "scaling": "paper", "scaling_steps": 60,
        "channel_N": [8, 12, 16, 24], "channel_nu": 0.1, "channel_tend": 32.0,
        "dambreak_dr": [0.08, 0.06, 0.05, 0.04], "dambreak_tend": 6.0,
        # the peer: sph/taitwater, its alpha and step scanned at the coarsest dr (bench_accuracy.peer_at_its_best;
        # the package's water_collapse example: alpha 1.0, dt 0.1 cutoff/c0 = 0.25 h/c0 here). Its walls
        # leak at low alpha and large steps (CHANGELOG, 2026-12-22): "kept" is no more than 1 % lost
        "peer_dambreak_dr": [0.08, 0.06, 0.05], "peer_alpha_scan": [0.1, 1.0],
        "peer_dtf_scan": [0.25, 0.1], "peer_kept_share": 0.01,
        "papercase": "paper",                # the paper's full case: validate dambreak --size paper
    },
    "quick": {
        "resolutions": {"default": 0.08, "paper": 0.07},
        "state_t": 0.02,
        "window_steps": {"default": 20, "paper": 20},
        "peer_rounds": 1, "peer_steps": 20,
        "skins": [0.3, 0.5],
        "memory_run_tend": 0.01,
        "scaling": "paper", "scaling_steps": 20,
        "channel_N": [6, 8, 10], "channel_nu": 0.1, "channel_tend": 0.5,
        "dambreak_dr": [0.08, 0.07, 0.06], "dambreak_tend": 0.1,
        "peer_dambreak_dr": [0.08, 0.07, 0.06], "peer_alpha_scan": [0.1, 1.0], "peer_dtf_scan": [0.25, 0.1],
        "peer_kept_share": 0.01,
        "papercase": "quick",
    },
}


# ---------------------------------------------------------------------------
# running lmp and reading its log

def header():
    """The provenance of a result (sph3d.provenance), with the peer's compiler flags."""
    h = provenance.header()
    try:
        h["flags"]["peer"] = (Path(peer.library_path()).parent / "flags").read_text().strip()
    except Exception:
        h["flags"]["peer"] = "unknown"
    return h


def run_lmp(deck, wd, variables, nprocs=1, timeout=None, library=None):
    """Runs a deck in wd through the package's runner (with another build's
    libsph3d.so where library names one); returns (log text, peak resident
    memory in KiB of the largest process, wall seconds)."""
    env = lmp_env(extra_path=HERE)
    if library:
        env["SPH3D_LIBRARY"] = str(library)
    r = run_deck(deck, wd, variables, nprocs=nprocs, progress=False, timeout=timeout, measure=True, env=env)
    return Path(r.log).read_text(), r.maxrss_kib, r.wall_s


parse_loop = lammps_log.loop    # the last run of a log: loop time, timers, thermo


def write(out, name, res):
    out.mkdir(parents=True, exist_ok=True)
    res = dict(header(), **res)
    (out / (name + ".json")).write_text(json.dumps(res, indent=1) + "\n")
    print("bench: wrote %s" % (out / (name + ".json")), file=sys.stderr)
    return res


def plt():
    return plots.pyplot()


def finish(fig, ax, path, ylabel, title, ticks=None, ticklabels=None, tickfont=7, legend=True):
    """The common end of every plot of the benchmarks: labels, title, legend, PNG."""
    if ticklabels is not None:
        ax.set_xticks(ticks if ticks is not None else range(len(ticklabels)))
        ax.set_xticklabels(ticklabels, fontsize=tickfont)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    if legend:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


# ---------------------------------------------------------------------------
# states: the dam break at t = state_t, for SPH3D and converted for the peer

def state(cfg, work, res):
    dr = cfg["resolutions"][res]
    wd = work / ("state_%s" % res)
    data = wd / "sph3d.data"
    pdata = wd / "peer.data"
    stamp = wd / "stamp.json"
    want = {"dr": dr, "t": cfg["state_t"]}
    if not (data.is_file() and pdata.is_file() and stamp.is_file() and json.loads(stamp.read_text()) == want):
        print("bench: dam-break state at t = %g s, dr = %.5g m" % (cfg["state_t"], dr), file=sys.stderr)
        run_lmp(HERE / "in.state", wd, {"deck": DAMBREAK, "dr": dr, "tend": cfg["state_t"],
                                        "state": data.name, "out": "state"}, nprocs=2)
        peer.convert_data(data, pdata)
        stamp.write_text(json.dumps(want))
    types = data_file.read(data)["type"]
    return {"dr": dr, "sph3d": data, "peer": pdata, "particles": len(types), "fluid": int((types == 1).sum())}


# ---------------------------------------------------------------------------
# windows of the dam break

def window(code, st, wd, steps, nprocs=1, balance="none", library=None, **extra):
    """A window of the dam break (bench/in.window_CODE from the state st) with its
    loop's figures; library: another build's libsph3d.so (bench_ab)."""
    deck = HERE / ("in.window_%s" % code)
    variables = {"data": st[code], "dr": st["dr"], "steps": steps, "balance": balance}
    variables.update(extra)
    log, rss, wall = run_lmp(deck, wd, variables, nprocs=nprocs, library=library)
    r = parse_loop(log)
    r.update({"code": code, "maxrss_kib": rss, "fluid": st["fluid"], "options": {k: str(v) for k, v in
                                                                                 variables.items() if k != "data"}})
    r["step_ms"] = 1e3 * r["loop_s"] / max(r["steps"], 1)
    r["fluid_steps_per_s"] = st["fluid"] * r["steps"] / r["loop_s"] if r["loop_s"] > 0 else None
    cols, rows = r.pop("thermo_cols"), r.pop("thermo")
    if code == "sph3d" and cols and "c_pc[1]" in cols and rows:
        a = np.array(rows)
        ip, ie, ib, it = (cols.index("c_pc[%d]" % k) for k in (1, 2, 3, 4))
        r["pairs_in_support"] = float(np.mean(a[:, ip]))
        r["list_entries"] = float(a[-1, ie])
        r["list_builds"] = int(a[-1, ib] - a[0, ib]) if len(a) > 1 else int(a[-1, ib])
        r["list_build_s_per_rank"] = float(a[-1, it] - (a[0, it] if len(a) > 1 else 0.0)) / r["ranks"]
        r["pair_interactions_per_s"] = (r["pairs_in_support"] * r["steps"] / r["loop_s"]
                                        if r["loop_s"] > 0 else None)
        if "c_pc[5]" in cols:    # DualSPHysics's unit of work (JDsPips): both sides of every pair, per core
            r["pips_per_step"] = float(np.mean(a[:, cols.index("c_pc[5]")]))
            r["pips_per_core"] = (r["pips_per_step"] * r["steps"] / r["loop_s"] / r["ranks"]
                                  if r["loop_s"] > 0 else None)
        r["time_physical"] = float(a[-1, cols.index("Time")] - a[0, cols.index("Time")])
        if "c_pc[6]" in cols:    # the vector path of the hot loops (sph3d_simd.h)
            r["simd_path"] = ("portable", "avx2", "avx512")[int(round(a[-1, cols.index("c_pc[6]")]))]
    elif rows and cols and "Time" in cols:
        a = np.array(rows)
        r["time_physical"] = float(a[-1, cols.index("Time")] - a[0, cols.index("Time")])
        r["list_builds"] = r["lammps_builds"]
    return r
