"""Command line:
    /usr/bin/python3 -m sph3d validate CASE [--size quick|default|paper] [--np N] --json FILE --plot FILE
        [--workdir DIR]
    /usr/bin/python3 -m sph3d records [--size default] [--np N] [--out docs/validation] [--only CASE ...]
        (every case's runs of record, make validate)
    /usr/bin/python3 -m sph3d vtk DUMP OUTDIR [--eos RHO0 C0 GAMMA] [--every N]
    /usr/bin/python3 -m sph3d scene SCENE.toml -o scene.data [--deck in.scene]
    /usr/bin/python3 -m sph3d report [--check]    (the docs' tables from docs/results.json)"""

import argparse
import sys
import tempfile
from pathlib import Path

from .validate import CASES, run_records, write_json


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph3d")
    sub = ap.add_subparsers(dest="cmd", required=True)
    v = sub.add_parser("validate", help="run a validation case and compare with its reference")
    v.add_argument("case", choices=sorted(CASES))
    v.add_argument("--size", choices=["quick", "default", "fine", "paper"], default="default")
    v.add_argument("--np", type=int, default=None, help="MPI ranks (poiseuille: 1; parallel: 4)")
    v.add_argument("--json", required=True)
    v.add_argument("--plot", required=True)
    v.add_argument("--workdir", default=None, help="where the runs go (default: a temporary folder)")
    v.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                   help="a deck variable to set (repeatable), e.g. --var integrator=verlet (every case but parallel)")
    v.add_argument("--forms", default="monaghan,morris",
                   help="poiseuille: viscous forms to run, comma-separated (default both)")
    r = sub.add_parser("records", help="run every case's runs of record (Case.records) into OUT/CASE/")
    r.add_argument("--size", choices=["quick", "default", "fine", "paper"], default="default")
    r.add_argument("--np", type=int, default=None, help="MPI ranks (default: each case's own)")
    r.add_argument("--out", default="docs/validation")
    r.add_argument("--only", nargs="*", choices=sorted(CASES), default=None)
    r.add_argument("--workdir", default=None, help="where the runs go (default: a temporary folder)")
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
    if a.cmd == "records":
        for path in run_records(a.size, a.out, nprocs=a.np, only=a.only, workroot=a.workdir):
            print("wrote %s" % path, file=sys.stderr)
        return 0
    if a.cmd == "vtk":
        from .vtk import DumpError, dump_to_vtk
        try:
            pvd, written = dump_to_vtk(a.dump, a.outdir, eos=a.eos, every=a.every)
        except DumpError as e:
            print(e, file=sys.stderr)
            return 2
        print("wrote %d frames and %s (open it in ParaView)" % (len(written), pvd))
        return 0
    case = CASES[a.case]
    nprocs = a.np or case.default_ranks()
    work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="sph3d-%s-" % a.case))
    print("sph3d validate %s --size %s: runs in %s" % (a.case, a.size, work), file=sys.stderr)
    options = {}
    if a.var:
        if "var" not in case.options:
            ap.error("validate %s takes no --var (the cases that do: %s)"
                     % (a.case, ", ".join(sorted(n for n, c in CASES.items() if "var" in c.options))))
        options["extra"] = dict(kv.split("=", 1) for kv in a.var)
    if "forms" in case.options:
        options["forms"] = a.forms.split(",")
    res = case.run(a.size, work, nprocs, **options)
    res["workdir"] = str(work)
    write_json(res, a.json)
    case.plot(res, a.plot)
    print("wrote %s and %s" % (a.json, a.plot), file=sys.stderr)
    if case.headline:
        print(case.headline(res, a.json, a.plot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
