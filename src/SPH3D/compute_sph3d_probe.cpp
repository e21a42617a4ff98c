/* SPH3D: compute sph3d/probe.

   Height of the free surface on a vertical line (x, y), from the fluid volume
   fraction phi(z) = sum_b (m_b/rho_b) W(|r - r_b|) over fluid particles b: 1
   inside the fluid, 1/2 at a flat free surface, whatever the resolution.
     mode integral (default): the wetted length of the line, as a resistance-
       wire gauge reads it, zlo + int min(phi, 1) dz from zlo - 2.5h (the kernel
       tails of the water standing on the floor zlo) to zhi; a drop over the
       line adds only its own volume-equivalent length;
     mode top: the highest z where phi >= 1/2, refined linearly between the
       two grid points that bracket 1/2 (a drop over the line reads as the
       surface).
   Both on a grid of spacing h/8; 0 when the line is dry.

   Pressure at a point r_s, each fluid particle's pressure carried to r_s by
   the momentum equation, grad p = rho (g - a) (inviscid; after Adami, Hu,
   Adams 2012, whose wall pressure uses the same balance):
     p(r_s) = sum_b V_b W_sb [p_b + rho_b (g - a_b).(r_s - r_b)] / sum_b V_b W_sb,
   V_b = m_b/rho_b, g the gravity of the scene (fix gravity), a_b = f_b/m_b
   the particle's acceleration (extrapolate dynamic, the default) or 0
   (extrapolate hydrostatic). So a sensor on a wall reads the pressure at the
   wall: the plain Shepard sum reads the fluid a kernel radius away (16 % low
   on the floor of a tank 0.3 m deep at dr = 2 cm, more at a stagnation
   point); in the interior the correction sums to about zero by symmetry.
   0 when no fluid is within 2.5h. The carry is sph3d_boundary.h's, which
   wallrho extrapolate uses too.

   Each rank sums its own particles; one MPI_Allreduce per evaluation. */

#include "compute_sph3d_probe.h"
#include "sph3d_args.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair_sph3d.h"
#include "sph3d_boundary.h"
#include "sph3d_kernel.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using SPH3D::KernelM5;
using SPH3D::carry_add;
using SPH3D::carry_value;

/* ---------------------------------------------------------------------- */

ComputeSPH3DProbe::ComputeSPH3DProbe(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), zlo(0.0), zhi(0.0), dz(0.0), mode(INTEGRAL), dynamic(1), pair(nullptr)
{
  int iarg = 3;
  int zset = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "height") {
      if (iarg + 3 > narg) error->all(FLERR, "compute sph3d/probe: 'height' needs x y");
      probes.push_back({1, utils::numeric(FLERR, arg[iarg + 1], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 2], false, lmp), 0.0, 0.0, {0.0, 0.0, 0.0}});
      iarg += 3;
    } else if (key == "pressure") {
      if (iarg + 4 > narg) error->all(FLERR, "compute sph3d/probe: 'pressure' needs x y z");
      probes.push_back({0, utils::numeric(FLERR, arg[iarg + 1], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 2], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 3], false, lmp), 0.0, {0.0, 0.0, 0.0}});
      iarg += 4;
    } else if (key == "disc") {
      // the preceding pressure probe reads the mean over a disc (a transducer's face) of diameter D
      // centred on its point, normal to (nx, ny, nz)
      if (iarg + 5 > narg) error->all(FLERR, "compute sph3d/probe: 'disc' needs D nx ny nz");
      if (probes.empty() || probes.back().height || probes.back().disc > 0.0)
        error->all(FLERR, "compute sph3d/probe: 'disc' follows the 'pressure x y z' it applies to (once)");
      Probe &p = probes.back();
      p.disc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(p.disc > 0.0)) error->all(FLERR, "compute sph3d/probe: disc diameter must be > 0, got {}", arg[iarg + 1]);
      double len = 0.0;
      for (int d = 0; d < 3; d++) {
        p.n[d] = utils::numeric(FLERR, arg[iarg + 2 + d], false, lmp);
        len += p.n[d] * p.n[d];
      }
      if (!(len > 0.0)) error->all(FLERR, "compute sph3d/probe: disc normal must not be zero");
      for (int d = 0; d < 3; d++) p.n[d] /= std::sqrt(len);
      iarg += 5;
    } else if (key == "mode") {
      if (iarg + 2 > narg) error->all(FLERR, "compute sph3d/probe: 'mode' needs integral or top");
      mode = SPH3D::word_choice(error, "compute sph3d/probe", key, arg[iarg + 1], {"integral", "top"}) == 0
          ? INTEGRAL : TOP;
      iarg += 2;
    } else if (key == "extrapolate") {
      if (iarg + 2 > narg) error->all(FLERR, "compute sph3d/probe: 'extrapolate' needs hydrostatic or dynamic");
      dynamic = SPH3D::word_choice(error, "compute sph3d/probe", key, arg[iarg + 1], {"hydrostatic", "dynamic"});
      iarg += 2;
    } else if (key == "zrange") {
      if (iarg + 3 > narg) error->all(FLERR, "compute sph3d/probe: 'zrange' needs zlo zhi");
      zlo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      zhi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(zhi > zlo)) error->all(FLERR, "compute sph3d/probe: zrange needs zlo < zhi, got {} {}", zlo, zhi);
      zset = 1;
      iarg += 3;
    } else {
      error->all(FLERR, "compute sph3d/probe: unknown keyword '{}'", key);
    }
  }
  if (probes.empty()) error->all(FLERR, "compute sph3d/probe: give at least one 'height x y' or 'pressure x y z'");
  if (!zset) {
    zlo = domain->boxlo[2];
    zhi = domain->boxhi[2];
  }
  // every probe inside the simulation box
  for (size_t k = 0; k < probes.size(); k++) {
    const Probe &p = probes[k];
    const double c[3] = {p.x, p.y, p.z};
    for (int d = 0; d < (p.height ? 2 : 3); d++)
      if (!(c[d] >= domain->boxlo[d] && c[d] <= domain->boxhi[d]))
        error->all(FLERR, "compute sph3d/probe: {} probe {} at {} = {} is outside the box ({} to {})",
                   p.height ? "height" : "pressure", k + 1, "xyz"[d], c[d], domain->boxlo[d], domain->boxhi[d]);
  }
  disc_points();
  vector_flag = 1;
  size_vector = (int) probes.size();
  extvector = 0;
  vector = new double[size_vector];
}

/* ----------------------------------------------------------------------
   the points each pressure probe reads: its point, or on a disc the points
   of a square grid of spacing D/8 within it (49 points; equal areas, so the
   disc's mean is their mean: a pressure linear across the disc reads its
   value at the centre), in the plane normal to n
------------------------------------------------------------------------- */

void ComputeSPH3DProbe::disc_points()
{
  points.clear();
  for (size_t k = 0; k < probes.size(); k++) {
    const Probe &p = probes[k];
    if (p.height) continue;
    if (p.disc <= 0.0) {
      points.push_back({(int) k, p.x, p.y, p.z, 1.0});
      continue;
    }
    // two unit vectors spanning the disc: e1 normal to n and to the axis n is least along, e2 = n x e1
    const double *n = p.n;
    const int a = (std::fabs(n[0]) <= std::fabs(n[1]) && std::fabs(n[0]) <= std::fabs(n[2])) ? 0
                  : (std::fabs(n[1]) <= std::fabs(n[2]) ? 1 : 2);
    double e1[3] = {0.0, 0.0, 0.0};
    e1[a] = 1.0;
    const double dot = n[a];
    double len = 0.0;
    for (int d = 0; d < 3; d++) {
      e1[d] -= dot * n[d];
      len += e1[d] * e1[d];
    }
    for (int d = 0; d < 3; d++) e1[d] /= std::sqrt(len);
    const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
    const double R = 0.5 * p.disc, s = p.disc / 8.0;
    for (int i = -4; i <= 4; i++)
      for (int j = -4; j <= 4; j++) {
        const double u = i * s, v = j * s;
        if (u * u + v * v > R * R * (1.0 + 1e-12)) continue;
        points.push_back({(int) k, p.x + u * e1[0] + v * e2[0], p.y + u * e1[1] + v * e2[1],
                          p.z + u * e1[2] + v * e2[2], 1.0});
      }
  }
}

/* ---------------------------------------------------------------------- */

ComputeSPH3DProbe::~ComputeSPH3DProbe()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeSPH3DProbe::init()
{
  pair = PairSPH3D::require(lmp, "compute sph3d/probe");
  const double h = pair->params().h;
  dz = h / 8.0;
  check_points();
}

/* ----------------------------------------------------------------------
   a pressure probe inside a solid reads nothing physical: the boundary
   particles' volume fraction there, sum_b V_b W over wall and fictitious
   particles, is 1/2 on a flat wall face, up to about 3/4 in a concave corner
   of two faces and 7/8 of three; above 0.9 the point is at least about h
   inside the solid (checked when a run starts)
------------------------------------------------------------------------- */

void ComputeSPH3DProbe::check_points()
{
  const double h = pair->params().h;
  const double cut2 = (KernelM5::support * h) * (KernelM5::support * h);
  std::vector<double> frac(probes.size(), 0.0), all(probes.size());
  double **x = atom->x;
  const double *rho = atom->rho, *mass = atom->mass;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (pair->is_fluid(type[i]) || !(rho[i] > 0.0)) continue;
    const double vol = mass[type[i]] / rho[i];
    for (size_t k = 0; k < probes.size(); k++) {
      const Probe &p = probes[k];
      if (p.height) continue;
      const double dx = x[i][0] - p.x, dy = x[i][1] - p.y, dzz = x[i][2] - p.z;
      const double r2 = dx * dx + dy * dy + dzz * dzz;
      if (r2 < cut2) frac[k] += vol * KernelM5::W(std::sqrt(r2), h);
    }
  }
  MPI_Allreduce(frac.data(), all.data(), (int) frac.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t k = 0; k < probes.size(); k++)
    if (all[k] > 0.9)
      error->all(FLERR,
                 "compute sph3d/probe: pressure probe {} at ({}, {}, {}) is inside a solid (boundary particles "
                 "fill {:.2f} of its kernel; a sensor on a wall face has about 0.5)",
                 k + 1, probes[k].x, probes[k].y, probes[k].z, all[k]);
}

/* ---------------------------------------------------------------------- */

void ComputeSPH3DProbe::compute_vector()
{
  invoked_vector = update->ntimestep;
  std::vector<double> out(probes.size(), 0.0);
  heights(out);
  pressures(out);
  for (size_t k = 0; k < probes.size(); k++) vector[k] = out[k];
}

/* ---------------------------------------------------------------------- */

void ComputeSPH3DProbe::heights(std::vector<double> &out)
{
  const double h = pair->params().h;
  const double cut = KernelM5::support * h, cut2 = cut * cut;
  // integral: from zlo - 2.5h, so that the kernel tails of water on the floor count
  const double zbot = (mode == INTEGRAL) ? zlo - cut : zlo;
  const int ngrid = (int) std::ceil((zhi - zbot) / dz) + 1;
  std::vector<int> lines;
  for (size_t k = 0; k < probes.size(); k++)
    if (probes[k].height) lines.push_back((int) k);
  if (lines.empty()) return;

  std::vector<double> phi(lines.size() * ngrid, 0.0), all(phi.size());
  double **x = atom->x;
  const double *rho = atom->rho, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    const double vol = mass[type[i]] / rho[i];
    for (size_t l = 0; l < lines.size(); l++) {
      const Probe &p = probes[lines[l]];
      const double dx = x[i][0] - p.x, dy = x[i][1] - p.y;
      const double rh2 = dx * dx + dy * dy;
      if (rh2 >= cut2) continue;
      const double half = std::sqrt(cut2 - rh2);
      int g0 = (int) std::ceil((x[i][2] - half - zbot) / dz), g1 = (int) std::floor((x[i][2] + half - zbot) / dz);
      if (g0 < 0) g0 = 0;
      if (g1 > ngrid - 1) g1 = ngrid - 1;
      for (int g = g0; g <= g1; g++) {
        const double ddz = zbot + g * dz - x[i][2];
        phi[l * ngrid + g] += vol * KernelM5::W(std::sqrt(rh2 + ddz * ddz), h);
      }
    }
  }
  MPI_Allreduce(phi.data(), all.data(), (int) phi.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t l = 0; l < lines.size(); l++) {
    const double *f = &all[l * ngrid];
    double height = 0.0;
    if (mode == INTEGRAL) {
      // trapezoidal rule over the grid (its end at zhi within dz/2 of zhi)
      double wet = 0.0;
      for (int g = 0; g + 1 < ngrid; g++) wet += 0.5 * dz * (std::min(f[g], 1.0) + std::min(f[g + 1], 1.0));
      height = (wet > 0.0) ? zlo + wet : 0.0;
    } else {
      for (int g = ngrid - 1; g >= 0; g--) {
        if (f[g] >= 0.5) {
          height = zlo + g * dz;
          if (g + 1 < ngrid && f[g + 1] < 0.5) height += dz * (f[g] - 0.5) / (f[g] - f[g + 1]);
          break;
        }
      }
    }
    out[lines[l]] = height;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeSPH3DProbe::pressures(std::vector<double> &out)
{
  const double h = pair->params().h;
  const double cut = KernelM5::support * h, cut2 = cut * cut;
  if (points.empty()) return;

  const double *press = pair->particle_pressure();
  const double *g = pair->gravity();
  std::vector<double> sums(3 * points.size(), 0.0), all(sums.size());    // the carry's sums (sph3d_boundary.h)
  // a bounding sphere per probe (its disc's radius + the support): most particles skip its points
  std::vector<double> reach(probes.size(), 0.0);
  for (size_t k = 0; k < probes.size(); k++) reach[k] = (0.5 * probes[k].disc + cut) * (0.5 * probes[k].disc + cut);
  double **x = atom->x, **f = atom->f;
  const double *rho = atom->rho, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    const double vol = mass[type[i]] / rho[i];
    // grad p / rho = g - a: g alone (hydrostatic), or with the particle's acceleration f/m
    double ge[3] = {g[0], g[1], g[2]};
    if (dynamic)
      for (int d = 0; d < 3; d++) ge[d] -= f[i][d] / mass[type[i]];
    int near = -1;    // the probe whose sphere holds i (points are grouped by probe)
    for (size_t k = 0; k < points.size(); k++) {
      const Point &p = points[k];
      if (p.probe != near) {
        const Probe &c = probes[p.probe];
        const double cx = x[i][0] - c.x, cy = x[i][1] - c.y, cz = x[i][2] - c.z;
        if (cx * cx + cy * cy + cz * cz >= reach[p.probe]) {
          while (k + 1 < points.size() && points[k + 1].probe == p.probe) k++;
          continue;
        }
        near = p.probe;
      }
      const double dx = x[i][0] - p.x, dy = x[i][1] - p.y, dzz = x[i][2] - p.z;
      const double r2 = dx * dx + dy * dy + dzz * dzz;
      if (r2 >= cut2) continue;
      // p_b + rho_b (g - a_b).(r_s - r_b), r_s - r_b = -(dx, dy, dzz)
      carry_add(&sums[3 * k], vol * KernelM5::W(std::sqrt(r2), h), press[i], rho[i], ge, -dx, -dy, -dzz);
    }
  }
  MPI_Allreduce(sums.data(), all.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);
  // a probe reads its points' mean (weights w); a point with no fluid within 2.5h reads 0 (a dry sensor)
  std::vector<double> num(probes.size(), 0.0), den(probes.size(), 0.0);
  for (size_t k = 0; k < points.size(); k++) {
    const double pk = (all[3 * k] > 0.0) ? carry_value(&all[3 * k]) : 0.0;
    num[points[k].probe] += points[k].w * pk;
    den[points[k].probe] += points[k].w;
  }
  for (size_t k = 0; k < probes.size(); k++)
    if (!probes[k].height) out[k] = num[k] / den[k];
}
