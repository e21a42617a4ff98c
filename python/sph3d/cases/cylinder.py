"""The laminar flow past a cylinder of Schaefer & Turek (1996) (examples/cylinder/in.cylinder), quasi-2-D
with a thin periodic span, through fix sph3d/open's inlet and outlet: 2D-1 (Re = 20, steady) and 2D-2
(Re = 100, periodic).

Coefficients: c_D = 2 F_x / (rho U^2 D W), c_L = 2 F_z / (rho U^2 D W), U = 2 u_max / 3 the mean inflow,
W the span; the cylinder's wall layer on its surface and three fictitious layers inside it, each a ring of
particles a spacing apart (the deck's cylwall ring; cylwall lattice: the lattice's points, a staircase); F the
force on the cylinder's wall and fictitious particles (the pair's forces from the fluid,
compute reduce), dp = (p(front) - p(back)) / rho0 at (x_c -+ D/2, z_c) (compute sph3d/probe): the
benchmark's Pa for its rho = 1 kg/m^3. The references (the
benchmark's ranges of the solutions it collected, and its best values):
2D-1: c_D 5.57-5.59 (5.5795), c_L 0.0104-0.0110 (0.0106), dp 0.1172-0.1176 Pa (0.1175);
2D-2: c_D,max 3.22-3.24, c_L,max 0.99-1.01, St = f D / U 0.295-0.305.

The steady case is judged on the mean of the last quarter of the run (its drift: that mean less the
third quarter's); the periodic one on its last half: the largest c_D and c_L, the frequency from the
upward zero crossings of c_L less its mean (st) and from the peak of c_L's spectrum (st_spectrum: the
crossings also count the force noise of the weakly compressible scheme, far above the shedding's
frequency; the spectrum's resolution 1/T of the window is recorded beside it). The mass balance: the particles in through the inlet and out
through the outlet over the judged window, and the fluid's count against its start plus in less out at
every sample (nothing lost).

    /usr/bin/python3 -m sph3d validate cylinder --size quick|default --json F --plot F
"""

from pathlib import Path

import numpy as np

from .. import plots
from ..run import EXAMPLES, run_deck
from . import key_values, sized, zero_crossing_period

DECK = EXAMPLES / "cylinder" / "in.cylinder"

REFERENCE = {
    "re20": {"cd": (5.57, 5.59, 5.5795), "cl": (0.0104, 0.0110, 0.0106), "dp": (0.1172, 0.1176, 0.1175)},
    "re100": {"cd_max": (3.22, 3.24), "cl_max": (0.99, 1.01), "st": (0.295, 0.305)},
}


def peak_frequency(t, y, pad=16):
    """The frequency of the largest peak of y's spectrum (y less its mean, a Hann window, zero-padded pad
    times, the peak refined by a parabola through its three bins), and the spectrum's resolution 1/T."""
    n = len(y)
    dt = (t[-1] - t[0]) / (n - 1)
    p = np.abs(np.fft.rfft((y - y.mean()) * np.hanning(n), pad * n)) ** 2
    fr = np.fft.rfftfreq(pad * n, dt)
    k = 1 + int(np.argmax(p[1:-1]))
    a, b, c = np.log(p[k - 1:k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
    return float(fr[k] + shift * (fr[1] - fr[0])), 1.0 / (t[-1] - t[0])


def shedding(t, cl, d_over_u):
    """St from c_L's spectral peak (the zero crossings of c_L also count the scheme's force noise, whose
    frequency is far above the shedding's: both figures are kept)."""
    f, res = peak_frequency(np.asarray(t), np.asarray(cl))
    st = f * d_over_u
    return {"st_spectrum": st, "st_spectrum_resolution": res * d_over_u,
            "st_spectrum_error": st / (0.5 * sum(REFERENCE["re100"]["st"])) - 1}


def run_cylinder(workdir, nprocs=2, **variables):
    wd = Path(workdir)
    res = run_deck(DECK, wd, variables=variables, nprocs=nprocs)
    info = key_values(wd / "cylinder.info")
    a = np.loadtxt(wd / "cylinder.forces", ndmin=2)
    t, fx, fz, pf, pb, nf, nin, min_, nout, mout = a.T
    U = 2.0 * info["umax"] / 3.0
    q = 0.5 * info["rho0"] * U ** 2 * info["D"] * info["W"]
    cd, cl = fx / q, fz / q
    dp = (pf - pb) / info["rho0"]    # Pa for the benchmark's rho = 1 kg/m^3 (the flow is the same)
    re = U * info["D"] / info["nu"]
    out = {"variables": variables, "wall_s": res["wall_s"], "particles": res["particles"], "ranks": nprocs,
           "steps": res["steps"], "Re": re, "D_over_dr": info["D"] / info["dr"], "dt": info["dt"],
           "c0": info["c0"], "t_end": float(t[-1]),
           "cylinder_wall": "ring" if info.get("ring", 0.0) == 1.0 else "lattice",
           "lost": int(np.abs(nf - (nf[0] + nin - nout)).max())}
    steady = re < 50
    w = t >= (0.75 if steady else 0.5) * t[-1]
    if steady:
        prev = (t >= 0.5 * t[-1]) & ~w
        for name, y in (("cd", cd), ("cl", cl), ("dp", dp)):
            out[name] = float(y[w].mean())
            out[name + "_drift"] = float(y[w].mean() - y[prev].mean())
            out[name + "_std"] = float(y[w].std())
        # each probe's mean above the outlet's (background) pressure, Pa at the deck's rho0
        out["p_front"], out["p_back"] = float(pf[w].mean() - info["pback"]), float(pb[w].mean() - info["pback"])
        ref = REFERENCE["re20"]
        out["cd_error"] = out["cd"] / ref["cd"][2] - 1
        out["dp_error"] = out["dp"] / ref["dp"][2] - 1
    else:
        period, n = zero_crossing_period(t[w], cl[w] - cl[w].mean())
        f = 1.0 / period
        out.update(cd_max=float(cd[w].max()), cl_max=float(cl[w].max()), cl_mean=float(cl[w].mean()),
                   cd_mean=float(cd[w].mean()), st=f * info["D"] / U, crossings=n)
        ref = REFERENCE["re100"]
        out["st_error"] = out["st"] / (0.5 * sum(ref["st"])) - 1
        out["cd_max_error"] = out["cd_max"] / (0.5 * sum(ref["cd_max"])) - 1
        out.update(shedding(t[w], cl[w], info["D"] / U))
    into = float(min_[w][-1] - min_[w][0])
    gone = float(mout[w][-1] - mout[w][0])
    out["window"] = [float(t[w][0]), float(t[w][-1])]
    out["mass_in_kg"], out["mass_out_kg"] = into, gone
    out["mass_out_over_in"] = gone / into - 1 if into > 0 else None
    out["series"] = {"t": t.tolist(), "cd": cd.tolist(), "cl": cl.tolist(), "dp": dp.tolist()}
    return out


# the runs of each size (python3 -m sph3d validate cylinder --size SIZE)
CYLINDER_SIZES = {
    "quick": {"re20_D10": {"Dn": 10, "umax": 0.3, "tend": 1.0}},
    "default": {"re20_D10": {"Dn": 10, "umax": 0.3, "tend": 6},
                "re100_D10": {"Dn": 10, "umax": 1.5, "tend": 8}},
    # D/dr = 20: about 40 min here
    "fine": {"re20_D20": {"Dn": 20, "umax": 0.3, "tend": 6}},
}
validate_cylinder = sized("cylinder", CYLINDER_SIZES, run_cylinder)


def plot_cylinder(res, path):
    plt = plots.pyplot()
    runs = res["runs"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for name, r in runs.items():
        s = r.get("series") or r.get("_series")
        if not s:
            continue
        axes[0].plot(s["t"], s["cd"], lw=1, label="%s, D/dr = %g" % (name, r["D_over_dr"]))
        axes[1].plot(s["t"], s["cl"], lw=1, label=name)
    for k, key in ((0, "cd"), (1, "cl")):
        lo, hi = REFERENCE["re20"][key][:2]
        axes[k].axhspan(lo, hi, color="k", alpha=0.2, label="2D-1 reference" if k == 0 else None)
    axes[0].set_ylabel("c_D")
    axes[1].set_ylabel("c_L")
    axes[1].set_xlabel("t (s)")
    axes[0].legend(fontsize=8)
    axes[0].set_title("Flow past a cylinder (Schaefer & Turek 1996), fix sph3d/open")
    plots.save(fig, path)
