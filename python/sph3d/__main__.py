"""Command line:
    /usr/bin/python3 -m sph3d validate CASE [--size quick|default|paper] [--np N] --json FILE --plot FILE
        [--workdir DIR]
    /usr/bin/python3 -m sph3d vtk DUMP OUTDIR [--eos RHO0 C0 GAMMA] [--every N]
    /usr/bin/python3 -m sph3d scene SCENE.toml -o scene.data [--deck in.scene]
    /usr/bin/python3 -m sph3d report [--check]    (the docs' tables from docs/results.json)"""

import argparse
import sys
import tempfile
from pathlib import Path

from .validate import CASES, write_json


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph3d")
    sub = ap.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("validate", help="run a validation case and compare with its reference")
    v.add_argument("case", choices=sorted(CASES))
    v.add_argument("--size", choices=["quick", "default", "paper"], default="default")
    v.add_argument("--np", type=int, default=None, help="MPI ranks (poiseuille: 1; parallel: 4)")
    v.add_argument("--json", required=True)
    v.add_argument("--plot", required=True)
    v.add_argument("--workdir", default=None, help="where the runs go (default: a temporary folder)")
    v.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="dambreak, hill: a deck variable to set (repeatable), e.g. --var avisc=0.01")
    v.add_argument("--forms", default="monaghan,morris",
                   help="poiseuille: viscous forms to run, comma-separated (default both)")
    w = sub.add_parser("vtk", help="convert a LAMMPS text dump to ParaView files (.vtu per frame, .pvd index)")
    w.add_argument("dump")
    w.add_argument("outdir")
    w.add_argument("--eos", nargs=3, type=float, metavar=("RHO0", "C0", "GAMMA"), default=None,
                   help="add the pressure of Eq. (2) from the density column")
    w.add_argument("--every", type=int, default=1, help="convert every N-th frame (default 1)")
    sc = sub.add_parser("scene", help="build a scene file (TOML: tank, solids, fluid, STL surfaces) into a data file "
                                      "and a deck")
    sc.add_argument("scene")
    sc.add_argument("-o", "--output", required=True, help="the LAMMPS data file to write")
    sc.add_argument("--deck", default=None, help="the deck to write (default: in.scene beside the data file)")
    from . import report
    report.add_arguments(sub.add_parser("report", help="render the tables of README.md and docs/ from "
                                                     "docs/results.json (--check: only compare)"))
    a = ap.parse_args(argv)
    if a.cmd == "report":
        return report.main_args(a)
    if a.cmd == "scene":
        from .scene import main_scene
        return main_scene(a)
    if a.cmd == "vtk":
        from .vtk import DumpError, dump_to_vtk
        try:
            pvd, written = dump_to_vtk(a.dump, a.outdir, eos=a.eos, every=a.every)
        except DumpError as e:
            print(e, file=sys.stderr)
            return 2
        print("wrote %d frames and %s (open it in ParaView)" % (len(written), pvd))
        return 0
    run, plot = CASES[a.case]
    ncores = __import__("os").cpu_count() or 1
    nprocs = a.np or {"parallel": 4, "dambreak": ncores, "tank": ncores, "hill": ncores}.get(a.case, 1)
    work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="sph3d-%s-" % a.case))
    print("sph3d validate %s --size %s: runs in %s" % (a.case, a.size, work), file=sys.stderr)
    if a.case == "poiseuille":
        res = run(a.size, work, nprocs, forms=a.forms.split(","))
    elif a.case in ("dambreak", "hill"):
        extra = dict(kv.split("=", 1) for kv in a.var)
        res = run(a.size, work, nprocs, extra=extra)
    else:
        res = run(a.size, work, nprocs)
    res["workdir"] = str(work)
    write_json(res, a.json)
    plot(res, a.plot)
    print("wrote %s and %s" % (a.json, a.plot), file=sys.stderr)
    if a.case == "dambreak":
        print(headline_dambreak(res, a.json, a.plot))
    return 0


def headline_dambreak(res, json_path, plot_path):
    f = res["files"]
    fmt = lambda x, u="", p="%.3f": "-" if x is None else ((p + "%s") % (x, u))  # noqa: E731
    c = res["checks"]
    lines = [
        "MARIN dam break, dr = %.3g m, %d particles (%d fluid), %.2f s physical in %d steps, %.0f s wall on %d ranks"
        % (res["dr"], res["particles"], res["fluid_particles"], res["tend"], res["steps"], res["wall_s"], res["ranks"]),
        "  water volume %.4f m^3 (physical %.4f m^3); heights are wetted lengths (probe mode integral)"
        % (res["fluid_volume"], res["fluid_volume_physical"]),
    ]
    for name in ("H1", "H2", "H3", "H4"):
        r = res[name]
        if r["measured"] is None:
            lines.append("  %s: front arrival %s (no measurement)" % (name, fmt(r["arrival"], " s")))
        else:
            lines.append("  %s: RMS 0-2.5 s %s, 2.5-6 s %s, lag %s; arrival %s (measured %s)"
                         % (name, fmt(r["rms_0_2.5"], " m"), fmt(r["rms_2.5_6"], " m"), fmt(r["lag_2.5_6"], " s"),
                            fmt(r["arrival"], " s"), fmt(r["arrival_measured"], " s")))
    for name in ("P1", "P2"):
        r = res[name]
        m = r["measured"]
        lines.append("  %s: 5-ms peak %s at %s (measured %s at %s); mean 1-2.5 s %s (measured %s)"
                     % (name, fmt(r["peak_5ms"], " Pa", "%.0f"), fmt(r["peak_5ms_time"], " s"),
                        fmt(m["peak_5ms"], " Pa", "%.0f"), fmt(m["peak_5ms_time"], " s"),
                        fmt(r["mean_1_2.5"], " Pa", "%.0f"), fmt(m["mean_1_2.5"], " Pa", "%.0f")))
    hang = max([h["count"] for h in c["hanging_on_walls"]] or [0])
    lines += [
        "  fluid particles %d..%d, behind walls or in the box at most %d, hanging on walls at most %d, NaN: %s"
        % (c["fluid_count_min"], c["fluid_count_max"], c["inside_walls_max"], hang, c["nan"]),
        "  plot %s, summary %s" % (plot_path, json_path),
        "  probes %s, %s; snapshots %s" % (f["heights"], f["pressures"], ", ".join(f["snapshots"][:4])
                                           + (" ..." if len(f["snapshots"]) > 4 else "")),
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
