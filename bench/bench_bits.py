"""Same bits (bench/bench.py's part ``bits``): two builds of SPH3D run the
example decks at small sizes, each with both integrators, on 1 and 2 ranks, and
a change that should not move physics must leave every particle's final x, u,
f and rho the same to the last bit.

- the decks (examples/), coarse and short, each with a final write_dump of
  id x y z vx vy vz fx fy fz rho at %.17g sorted by id (at the setup of a
  run 0 after the deck's last run, so the forces are those of that state): the tank at rest
  (hydrostatic walls), the dam break (walls, the gate's box; also with free-slip
  walls and with wallrho extrapolate), the floating box (fix rigid, wallrho
  extrapolate), the piston (fix move), the sloshing tank (wallrho extrapolate),
  the wave maker (fix move), the column collapse, the channel (fix
  sph3d/flowrate; Morris's viscosity, artificial viscosity with wallpull no, and
  transport P_b among the pair keywords), the serial/parallel check with
  summation ordered on 1 and 2 ranks, a stirred periodic box of water
  (bench/in.stirred, fast and ordered summation), the open channel and the
  cylinder (fix sph3d/open);
- the screen's thermo table and the deck's own output files (probe readings,
  samples, dumps) too, compared as text.

    .venv/bin/python bench/bench.py bits --libs LIB_A LIB_B
    .venv/bin/python bench/bench.py bits --commits BASE [HEAD]   (builds in worktrees under WORK/history,
                                                  each run with its commit's decks; one commit: against
                                                  the checkout's build/ and examples/)
    ... --cases NAME ...                          (some of the cases only)

Writes OUT/bits.json: each run, whether its dump and thermo are the same, and
the largest difference where they are not.
"""

import subprocess
from pathlib import Path

import numpy as np

from bench_ab import _build
from bench_common import ROOT, write
from sph3d import dump
from sph3d.run import lmp_env, run_deck

# name: (deck under examples/, or a path, -var pairs); every deck at a coarse dr and a short tend
CASES = {
    "tank": ("tank/in.tank", {"dr": 0.04, "tend": 0.3}),
    "dambreak": ("dambreak/in.dambreak", {"dr": 0.08, "tend": 0.6}),
    "dambreak slip": ("dambreak/in.dambreak", {"dr": 0.08, "tend": 0.6, "wall": "slip"}),
    "dambreak extrapolate": ("dambreak/in.dambreak", {"dr": 0.08, "tend": 0.6, "wallrho": "extrapolate"}),
    "floating": ("floating/in.floating", {"dr": 0.05, "tend": 0.3}),
    "piston": ("piston/in.piston", {"dr": 0.04, "tend": 0.1}),
    "sloshing": ("sloshing/in.sloshing", {"dr": 0.04, "tend": 0.3}),
    "wavemaker": ("wavemaker/in.wavemaker", {"dr": 0.05, "tend": 0.3}),
    "collapse": ("collapse/in.collapse", {"dr": 0.04, "tend": 0.2}),
    "channel": ("poiseuille/in.poiseuille", {"N": 8, "tend": 3.0}),
    "channel morris": ("poiseuille/in.poiseuille", {"N": 8, "tend": 3.0, "visc": "morris"}),
    "channel avisc wallpull": ("poiseuille/in.poiseuille", {"N": 8, "tend": 3.0, "extra": "avisc 0.05 wallpull no"}),
    "parallel ordered": ("parallel_check/in.parallel", {"dr": 0.04, "summation": "ordered", "tend": 0.1}),
    # bench/in.stirred (this checkout's, for both builds): a periodic box of water, no walls, stirred
    "stirred": (ROOT / "bench" / "in.stirred", {"steps": 100}),
    "stirred ordered": (ROOT / "bench" / "in.stirred", {"steps": 100, "summation": "ordered"}),
    # inlets and outlets (fix sph3d/open): the channel and the cylinder, coarse
    "open channel": ("open_channel/in.open_channel", {"N": 6, "tend": 0.3}),
    "cylinder": ("cylinder/in.cylinder", {"Dn": 8, "tend": 0.3}),
}
# the transport term: fix sph3d/euler only
EULER_ONLY = {"channel transport": ("poiseuille/in.poiseuille", {"N": 8, "tend": 3.0, "extra": "transport 1000"})}

# the state the deck ended on, written at the setup of a run 0 (a compute in a dump must be current;
# a deck stopped by fix halt's "error soft" skips later runs unless the timer's timeout is cleared)
FINAL = """
timer timeout off
compute bits_rho all property/atom rho
dump bits all custom 1 final.dump id x y z vx vy vz fx fy fz c_bits_rho
dump_modify bits sort id format float %.17g
run 0 post no
"""


def _thermo(text):
    """The screen's thermo rows (lines of numbers after a 'Step' header), as text."""
    rows, on = [], False
    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            on = True
            continue
        if on and words and all(w.lstrip("-+").replace(".", "", 1).replace("e", "", 1).replace("-", "").replace(
                "+", "").isdigit() for w in words):
            rows.append(line.strip())
        elif on and line.startswith("Loop time"):
            on = False
    return rows


def _one(deck, variables, ranks, wd, lib, root):
    text = "include %s\n%s" % (root / "examples" / deck, FINAL)
    env = dict(lmp_env(), SPH3D_LIBRARY=str(lib))
    run = run_deck(text, wd, variables=dict(variables, edir=root / "examples"), nprocs=ranks, progress=False,
                   env=env)
    return dump.frame(wd / "final.dump"), _thermo(run.output), _outputs(wd)


def _outputs(wd):
    """The deck's own output files (probes, samples, dumps), as bytes, by name."""
    skip = {"log.lammps", "in.deck", "final.dump"}
    return {p.name: p.read_bytes() for p in sorted(wd.iterdir())
            if p.is_file() and p.name not in skip and not p.name.startswith("in.") and p.suffix != ".rst"}


def compare(a, b):
    """(same, largest absolute difference of any column, same thermo, the output files that differ,
    {column: [largest difference, particles that differ]} of the columns that differ) of two runs."""
    (fa, ta, oa), (fb, tb, ob) = a, b
    files = sorted(n for n in set(oa) | set(ob) if oa.get(n) != ob.get(n))
    if fa["columns"] != fb["columns"] or fa["data"].shape != fb["data"].shape:
        return False, float("inf"), ta == tb, files, {}
    x, y = fa["data"], fb["data"]
    same = bool(np.array_equal(x, y))
    return same, (0.0 if same else float(np.max(np.abs(x - y)))), ta == tb, files, {
        c: [float(np.max(np.abs(x[:, k] - y[:, k]))), int(np.sum(x[:, k] != y[:, k]))]
        for k, c in enumerate(fa["columns"]) if not np.array_equal(x[:, k], y[:, k])}


def part_bits(cfg, work, out, libs=None, commits=None, only=None):
    if commits:
        shas = [subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", c], capture_output=True, text=True,
                               check=True).stdout.strip() for c in commits]
        libs = [_build(s, work) for s in shas]
        roots = [lib.parent.parent for lib in libs]    # each commit's decks with its library
        if len(libs) == 1:
            libs.append(ROOT / "build" / "libsph3d.so")
            roots.append(ROOT)
    else:
        roots = [ROOT, ROOT]
    if not libs or len(libs) != 2:
        raise SystemExit("bench bits: --libs LIB_A LIB_B, or --commits BASE [HEAD]")
    runs = []
    cases = [(n, c, integ) for n, c in CASES.items() for integ in ("euler", "verlet")]
    cases += [(n, c, "euler") for n, c in EULER_ONLY.items()]
    for name, (deck, variables), integ in cases:
        if only and name not in only:
            continue
        for ranks in (1, 2):
            tag = "%s_%s_%d" % (name.replace(" ", "_"), integ, ranks)
            got = [_one(deck, dict(variables, integrator=integ), ranks, Path(work) / "bits" / lab / tag, lib, root)
                   for lab, lib, root in zip("AB", libs, roots)]
            same, diff, thermo, files, columns = compare(*got)
            runs.append({"case": name, "integrator": integ, "ranks": ranks, "particles": got[0][0]["n"],
                         "same_bits": same, "largest_difference": diff, "columns_differing": columns,
                         "same_thermo": thermo,
                         "outputs": sorted(got[0][2]), "outputs_differing": files})
            print("bits: %-24s %-6s %d rank(s): %s%s%s" % (
                name, integ, ranks, "same" if same else "DIFFER %.3g" % diff, "" if thermo else ", thermo differs",
                (", outputs differ: " + " ".join(files)) if files else ""), flush=True)
    res = {"what": "two builds on the example decks (coarse, short), final x, u, f, rho of every particle "
                   "compared bit for bit, and the thermo rows as text",
           "libs": dict(zip("AB", [str(x) for x in libs])), "decks": dict(zip("AB", [str(x) for x in roots])),
           "commits": commits, "runs": runs,
           "all_same": all(r["same_bits"] and r["same_thermo"] and not r["outputs_differing"] for r in runs)}
    return write(out, "bits", res)
