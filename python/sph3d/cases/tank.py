"""Water at rest in a tank (examples/tank/in.tank): the wall sensors against
rho0 g d, the hydrostatic start and the density diffusion's hydrostatic
consistency.

    /usr/bin/python3 -m sph3d validate tank --size quick|default|paper --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import plots, provenance
from ..run import EXAMPLES, run_deck


TANK_SIZES = {"quick": {"dr": 0.02, "tend": 2.0, "startup_tend": 1.0},
              "default": {"dr": 0.02, "tend": 10.0, "startup_tend": 2.0},
              "paper": {"dr": 0.01, "tend": 10.0, "startup_tend": 2.0}}
TANK_D = 0.3
# the runs: the default options, the Molteni diffusion, and the start-up
# transient with the walls started at rho0 or hydrostatically, with and without diffusion
TANK_RUNS = {"default": {}, "molteni": {"dform": "molteni"},
             "walls_rho0": {"walls_hydro": 0, "startup": True},
             "walls_rho0_no_ddiff": {"walls_hydro": 0, "ddiff": 0.0, "startup": True},
             "walls_hydro_no_ddiff": {"ddiff": 0.0, "startup": True}}


def validate_tank(size, workdir, nprocs=2, extra=None):
    cfg = TANK_SIZES[size]
    exact = 1000.0 * 9.81 * TANK_D * np.array([1.0, 0.5, 0.5, 1.0])    # floor, side wall, interior, corner
    out = {"case": "tank", "size": size, "dr": cfg["dr"], "depth": TANK_D, "ranks": nprocs, "machine": provenance.machine(),
           "sensors": ["floor centre", "side wall x = 0 at mid-depth", "interior at mid-depth", "floor corner"],
           "exact_Pa": exact.tolist(), "extra": dict(extra or {}), "runs": {}}
    for name, opts in TANK_RUNS.items():
        opts = dict(opts)
        tend = cfg["startup_tend"] if opts.pop("startup", False) else cfg["tend"]
        wd = Path(workdir) / ("tank_%s_%s" % (size, name))
        res = run_deck(EXAMPLES / "tank" / "in.tank", wd, nprocs=nprocs, tend=tend,
                       variables=dict(opts, dr=cfg["dr"], tend=tend, **(extra or {})))
        a = np.loadtxt(wd / "tank.pressures", ndmin=2)
        rel = a[:, 1:5] / exact - 1.0
        n = len(a) // 10 * 10
        win = rel[:n, 0].reshape(-1, 10).mean(axis=1) if n else rel[:, 0]
        half = a[:, 0] >= 0.5 * a[-1, 0]
        out["runs"][name] = {
            "options": opts, "tend": float(a[-1, 0]), "wall_s": res["wall_s"], "steps": res["steps"],
            "floor_rel_samples": [float(rel[:, 0].min()), float(rel[:, 0].max())],
            "floor_rel_0.1s_means": [float(win.min()), float(win.max())],
            "floor_rel_end": float(rel[-1, 0]),
            "sensors_rel_max": [float(np.abs(rel[:, k]).max()) for k in range(4)],
            "sensors_rel_mean_second_half": [float(rel[half, k].mean()) for k in range(4)],
            "ke_max": float(a[:, 5].max()), "ke_max_time": float(a[np.argmax(a[:, 5]), 0]),
            "ke_end": float(a[-1, 5]), "speed_max": float(a[:, 6].max()),
            "series": {"t": a[:, 0].tolist(), "floor": a[:, 1].tolist(), "ke": a[:, 5].tolist()}}
    return out


def plot_tank(res, path):
    plt = plots.pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for name, r in res["runs"].items():
        s = r["series"]
        ax[0].plot(s["t"], np.array(s["floor"]) / res["exact_Pa"][0], lw=0.8, label=name)
        ax[1].semilogy(s["t"], np.maximum(s["ke"], 1e-12), lw=0.8, label=name)
    ax[0].axhspan(0.98, 1.02, color="0.9")
    ax[0].set_ylabel("floor pressure / rho0 g d")
    ax[0].set_ylim(0.5, 1.5)
    ax[1].set_ylabel("fluid kinetic energy (J)")
    ax[1].set_xlabel("time (s)")
    ax[0].legend(fontsize=8)
    fig.suptitle("SPH3D, water at rest, %.2f m deep, dr = %g m, %s, %s" % (
        res["depth"], res["dr"], res["machine"]["date"], res["machine"]["cpu"]), fontsize=10)
    plots.save(fig, path)
