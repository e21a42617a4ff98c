"""Command line: /usr/bin/python3 -m sph3d validate CASE [--size quick|default|paper] [--np N]
--json FILE --plot FILE [--workdir DIR]"""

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
    v.add_argument("--forms", default="monaghan,morris",
                   help="poiseuille: viscous forms to run, comma-separated (default both)")
    a = ap.parse_args(argv)
    run, plot = CASES[a.case]
    nprocs = a.np or {"parallel": 4, "dambreak": __import__("os").cpu_count() or 1}.get(a.case, 1)
    work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="sph3d-%s-" % a.case))
    print("sph3d validate %s --size %s: runs in %s" % (a.case, a.size, work), file=sys.stderr)
    if a.case == "poiseuille":
        res = run(a.size, work, nprocs, forms=a.forms.split(","))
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
    fmt = lambda x, u="": "-" if x is None else ("%.3f%s" % (x, u))  # noqa: E731
    lines = [
        "MARIN dam break, dr = %.3g m, %d particles (%d fluid), %.2f s physical in %d steps, %.0f s wall on %d ranks"
        % (res["dr"], res["particles"], res["fluid_particles"], res["tend"], res["steps"], res["wall_s"], res["ranks"]),
        "  H2: RMS 0-2.5 s %s, 2.5-6 s %s, lag %s; front arrival %s (measured %s)"
        % (fmt(res["H2"]["rms_0_2.5"], " m"), fmt(res["H2"]["rms_2.5_6"], " m"), fmt(res["H2"]["lag_2.5_6"], " s"),
           fmt(res["H2"]["arrival"], " s"), fmt(res["H2"]["arrival_measured"], " s")),
        "  H4: RMS 0-2.5 s %s, 2.5-6 s %s, lag %s"
        % (fmt(res["H4"]["rms_0_2.5"], " m"), fmt(res["H4"]["rms_2.5_6"], " m"), fmt(res["H4"]["lag_2.5_6"], " s")),
        "  fluid particles %d..%d, inside walls or the box at most %d, NaN: %s"
        % (res["checks"]["fluid_count_min"], res["checks"]["fluid_count_max"], res["checks"]["inside_walls_max"],
           res["checks"]["nan"]),
        "  plot %s, summary %s" % (plot_path, json_path),
        "  probes %s, %s; snapshots %s" % (f["heights"], f["pressures"], ", ".join(f["snapshots"][:4])
                                           + (" ..." if len(f["snapshots"]) > 4 else "")),
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
