"""Every error message the styles can print is reached by a test: each
error->all/one message of src/SPH3D (sources and headers) must share a run of 25 characters of its
literal text with the tests (test_errors.py and the others check the message
in a real lmp run). Exempt, with the reason: the two checks of sph3d_attach
that refuse a library built against another LAMMPS (they need a second LAMMPS
build to reach), and sph3d_args.h's message, all of it its caller's words."""

import re

from conftest import ROOT

EXEMPT = ("SPH3D was built against LAMMPS", "SPH3D was built with integer sizes",
          # sph3d_args.h's word_choice: every word of it comes from its caller (style, keyword, words);
          # each caller's message is tested by its own words (test_errors: "mode must be integral or top")
          "{}: {} must be {}, got '{}'")


def messages():
    out = []
    for f in sorted(list((ROOT / "src" / "SPH3D").glob("*.cpp")) + list((ROOT / "src" / "SPH3D").glob("*.h"))):
        for m in re.finditer(r'error->(?:all|one)\(FLERR,\s*((?:"(?:[^"\\]|\\.)*"\s*)+)', f.read_text()):
            out.append((f.name, "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))))
    return out


def test_every_error_message_is_tested():
    msgs = messages()
    assert len(msgs) > 60          # the parse found the styles' messages
    tests = "".join(p.read_text() for p in (ROOT / "tests").glob("test_*.py") if p.name != "test_error_coverage.py")
    missing = []
    for f, text in msgs:
        if text.startswith(EXEMPT):
            continue
        pieces = [p.strip() for p in re.split(r"\{[^}]*\}", text) if len(p.strip()) >= 12]
        windows = [p[k:k + 25] for p in pieces for k in range(max(1, len(p) - 24))]
        if not any(w in tests for w in windows):
            missing.append("%s: %s" % (f, text[:100]))
    assert not missing, "\n".join(missing)
