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
    nprocs = a.np or (4 if a.case == "parallel" else 1)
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
