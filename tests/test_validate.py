"""`python3 -m sph3d validate CASE --size quick`: the command line works end to
end (real lmp runs, MDAnalysis on their dumps, JSON and PNG), and the quick
figures meet stated bounds.

Poiseuille, quick = the paper's channel at Re = 20, H/dr = 8, 12, 16 (measured
2026-12-14 on this machine; bounds leave about 1.5x margin):
  steady L2 error / u_max, monaghan: 1.18, 0.54, 0.33 % (order 1.8); morris: 1.39, 0.78, 0.57 % (1.3)
  converged force vs 12 nu U_b/H^2: monaghan -4.7..-5.4 % (its lattice error), morris -2.1..-3.1 %
  start-up L2 at 0.1, 0.5, 1, 2 t_v (H/dr = 12): monaghan up to 2.8 %, morris up to 1.5 %
Parallel, quick (dr = 2 cm, 1000 steps): ordered summation agrees bit for bit on
1, 2 and 4 ranks (per particle; sums over all particles reduced across ranks
differ in the last bits); fast summation differs by round-off that the flow amplifies
(about 1e-8 after 1000 steps)."""

import json
from pathlib import Path
import subprocess

import numpy as np
import pytest

from conftest import ROOT, env


def validate(case, tmp_path, *extra):
    j, p = tmp_path / (case + ".json"), tmp_path / (case + ".png")
    r = subprocess.run(["/usr/bin/python3", "-W", "ignore", "-m", "sph3d", "validate", case, "--size", "quick",
                        "--json", str(j), "--plot", str(p), "--workdir", str(tmp_path / "runs")] + list(extra),
                       cwd=ROOT, env=env(), capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert p.stat().st_size > 10000 and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    res = json.loads(j.read_text())
    for key in ("case", "size", "particles", "steps", "ranks", "wall_s"):
        assert key in res, key
    assert res["case"] == case and res["size"] == "quick"
    return res, r.stderr


def test_validate_poiseuille_quick(tmp_path):
    """Through `python3 -m sph3d records` (make validate's command): the case's two runs of record, one
    JSON and PNG per viscous form (Case.records), the figures of each within the bounds above."""
    r = subprocess.run(["/usr/bin/python3", "-W", "ignore", "-m", "sph3d", "records", "--size", "quick", "--only",
                        "poiseuille", "--out", str(tmp_path), "--workdir", str(tmp_path / "runs")],
                       cwd=ROOT, env=env(), capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "particle-steps/s" in r.stderr  # progress was shown
    runs = {}
    for form in ("monaghan", "morris"):
        png = tmp_path / "poiseuille" / ("quick_%s.png" % form)
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        runs[form] = json.loads((tmp_path / "poiseuille" / ("quick_%s.json" % form)).read_text())
        assert runs[form]["Re"] == pytest.approx(20.0) and list(runs[form]["summary"]) == [form]
    m, g = runs["monaghan"]["summary"]["monaghan"], runs["morris"]["summary"]["morris"]
    assert m["l2"][-1] < 0.005 and g["l2"][-1] < 0.009
    assert m["l2"][0] > m["l2"][1] > m["l2"][2] and g["l2"][0] > g["l2"][1] > g["l2"][2]
    assert m["observed_order_l2"] > 1.5 and g["observed_order_l2"] > 1.0
    assert all(-0.09 < e < -0.03 for e in m["force_error"])    # the monaghan form's known bias
    assert all(abs(e) < 0.05 for e in g["force_error"])
    assert max(g["transient_l2"]) < 0.025 and max(m["transient_l2"]) < 0.04
    for s in runs["morris"]["steady"]["morris"]:
        assert s["steady_change"] < 1e-3  # the run reached its steady state


def test_validate_parallel_quick(tmp_path):
    res, _ = validate("parallel", tmp_path, "--np", "4")
    assert res["ordered_largest_difference"] == 0.0
    for label, r in res["runs"].items():
        if r["mode"] == "ordered":
            assert max(r["probes"].values()) == 0.0, label
            assert r["field"]["position"] == r["field"]["velocity"] == r["field"]["neighbour_sum"] == 0.0, label
            # a sum over all particles is reduced across ranks in another order: round-off only
            assert r["field"]["density_sum"] < 1e-13, label
    fast = res["runs"]["fast_np2_balance"]
    assert 0.0 < fast["probes"]["velocity"] < 1e-4   # round-off, amplified, but far from O(1)
    assert fast["growth_velocity"][1] < 1e-12        # it starts at round-off
    assert res["oversubscribed"] is True


def test_validate_dambreak_quick(tmp_path):
    """MARIN dam break, quick = dr 8 cm, 1.2 s: past the impact on the box (the
    front reaches it at about 0.45 s) and the run-up on the end wall. 1,365 fluid
    particles (15 x 13 x 7 whole cells of the 1.228 x 1 x 0.55 m block).
    Nothing lost or through a wall at any sampled time (every 0.01 s), no NaN,
    no water hanging on the walls, the water's volume the block's within 1 %.
    Front arrival at H2 (wetted length above 2 cm): measured 0.368 s; the coarse
    front is one particle thick, so it is late (0.54 s at dr = 8 cm,
    2026-12-14) -- the bound 0.25 s only catches a broken front (no arrival, or
    one through a wall). The summary has every probe's figures under its name.
    The run's density extremes (fix sph3d/euler, in the checks file): the
    largest compression at least the reservoir floor's hydrostatic one,
    (1 + 7 g (0.55 m - dr/2)/c0^2)^(1/7) - 1 = 0.0046 (c0 = 10 sqrt(2 g 0.55),
    Eq. 2 inverted), and no more than the impact's
    water hammer at twice the free-fall speed, 2 sqrt(2 g 0.55)/c0 = 0.2 (a jet
    off the box is faster than the front); the expansion within the cavitation
    floor's -0.137 (863 kg/m^3 at -9.9e4 Pa)."""
    res, _ = validate("dambreak", tmp_path, "--np", "2")
    c = res["checks"]
    assert res["tend"] >= 1.2 - 1e-9
    assert c["fluid_count_min"] == c["fluid_count_max"] == res["fluid_particles"] == 15 * 13 * 7
    assert c["inside_walls_max"] == 0 and not c["nan"]
    assert abs(res["fluid_volume"] / res["fluid_volume_physical"] - 1) < 0.01
    assert c["hanging_reservoir_max"] == 0 and all(h["count"] == 0 for h in c["hanging_on_walls"])
    assert len(c["hanging_on_walls"]) >= 2
    assert res["H2"]["arrival"] is not None
    assert 0.0 < res["H2"]["arrival_error"] < 0.25
    assert res["H4"]["rms_0_2.5"] < 0.03    # the reservoir level: measured 0.015 m over 0-0.6 s (2026-12-14)
    for name in ("H1", "H2", "H3", "H4"):
        assert set(res[name]) >= {"rms_0_2.5", "rms_2.5_6", "lag_2.5_6", "arrival"}, name
    for name in ("P%d" % k for k in range(1, 9)):
        assert set(res[name]) >= {"peak", "peak_time", "peak_5ms", "mean_1_2.5"}, name
    for name in ("H2", "H4"):
        assert res[name]["measured"] is not None
    for name in ("P1", "P2"):
        assert res[name]["measured"]["peak_5ms"] > 1000.0     # the measured impact (about 9 kPa at P1)
    # the impact reaches the box face: P1 rises well above the water's static head there
    assert res["P1"]["peak_5ms"] > 1000.0
    # the probe files: time first, then H1..H4 / P1..P8
    assert Path(res["files"]["heights"]).read_text().splitlines()[1].split()[1:] == \
        ["time"] + ["c_heights[%d]" % k for k in range(1, 5)]
    assert Path(res["files"]["pressures"]).read_text().splitlines()[1].split()[1:] == \
        ["time"] + ["c_press[%d]" % k for k in range(1, 9)]
    assert len(res["files"]["snapshots"]) >= 2
    hydro = (1 + 7 * 9.81 * (0.55 - 0.04) / (10 * (2 * 9.81 * 0.55) ** 0.5) ** 2) ** (1 / 7) - 1
    assert hydro <= c["rho_dev_max"] <= 0.2
    assert -0.137 - 1e-3 <= c["rho_dev_min"] < 0.0


def test_validate_cylinder_quick(tmp_path):
    """The flow past a cylinder, quick = Re 20, D/dr = 10, 1 s (the start-up, not the steady state: its
    figures are the record's, docs/validation/cylinder.md): the command line end to end, Re from the deck's
    constants, nothing lost (the fluid's count is its start's plus in less out at every sample), and the
    outlet passes what the inlet feeds to within the fluid's start-up swing (the flow's pressure drop fills
    the channel by about dp / (rho c0^2) of its mass, 1 %, in its first second: 3 %)."""
    j, p = tmp_path / "c.json", tmp_path / "c.png"
    run = subprocess.run(["/usr/bin/python3", "-W", "ignore", "-m", "sph3d", "validate", "cylinder", "--size", "quick",
                          "--json", str(j), "--plot", str(p), "--workdir", str(tmp_path / "runs")],
                         cwd=ROOT, env=env(), capture_output=True, text=True, timeout=1200)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert p.stat().st_size > 10000 and p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    res = json.loads(j.read_text())
    assert res["case"] == "cylinder" and res["size"] == "quick"
    r = res["runs"]["re20_D10"]
    assert r["Re"] == pytest.approx(20.0, rel=1e-12) and r["D_over_dr"] == pytest.approx(10.0)
    assert r["lost"] == 0
    assert abs(r["mass_out_over_in"]) < 0.03


def test_cylinder_shedding_frequency_from_the_spectrum():
    """St from c_L's spectral peak (sph3d.cases.cylinder.peak_frequency) on a signal like the record's: a
    tone of 3.1 Hz, one of 9.3 Hz at half its amplitude and noise, sampled every 0.01 s for 4 s (a
    resolution 1/T of 0.25 Hz): the refined peak within a tenth of the resolution (a Hann window's peak,
    refined by a parabola on log power, is good to a few hundredths of a bin for a clean tone)."""
    from sph3d.cases.cylinder import peak_frequency
    t = np.arange(0, 4, 0.01)
    y = np.sin(2 * np.pi * 3.1 * t) + 0.5 * np.sin(2 * np.pi * 9.3 * t) + 0.3 * np.random.default_rng(1).normal(size=t.size)
    f, res = peak_frequency(t, y)
    assert res == pytest.approx(1 / 3.99)
    assert abs(f - 3.1) < 0.1 * res


def record(case):
    return json.loads((ROOT / "docs" / "validation" / case / "default.json").read_text())


@pytest.mark.parametrize("case", ["floating", "sloshing", "wavemaker"])
def test_moving_wall_plots_from_the_committed_results(tmp_path, case):
    """The plots of the moving-wall cases drawn from their committed records (their runs are tested in
    test_floating, test_sloshing and test_wavemaker; the records' figures below)."""
    from sph3d.validate import CASES
    res = record(case)
    assert res["case"] == case and res["size"] == "default" and res["runs"]
    CASES[case].plot(res, tmp_path / "p.png")
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_floating_record_meets_archimedes():
    """The committed floating-box runs with the default wallrho extrapolate: the equilibrium draft within
    2 % of the box's height of Archimedes' (the target of docs/validation/floating.md), nothing inside the
    box; the 1.5 rho0 box rests on the floor within 0.1 dr (the contact wall's range, docs/moving_walls.md).
    The Eq. (13) run is recorded as the contrast and must miss it (its drift is why extrapolate exists)."""
    runs = record("floating")["runs"]
    for name in ("dr0.025", "dr0.01875"):
        assert abs(runs[name]["draft_error_over_H"]) <= 0.02, name
    assert abs(runs["dr0.025_continuity"]["draft_error_over_H"]) > 0.02
    dense = runs["dense_dr0.025"]
    assert max(abs(z) for z in dense["rest_bottom_m"]) <= 0.1 * dense["variables"]["dr"]
    assert all(r["fluid_inside_max"] == 0 for r in runs.values())


def test_sloshing_record_follows_linear_theory():
    """The committed sloshing runs (wallrho extrapolate) at 0.9 omega_1: the forced response within 15 % of
    the theory's peak (RMS; the nonlinear terms at this steepness are a few per cent, the probe's 0.05 dr
    under 1 %), the free period within 3 % of 2 pi/omega_1; the large stroke runs with nothing lost."""
    runs = record("sloshing")["runs"]
    for name in ("small_dr0.02", "small_dr0.0133", "small_dr0.01"):
        assert runs[name]["rms_forced_over_peak"] <= 0.15, name
        assert abs(runs[name]["free_period_over_linear"] - 1) <= 0.03, name
    assert all(r["fluid_lost"] == 0 for r in runs.values())


def test_wavemaker_record_converges_to_biesel():
    """The committed wave-maker runs: no wave above Biesel's H/S by more than the probe's resolution plus
    second-order terms (0.05 dr / H and 2 %: a dissipative scheme does not amplify); at T = 1 s the error
    shrinks with each finer dr, and the two finest extrapolated as dr^2 (the observed trend) to dr = 0 lie
    within the damping over the gauge's distance (the drop between the gauges, per metre, times x) plus 3 %."""
    runs = record("wavemaker")["runs"]
    for name, r in runs.items():
        assert r["behind_piston_max"] == 0 and r["fluid_lost"] == 0, name
        for g in r["gauges"].values():
            assert g["H_over_S"] <= r["H_over_S_biesel"] * (1 + 0.05 * r["variables"]["dr"] / g["H_m"] + 0.02), name
    series = sorted((r["variables"]["dr"], r) for r in runs.values() if r["period_s"] == 1.0)
    for gauge in ("xg1", "xg2"):
        err = [r["gauges"][gauge]["error"] for _, r in series]
        assert all(abs(a) < abs(b) for a, b in zip(err, err[1:])), (gauge, err)   # finer is better
        (d1, r1), (d2, r2) = series[0], series[1]
        e1, e2 = r1["gauges"][gauge]["error"], r2["gauges"][gauge]["error"]
        e0 = e1 - (e2 - e1) * d1 ** 2 / (d2 ** 2 - d1 ** 2)
        g1, g2 = r1["gauges"]["xg1"], r1["gauges"]["xg2"]
        damping_per_m = (g1["H_over_S"] - g2["H_over_S"]) / g1["H_over_S"] / (g2["x_m"] - g1["x_m"])
        assert abs(e0) <= damping_per_m * r1["gauges"][gauge]["x_m"] + 0.03, (gauge, e0)


def test_cases_options_follow_their_protocol(tmp_path):
    """The command line reads each case's Case (sph3d.validate): its default ranks and the options it
    takes; an option the case does not take is an error naming the cases that do (before any run)."""
    from sph3d.validate import CASES
    assert CASES["parallel"].default_ranks() == 4 and CASES["poiseuille"].default_ranks() == 1
    # every case takes deck variables but the serial/parallel check (its runs are its own comparison)
    assert {n for n, c in CASES.items() if "var" not in c.options} == {"parallel"}
    r = subprocess.run(["/usr/bin/python3", "-W", "ignore", "-m", "sph3d", "validate", "parallel", "--size", "quick",
                        "--json", str(tmp_path / "t.json"), "--plot", str(tmp_path / "t.png"), "--workdir",
                        str(tmp_path / "runs"), "--var", "dr=0.05"], cwd=ROOT, env=env(), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "validate parallel takes no --var (the cases that do: cylinder, dambreak, floating, hill, " \
        "poiseuille, sloshing, tank, wavemaker)" in r.stderr, r.stderr
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())
