"""The docs' tables are the runs of record: `python3 -m sph3d report --check`
(sph3d.report) re-renders every marked table of README.md and docs/ and every
generated table file from the JSON named in docs/results.json, and fails on a
difference. The check must pass on the tree as committed, and must fail when a
figure of a record changes (a table copied by hand would not follow), when a
page names a table that does not exist, and when a record is missing."""

import json
import shutil
import subprocess

import pytest

from conftest import ROOT, env


def check(root):
    return subprocess.run(["/usr/bin/python3", "-m", "sph3d", "report", "--check", "--root", str(root)],
                          cwd=ROOT, env=env(), capture_output=True, text=True, timeout=300)


@pytest.fixture
def tree(tmp_path):
    """A copy of what the report reads: README.md, docs/, and the bench and tools scripts behind its tables."""
    dst = tmp_path / "tree"
    shutil.copytree(ROOT / "docs", dst / "docs", ignore=shutil.ignore_patterns("*.png"))
    shutil.copytree(ROOT / "bench", dst / "bench", ignore=shutil.ignore_patterns("__pycache__"))
    for sub in ("python", "tools"):
        shutil.copytree(ROOT / sub, dst / sub, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "README.md", dst / "README.md")
    return dst


def test_every_table_matches_its_record():
    r = check(ROOT)
    assert r.returncode == 0, "tables differ from their records (run `make report`):\n" + r.stdout + r.stderr


def test_the_pages_have_tables():
    """The pages that quote results carry rendered blocks (a page rewritten by hand would lose them)."""
    for page, names in {"README.md": ["readme-validation", "bench-peer"],
                        "docs/validation/hill.md": ["hill-convergence"],
                        "docs/validation/dambreak.md": ["dambreak-record", "dambreak-convergence"],
                        "docs/benchmarks/README.md": ["bench-peer", "bench-memory", "bench-scaling"]}.items():
        text = (ROOT / page).read_text()
        for n in names:
            assert "<!-- report:%s -->" % n in text and "<!-- /report:%s -->" % n in text, (page, n)


def test_a_changed_figure_is_caught(tree):
    path = tree / "docs" / "validation" / "dambreak" / "summary.json"
    d = json.loads(path.read_text())
    d["H2"]["rms_2.5_6"] += 0.01          # 1 cm more error than the record: every table quoting it is stale
    path.write_text(json.dumps(d))
    r = check(tree)
    assert r.returncode == 1
    assert "docs/validation/dambreak.md: dambreak-record" in r.stdout
    assert "README.md: readme-validation" in r.stdout


def test_a_changed_generated_file_is_caught(tree):
    path = tree / "docs" / "validation" / "hill" / "scan.md"
    path.write_text(path.read_text().replace("|", "| ", 1))
    r = check(tree)
    assert r.returncode == 1 and "validation/hill/scan.md" in r.stdout


def test_an_unknown_table_is_an_error(tree):
    p = tree / "docs" / "validation" / "tank.md"
    p.write_text(p.read_text() + "\n<!-- report:no-such-table -->\n<!-- /report:no-such-table -->\n")
    r = check(tree)
    assert r.returncode != 0 and "no table named 'no-such-table'" in r.stderr


def test_every_record_exists_and_is_tracked():
    idx = json.loads((ROOT / "docs" / "results.json").read_text())
    tracked = set(subprocess.run(["git", "ls-files", "docs"], cwd=ROOT, capture_output=True, text=True).stdout.split())
    for key, rel in idx["records"].items():
        assert (ROOT / "docs" / rel).is_file(), key
        if tracked:    # in a git checkout (CI's clone is one)
            assert "docs/" + rel in tracked, key


def test_summaries_name_their_committed_files():
    """A committed dam-break summary names probe files that lie beside it, and carries no series."""
    idx = json.loads((ROOT / "docs" / "results.json").read_text())
    for key in ("dambreak", "dambreak_paper_1rank", "dambreak_paper_2rank"):
        path = ROOT / "docs" / idx["records"][key]
        d = json.loads(path.read_text())
        assert "series" not in d and "_series" not in d, key
        for k, v in d["files"].items():
            for name in (v if isinstance(v, list) else [v]):
                assert (path.parent / name).is_file(), (key, k, name)
