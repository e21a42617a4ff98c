"""The periodic hill: the deck's quick run (examples/hill, dr = H/8, 300 s,
real lmp on 2 ranks) and the committed Eulerian reference.

- The quick run holds the flow rate: the fluid's mean velocity over the second
  half within 0.5 % of its target (the issue's budget), and loses no particle.
  It is not steady yet (a third of a viscous time H^2/nu): its profiles are
  not compared here (the 3.5-mm run to 1,500 s below is).
- The reference files parse, and the separation and reattachment points
  recomputed from the committed wall-velocity file (where the first cell's
  tangential velocity changes sign) are the recorded ones; the two finest
  meshes' recorded points agree to 0.05 H; the recorded driving pressure
  gradients of the two meshes agree to 0.1 % (the profiles' 0.16 % budget);
  its separation and reattachment seen from heights off the floor make a
  bubble that shortens with the height; the separation and reattachment
  extrapolated to the wall from where SPH's two near-floor bands sit read the
  reference's own wall values (the estimator's error on a known field).
- The near-floor bands on synthetic particles whose zero-velocity line is
  straight give back its wall point.
- The analysis on synthetic frames (no run): particles carrying exactly the
  reference's u at random heights read a station error of 0 (each against
  the reference at its own height: against the bins' centres the same
  particles read the profile's slope times their offset), and a change of 0
  between halves whose particles sit at different heights; a linear profile
  with its zero 0.5 dr above the roof reads roof_noslip_dr = 0.5 (to 0.02:
  the parabola's fit of a straight line is exact but for round-off and the
  bins' mean heights).
"""

import itertools
import json

import numpy as np

from conftest import ROOT

REF = ROOT / "examples" / "hill" / "reference"


def test_reference_files_agree_with_their_record():
    ref = json.loads((REF / "reference.json").read_text())
    mesh = ref["reference_mesh"]
    prof = np.loadtxt(REF / ("profiles_%s.csv" % mesh), delimiter=",")
    assert sorted(set(prof[:, 0])) == [0.05, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    assert np.all(np.isfinite(prof))
    w = np.loadtxt(REF / ("wall_%s.csv" % mesh), delimiter=",")
    x, ut = w[:, 0], w[:, 1]
    i = next(k for k in range(len(x) - 1) if x[k] < 4.5 and ut[k] > 0 >= ut[k + 1])
    sep = x[i] + (x[i + 1] - x[i]) * ut[i] / (ut[i] - ut[i + 1])
    j = next(k for k in range(i + 1, len(x) - 1) if ut[k] < 0 <= ut[k + 1])
    reat = x[j] + (x[j + 1] - x[j]) * ut[j] / (ut[j] - ut[j + 1])
    assert abs(sep - ref["separation_xH"]) < 1e-6 and abs(reat - ref["reattachment_xH"]) < 1e-6
    meshes = list(ref["meshes"])
    a, b = ref["meshes"][meshes[-2]], ref["meshes"][meshes[-1]]
    assert abs(a["separation_xH"] - b["separation_xH"]) < 0.05
    assert abs(a["reattachment_xH"] - b["reattachment_xH"]) < 0.05
    assert all(m["converged"] for m in ref["meshes"].values())


def test_reference_pressure_gradients_agree():
    ref = json.loads((REF / "reference.json").read_text())
    g = [m["pressure_gradient"] for m in ref["meshes"].values()]
    assert all(x > 0 for x in g) and abs(g[0] / g[1] - 1) < 1e-3
    assert ref["pressure_gradient"] == ref["meshes"][ref["reference_mesh"]]["pressure_gradient"]


def test_reference_bubble_seen_from_above_is_shorter():
    """The reference's sign changes a distance d off the floor (what a probe at
    that height reads): the separation moves downstream and the reattachment
    upstream as d grows (the reversed layer thins towards both points), from
    the wall's values."""
    ref = json.loads((REF / "reference.json").read_text())
    at = ref["sign_changes_at_height_mm"]
    hs = sorted(at, key=float)
    sep = [ref["separation_xH"]] + [at[h][0] for h in hs]
    reat = [ref["reattachment_xH"]] + [at[h][1] for h in hs]
    assert all(b > a for a, b in zip(sep, sep[1:])), sep
    assert all(b < a for a, b in zip(reat, reat[1:])), reat


def synthetic_frames(rprof, dr, span, seed, profile=None, hmin=0.0):
    """Frames of particles at the ten stations (within dr in x), at random
    heights, carrying u = profile(s, h/H) (default: the reference's) of a
    flow that follows the walls: a particle's fraction of the gap between the
    floor under it and the roof is that of the height h at the station; h at
    least hmin (m)."""
    from sph3d import geometry as g
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    rng = np.random.default_rng(seed)
    rows = []
    for s in hf.STATIONS:
        zw = float(g.hill_floor(s * hf.H))
        n = 4000
        rr = rprof[rprof[:, 0] == s]                      # within the reference's heights
        hz = rng.uniform(max(rr[0, 1] * hf.H, hmin), rr[-1, 1] * hf.H, n)
        x = s * hf.H + rng.uniform(-0.9 * dr, 0.9 * dr, n)
        u = (hf.reference_at(rprof, s, hz / hf.H) if profile is None else profile(s, hz / hf.H)) * hf.UB
        f = g.hill_floor(np.mod(x, g.HILL_L))
        z = f + hz * (g.HILL_TOP - f) / (g.HILL_TOP - zw)
        rows.append(np.c_[np.zeros(n), np.mod(x, g.HILL_L), rng.uniform(0, span, n), z, u, np.zeros(n)])
    a = np.vstack(rows)
    a[:, 0] = np.arange(1, len(a) + 1)
    return [(0, a)]


def test_station_error_is_taken_at_each_particles_height():
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    _, rprof = hl.reference()
    dr, span = 0.002, 0.008
    prof = hf.station_profiles(synthetic_frames(rprof, dr, span, 1), dr, span, rprof)
    for s in hf.STATIONS:
        r = prof[s]["resid"]
        assert np.all(np.abs(r[np.isfinite(r)]) < 1e-12), s
    # against the bins' centres the same particles would read an error: the check can fail
    p = prof[0.05]
    centre = (p["bin"] + 0.5) * dr / hf.H
    assert np.nanmax(np.abs(p["u"] - hf.reference_at(rprof, 0.05, centre))) > 0.01
    # two halves with their particles at other heights: no change
    other = hf.station_profiles(synthetic_frames(rprof, dr, span, 2), dr, span, rprof)
    assert max(c[0] for c in hf.profile_change(prof, other).values()) < 1e-12


def test_station_heights_follow_the_floor_under_each_particle():
    """On the sloped stations (x/H = 0.5, 1, 8: slope about 0.78) a
    particle dr from the station has its floor up to 0.78 dr from the
    station's. With the particles a spacing or more off the floor under them
    (as SPH's are), heights from the station's floor put only those downhill
    of it into the first bin, at a height below their own: on the lee's
    crest side (x/H = 0.5) and the windward face (x/H = 8), where the
    reference's flow next to the floor is forward, that bin reads the
    reference's own flow too fast (3.4 and 3.7 % of U_b here; asserted: more
    than 1 %, a third of the 3 % target, so the difference is material).
    Heights from the floor under each particle read it exactly.
    Flat stations: the two heights are the same."""
    from sph3d import geometry as g
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    _, rprof = hl.reference()
    dr, span = 0.002, 0.008
    frames = synthetic_frames(rprof, dr, span, 4, hmin=dr)
    prof = hf.station_profiles(frames, dr, span, rprof)
    a = frames[0][1]
    for s in hf.STATIONS:
        zw = float(g.hill_floor(s * hf.H))
        nb = int(np.ceil((g.HILL_TOP - zw) / dr))
        m, hgt, k = hf.station_bins(a, s * hf.H, zw, nb, dr)
        plain = a[m, 3] - zw                       # from the station's floor
        res = a[m, 4] / hf.UB - hf.reference_at(rprof, s, plain / hf.H)
        first = (plain < dr) & np.isfinite(res)
        r = prof[s]["resid"]
        assert np.all(np.abs(r[np.isfinite(r)]) < 1e-12), s
        if s in (0.5, 8.0):                        # (x/H = 1, sloped too: under the reversed flow, the sign turns)
            assert res[first].mean() > 0.01, (s, res[first].mean())
        elif s not in (0.05, 1.0):                 # x/H = 0.05: flat to 3.19 mm from the crest, the window 3.4
            assert np.allclose(hgt, plain, rtol=0, atol=1e-15), s


def test_roof_noslip_reads_the_plane_of_a_linear_profile():
    from sph3d import geometry as g
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    _, rprof = hl.reference()
    dr, span = 0.002, 0.008

    def slipping(s, hz):    # u/U_b = 0.07 (d/dr + 0.5), d the distance below the roof
        gap = (g.HILL_TOP - float(g.hill_floor(s * hf.H))) / hf.H
        return 0.07 * ((gap - hz) * hf.H / dr + 0.5)
    prof = hf.station_profiles(synthetic_frames(rprof, dr, span, 3, slipping), dr, span)
    assert abs(hf.roof_noslip(prof, dr) - 0.5) < 0.02


def test_floor_layers_extrapolate_a_straight_zero_line_to_the_wall():
    """Particles over the flat floor (x/H 2.2-6.8) in the two bands that the
    analysis reads (0-1.5 dr and 1.5-2.5 dr off the floor), carrying a
    tangential velocity linear in x and in the distance d, whose zero lies on
    the straight lines x = xs + 2 d (separation, upstream half) and
    x = xr - 3 d (reattachment): each band reads the sign change at its own
    mean distance, and the line through the two reads the wall's xs and xr.
    Tolerance 0.01 H, a tenth of the separation target's 0.1 H; what it
    allows for: the bands' mean distances in an x bin scatter about the band's
    (about 600 uniform particles a bin and band: 0.012 dr, times the slopes
    2-3, 0.001 H). The first band alone reads 2 d1 = 0.16 H off: the check
    can fail."""
    from sph3d import geometry as g
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    dr = 0.002
    xs, xr = 3.0 * hf.H, 6.0 * hf.H
    rng = np.random.default_rng(7)
    n = 100000
    x = rng.uniform(2.2 * hf.H, 6.8 * hf.H, n)
    d = rng.uniform(0.0, 2.5 * dr, n)
    assert np.all(g.hill_floor(np.r_[2.2, 6.8] * hf.H) == 0.0)
    u = np.where(x < 4.5 * hf.H, (xs + 2.0 * d) - x, x - (xr - 3.0 * d)) * 1e-2
    a = np.c_[np.arange(1, n + 1), x, np.zeros(n), d, u, np.zeros(n)]
    (s1, r1, _, d1), (s2, r2, _, d2) = hf.floor_layers([(0, a)], dr)
    assert abs(d1 - 0.75 * dr) < 0.01 * dr and abs(d2 - 2.0 * dr) < 0.01 * dr
    assert abs(s1 - (xs + 2.0 * d1) / hf.H) < 0.01 and abs(r2 - (xr - 3.0 * d2) / hf.H) < 0.01
    assert abs(hf.extrapolate_to_wall([(d1, s1), (d2, s2)]) - xs / hf.H) < 0.01
    assert abs(hf.extrapolate_to_wall([(d1, r1), (d2, r2)]) - xr / hf.H) < 0.01
    assert abs(s1 - xs / hf.H) > 0.1


def test_wall_extrapolation_on_the_reference_reads_its_wall_values():
    """The same estimator on the reference's own field: its sign changes seen
    where SPH's two bands sit (their mean distances 1.05 and 2.05 dr on the
    2-mm run of the hill's scene, 1.11 and 1.94 dr with its former clearance
    of a spacing), extrapolated to the wall, for dr = 1 to
    2.52 mm, read the wall's separation within 0.033 H and reattachment
    within 0.1 H: a third of the targets' 0.1 and 0.3 H, since the
    estimator's own error must be small against what it judges. The zero line
    bends away from the wall (at dr = 3.5 mm the bands' 3.9 and 6.8 mm read
    the reattachment 0.12 H late, docs/validation), so this fails where the
    bands sit too high. A band alone reads worse: the check can fail."""
    from sph3d.cases import hill as hl
    from sph3d.cases import hill_fields as hf
    ref, _ = hl.reference()
    for dr, bands in itertools.product((1.0e-3, 1.5e-3, 2.0e-3, 2.52e-3), ((1.05, 2.05), (1.11, 1.94))):
        for k, tol in ((0, 0.1 / 3), (1, 0.3 / 3)):
            pts = [(f * dr, hf.reference_sign_change_at(ref, f * dr, k)) for f in bands]
            assert None not in (pts[0][1], pts[1][1]), dr
            wall = (ref["separation_xH"], ref["reattachment_xH"])[k]
            assert abs(hf.extrapolate_to_wall(pts) - wall) < tol, (dr, k, pts)
            assert abs(pts[0][1] - wall) > abs(hf.extrapolate_to_wall(pts) - wall), (dr, k)


def test_hill_quick_holds_the_flow_rate(tmp_path):
    from test_validate import validate
    res, _ = validate("hill", tmp_path, "--np", "2")
    assert abs(res["bulk_error"]) < 0.005 and res["bulk_error_max"] < 0.005
    assert res["lost"] == 0
    assert res["tend"] >= 300.0 - 1e-6
    for key in ("case", "size", "particles", "steps", "ranks", "wall_s", "stations", "separation_xH",
                "reattachment_xH", "bulk_error", "steady_change", "reference", "roof_noslip_dr",
                "drag_over_reference"):
        assert key in res, key
    assert [s["xH"] for s in res["stations"]] == [0.05, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    assert res["reference"]["separation_xH"] is not None


def test_hill_at_3p5mm_within_the_convergence_budget(tmp_path):
    """The periodic hill at dr = 3.5 mm (H/8), 1,500 s, in.hill's defaults otherwise, on 2 ranks (about two
    minutes): the coarsest row of the convergence table (docs/validation/hill.md, hill/scan.json), run again.
    Its bounds are that table's error budget at this dr:
    - the stations' mean RMS against the reference at most the row's own (the discretisation error at H/8)
      plus twice the row's steady change: at 1,500 s the flow still changes by that much between the halves
      of its last tenth, so a run that differs by round-off (another host or rank count) may land anywhere
      within it;
    - separation and reattachment within the targets (0.1 H, 0.3 H) widened by the estimator's own bias at
      this dr (the same estimator on the reference's field, the table's column);
    - the flow rate held (0.5 %), nothing lost.
    A wrong viscosity, a slipping wall or a broken flow-rate forcing moves the stations by several times
    the budget (the table's rows of other options)."""
    from sph3d.cases.hill import validate_hill
    scan = json.loads((ROOT / "docs" / "validation" / "hill" / "scan.json").read_text())
    idx = json.loads((ROOT / "docs" / "results.json").read_text())
    row = scan["dr 3.5 mm" + idx["hill_rows_suffix"]]
    res = validate_hill("default", tmp_path, nprocs=2, extra={"dr": 0.0035})
    ref = res["reference"]
    print("stations %.4f (row %.4f), separation %.3f, reattachment %.3f (ref. %.3f / %.3f)" % (
        res["station_rms_mean_over_Ub"], row["station_rms_mean_over_Ub"], res["separation_xH"],
        res["reattachment_xH"], ref["separation_xH"], ref["reattachment_xH"]))
    assert res["particles"] == row["particles"] and res["lost"] == 0
    assert abs(res["bulk_error"]) < 0.005
    assert res["station_rms_mean_over_Ub"] <= row["station_rms_mean_over_Ub"] + 2 * row["steady_change"]
    bias_sep = abs(ref["separation_extrapolated_xH"] - ref["separation_xH"])
    bias_re = abs(ref["reattachment_extrapolated_xH"] - ref["reattachment_xH"])
    assert abs(res["separation_xH"] - ref["separation_xH"]) <= 0.1 + bias_sep
    assert abs(res["reattachment_xH"] - ref["reattachment_xH"]) <= 0.3 + bias_re
