"""The validation cases, each a module of sph3d.cases that runs real decks
with the stock lmp, compares with its reference and returns a JSON-ready
summary (plot_* draws it as a PNG):

    /usr/bin/python3 -m sph3d validate CASE --size quick|default|paper --json F --plot F

CASE: poiseuille, parallel, dambreak, tank, hill, floating, sloshing, wavemaker, cylinder.
"""

import json
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from .cases import cylinder, dambreak, floating, hill, parallel, poiseuille, sloshing, tank, wavemaker


@dataclass(frozen=True)
class Case:
    """A validation case as the command line runs it: run(size, workdir, nprocs, **options) returns
    the JSON-ready summary, plot(summary, path) draws it; ranks: its default rank count (an int,
    or "cores": this machine's cores); options: the command-line options it takes ("var": deck
    variables, passed as extra=; "forms": the viscous forms, as forms=); headline(summary, json,
    plot): the lines the command prints after the run, where the case has them; records: its runs
    of record (``python3 -m sph3d records``, ``make validate``), each (a suffix of the file names or
    None, the options of that run): docs/validation/CASE/SIZE[_SUFFIX].json and .png; none where a
    scan of bench/ makes them (the dam break: bench/dambreak_scan.py)."""
    name: str
    run: Callable
    plot: Callable
    ranks: object = 1
    options: tuple = ()
    headline: Optional[Callable] = None
    records: tuple = ((None, {}),)

    def default_ranks(self):
        return (os.cpu_count() or 1) if self.ranks == "cores" else int(self.ranks)


CASES = {c.name: c for c in (
    Case("poiseuille", poiseuille.validate_poiseuille, poiseuille.plot_poiseuille, options=("forms", "var"),
         records=(("monaghan", {"forms": ["monaghan"]}), ("morris", {"forms": ["morris"]}))),
    Case("parallel", parallel.validate_parallel, parallel.plot_parallel, ranks=4),
    Case("tank", tank.validate_tank, tank.plot_tank, ranks="cores", options=("var",)),
    Case("hill", hill.validate_hill, hill.plot_hill, ranks="cores", options=("var",)),
    Case("floating", floating.validate_floating, floating.plot_floating, ranks="cores", options=("var",)),
    Case("sloshing", sloshing.validate_sloshing, sloshing.plot_sloshing, ranks="cores", options=("var",)),
    Case("wavemaker", wavemaker.validate_wavemaker, wavemaker.plot_wavemaker, ranks="cores", options=("var",)),
    Case("cylinder", cylinder.validate_cylinder, cylinder.plot_cylinder, ranks="cores", options=("var",)),
    Case("dambreak", dambreak.validate_dambreak, dambreak.plot_dambreak, ranks="cores", options=("var",),
         headline=dambreak.headline, records=()),
)}


def run_records(size, out, nprocs=None, only=None, workroot=None, stream=sys.stderr):
    """Every case's runs of record at a size (Case.records), in CASES' order: OUT/CASE/SIZE[_SUFFIX]
    .json and .png; nprocs None: each case's default ranks. Returns the paths written."""
    written = []
    for name, case in CASES.items():
        if only and name not in only:
            continue
        for suffix, options in case.records:
            stem = size + ("_" + suffix if suffix else "")
            folder = Path(out) / name
            folder.mkdir(parents=True, exist_ok=True)
            work = Path(workroot or tempfile.mkdtemp(prefix="sph3d-records-")) / name / stem
            print("sph3d records: %s %s in %s" % (name, stem, work), file=stream, flush=True)
            res = case.run(size, work, nprocs or case.default_ranks(), **options)
            res["workdir"] = str(work)
            write_json(res, folder / (stem + ".json"))
            case.plot(res, folder / (stem + ".png"))
            written += [folder / (stem + ".json"), folder / (stem + ".png")]
    return written


def write_json(res, path):
    """The summary as JSON. Keys starting with "_" are the run's in-memory extras (the dam
    break's plotted series, which its probe files hold) and stay out of it."""
    def conv(o):
        if isinstance(o, Path):
            return str(o)
        if isinstance(o, (np.floating, np.integer)):
            return o.item()
        raise TypeError(type(o))
    res = {k: v for k, v in res.items() if not k.startswith("_")}
    Path(path).write_text(json.dumps(res, indent=1, default=conv))
