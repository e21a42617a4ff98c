"""Formatting the docs' tables (sph3d.report_tables, sph3d.report_bench): numbers, percentages,
Markdown tables, and the line that names a table's source records and the machines they were
measured on."""

import math

def f(x, p="%.3f"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else p % x


def pct(x, p="%+.1f"):
    return "-" if x is None else (p % (100.0 * x)) + " %"


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def where(m):
    """'date, cpu' of a result's machine record."""
    return "%s, %s" % (m.get("date", "?"), m.get("cpu", "?"))


def machines(d):
    """The machine records of a result, or of the rows it holds."""
    if isinstance(d, dict) and "machine" in d:
        return [d["machine"]]
    rows = d.values() if isinstance(d, dict) else d
    return [m for r in rows if isinstance(r, dict) for m in machines(r.get("summary", r))]


def source(rec, *keys):
    ms = sorted({where(m) for k in keys for m in machines(rec[k])})
    return "\n\n*From %s%s.*" % (", ".join("`docs/%s`" % rec.name(k) for k in keys),
                                 " (measured %s)" % "; ".join(ms) if ms else "")
