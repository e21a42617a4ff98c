"""Reading a LAMMPS log: the thermo table of each run and the summary of the
last run's loop. The one log reader of the package (validations, benchmarks
and tests use it). ``log`` is a path (str or Path) or the log's text."""

import re
from pathlib import Path

import numpy as np

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
# the lines that change the particle count (sph3d.run's progress reads them as they come)
CREATED = re.compile(r"\s*Created (\d+) atoms")
READ_ATOMS = re.compile(r"^\s+(\d+) atoms$", re.M)    # read_data's "  N atoms"
DELETED = re.compile(r"\s*Deleted \d+ atoms, new total = (\d+)")
TOTAL_WALL = re.compile(r"Total wall time: (\d+):(\d+):(\d+)")
MEMORY = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes")
NUMBER = r"(?<![\w^.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"    # not the 3 of m^3 or x2


def text(log):
    """The log's text, from a path or the text itself."""
    if isinstance(log, Path):
        return log.read_text()
    if "\n" not in log and Path(log).is_file():
        return Path(log).read_text()
    return log


def thermo_tables(log):
    """Every thermo table of the log, in run order: [(columns, rows)], rows a
    2-D float array (a table ends at 'Loop time' or any line that is not a row
    of numbers of the header's width; WARNING lines inside it are skipped)."""
    lines = text(log).splitlines()
    tables = []
    k = 0
    while k < len(lines):
        words = lines[k].split()
        if words[:1] == ["Step"]:
            cols, rows = words, []
            k += 1
            while k < len(lines):
                if lines[k].startswith("WARNING"):
                    k += 1
                    continue
                w = lines[k].split()
                if len(w) != len(cols):
                    break
                try:
                    rows.append([float(x) for x in w])
                except ValueError:
                    break
                k += 1
            tables.append((cols, np.array(rows, dtype=float).reshape(-1, len(cols))))
            continue
        k += 1
    return tables


def thermo(log, run=None):
    """(columns, rows) of one run's thermo table (run = 0, 1, ..., -1), or with
    run=None the rows of every run with the first run's columns, concatenated."""
    tables = thermo_tables(log)
    if not tables:
        raise ValueError("no thermo table in the log")
    if run is not None:
        return tables[run]
    cols = tables[0][0]
    rows = [r for c, r in tables if c == cols]
    return cols, np.concatenate(rows) if rows else np.zeros((0, len(cols)))


def column(log, name, run=None):
    """One thermo column (by its header name) as an array."""
    cols, rows = thermo(log, run)
    return rows[:, cols.index(name)]


def loop(log):
    """The last run: loop seconds, ranks, steps, atoms, LAMMPS's timer breakdown
    (section -> seconds averaged over ranks), its neighbour counts, and its
    thermo table (thermo_cols, thermo)."""
    t = text(log)
    m = LOOP.findall(t)
    if not m:
        raise ValueError("no 'Loop time' in the log")
    secs, ranks, steps, atoms = m[-1]
    at = t.rindex("Loop time of")
    tail = t[at:]
    timers = {}
    for sec in ("Pair", "Neigh", "Comm", "Output", "Modify"):
        mm = re.search(r"^%s\s*\|\s*(\S+)\s*\|\s*(\S+)" % sec, tail, re.M)
        if mm:
            timers[sec] = float(mm.group(2))
    mm = re.search(r"^Other\s*\|\s*\|\s*(\S+)", tail, re.M)
    if mm:
        timers["Other"] = float(mm.group(1))
    tables = thermo_tables(t[:at])
    cols, rows = tables[-1] if tables else (None, np.zeros((0, 0)))
    # the per-rank particle counts of the run's end (ave, max, min over ranks)
    counts = {}
    for name in ("Nlocal", "Nghost"):
        mm = re.search(r"^%s:\s*(\S+) ave\s+(\S+) max\s+(\S+) min" % name, tail, re.M)
        if mm:
            counts[name.lower()] = {"ave": float(mm.group(1)), "max": float(mm.group(2)), "min": float(mm.group(3))}
    mm = re.search(r"^Comm\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)", tail, re.M)
    if mm:
        counts["comm_s"] = {"min": float(mm.group(1)), "avg": float(mm.group(2)), "max": float(mm.group(3))}
    nb = re.findall(r"Total # of neighbors = (\d+)", t)
    builds = re.findall(r"Neighbor list builds = (\d+)", t)
    return {"loop_s": float(secs), "ranks": int(ranks), "steps": int(steps), "atoms": int(atoms),
            "timers": timers, "thermo_cols": cols, "thermo": rows.tolist(), "per_rank": counts,
            "lammps_neighbors": int(nb[-1]) if nb else None,
            "lammps_builds": int(builds[-1]) if builds else None}


def total_wall_s(log):
    """LAMMPS's 'Total wall time' (the whole process, set-up included), in seconds."""
    h, m, sec = TOTAL_WALL.findall(text(log))[-1]
    return 3600 * int(h) + 60 * int(m) + int(sec)


def memory_mbytes(log):
    """The last run's 'Per MPI rank memory allocation' (min, avg, max) in Mbytes, or None."""
    m = MEMORY.findall(text(log))
    return tuple(float(v) for v in m[-1]) if m else None


def atoms_read(log):
    """The particle count of the last read_data ('  N atoms'), or None."""
    m = READ_ATOMS.findall(text(log))
    return int(m[-1]) if m else None


def printed(log, prefix):
    """The numbers of the last log line that starts with prefix (a deck's print), as floats
    (a digit after a letter or ^ is not a number: "0.5 m^3" gives [0.5])."""
    lines = [l for l in text(log).splitlines() if l.startswith(prefix)]
    if not lines:
        raise ValueError("no line starting with %r in the log" % prefix)
    return [float(v) for v in re.findall(NUMBER, lines[-1][len(prefix):])]
