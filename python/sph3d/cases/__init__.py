"""Validation cases, one module each, owning its constants (sph3d.validate
registers them for ``python3 -m sph3d validate CASE``)."""

from pathlib import Path

import numpy as np

G = 9.81    # m/s^2: the decks' fix gravity


def key_values(path):
    """The 'key value key value ...' line a deck prints into its .info file, as floats."""
    w = Path(path).read_text().split()
    return {w[k]: float(w[k + 1]) for k in range(0, len(w) - 1, 2)}


def zero_crossing_period(t, y):
    """The mean period between the upward zero crossings of y (linear interpolation)."""
    s = np.sign(y)
    up = np.where((s[:-1] < 0) & (s[1:] >= 0))[0]
    tc = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    return float(np.mean(np.diff(tc))) if len(tc) >= 2 else float("nan"), len(tc)


def run_size(case, sizes, runner, size, workdir, nprocs, extra=None):
    """The runs of one size of a case (sizes: {size: {run name: deck variables}}), each in
    workdir/CASE_SIZE_NAME (with the deck variables extra over each run's own): a JSON-ready dict
    with this machine's provenance."""
    from .. import provenance
    if size not in sizes:
        raise SystemExit("validate %s: size %r is not one of %s" % (case, size, ", ".join(sizes)))
    out = {"case": case, "size": size, "ranks": nprocs, "machine": provenance.machine(), "runs": {}}
    if extra:
        out["extra"] = dict(extra)
    for name, v in sizes[size].items():
        out["runs"][name] = runner(Path(workdir) / ("%s_%s_%s" % (case, size, name)), nprocs=nprocs,
                                   **dict(v, **(extra or {})))
    return out


def sized(case, sizes, runner):
    """validate(size, workdir, nprocs=2, extra=None) of a case whose sizes are runs of one runner."""
    def validate(size, workdir, nprocs=2, extra=None):
        return run_size(case, sizes, runner, size, workdir, nprocs, extra)
    validate.__name__ = "validate_" + case
    validate.__doc__ = "The runs of a size of the %s case (%s), by %s." % (case, ", ".join(sizes), runner.__name__)
    return validate
