"""The periodic hill (the paper's §7): examples/hill/in.hill against the
Eulerian reference computed by tools/hill_reference.py (OpenFOAM, committed
in examples/hill/reference/).

    /usr/bin/python3 -m sph3d validate hill --size quick|default|paper --json F --plot F

Figures, each from the SPH run's last tenth (the frames written there,
averaged; chosen before any run):
- stations: at the ten ERCOFTAC stations x/H, the fluid particles within dr of
  the station (all rows across the span) binned by height above the local wall
  in bins of dr; each particle's u/U_b against the reference interpolated to
  its own height, averaged over a bin (so the figure does not depend on where
  the particles sit in their bins: the first layer sits at a spacing from the
  wall, not at the first bin's centre; heights terrain-following, from the
  floor under each particle: station_bins); the RMS and the largest of the bins'
  differences; the spread across the span (the largest standard deviation
  over the span rows of a bin, in U_b); the profiles reported at the bins'
  mean particle heights;
- separation and reattachment on the lower wall (separation_xH,
  reattachment_xH): where the wall shear changes sign, as the reference's are.
  SPH has no fluid on the wall; its fluid next to the floor is read in two
  bands of distance along the floor's normal, 0-1.5 dr (the first layer, at
  about 1.05 dr) and 1.5-2.5 dr (the second, about 2.05 dr), each band's
  tangential velocity binned in x by dr; where each changes sign
  (near_floor; the first band's is separation_probe_xH, what this figure was
  until 2026-12-21), and the wall's from the straight line through the two,
  at distance 0 (extrapolate_to_wall). Near both points the reversed layer is
  thinner than a spacing, so one band alone reads a shorter bubble than the
  wall does; the reference's zero-velocity line next to the floor is straight
  within the estimator's budget (tests/test_hill.py).
  separation_halves_xH / reattachment_halves_xH: the same from each half of
  the last tenth's frames (the particle noise in them). Beside them: the
  reference's sign changes at the bands' mean distances (like with like;
  reference.json has them every 0.25 mm to 10 mm) and the same extrapolation
  made on the reference (reference.*_extrapolated_xH: the estimator's own
  error on a known field);
- bulk: the held mean velocity against its target over the second half, and
  the crest's bulk velocity (the flux through |x| < dr at the crest over 2.035 H)
  against U_b;
- steady_change: the change of the station profiles' differences from the
  reference (above) between the means of the first and the second half of the
  last tenth (RMS over a station's bins, largest over the stations), in U_b;
  against the reference so that particles moving between height bins do not
  read as a change of the flow (bins' u compared directly read 0.0126 U_b on
  the 1.5-mm run where this reads 0.0073: near the crest's wall, where the
  first bins' mean heights moved by 0.07-0.2 dr between the halves);
  steady_noise_floor: what that measure
  reads for a flow that does not change, from the frames' scatter (the frames:
  the tail dump's, every taildt, where the size has one; else every outdt);
  steady_change_frames: the largest bin
  change between the tenth's first and last single frames (the first
  definition: one frame carries the particle noise);
- roof_noslip_dr: where the velocity next to the roof extrapolates to zero,
  in dr above the roof (mean over the stations of a parabola through the six
  bins nearest it): 0 where the SPH wall's no-slip plane is the reference's;
- drag_over_reference: the total drag, the held force per unit mass over the
  last tenth (its outdt samples) times the fluid's volume (the particles'),
  over the reference's driving pressure gradient times its fluid area x span;
- field: the last tenth's mean u/U_b binned in (x, z) by dr (the picture's
  third panel: the recirculation).
"""

import json
from pathlib import Path

import numpy as np

from .. import dump, geometry, lammps_log, plots
from ..run import EXAMPLES, run_deck
from .hill_fields import (BANDS, H, STATIONS, UB, extrapolate_to_wall, floor_sums, layers_from_sums,
                          profile_change, reference_sign_change_at, roof_noslip, station_profiles,
                          steady_noise_floor, velocity_field)

REFERENCE = EXAMPLES / "hill" / "reference"
SIZES = {
    # quick: a smoke run of make test (the flow is not yet steady at 300 s);
    # default: dr = 2 mm (H/14), 1,500 s (about two viscous times H^2/nu... 1.9);
    # paper: dr = 1 mm, 16 mm span, 700 s (the paper's 50,000 iterations at its step)
    # taildt: the last tenth sampled every taildt (in.hill's tail dump) for its
    # averages; 2 s is about the time the bulk takes to move one 2-mm spacing,
    # so consecutive frames carry mostly fresh particle noise
    "quick": {"dr": 0.0035, "rows": 4, "tend": 300.0, "outdt": 10.0, "taildt": 5.0},
    "default": {"dr": 0.002, "rows": 4, "tend": 1500.0, "outdt": 25.0, "taildt": 2.0},
    "paper": {"dr": 0.001, "rows": 16, "tend": 700.0, "outdt": 10.0, "taildt": 1.0},
}


def id_sorted_frames(path):
    """The dump's frames as (step, rows sorted by id) in the dump's column order (id x y z vx vz ...)."""
    return [(fr["step"], dump.sorted_by_id(fr)["data"]) for fr in dump.frames(path)]


def reference():
    ref = json.loads((REFERENCE / "reference.json").read_text())
    prof = np.loadtxt(REFERENCE / ("profiles_%s.csv" % ref["reference_mesh"]), delimiter=",")
    return ref, prof


def hill_variables(size, extra=None):
    """The deck variables of a run at a size: extra may change dr (the span then
    stays the size's number of rows), span, tend, outdt and taildt too, and add others."""
    cfg = SIZES[size]
    extra = dict(extra or {})
    dr = float(extra.pop("dr", cfg["dr"]))
    span = float(extra.pop("span", cfg["rows"] * dr))
    tend = float(extra.pop("tend", cfg["tend"]))
    outdt = float(extra.pop("outdt", cfg["outdt"]))
    taildt = float(extra.pop("taildt", cfg["taildt"]))
    variables = {"dr": dr, "span": span, "tend": tend, "outdt": outdt, "taildt": taildt}
    variables.update(extra)
    return variables


def validate_hill(size, workdir, nprocs=2, extra=None):
    """Run the hill deck at a size (hill_variables) in workdir/hill_<size> and analyse it."""
    variables = hill_variables(size, extra)
    wd = Path(workdir) / ("hill_%s" % size)
    res = run_deck(EXAMPLES / "hill" / "in.hill", wd, nprocs=nprocs, tend=variables["tend"], variables=variables)
    return analyse_hill(wd, size, variables, nprocs, res["steps"], res["wall_s"], res["log"])


def reanalyse_hill(size, workdir, extra=None):
    """The figures of a run validate_hill(size, workdir, extra=extra) finished
    before (its folder kept): steps, ranks and run time from its log (LAMMPS's
    total wall time, which is what the run took less its start-up in Python)."""
    variables = hill_variables(size, extra)
    wd = Path(workdir) / ("hill_%s" % size)
    log = wd / "log.lammps"
    lp = lammps_log.loop(log)
    return analyse_hill(wd, size, variables, lp["ranks"], lp["steps"], lammps_log.total_wall_s(log), log)


def analyse_hill(wd, size, variables, nprocs, steps, wall_s, log):
    """The figures of a finished run of in.hill in wd (run with the deck
    variables `variables`: dr, span, outdt, taildt and any others)."""
    wd = Path(wd)
    dr, span = float(variables["dr"]), float(variables["span"])
    taildt = float(variables.get("taildt", 0.0))
    frames = id_sorted_frames(wd / "hill.dump")
    flow = np.loadtxt(wd / "hill.flow", ndmin=2)       # time, held mean, force, crest bulk (instantaneous)
    t_end = flow[-1, 0]
    # the dump and the flow file are written at the same sample times (fix sph3d/sample, outdt)
    if taildt > 0:
        # the dense tail (in.hill's tail dump, from 0.9 tend every taildt) instead of the outdt frames;
        # that dump also wrote the run's first step (LAMMPS writes step 0 of a dump's schedule): the
        # sample times are its last frames
        times = np.loadtxt(wd / "hill.tail", ndmin=2)[:, 0]
        sampled = id_sorted_frames(wd / "hill.tail.dump")[-len(times):]
    else:
        times, sampled = flow[:len(frames), 0], frames
    last = [f for f, t in zip(sampled, times) if t >= 0.9 * t_end - 1e-9]
    ref, rprof = reference()
    prof = station_profiles(last, dr, span, rprof)
    stations = []
    for s in STATIONS:
        p = prof[s]
        d = p["resid"][np.isfinite(p["resid"])]
        stations.append({"xH": s, "rms_over_Ub": float(np.sqrt(np.mean(d ** 2))), "max_over_Ub": float(np.abs(d).max()),
                         "span_spread_over_Ub": float(np.nanmax(p["spread"])) if np.isfinite(p["spread"]).any() else None,
                         "height_over_H": p["height"].tolist(), "u_over_Ub": p["u"].tolist()})
    # the floor's fluid in two bands: the first layer (within 1.5 dr) and the second (1.5-2.5 dr); the sign
    # changes of each band's tangential velocity, and the wall's from the straight line through the two
    # (each half of the last tenth's frames too: how far the particle noise moves the wall values; the
    # whole tenth's sums are the halves' added)
    nh = max(1, len(last) // 2)
    acc = [floor_sums(last[:nh], dr), floor_sums(last[nh:] or last, dr)]
    halves = []
    for a_ in acc:
        (s1, r1, _, d1), (s2, r2, _, d2) = layers_from_sums(a_, dr)
        halves.append([extrapolate_to_wall([(d1, s1), (d2, s2)]), extrapolate_to_wall([(d1, r1), (d2, r2)])])
    if not last[nh:]:    # one frame: both halves are it
        acc = acc[:1]
    layers = layers_from_sums(tuple(sum(v) for v in zip(*acc)), dr)
    (sep1, reat1, (xw, utw), probe_d), (sep2, reat2, (xw2, utw2), probe_d2) = layers
    sep = extrapolate_to_wall([(probe_d, sep1), (probe_d2, sep2)])
    reat = extrapolate_to_wall([(probe_d, reat1), (probe_d2, reat2)])
    # the reference seen the same ways: at the bands' mean distances (like with like), and the same
    # extrapolation from there (the estimator's own error on a known field)
    ref_at = [[reference_sign_change_at(ref, d, k) for d in (probe_d, probe_d2)] for k in (0, 1)]
    ref_extrap = [extrapolate_to_wall([(probe_d, ref_at[k][0]), (probe_d2, ref_at[k][1])]) for k in (0, 1)]
    roof = roof_noslip(prof, dr)
    # steady_change: the residuals' change between the mean profiles of the
    # first and the second half of the last tenth (RMS over a station's bins,
    # largest over the stations); steady_change_frames: the largest bin change
    # between its first and last frame (what was reported first; one frame
    # carries the particle noise); nh: the halves' split (above)
    steady = max(c[0] for c in profile_change(station_profiles(last[:nh], dr, span, rprof),
                                              station_profiles(last[nh:], dr, span, rprof)).values())
    noise = steady_noise_floor(last, nh, rprof, dr, span)
    steady_frames = max(c[1] for c in profile_change(station_profiles(last[:1], dr, span, rprof),
                                                     station_profiles(last[-1:], dr, span, rprof)).values())
    field = velocity_field(last, dr)
    half = flow[:, 0] >= 0.5 * t_end
    # the held mean's target: the flow file's fifth column (in.hill computes it from the particles), or
    # the deck variable of runs from before it
    umean_target = float(flow[-1, 4]) if flow.shape[1] > 4 else float(variables.get("umean", 1.2869e-3))
    # crest flux from the dumps: the fluid within dr of the crest, each particle its cell's volume
    qs = []
    for _, a in last:
        dx = np.mod(a[:, 1] + 0.5 * geometry.HILL_L, geometry.HILL_L) - 0.5 * geometry.HILL_L
        qs.append(a[np.abs(dx) < dr, 4].sum())
    dz = geometry.HILL_TOP / int(np.floor(geometry.HILL_TOP / dr + 0.5))    # the fluid cells' height (hill_scene)
    crest = float(np.mean(qs)) * dr * dr * dz / (2 * dr * span * (geometry.HILL_TOP - H)) / UB
    natoms = len(frames[0][1])
    # the total drag: the held force per unit mass times the fluid's mass, against the reference's pressure
    # gradient times its fluid's mass (per unit rho: the particles' volume, the reference's area x span)
    tenth = flow[:, 0] >= 0.9 * t_end - 1e-9
    drag = None
    if ref.get("pressure_gradient"):
        drag = float(np.mean(flow[tenth, 2]) * natoms * dr * dr * dz / (ref["pressure_gradient"] * ref["fluid_area_m2"] * span))
    out = {"case": "hill", "size": size, "dr": dr, "span": span, "particles": None, "fluid_particles": natoms,
           "steps": steps, "ranks": nprocs, "wall_s": wall_s, "tend": float(t_end),
           "options": variables, "stations": stations,
           "separation_xH": sep, "reattachment_xH": reat,
           "separation_probe_xH": sep1, "reattachment_probe_xH": reat1,
           "separation_halves_xH": [h[0] for h in halves], "reattachment_halves_xH": [h[1] for h in halves],
           "near_floor": [{"band_dr": list(b), "mean_distance_mm": None if d is None else d * 1e3,
                           "separation_xH": sp, "reattachment_xH": rt}
                          for b, (sp, rt, _, d) in zip(BANDS, layers)],
           "bulk_error": float(np.mean(flow[half, 1]) / umean_target - 1.0),
           "bulk_error_max": float(np.abs(flow[half, 1] / umean_target - 1.0).max()),
           "crest_bulk_over_Ub": crest, "steady_change": steady, "steady_change_frames": steady_frames,
           "steady_noise_floor": noise, "roof_noslip_dr": roof, "drag_over_reference": drag,
           "station_rms_mean_over_Ub": float(np.mean([st["rms_over_Ub"] for st in stations])),
           "station_rms_max_over_Ub": float(max(st["rms_over_Ub"] for st in stations)),
           "field": field,
           "lost": natoms - min(len(a) for _, a in frames),
           "reference": {"separation_xH": ref["separation_xH"], "reattachment_xH": ref["reattachment_xH"],
                         "mesh": ref["reference_mesh"], "solver": ref["solver"],
                         "mesh_difference_max_over_Ub": ref.get("mesh_difference_max_over_Ub"),
                         "pressure_gradient": ref.get("pressure_gradient"),
                         "probe_height_mm": None if probe_d is None else probe_d * 1e3,
                         "separation_at_probe_height_xH": ref_at[0][0],
                         "reattachment_at_probe_height_xH": ref_at[1][0],
                         "second_layer_height_mm": None if probe_d2 is None else probe_d2 * 1e3,
                         "separation_at_second_layer_xH": ref_at[0][1],
                         "reattachment_at_second_layer_xH": ref_at[1][1],
                         "separation_extrapolated_xH": ref_extrap[0],
                         "reattachment_extrapolated_xH": ref_extrap[1]},
           "wall_velocity": {"x_over_H": xw.tolist(), "ut_over_Ub": utw.tolist(),
                             "second_x_over_H": xw2.tolist(), "second_ut_over_Ub": utw2.tolist()},
           "averaged_frames": len(last)}
    out["particles"] = lammps_log.atoms_read(log)
    return out


def plot_hill(res, path):
    plt = plots.pyplot()
    ref, rprof = reference()
    fig, ax = plt.subplots(3, 1, figsize=(12, 11.5))
    x = np.linspace(0, geometry.HILL_L, 1000)
    a = ax[0]
    a.fill_between(x / H, 0, geometry.hill_floor(x) / H, color="0.8")
    a.axhline(geometry.HILL_TOP / H, color="0.3")
    scale = 0.8    # one U_b drawn as 0.8 H
    for st in res["stations"]:
        s = st["xH"]
        zw = float(geometry.hill_floor(s * H)) / H
        rr = rprof[rprof[:, 0] == s]
        a.plot(s + scale * rr[:, 2], zw + rr[:, 1], "k-", lw=1)
        a.plot(s + scale * np.array(st["u_over_Ub"]), zw + np.array(st["height_over_H"]), "C0.", ms=3)
        a.axvline(s, color="0.85", lw=0.5, zorder=0)
    a.set_aspect("equal")
    a.set_xlabel("x/H")
    a.set_ylabel("z/H")
    a.set_title("u/U_b at the stations (one U_b = %.1f H): SPH3D dr = %g m (dots), OpenFOAM %s (lines); "
                "separation %s / %.2f H, reattachment %s / %.2f H" % (
                    scale, res["dr"], ref["reference_mesh"],
                    "-" if res["separation_xH"] is None else "%.2f" % res["separation_xH"], ref["separation_xH"],
                    "-" if res["reattachment_xH"] is None else "%.2f" % res["reattachment_xH"],
                    ref["reattachment_xH"]), fontsize=8)
    w = res["wall_velocity"]
    ax[1].plot(w["x_over_H"], w["ut_over_Ub"], "C0-", lw=1, label="SPH3D, fluid within 1.5 dr of the floor")
    if "second_x_over_H" in w:
        ax[1].plot(w["second_x_over_H"], w["second_ut_over_Ub"], "C1-", lw=1,
                   label="SPH3D, fluid 1.5-2.5 dr off the floor")
    for v in (res["separation_xH"], res["reattachment_xH"]):
        if v is not None:
            ax[1].axvline(v, color="C0", ls=":", lw=1)
    ax[1].axhline(0, color="k", lw=0.5)
    for v, c in ((ref["separation_xH"], "k"), (ref["reattachment_xH"], "k")):
        ax[1].axvline(v, color=c, ls="--", lw=0.8)
    ax[1].set_xlabel("x/H")
    ax[1].set_ylabel("tangential velocity / U_b")
    ax[1].legend(fontsize=8)
    ax[1].set_title("near-wall velocity on the floor (dashed: the reference's separation and reattachment at the "
                    "wall; dotted: SPH3D's, the two bands' sign changes extrapolated to the wall)", fontsize=9)
    f = res.get("field")
    if f:
        u = np.array([[np.nan if v is None else v for v in row] for row in f["u_over_Ub"]], dtype=float)
        xh, zh = np.array(f["x_over_H"]), np.array(f["z_over_H"])
        im = ax[2].pcolormesh(xh, zh, u, cmap="RdBu_r", vmin=-1.6, vmax=1.6, shading="nearest")
        ax[2].contour(xh, zh, np.nan_to_num(u, nan=1.0), levels=[0.0], colors="k", linewidths=0.8)
        ax[2].fill_between(x / H, 0, geometry.hill_floor(x) / H, color="0.8")
        ax[2].set_aspect("equal")
        ax[2].set_xlabel("x/H")
        ax[2].set_ylabel("z/H")
        ax[2].set_title("u/U_b, the last tenth's mean binned by dr (black: u = 0, the recirculation's edge)",
                        fontsize=9)
        fig.colorbar(im, ax=ax[2], shrink=0.6)
    plots.save(fig, path)
