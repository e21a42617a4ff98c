#!/usr/bin/env python3
"""A model of SPH3D's strong and weak scaling beyond this 2-core machine
(issue 14, part 5), built from what docs/benchmarks/scaling.json measured at
1, 2 and 4 ranks on the paper's dam break, and stated assumptions about a
cluster's network. Writes docs/benchmarks/scaling_model.json and prints the
table that docs/benchmarks/README.md quotes.

    .venv/bin/python bench/scaling_model.py [--latency-us 2] [--bandwidth-gbs 5] [--pack-ns 10]

The model, per step on P ranks with N particles (N_f fluid):

  compute   t_f N_f / P * (1 + imbalance)  t_f: the measured 1-rank step per fluid particle
                                           (pair loops, list builds, integration: all of it)
  ghosts    g = N_r [(1 + 2 r_l / a)^3 - 1] * f_int * c
            N_r = N / P particles a rank, a = N_r^(1/3) dr the side of its subdomain (as a cube of
            the scene's particle density), r_l = 2.5 h + skin = 3.6 dr the ghost shell, f_int =
            1 - P^(-1/3) the share of a subdomain's faces that are cuts rather than the tank's walls
            (a cubic grid of subdomains), c fitted to the ghosts measured at 4 ranks
  messages  5 exchanges a step (LAMMPS's forward x, v, rho; the pair's forward rho after the density
            update; its reverse drho; LAMMPS's reverse f; and at rebuilds the borders, 1 in 2.7 steps),
            each with 6 neighbours (LAMMPS's brick swaps; tiled rcb has a few more), 2 allreduces
            (fix sph3d/dt's step and the density-bound flag) of log2 P latencies each
  bytes     15 doubles a ghost a step (x, v, rho forward = 7, rho = 1, drho = 1, f = 3, borders 3/2.7)
  comm      messages * latency + bytes * g / bandwidth + 5 g * (packing and unpacking a ghost, 10 ns)

The imbalance is taken as 10 % at every P (the decks' fix balance threshold, 1.1); the scene's own
imbalance grows as the water spreads between rebalances (every 200 steps), which the model does not
follow. The 2-rank overhead measured on this machine (two ranks sharing one VM's memory bandwidth and
caches, plus the comm) is recorded beside it: it is the host's, not a network's.
"""

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "benchmarks"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--latency-us", type=float, default=2.0, help="one message's latency (InfiniBand class: 1-2)")
    ap.add_argument("--bandwidth-gbs", type=float, default=5.0, help="one rank's share of the link, GB/s")
    ap.add_argument("--pack-ns", type=float, default=10.0, help="packing and unpacking one ghost in one exchange")
    a = ap.parse_args()
    sc = json.loads((OUT / "scaling.json").read_text())
    one = sc["runs"][0]
    w4 = next(r for r in sc["runs"] if r["ranks"] == 4)
    w2 = next(r for r in sc["runs"] if r["ranks"] == 2 and "weighted" in r["label"])
    n_all = one["per_rank"]["nlocal"]["ave"]
    n_fluid = one["fluid"]
    t_f = one["step_ms"] * 1e-3 / n_fluid                   # s per fluid particle-step, 1 rank
    dr = float(one["options"]["dr"])
    rl = 3.6                                                 # (2.5 h + 0.5 h) / dr, h = 1.2 dr
    imbalance = 0.1      # fix balance's threshold in the decks (rebalance when max/mean load > 1.1)
    overhead2 = w2["step_ms"] / (one["step_ms"] / 2) - 1.0   # measured here: all of the 2-rank overhead

    def shell(nr, p):
        return nr * ((1.0 + 2.0 * rl / nr ** (1.0 / 3.0)) ** 3 - 1.0) * (1.0 - p ** (-1.0 / 3.0))

    c = w4["per_rank"]["nghost"]["ave"] / shell(n_all / 4, 4)
    lat, bw = a.latency_us * 1e-6, a.bandwidth_gbs * 1e9
    bytes_per_ghost = 8.0 * 15
    pack = a.pack_ns * 1e-9

    def step(n, nf, p):
        nr = n / p
        comp = t_f * nf / p * (1.0 + (imbalance if p > 1 else 0.0))
        g = c * shell(nr, p) if p > 1 else 0.0
        msgs = (5 * 6 + 2 * math.log2(p)) if p > 1 else 0.0
        comm = msgs * lat + bytes_per_ghost * g / bw + 5 * pack * g
        return comp, comm, g

    rows = {"strong": [], "weak": []}
    t1 = step(n_all, n_fluid, 1)[0]
    for p in (1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024):
        comp, comm, g = step(n_all, n_fluid, p)
        rows["strong"].append({"ranks": p, "particles_per_rank": n_all / p, "ghosts_per_rank": g,
                               "compute_ms": 1e3 * comp, "comm_ms": 1e3 * comm, "step_ms": 1e3 * (comp + comm),
                               "speedup": t1 / (comp + comm), "efficiency": t1 / (comp + comm) / p,
                               "paper_case_6s_min": 24000 * (comp + comm) / 60.0})
        # weak: the paper case's particles on every rank (a P times larger tank)
        compw, commw, gw = step(n_all * p, n_fluid * p, p)
        rows["weak"].append({"ranks": p, "particles_per_rank": n_all, "ghosts_per_rank": gw,
                             "step_ms": 1e3 * (compw + commw), "efficiency": t1 / (compw + commw)})
    res = {"what": "a model of the paper's dam break's step on P ranks from the 1/2/4-rank measurements of "
                   "scaling.json (see bench/scaling_model.py for the model and its assumptions)",
           "measured_inputs": {"particles": n_all, "fluid": n_fluid, "dr": dr, "step_ms_1rank": one["step_ms"],
                               "t_per_fluid_particle_step_us": 1e6 * t_f, "overhead_2ranks_weighted_rcb_here": overhead2,
                               "ghosts_4ranks": w4["per_rank"]["nghost"]["ave"], "ghost_fit_c": c,
                               "machine": sc.get("machine")},
           "assumptions": {"imbalance": imbalance, "latency_us": a.latency_us, "bandwidth_gbs": a.bandwidth_gbs,
                           "bytes_per_ghost_per_step": bytes_per_ghost, "pack_ns_per_ghost_exchange": a.pack_ns, "exchanges_per_step": 5,
                           "neighbours_per_exchange": 6, "allreduces_per_step": 2},
           "rows": rows}
    (OUT / "scaling_model.json").write_text(json.dumps(res, indent=1))
    print("| ranks | particles a rank | ghosts a rank | compute (ms) | comm (ms) | strong: speed-up, efficiency | "
          "paper case, 6 s (min) | weak: efficiency |")
    print("|---|---|---|---|---|---|---|---|")
    for s, w in zip(rows["strong"], rows["weak"]):
        print("| %d | %.0f | %.0f | %.3g | %.3g | %.1f, %.0f %% | %.2g | %.0f %% |" % (
            s["ranks"], s["particles_per_rank"], s["ghosts_per_rank"], s["compute_ms"], s["comm_ms"], s["speedup"],
            100 * s["efficiency"], s["paper_case_6s_min"], 100 * w["efficiency"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
