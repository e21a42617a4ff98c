"""The validation cases, each a module of sph3d.cases that runs real decks
with the stock lmp, compares with its reference and returns a JSON-ready
summary (plot_* draws it as a PNG):

    /usr/bin/python3 -m sph3d validate CASE --size quick|default|paper --json F --plot F

CASE: poiseuille, parallel, dambreak, tank, hill, floating, sloshing, wavemaker.
"""

import json
from pathlib import Path

import numpy as np

from .cases import dambreak, floating, hill, parallel, poiseuille, sloshing, tank, wavemaker

CASES = {"poiseuille": (poiseuille.validate_poiseuille, poiseuille.plot_poiseuille),
         "parallel": (parallel.validate_parallel, parallel.plot_parallel),
         "dambreak": (dambreak.validate_dambreak, dambreak.plot_dambreak),
         "tank": (tank.validate_tank, tank.plot_tank),
         "hill": (hill.validate_hill, hill.plot_hill),
         "floating": (floating.validate_floating, floating.plot_floating),
         "sloshing": (sloshing.validate_sloshing, sloshing.plot_sloshing),
         "wavemaker": (wavemaker.validate_wavemaker, wavemaker.plot_wavemaker)}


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
