"""fix sph3d/dt: the step equals Eqs. (9)-(12) computed here from the particles'
own state (forces, masses) at several steps of the collapse deck, for each
criterion made active in turn; thermo's time is the sum of the steps.
Tolerance 1e-12 relative: the same formula, evaluated in another language."""

import math

import numpy as np
import pytest

from conftest import EXAMPLES

DR = 0.02
H = 1.2 * DR
C0 = 10.0 * math.sqrt(2 * 9.81 * 0.2)


def scene(L, fixargs, nu):
    text = (EXAMPLES / "collapse" / "in.collapse").read_text()
    text = text.replace("variable edir   index ..", "variable edir   index %s" % EXAMPLES)
    body = "\n".join(l for l in text.splitlines() if not l.startswith("python sph3d_load"))
    body = body.replace("index 0.02", "").replace("run            ${nrun}", "")
    body = body.replace("fix            bal all balance 200 1.1 shift x 10 1.05", "").replace(" f_bal", "")
    L.command("variable dr index %g" % DR)
    L.command("variable nu index %g" % nu)
    L.commands_string(body)
    L.command("fix dt all sph3d/dt " + fixargs)
    L.command("thermo 1")


@pytest.mark.parametrize("fixargs,nu,expect", [("", 1e-6, 1), ("cfl 10 force 0.01", 1e-6, 2), ("", 0.5, 3)])
def test_dt_formula(lammps_instance, fixargs, nu, expect):
    L = lammps_instance
    scene(L, fixargs, nu)
    kw = dict(zip(fixargs.split()[::2], map(float, fixargs.split()[1::2])))
    total = 0.0
    seen = set()
    for k in range(6):
        L.command("run 20 post no")
        n = L.extract_global("nlocal")
        f = np.array(L.numpy.extract_atom("f")[:n])
        t = np.array(L.numpy.extract_atom("type")[:n])
        amax = np.max(np.linalg.norm(f[t == 1], axis=1)) / (1000.0 * DR ** 3)
        parts = [kw.get("cfl", 0.4) * H / C0, kw.get("force", 0.25) * math.sqrt(H / amax),
                 kw.get("visc", 0.125) * H * H / nu]
        vec = [L.extract_fix("dt", 0, 1, i) for i in range(5)]
        assert vec[2:] == pytest.approx(parts, rel=1e-12)
        assert vec[0] == pytest.approx(min(parts), rel=1e-12)
        assert vec[0] == L.extract_fix("dt", 0, 0) == L.extract_global("dt")
        assert int(vec[1]) == 1 + int(np.argmin(parts))
        seen.add(int(vec[1]))
    assert expect in seen
    # elapsed time: with a varying dt, thermo time must be the sum of the steps
    L.command("variable t equal time")
    L.command("fix sum all ave/time 1 1 1 f_dt file /dev/null")
    before = L.extract_variable("t")
    for _ in range(30):
        total += L.extract_global("dt")
        L.command("run 1 post no")
    assert L.extract_variable("t") - before == pytest.approx(total, rel=1e-12)
