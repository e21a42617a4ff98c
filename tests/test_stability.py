"""The stability map's small subset (bench/stability.py --set quick, seconds):
the tank at rest and the hard impact at coarse resolution, with the default
settings and with the CFL coefficient at 1.0. Asserted on the defaults:
- every cell runs to its end (a failure is the map's 'failed');
- no fluid particle behind a wall, none lost;
- at rest the start-up's kinetic energy decays (the largest KE of the last
  quarter below that of the first: a growing KE is an instability) and the
  density stays within the warning bound 5 % (docs/pair_sph3d.md: Mach 0.1
  gives about 1 %);
- the impact stays within the hard density bound 30 % (else the run stops).
The full map (make stress) is docs/stability/README.md."""

import json
import subprocess
import sys

from conftest import ROOT, env


def test_quick_map(tmp_path):
    p = subprocess.run([sys.executable, "-W", "ignore", str(ROOT / "bench" / "stability.py"), "--set", "quick",
                        "--np", "2", "--out", str(tmp_path / "out"), "--work", str(tmp_path / "work")],
                       env=env(), capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    res = json.loads((tmp_path / "out" / "map.json").read_text())
    assert (tmp_path / "out" / "map.png").is_file()
    cells = {(c["case"], c["label"]): c for c in res["cells"]}
    assert set(cells) == {("rest", "default"), ("rest", "cfl=1.0"), ("impact", "default"), ("impact", "cfl=1.0")}
    for c in cells.values():
        assert c["finished"], c
        assert c["behind_max"] == 0 and c["fluid_lost"] == 0, c
    rest = cells[("rest", "default")]
    assert rest["ke_last_quarter"] < rest["ke_first_quarter"], rest
    assert rest["max_drho"] < 0.05, rest
    assert cells[("impact", "default")]["max_drho"] < 0.3
