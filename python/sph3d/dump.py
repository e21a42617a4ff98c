"""The one reader of LAMMPS text dumps: frames streamed one at a time, every
column as float64 exactly as LAMMPS printed it (MDAnalysis, through
sph3d.analysis.universe, keeps float32 positions and no extra columns).

    for fr in dump.frames("run.dump"):      # dict: step, time (if the dump has it), n,
        fr["box"], fr["columns"], fr["data"]    # box (3 x 2), column names, n x ncol
    cols = dump.columns(dump.frame("run.dump", -1))   # {name: array}, sorted by id
"""

import collections
from pathlib import Path

import numpy as np


class DumpError(ValueError):
    """A dump that cannot be read (said why)."""


def frames(path, who="sph3d.dump"):
    """Yield the frames of a LAMMPS text dump: dict(step, time where given, n, box (3x2), columns, data)."""
    path = Path(path)
    if not path.is_file():
        raise DumpError("%s: no dump file %s" % (who, path))
    with open(path) as fh:
        frame = {}
        while True:
            line = fh.readline()
            if not line:
                return
            if not line.startswith("ITEM:"):
                if line.strip():
                    raise DumpError("%s: %s is not a LAMMPS text dump (read '%s')" % (who, path, line.strip()[:60]))
                continue
            item = line[5:].strip()
            if item == "TIME":
                frame["time"] = float(fh.readline())
            elif item == "TIMESTEP":
                frame["step"] = int(fh.readline())
            elif item == "NUMBER OF ATOMS":
                frame["n"] = int(fh.readline())
            elif item.startswith("BOX BOUNDS"):
                if "xy" in item.split():
                    raise DumpError("%s: %s has a triclinic box (not supported)" % (who, path))
                frame["box"] = np.array([[float(v) for v in fh.readline().split()[:2]] for _ in range(3)])
            elif item.startswith("ATOMS"):
                cols = item.split()[1:]
                n = frame.get("n")
                if n is None or "step" not in frame:
                    raise DumpError("%s: %s: a frame without TIMESTEP or NUMBER OF ATOMS" % (who, path))
                rows = [fh.readline().split() for _ in range(n)]
                if any(len(r) != len(cols) for r in rows):
                    raise DumpError("%s: %s: frame at step %d is cut short or malformed" % (who, path, frame["step"]))
                frame.update(columns=cols, data=np.array(rows, dtype=float).reshape(n, len(cols)))
                yield frame
                frame = {}
            else:
                raise DumpError("%s: %s: unknown dump item '%s'" % (who, path, item))


def sorted_by_id(fr):
    """The frame with its rows in atom-ID order."""
    k = fr["columns"].index("id")
    return dict(fr, data=fr["data"][np.argsort(fr["data"][:, k], kind="stable")])


def frame(path, index=-1):
    """One frame (index as in a list: 0 the first, -1 the last), its rows sorted by id."""
    if index >= 0:
        for k, fr in enumerate(frames(path)):
            if k == index:
                return sorted_by_id(fr)
        raise DumpError("sph3d.dump: %s has no frame %d" % (path, index))
    last = collections.deque(frames(path), maxlen=-index)
    if len(last) < -index:
        raise DumpError("sph3d.dump: %s has no frame %d" % (path, index))
    return sorted_by_id(last[0])


def columns(fr):
    """A frame's columns by name."""
    return {c: fr["data"][:, k] for k, c in enumerate(fr["columns"])}
