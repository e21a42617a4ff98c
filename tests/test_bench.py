"""The regression guard of the benchmarks: bench/bench.py runs every part at
its quick size (tiny particle sets, a few steps; real lmp runs of SPH3D and of
LAMMPS's SPH package, built on first use) and writes JSON with the fields the
docs and the README read. No timing is asserted: only that the numbers exist,
are finite and positive, and the facts that do not depend on the machine (the
identical particle set gives the two codes identical neighbour lists; the
oversubscribed run is labelled so)."""

import json
import math
import subprocess
import sys

import pytest

from conftest import ROOT, env

PARTS = ["throughput", "peer", "skin", "scaling", "memory", "poiseuille", "dambreak", "summary"]


@pytest.fixture(scope="module")
def bench_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench_out")
    work = tmp_path_factory.mktemp("bench_work")
    p = subprocess.run([sys.executable, "-W", "ignore", str(ROOT / "bench" / "bench.py"), "all", "--size", "quick",
                        "--out", str(out), "--work", str(work)], env=env(), capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return out


def load(out, name):
    r = json.loads((out / (name + ".json")).read_text())
    for key in ("machine", "lammps", "flags"):
        assert key in r, (name, key)
    assert r["machine"]["cpu"] and r["machine"]["cores"] >= 1 and r["machine"]["date"]
    assert "-O3" in r["flags"]["sph3d"] and "-O3" in r["flags"]["peer"]
    return r


def positive(x):
    return x is not None and math.isfinite(x) and x > 0


def test_throughput_fields(bench_out):
    r = load(bench_out, "throughput")
    assert set(r["runs"]) == {"default", "paper"}
    for rr in r["runs"].values():
        assert rr["fluid"] > 0 and rr["particles"] > rr["fluid"]
        for w in rr["windows"].values():
            assert positive(w["step_ms"]) and positive(w["fluid_steps_per_s"])
            assert positive(w["pair_interactions_per_s"]) and positive(w["pairs_in_support"])
            assert set(w["timers"]) >= {"Pair", "Neigh", "Comm", "Modify", "Other"}
            assert w["list_builds"] >= 0 and w["time_physical"] > 0
    assert (bench_out / "throughput.png").stat().st_size > 1000


def test_peer_identical_particle_set(bench_out):
    r = load(bench_out, "peer")
    n = r["neighbours_step0"]
    # same particles, same cutoff + skin, boundary pairs excluded in both: the same list
    assert n["sph3d_list_entries"] == n["peer_lammps_neighbors"] > 0
    assert all(positive(x) for x in r["ratio_per_round"])
    assert positive(r["sph3d_step_ms"]) and positive(r["peer_step_ms"])
    assert positive(r["ratio_per_physical_second"])
    assert (bench_out / "peer.png").stat().st_size > 1000


def test_scaling_and_memory_fields(bench_out):
    s = load(bench_out, "scaling")
    labels = [w["label"] for w in s["runs"]]
    assert [w["ranks"] for w in s["runs"]] == [1, 2, 2, 2, 4]
    for w in s["runs"]:
        assert positive(w["speedup"]) and positive(w["efficiency"])
        assert w["oversubscribed"] == (w["ranks"] > s["cores"])
        assert ("oversubscribed" in w["label"]) == w["oversubscribed"]
    assert len(set(labels)) == 5
    m = load(bench_out, "memory")
    for code in ("sph3d", "peer"):
        for res in ("default", "paper"):
            assert positive(m["codes"][code][res]["kib_per_particle"])
        assert math.isfinite(m["codes"][code]["marginal_bytes_per_particle"])


def test_skin_and_error_runtime_fields(bench_out):
    k = load(bench_out, "skin")
    assert k["best_skin_h"] in [r["skin_h"] for r in k["runs"]]
    p = load(bench_out, "error_runtime_poiseuille")
    assert len(p["series"]) == 3
    for rows in p["series"].values():
        assert len(rows) >= 3
        assert all(positive(r["loop_s"]) and positive(r["l2"]) for r in rows)
    d = load(bench_out, "error_runtime_dambreak")
    assert set(d["series"]) == {"SPH3D (fix sph3d/euler)", "SPH3D (fix sph3d/verlet)",
                                "LAMMPS SPH package (sph/taitwater)"}
    # the peer's setting is one its scan ran: the lowest error of those that kept their fluid (or, where
    # none did, the least lost)
    ps, scan = d["peer_setting"], d["peer_scan"]
    good = [r for r in scan if r["rms"] is not None and r["fluid_lost"] <= ps["kept_share"] * r["fluid_start"]]
    chosen = [r for r in scan if r["alpha"] == ps["alpha"] and r["dtf"] == ps["dtf"]]
    assert len(chosen) == 1 and ps["kept"] == bool(good)
    if good:
        assert chosen[0]["rms"] == min(r["rms"] for r in good)
    else:
        assert chosen[0]["fluid_lost"] == min(r["fluid_lost"] for r in scan)
    for rows in d["series"].values():
        assert len(rows) >= 3
        assert all(positive(r["loop_s"]) and r["rms"] is not None and math.isfinite(r["rms"]) for r in rows)
    for name in ("error_runtime_poiseuille.png", "error_runtime_dambreak.png", "scaling.png"):
        assert (bench_out / name).stat().st_size > 1000
    pc = load(bench_out, "papercase")
    assert positive(pc["wall_s"]) and pc["steps"] > 0 and pc["checks"]["fluid_count_min"] > 0
    table = (bench_out / "summary.md").read_text()
    assert table.count("\n|") >= 10 and "LAMMPS SPH package" in table


def test_bits_sees_the_same_build_as_the_same_and_one_ulp_as_a_difference(tmp_path):
    """bench.py bits (two builds bit for bit on the example decks): the same library twice gives the same
    bits in every run (the tank at rest, both integrators, 1 and 2 ranks: a run is deterministic for its
    rank count), and its comparison reports a final state that differs in one value by one ulp."""
    import numpy as np
    lib = ROOT / "build" / "libsph3d.so"
    out, work = tmp_path / "out", tmp_path / "work"
    p = subprocess.run([sys.executable, "-W", "ignore", str(ROOT / "bench" / "bench.py"), "bits", "--libs", str(lib),
                        str(lib), "--cases", "tank", "--out", str(out), "--work", str(work)], env=env(),
                       capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    r = json.loads((out / "bits.json").read_text())
    assert r["all_same"] and len(r["runs"]) == 4
    assert all(run["particles"] > 1000 and "tank.pressures" in run["outputs"] for run in r["runs"])
    sys.path.insert(0, str(ROOT / "bench"))
    import bench_bits
    from sph3d import dump
    fr = dump.frame(work / "full" / "bits" / "A" / "tank_euler_1" / "final.dump")
    other = dict(fr, data=fr["data"].copy())
    other["data"][5, 3] = np.nextafter(other["data"][5, 3], np.inf)    # one particle's z, one ulp
    same, diff, same_thermo, files, cols = bench_bits.compare((fr, ["1 2"], {"f": b"x"}), (other, ["1 2"], {"f": b"y"}))
    assert not same and 0.0 < diff < 1e-12 and same_thermo and files == ["f"]
    assert list(cols) == [fr["columns"][3]] and cols[fr["columns"][3]][1] == 1    # that column, one particle
