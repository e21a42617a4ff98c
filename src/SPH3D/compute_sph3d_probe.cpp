/* SPH3D: compute sph3d/probe.

   Height of the free surface on a vertical line (x, y): the fluid volume
   fraction phi(z) = sum_b (m_b/rho_b) W(|r - r_b|) over fluid particles b is 1
   inside the fluid and falls to 1/2 at a flat free surface (half of the kernel
   is covered), whatever the resolution; the height is the highest z of the line
   where phi >= 1/2, found on a grid of spacing h/8 and refined linearly between
   the two grid points that bracket 1/2. 0 when the line is dry.

   Pressure at a point r: the Shepard interpolation
     p(r) = sum_b V_b p_b W(|r - r_b|) / sum_b V_b W(|r - r_b|)
   over fluid particles (V_b = m_b/rho_b, p_b from the EOS of pair sph3d), so a
   probe on a wall face reads the fluid next to it. 0 when no fluid is within 2.5h.

   Each rank sums its own particles; one MPI_Allreduce per evaluation. */

#include "compute_sph3d_probe.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair_sph3d.h"
#include "sph3d_kernel.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using SPH3D::KernelM5;

/* ---------------------------------------------------------------------- */

ComputeSPH3DProbe::ComputeSPH3DProbe(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), zlo(0.0), zhi(0.0), dz(0.0), pair(nullptr)
{
  int iarg = 3;
  int zset = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "height") {
      if (iarg + 3 > narg) error->all(FLERR, "compute sph3d/probe: 'height' needs x y");
      probes.push_back({1, utils::numeric(FLERR, arg[iarg + 1], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 2], false, lmp), 0.0});
      iarg += 3;
    } else if (key == "pressure") {
      if (iarg + 4 > narg) error->all(FLERR, "compute sph3d/probe: 'pressure' needs x y z");
      probes.push_back({0, utils::numeric(FLERR, arg[iarg + 1], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 2], false, lmp),
                        utils::numeric(FLERR, arg[iarg + 3], false, lmp)});
      iarg += 4;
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
  vector_flag = 1;
  size_vector = (int) probes.size();
  extvector = 0;
  vector = new double[size_vector];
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
  int dim;
  const double h = *(double *) pair->extract("h", dim);
  dz = h / 8.0;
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
  int dim;
  const double h = *(double *) pair->extract("h", dim);
  const double cut = KernelM5::support * h, cut2 = cut * cut;
  const int ngrid = (int) std::ceil((zhi - zlo) / dz) + 1;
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
      int g0 = (int) std::ceil((x[i][2] - half - zlo) / dz), g1 = (int) std::floor((x[i][2] + half - zlo) / dz);
      if (g0 < 0) g0 = 0;
      if (g1 > ngrid - 1) g1 = ngrid - 1;
      for (int g = g0; g <= g1; g++) {
        const double ddz = zlo + g * dz - x[i][2];
        phi[l * ngrid + g] += vol * KernelM5::W(std::sqrt(rh2 + ddz * ddz), h);
      }
    }
  }
  MPI_Allreduce(phi.data(), all.data(), (int) phi.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t l = 0; l < lines.size(); l++) {
    const double *f = &all[l * ngrid];
    double height = 0.0;
    for (int g = ngrid - 1; g >= 0; g--) {
      if (f[g] >= 0.5) {
        height = zlo + g * dz;
        if (g + 1 < ngrid && f[g + 1] < 0.5) height += dz * (f[g] - 0.5) / (f[g] - f[g + 1]);
        break;
      }
    }
    out[lines[l]] = height;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeSPH3DProbe::pressures(std::vector<double> &out)
{
  int dim;
  const double h = *(double *) pair->extract("h", dim);
  const double cut2 = (KernelM5::support * h) * (KernelM5::support * h);
  std::vector<int> points;
  for (size_t k = 0; k < probes.size(); k++)
    if (!probes[k].height) points.push_back((int) k);
  if (points.empty()) return;

  const double *press = pair->particle_pressure();
  std::vector<double> sums(2 * points.size(), 0.0), all(sums.size());
  double **x = atom->x;
  const double *rho = atom->rho, *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    const double vol = mass[type[i]] / rho[i];
    for (size_t k = 0; k < points.size(); k++) {
      const Probe &p = probes[points[k]];
      const double dx = x[i][0] - p.x, dy = x[i][1] - p.y, dzz = x[i][2] - p.z;
      const double r2 = dx * dx + dy * dy + dzz * dzz;
      if (r2 >= cut2) continue;
      const double w = vol * KernelM5::W(std::sqrt(r2), h);
      sums[2 * k] += w * press[i];
      sums[2 * k + 1] += w;
    }
  }
  MPI_Allreduce(sums.data(), all.data(), (int) sums.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t k = 0; k < points.size(); k++)
    out[points[k]] = (all[2 * k + 1] > 0.0) ? all[2 * k] / all[2 * k + 1] : 0.0;
}
