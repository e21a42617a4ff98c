"""compute sph3d/probe and fix sph3d/sample's file output on scenes with known
answers (in-process LAMMPS, run 0: the state is exactly the one set).

- height, mode top: a block of fluid on a lattice of spacing dr whose top layer
  is at z_t occupies the volume up to z_t + dr/2; the kernel volume fraction
  crosses 1/2 there to within 0.05 dr (the kernel sum of a lattice is not
  exactly a half-space; measured below 0.02 dr at two resolutions and two
  h/dr), and a dry line reads 0;
- height, mode integral (the default): the wetted length of the line is the
  column's water volume per unit area, dr sum_k rho0/rho(z_k) over its layers
  (hydrostatic water is compressed: 0.6 % at the bottom of this block), within
  0.05 dr (the same lattice-sum budget); a drop of 8 particles over the line
  adds at most its volume-equivalent length (the diameter of a sphere of its
  volume, 2.48 dr), where mode top jumps to the drop;
- pressure (extrapolate hydrostatic: no fix gravity here, so the plain Shepard
  sum; the free block's edges, a kernel radius from the points, carry the
  truncated-kernel accelerations that the dynamic extrapolation would add; the
  wall sensors in a tank at rest are tests/test_scene.py): with the hydrostatic
  density (the inverse of Eq. 2 for p = rho0 g (d - z)) the interpolated pressure at interior points equals
  rho0 g (d - z) to 0.5 % of rho0 g d (a linear field, interpolated with the
  kernel's symmetric weights; the free surface and the walls are 2.5 h away);
- pressure with disc D nx ny nz: the mean over the disc's 49 points (a square
  grid of spacing D/8 within it), equal to the mean of the same points read as
  point probes to round-off (1e-12), and in the same linear field the value at
  its centre within the point probe's 0.5 % budget (the disc's mean of a linear
  field is its centre's)."""

import numpy as np
import pytest

from conftest import SETUP

G, RHO0, C0 = 9.81, 1000.0, 20.0


def block(L, dr, hfac, depth, extra="", mode="top"):
    B = RHO0 * C0 ** 2 / 7
    L.commands_string(SETUP + f"""region box block -0.5 1.5 -0.5 1.5 -0.5 1.5 units box
create_box 1 box
lattice sc {dr} origin 0.5 0.5 0.5
region fl block 0 1 0 1 0 {depth} units box
create_atoms 1 region fl
mass 1 {RHO0 * dr ** 3}
variable rhoh atom {RHO0}*(1+{RHO0}*{G}*({depth}-z)/{B})^(1/7)
set group all sph/rho v_rhoh
pair_style sph3d {hfac * dr}
pair_coeff 1 1 fluid {RHO0} {C0} 7 1e-6
compute pr all sph3d/probe height 0.5 0.5 height 0.37 0.61 height 1.3 0.5 pressure 0.5 0.5 0.2 &
        pressure 0.43 0.52 0.3 pressure 0.6 0.4 0.15 zrange 0 1.2 mode {mode} extrapolate hydrostatic
{extra}
thermo_style custom step c_pr[1] c_pr[2] c_pr[3] c_pr[4] c_pr[5] c_pr[6]
run 0
""")
    return [L.extract_compute("pr", 0, 1)[k] for k in range(6)]


def test_disc_is_the_mean_of_its_points(lammps_instance):
    dr, depth, D, c = 0.05, 0.5, 0.12, (0.5, 0.45, 0.25)
    s = D / 8.0
    pts = [(c[0], c[1] + i * s, c[2] + j * s) for i in range(-4, 5) for j in range(-4, 5) if i * i + j * j <= 16]
    assert len(pts) == 49
    probes = " ".join("pressure %.17g %.17g %.17g" % p for p in pts)
    extra = (f"compute disc all sph3d/probe pressure {c[0]} {c[1]} {c[2]} disc {D} 1 0 0 extrapolate hydrostatic\n"
             f"compute pts all sph3d/probe {probes} extrapolate hydrostatic\n"
             "variable d equal c_disc[1]\nvariable q equal c_pts[1]")
    block(lammps_instance, dr, 1.2, depth, extra=extra)
    L = lammps_instance
    disc = L.extract_compute("disc", 0, 1)[0]
    mean = np.mean([L.extract_compute("pts", 0, 1)[k] for k in range(len(pts))])
    assert abs(disc - mean) <= 1e-12 * abs(mean), (disc, mean)
    assert abs(disc - RHO0 * G * (depth - c[2])) < 0.005 * RHO0 * G * depth, disc


@pytest.mark.parametrize("dr,hfac", [(0.05, 1.2), (0.025, 1.2), (0.05, 1.5)])
def test_height_and_pressure(lammps_instance, dr, hfac):
    depth = 0.5
    vals = block(lammps_instance, dr, hfac, depth)
    ztop = (np.floor(depth / dr - 0.5) + 0.5) * dr      # top lattice layer (origin 0.5 dr)
    for hgt in vals[:2]:
        assert abs(hgt - (ztop + 0.5 * dr)) < 0.05 * dr, (hgt, ztop + 0.5 * dr)
    assert vals[2] == 0.0                               # x = 1.3 is outside the block: dry
    for p, z in zip(vals[3:], (0.2, 0.3, 0.15)):
        assert abs(p - RHO0 * G * (depth - z)) < 0.005 * RHO0 * G * depth


def test_sample_file(lammps_instance, tmp_path):
    f = tmp_path / "probes.txt"
    L = lammps_instance
    block(L, 0.05, 1.2, 0.5, extra=f"fix 1 all sph3d/euler\nfix g all gravity {G} vector 0 0 -1\n"
                                   f"timestep 1e-4\nvariable two equal 2.0\n"
                                   f"fix s all sph3d/sample 0.0007 file {f} c_pr[1] c_pr[4] v_two f_1[1] f_1")
    L.command("run 30")
    lines = f.read_text().splitlines()
    assert lines[0].startswith("# fix s sph3d/sample") and lines[1].split() == ["#", "time", "c_pr[1]",
                                                                               "c_pr[4]", "v_two", "f_1[1]", "f_1"]
    rows = np.array([[float(x) for x in l.split()] for l in lines[2:]])
    # a fix's vector element, then all of it (fix sph3d/euler: the running largest and smallest rho/rho0 - 1):
    # the largest never decreasing, the smallest never increasing, to what the fix gives after the run's
    # last two steps (past the last sample; the file's 10 digits: 1e-9 relative)
    assert rows.shape[1] == 1 + 3 + 1 + 2 and np.all(rows[:, 4] == rows[:, 5])
    assert np.all(np.diff(rows[:, 4]) >= 0) and np.all(np.diff(rows[:, 6]) <= 0)
    assert L.numpy.extract_fix("1", 0, 1, 0) >= rows[-1, 4] * (1 - 1e-9)
    assert L.numpy.extract_fix("1", 0, 1, 1) <= rows[-1, 6] + 1e-9 * abs(rows[-1, 6])
    # t = 0 (from run 0 and again from run 30: written once), then 0.0007 k up to 30 steps of 1e-4
    assert np.allclose(rows[:, 0], 0.0007 * np.arange(len(rows)), atol=1e-12) and len(rows) == 5
    assert np.all(rows[:, 3] == 2.0)
    # the block is unconfined and starts to spread, so only the first sample is the hydrostatic value
    assert np.all(np.abs(rows[:, 1] - 0.5) < 0.05 * 0.05) and abs(rows[0, 2] - RHO0 * G * 0.3) < 0.005 * RHO0 * G * 0.5


@pytest.mark.parametrize("dr,hfac,mode", [(0.05, 1.2, "top"), (0.05, 1.5, "top"), (0.05, 1.2, "integral")])
def test_numpy_height_equals_the_compute(lammps_instance, dr, hfac, mode):
    """sph3d.analysis.free_surface_height (used by bench/ on the peer's
    particles) is the compute's definition: on a perturbed block (positions
    jittered by 0.2 dr, so that nothing is a lattice coincidence) the two agree
    to 1e-9 dr (summation order only)."""
    from sph3d.analysis import free_surface_height
    L = lammps_instance
    depth = 0.5
    vals = block(L, dr, hfac, depth, extra=f"displace_atoms all random {0.2 * dr} {0.2 * dr} {0.2 * dr} 7 units box",
                 mode=mode)
    n = L.get_natoms()
    x = np.array(L.numpy.extract_atom("x")[:n])
    rho = np.array(L.numpy.extract_atom("rho")[:n])
    vol = RHO0 * dr ** 3 / rho
    for (x0, y0), hc in zip(((0.5, 0.5), (0.37, 0.61), (1.3, 0.5)), vals[:3]):
        hn = free_surface_height(x, vol, x0, y0, hfac * dr, 0.0, 1.2, mode=mode)
        assert abs(hn - hc) < 1e-9 * dr, (x0, y0, hn, hc)
    assert vals[0] > 0.3    # the lines through the block are wet


DROP = """
create_atoms 1 single 0.475 0.475 0.875 units box
create_atoms 1 single 0.525 0.475 0.875 units box
create_atoms 1 single 0.475 0.525 0.875 units box
create_atoms 1 single 0.525 0.525 0.875 units box
create_atoms 1 single 0.475 0.475 0.925 units box
create_atoms 1 single 0.525 0.475 0.925 units box
create_atoms 1 single 0.475 0.525 0.925 units box
create_atoms 1 single 0.525 0.525 0.925 units box
set region drop sph/rho 1000.0
"""


@pytest.mark.parametrize("dr,hfac", [(0.05, 1.2), (0.025, 1.2), (0.05, 1.5)])
def test_height_integral_is_the_water_volume(lammps_instance, dr, hfac):
    depth = 0.5
    vals = block(lammps_instance, dr, hfac, depth, mode="integral")
    B = RHO0 * C0 ** 2 / 7
    zk = (np.arange(int(round(depth / dr))) + 0.5) * dr          # the column's layers
    wet = dr * np.sum(1.0 / (1.0 + RHO0 * G * (depth - zk) / B) ** (1 / 7))
    for hgt in vals[:2]:
        assert abs(hgt - wet) < 0.05 * dr, (hgt, wet)
    assert vals[2] == 0.0


def _drop_heights(L, mode):
    # the drop's cube of 2 x 2 x 2 particles sits on the line (0.5, 0.5), 0.35 m over the block
    return block(L, 0.05, 1.2, 0.5, extra="region drop block 0.4 0.6 0.4 0.6 0.8 1.0 units box\n" + DROP,
                 mode=mode)


def test_height_integral_counts_a_drop_by_its_volume(tmp_path):
    """A drop over the line: the integral changes by at most the drop's
    volume-equivalent length, the top mode reads the drop's top."""
    from lammps import lammps
    import sph3d
    out = {}
    for mode in ("integral", "top"):
        for drop in (False, True):
            L = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
            sph3d.attach(L)
            out[mode, drop] = (_drop_heights(L, mode) if drop else block(L, 0.05, 1.2, 0.5, mode=mode))[0]
            L.close()
    dr = 0.05
    d_len = (6 * 8 / np.pi) ** (1 / 3) * dr    # diameter of a sphere of the drop's 8 dr^3
    rise = out["integral", True] - out["integral", False]
    assert 0.0 < rise <= d_len, (rise, d_len)
    assert out["top", True] > 0.9 > 0.5 + 0.1 > out["top", False]
