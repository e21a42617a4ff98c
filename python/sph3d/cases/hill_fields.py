"""The periodic hill's estimators (cases/hill.py's figures, described in its
docstring): station profiles binned by height above the local wall against the
reference, the roof's no-slip plane, the steady-state change and its noise
floor, the binned velocity field and its first bubble, the near-floor bands and
their sign changes extrapolated to the wall. Functions of frames (step, rows
sorted by id: id x y z vx vz ...) and numbers only; no runs, no files."""

import numpy as np

from .. import geometry

H = geometry.HILL_H
UB = 1.785e-3    # the reference's bulk velocity (m/s)
STATIONS = (0.05, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)    # the ERCOFTAC stations, x/H


def station_bins(a, xs, zw, nb, dr):
    """A frame's particles within dr of the station at x = xs (periodic in x):
    their mask, their heights carried to the station's vertical (m above its
    wall at zw) and their bins of dr in that height (nb bins).

    The height is terrain-following: a particle at x, z keeps its fraction of
    the gap between the floor under it, f(x), and the roof,
    (z - f(x)) / (roof - f(x)), at the station. Where the floor slopes (x/H =
    0.5, 1 and 8: slope -0.76, -0.78, +0.78) the floor under a particle dr
    from the station lies up to 0.78 dr from the station's; measured from the
    station's floor, a particle downhill of it reads as nearer the wall than it
    is, and the first bins collect those (they reach them first), faster than
    the reference at the height they are binned at. Where the floor is flat
    (x/H = 0.05, 2 ... 7) this is z - zw, as before."""
    x = np.mod(a[:, 1], geometry.HILL_L)
    dx = np.mod(x - xs + 0.5 * geometry.HILL_L, geometry.HILL_L) - 0.5 * geometry.HILL_L
    m = np.abs(dx) < dr
    f = geometry.hill_floor(x[m])
    hgt = (a[m, 3] - f) / (geometry.HILL_TOP - f) * (geometry.HILL_TOP - zw)
    return m, hgt, np.clip((hgt / dr).astype(int), 0, nb - 1)


def reference_at(rprof, s, hz):
    """The reference's u/U_b at station s and heights hz/H above its wall
    (linear in height; NaN outside its range)."""
    rr = rprof[rprof[:, 0] == s]
    return np.where((hz >= rr[0, 1]) & (hz <= rr[-1, 1]), np.interp(hz, rr[:, 1], rr[:, 2]), np.nan)


def station_profiles(frames, dr, span, rprof=None):
    """u/U_b binned by height above the wall at each station, {xH: dict}:
    ``bin`` (the bins' indices), ``height`` (the mean height/H of the bin's
    particles: a bin's particles do not sit at its centre, the first layer
    least of all), ``u`` (the bin's mean), ``spread`` (the largest standard
    deviation over the span rows) and, with the reference's profiles rprof,
    ``resid``: the bin's mean of u - u_ref(h) over its particles, each
    against the reference at its own height (NaN where a particle lies
    outside the reference's range), so that particles moving between bins
    do not read as a change of the flow."""
    out = {}
    rows = max(1, int(round(span / dr)))
    for s in STATIONS:
        xs = s * H
        zw = float(geometry.hill_floor(xs))
        nb = int(np.ceil((geometry.HILL_TOP - zw) / dr))
        sums, hsum, rsum, cnt, rcnt = (np.zeros(nb) for _ in range(5))
        rowsum = np.zeros((nb, rows))
        rowcnt = np.zeros((nb, rows))
        for _, a in frames:
            m, hgt, k = station_bins(a, xs, zw, nb, dr)
            r = np.clip((a[m, 2] / dr).astype(int), 0, rows - 1)
            hp = hgt / H
            np.add.at(sums, k, a[m, 4])
            np.add.at(hsum, k, hp)
            np.add.at(cnt, k, 1)
            np.add.at(rowsum, (k, r), a[m, 4])
            np.add.at(rowcnt, (k, r), 1)
            if rprof is not None:
                res = a[m, 4] / UB - reference_at(rprof, s, hp)
                ok = np.isfinite(res)
                np.add.at(rsum, k[ok], res[ok])
                np.add.at(rcnt, k[ok], 1)
        ok = cnt > 0
        with np.errstate(invalid="ignore", divide="ignore"):
            rm = rowsum / rowcnt / UB
            resid = np.where(rcnt > 0, rsum / rcnt, np.nan)
        rv = np.where(rowcnt > 0, rm, np.nan)
        spread = np.full(nb, np.nan)
        two = np.sum(rowcnt > 0, axis=1) >= 2          # a spread needs two rows
        if two.any():
            spread[two] = np.nanstd(rv[two], axis=1)
        spread = spread[ok]
        out[s] = {"bin": np.flatnonzero(ok), "height": hsum[ok] / cnt[ok], "u": sums[ok] / cnt[ok] / UB,
                  "spread": spread, "resid": resid[ok]}
    return out


def roof_noslip(prof, dr, nfit=6):
    """Where the velocity next to the roof extrapolates to zero: at each
    station, a parabola through the nfit bins nearest the roof (at their mean
    heights), its zero nearest the roof, as a height above the roof in dr (0:
    the no-slip plane on the roof, as the reference has it; > 0: above it, the
    fluid slipping along the roof); the mean over the stations. (On the
    1.5-mm run with the wall layers half a spacing above the roof: 0.64, the
    stations 0.59-0.72; straight lines through the nearest 2, 3, 4 bins:
    0.77, 0.71, 0.74.)"""
    out = []
    for s in STATIONS:
        p = prof[s]
        if len(p["height"]) < nfit:
            continue
        gap = (geometry.HILL_TOP - float(geometry.hill_floor(s * H))) / H
        d = (gap - p["height"][-nfit:]) * H / dr          # distance below the roof, in dr
        r = np.roots(np.polyfit(d, p["u"][-nfit:], 2))
        r = r[np.isreal(r)].real
        if len(r):
            out.append(-r[np.argmin(np.abs(r))])
    return float(np.mean(out)) if out else None


def profile_change(a, b):
    """Per station, (RMS, largest) over the bins both profiles have of the
    change of their residuals (station_profiles with the reference), in U_b."""
    out = {}
    for s in STATIONS:
        common, ia, ib = np.intersect1d(a[s]["bin"], b[s]["bin"], return_indices=True)
        d = a[s]["resid"][ia] - b[s]["resid"][ib]
        d = d[np.isfinite(d)]
        out[s] = (float(np.sqrt(np.mean(d ** 2))), float(np.abs(d).max())) if len(d) else (0.0, 0.0)
    return out


def steady_noise_floor(frames, nh, rprof, dr, span):
    """What steady_change would read for a flow that does not change at all:
    from the scatter of each station bin's residual over the single frames
    (s^2, the sample variance across frames), the RMS difference of the two
    halves' means is sqrt(s^2 (1/nh + 1/(n - nh))) if the frames are
    independent (consecutive frames that share noise make the true floor
    higher); RMS over a station's bins, largest over the stations, in U_b.
    None with < 4 frames."""
    n = len(frames)
    if n < 4:
        return None
    per_frame = [station_profiles([f], dr, span, rprof) for f in frames]
    worst = 0.0
    for s in STATIONS:
        nb = int(np.ceil((geometry.HILL_TOP - float(geometry.hill_floor(s * H))) / dr))
        per = np.full((n, nb), np.nan)
        for j, p in enumerate(per_frame):
            per[j, p[s]["bin"]] = p[s]["resid"]
        ok = np.all(np.isfinite(per), axis=0)
        if not ok.any():
            continue
        var = np.var(per[:, ok], axis=0, ddof=1)
        worst = max(worst, float(np.sqrt(np.mean(var * (1.0 / nh + 1.0 / (n - nh))))))
    return worst


def velocity_field(frames, dr):
    """The mean u/U_b of the frames binned in (x, z) by cells of dr (averaged
    over the span): {"x_over_H", "z_over_H", "u_over_Ub" (nz x nx, NaN where empty)}."""
    nx = int(round(geometry.HILL_L / dr))
    nz = int(np.ceil(geometry.HILL_TOP / dr))
    sums = np.zeros((nz, nx))
    cnt = np.zeros((nz, nx))
    for _, a in frames:
        i = np.clip((np.mod(a[:, 1], geometry.HILL_L) / dr).astype(int), 0, nx - 1)
        k = np.clip((a[:, 3] / dr).astype(int), 0, nz - 1)
        np.add.at(sums, (k, i), a[:, 4])
        np.add.at(cnt, (k, i), 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = np.where(cnt > 0, sums / cnt / UB, np.nan)
    return {"x_over_H": ((np.arange(nx) + 0.5) * dr / H).tolist(), "z_over_H": ((np.arange(nz) + 0.5) * dr / H).tolist(),
            "u_over_Ub": [[None if not np.isfinite(v) else round(float(v), 5) for v in row] for row in u]}


def first_bubble(x, v):
    """Separation and reattachment (x, same units) of a near-wall velocity v
    sampled at increasing x over a period: the first + to - change in the
    first half period, then the first - to + after it (linear between
    samples); None where there is none. The SPH's and the reference's
    (tools/hill_reference.py) both."""
    sep = reat = None
    for i in range(len(x) - 1):
        if sep is None and x[i] < 0.5 * geometry.HILL_L and v[i] > 0 >= v[i + 1]:
            sep = x[i] + (x[i + 1] - x[i]) * v[i] / (v[i] - v[i + 1])
        elif sep is not None and reat is None and v[i] < 0 <= v[i + 1]:
            reat = x[i] + (x[i + 1] - x[i]) * v[i] / (v[i] - v[i + 1])
    return sep, reat


BANDS = ((0.0, 1.5), (1.5, 2.5))    # the near-floor bands, in dr from the floor


def floor_layers(frames, dr, bands=BANDS):
    """The fluid near the floor in bands of distance from it (along its normal,
    in dr), each band's tangential velocity binned in x by dr: a list of
    (separation x/H, reattachment x/H, (x/H, u_t/U_b), the band's mean distance m)
    per band (None where a band has no sign change or no particle)."""
    return layers_from_sums(floor_sums(frames, dr, bands), dr)


def floor_sums(frames, dr, bands=BANDS):
    """floor_layers' sums over the frames, per band: (u_t summed per x bin of
    dr, the counts, the distances summed, their count); sums of two sets of
    frames add up to those of both."""
    floor = geometry.Profile.from_function(geometry.hill_floor, 0.0, geometry.HILL_L, periodic=True)
    nb = int(round(geometry.HILL_L / dr))
    top_d = max(b[1] for b in bands)
    sums = np.zeros((len(bands), nb))
    cnt = np.zeros((len(bands), nb))
    dsum, dcnt = np.zeros(len(bands)), np.zeros(len(bands))
    offsets = np.linspace(-top_d * dr, top_d * dr, int(np.ceil(8 * top_d)) + 1)
    for _, a in frames:
        x = np.mod(a[:, 1], geometry.HILL_L)
        # only the points that can be within top_d dr of the floor get the exact distance: one within it has
        # its nearest wall point within top_d dr in x, so it lies less than top_d dr above the floor's highest
        # point there (sampled every dr/4 at most, plus dr/4 for the floor's rise between samples: its slope is < 1)
        top = geometry.hill_floor(np.mod(x[:, None] + offsets, geometry.HILL_L)).max(axis=1)
        cand = np.flatnonzero(a[:, 3] - top < (top_d + 0.25) * dr)
        dist = floor.distance(x[cand], a[cand, 3])
        xc_ = x[cand]
        slope = np.gradient(geometry.hill_floor(np.r_[xc_ - 1e-5, xc_ + 1e-5]).reshape(2, -1), axis=0)[0] / 2e-5 \
            if len(xc_) else np.zeros(0)
        ut = (a[cand, 4] + a[cand, 5] * slope) / np.sqrt(1 + slope ** 2)
        k = np.clip((xc_ / dr).astype(int), 0, nb - 1)
        for j, (lo, hi) in enumerate(bands):
            m = (dist >= lo * dr) & (dist < hi * dr)
            np.add.at(sums[j], k[m], ut[m])
            np.add.at(cnt[j], k[m], 1)
            dsum[j] += float(dist[m].sum())
            dcnt[j] += int(m.sum())
    return sums, cnt, dsum, dcnt


def layers_from_sums(acc, dr):
    """floor_layers from floor_sums' sums."""
    sums, cnt, dsum, dcnt = acc
    out = []
    xc = (np.arange(sums.shape[1]) + 0.5) * dr
    for j in range(len(sums)):
        ok = cnt[j] > 0
        xj, uj = xc[ok], sums[j][ok] / cnt[j][ok]
        sep, reat = first_bubble(xj, uj)
        out.append(((None if sep is None else sep / H), (None if reat is None else reat / H), (xj / H, uj / UB),
                    (dsum[j] / dcnt[j] if dcnt[j] else None)))
    return out


def extrapolate_to_wall(points):
    """The x of a sign change at the wall (distance 0) from the same sign
    change seen at two distances [(d1, x1), (d2, x2)]: the straight line through
    them (the zero-velocity line next to the wall), at d = 0; None where either
    is missing. On the reference's field, from SPH's band distances (1.05-1.11
    and 1.94-2.05 dr), it reads the wall's separation within 0.013 H and
    reattachment within 0.056 H for dr <= 2.52 mm (0.03 and 0.12 H at 3.5 mm,
    where the bands reach 7 mm and the line bends; tests/test_hill.py)."""
    (d1, x1), (d2, x2) = points
    if None in (d1, x1, d2, x2) or d2 == d1:
        return None
    return x1 - d1 * (x2 - x1) / (d2 - d1)


def reference_sign_change_at(ref, d, k):
    """The reference's separation (k = 0) or reattachment (k = 1), x/H, seen a
    distance d (m) off the floor: reference.json's sign changes every 0.25 mm,
    the wall's value at 0, linear between; None above the range or where the
    bubble has gone."""
    rows = sorted((float(h), v) for h, v in ref["sign_changes_at_height_mm"].items())
    hs = np.array([0.0] + [h for h, _ in rows])
    vals = np.array([(ref["separation_xH"], ref["reattachment_xH"])[k]] +
                    [np.nan if v[k] is None else v[k] for _, v in rows], dtype=float)
    if d is None or d * 1e3 > hs[-1]:
        return None
    v = float(np.interp(d * 1e3, hs, vals))
    return None if not np.isfinite(v) else v
