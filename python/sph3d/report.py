"""The tables of README.md and docs/ rendered from the runs of record.

    /usr/bin/python3 -m sph3d report [--check] [--root DIR]

docs/results.json names one committed JSON per case and size (its records).
A Markdown file holds a generated table between two markers,

    <!-- report:NAME -->
    ...rendered by TABLES[NAME] (report_tables.py) from the records...
    <!-- /report:NAME -->

and `report` rewrites what lies between them; `--check` rewrites nothing and
exits 1 naming every block whose text differs from what the records give
(tests/test_report.py runs it). Whole generated files (GENERATED: the hill's
scan table, the stability map's cells) are checked the same way.
A number that a page quotes outside such a block is not a measurement.
"""

import json
import re
import sys
from pathlib import Path

from .report_tables import TABLES    # the renderers, by the names the pages use

MARK = re.compile(r"(<!-- report:([\w-]+) -->\n)(.*?)(<!-- /report:\2 -->)", re.S)


class Records:
    """The index docs/results.json and the files it names, read once each."""

    def __init__(self, root):
        self.root = Path(root)
        self.docs = self.root / "docs"
        self.index = json.loads((self.docs / "results.json").read_text())
        self._cache = {}

    def path(self, key):
        return self.docs / self.index["records"][key]

    def __getitem__(self, key):
        if key not in self._cache:
            self._cache[key] = json.loads(self.path(key).read_text())
        return self._cache[key]

    def name(self, key):
        """The record's file relative to docs/, for a table's source line."""
        return self.index["records"][key]


def _script(root, name):
    """A bench script of the tree as a module (its table function is the one its runs use)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("sph3d_bench_" + name, Path(root) / "bench" / (name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _stability_md(key):
    def make(root, rec):
        import tempfile
        with tempfile.TemporaryDirectory() as d:
            _script(root, "stability").table(rec[key], Path(d) / "map.md")
            return (Path(d) / "map.md").read_text()
    return make


def _disorder_md(key):
    def make(root, rec):
        d = rec[key]
        title = "with the transport velocity " if key.endswith("transport") else ""
        opt = " --transport" if title else ""
        return ("# The channel on disordered particles %s(%s, bench/disorder_channel.py%s)\n\n"
                % (title, d["date"], opt)) + _script(root, "disorder_channel").table(d["runs"])
    return make


# whole files that a bench script writes from a record: (file under docs/, what it must read)
GENERATED = {
    "validation/hill/scan.md": lambda root, rec: _script(root, "hill_scan").table(rec["hill_scan"]),
    "validation/dambreak_scan/scan_0p04.md": lambda root, rec: _script(root, "dambreak_scan").table(
        rec["dambreak_scan"], 0.04),
    "validation/dambreak_lag/lag_0p04.md": lambda root, rec: _script(root, "dambreak_lag").table(
        rec["dambreak_lag"], 0.04),
    "validation/integrators/quick.md": lambda root, rec: _script(root, "integrators").table(rec["integrators_quick"]),
    "stability/map.md": _stability_md("stability"),
    "stability/map_verlet.md": _stability_md("stability_verlet"),
    "validation/poiseuille/disorder.md": _disorder_md("poiseuille_disorder"),
    "validation/poiseuille/transport.md": _disorder_md("poiseuille_transport"),
}


def pages(root):
    root = Path(root)
    return [root / "README.md"] + sorted((root / "docs").rglob("*.md"))


def render_text(text, rec, path="?"):
    """The text with every marked block re-rendered; unknown names are errors."""
    def sub(m):
        name = m.group(2)
        if name not in TABLES:
            raise KeyError("%s: no table named %r (known: %s)" % (path, name, ", ".join(sorted(TABLES))))
        return m.group(1) + TABLES[name](rec).rstrip("\n") + "\n" + m.group(4)
    return MARK.sub(sub, text)


def run(root, check=False, out=sys.stdout):
    rec = Records(root)
    stale = []
    for page in pages(root):
        text = page.read_text()
        if "<!-- report:" not in text:
            continue
        new = render_text(text, rec, page)
        if new != text:
            names = [m.group(2) for m, n in zip(MARK.finditer(text), MARK.finditer(new)) if m.group(3) != n.group(3)]
            stale.append("%s: %s" % (page.relative_to(root), ", ".join(names) or "blocks"))
            if not check:
                page.write_text(new)
    for name, make in GENERATED.items():
        path = rec.docs / name
        want = make(root, rec)
        if path.read_text() != want:
            stale.append(name)
            if not check:
                path.write_text(want)
    for line in stale:
        print(("stale: " if check else "rendered: ") + line, file=out)
    return 1 if (check and stale) else 0


def add_arguments(ap):
    """The command's options (python3 -m sph3d report)."""
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if a table differs from its records")
    ap.add_argument("--root", default=str(Path(__file__).resolve().parents[2]), help="the checkout (default: this one)")


def main_args(a):
    if not (Path(a.root) / "docs" / "results.json").is_file():
        print("python3 -m sph3d report: no docs/results.json under %s (run it in a checkout of SPH3D, or give "
              "--root)" % a.root, file=sys.stderr)
        return 2
    return run(a.root, a.check)
