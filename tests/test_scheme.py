"""pair_style sph3d scheme paper: the paper's method by one keyword.

A column of water collapsing onto a floor of wall + three fictitious layers
(gravity, 150 steps, so that the walls' densities, the diffusion and the
viscous coefficient all act): `scheme paper` gives bit for bit the state of
the same deck with the paper's settings written out one by one (K = 16 as the
paper prints it, no diffusion, no artificial viscosity, boundary densities by
Eq. (13) free to fall below rho0, walls that pull, no cavitation floor), and a
state different from the style's defaults (else the comparison could not
fail). A keyword after it still applies: `scheme paper ddiff 0.1` is the
paper's settings with the diffusion."""

import pytest

from conftest import PREAMBLE, SETUP, run_lmp

DECK = PREAMBLE + SETUP + """region box block -0.05 0.25 -0.05 0.25 -0.09 0.4 units box
create_box 3 box
lattice sc 0.02 origin 0.5 0.5 0.5
region water block 0.0 0.1 0.0 0.2 0.0 0.2 units box
region floor block -0.05 0.25 -0.05 0.25 -0.08 -0.005 units box
create_atoms 1 region water
create_atoms 2 region floor
set type 2 type 3
region top block INF INF INF INF -0.02 -0.005 units box
group top region top
set group top type 2
mass * 0.008
pair_style sph3d 0.024 {options}
pair_coeff 1 1 fluid 1000 20 7 1e-4
pair_coeff 2 2 wall 1000 20 7
pair_coeff 3 3 fictitious 1000 20 7
neighbor 0.012 bin
neigh_modify every 1 delay 0 check yes
fix g all gravity 9.81 vector 0 0 -1
fix step all sph3d/euler
timestep 2.0e-4
run 150
write_data final.data
"""

PAPER = "kvisc 16 ddiff 0 avisc 0 walltension yes wallpull yes wallrho continuity cavitation none wall noslip"


def state(tmp_path, name, options):
    wd = tmp_path / name
    wd.mkdir()
    run_lmp(DECK.format(options=options), wd)
    text = (wd / "final.data").read_text()
    return text[text.index("Atoms"):]


@pytest.mark.parametrize("extra", ["", "ddiff 0.1"])
def test_scheme_paper_is_the_papers_settings(tmp_path, extra):
    got = state(tmp_path, "scheme", "scheme paper " + extra)
    want = state(tmp_path, "explicit", PAPER + " " + extra)
    assert got == want
    assert got != state(tmp_path, "defaults", extra)


def test_scheme_word_is_checked(tmp_path):
    p = run_lmp(DECK.format(options="scheme spartacus"), tmp_path, check=False)
    assert p.returncode != 0
    assert "pair_style sph3d: scheme must be sph3d or paper, got 'spartacus'" in p.stdout + p.stderr
