"""The periodic hill: the deck's quick run (examples/hill, dr = H/8, 300 s,
real lmp on 2 ranks) and the committed Eulerian reference.

- The quick run holds the flow rate: the fluid's mean velocity over the second
  half within 0.5 % of its target (the issue's budget), and loses no particle.
  It is not steady yet (a third of a viscous time H^2/nu): its profiles are
  not compared here (docs/validation/README.md has the default size).
- The reference files parse, and the separation and reattachment points
  recomputed from the committed wall-velocity file (where the first cell's
  tangential velocity changes sign) are the recorded ones; the two finest
  meshes' recorded points agree to 0.05 H.
"""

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


def test_hill_quick_holds_the_flow_rate(tmp_path):
    from test_validate import validate
    res, _ = validate("hill", tmp_path, "--np", "2")
    assert abs(res["bulk_error"]) < 0.005 and res["bulk_error_max"] < 0.005
    assert res["lost"] == 0
    assert res["tend"] >= 300.0 - 1e-6
    for key in ("case", "size", "particles", "steps", "ranks", "wall_s", "stations", "separation_xH",
                "reattachment_xH", "bulk_error", "steady_change", "reference"):
        assert key in res, key
    assert [s["xH"] for s in res["stations"]] == [0.05, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    assert res["reference"]["separation_xH"] is not None
