/* SPH3D: fix sph3d/dt. After each step's forces, the next step is

     dt = min(dt_CFL, dt_forces, dt_visc)                      Eq. (9)
     dt_CFL    = C_cfl h / c0                (C_cfl = 0.4)     Eq. (10)
     dt_forces = C_f min_a sqrt(h / |f_a|)   (C_f = 0.25)      Eq. (11)
     dt_visc   = C_v h^2 / nu                (C_v = 0.125)     Eq. (12)

   with c0 and nu the largest of the fluid types, f_a the acceleration of fluid
   particle a of the group (all forces over mass), then clipped to [min, max]
   if given. One MPI_Allreduce per step. The step is changed the way fix
   dt/reset does it, so thermo's time stays the sum of the steps. */

#include "fix_sph3d_dt.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_sph3d.h"
#include "sph3d_timestep.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPH3DDt::FixSPH3DDt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), c_cfl(0.4), c_force(0.25), c_visc(0.125), dtmin(0.0), dtmax(0.0), h(0.0),
    c0max(0.0), numax(0.0), active(0), pair(nullptr)
{
  dt_parts[0] = dt_parts[1] = dt_parts[2] = 0.0;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "fix sph3d/dt: keyword '{}' needs a value", key);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(value > 0.0)) error->all(FLERR, "fix sph3d/dt: {} must be > 0, got {}", key, arg[iarg + 1]);
    if (key == "cfl") c_cfl = value;
    else if (key == "force") c_force = value;
    else if (key == "visc") c_visc = value;
    else if (key == "min") dtmin = value;
    else if (key == "max") dtmax = value;
    else error->all(FLERR, "fix sph3d/dt: unknown keyword '{}'", key);
    iarg += 2;
  }
  if (dtmin > 0.0 && dtmax > 0.0 && dtmin > dtmax)
    error->all(FLERR, "fix sph3d/dt: min {} is larger than max {}", dtmin, dtmax);

  scalar_flag = vector_flag = global_freq = 1;    // a global scalar and 5-vector, every step
  size_vector = 5;
  extscalar = extvector = 0;
  nevery = 1;
}

/* ---------------------------------------------------------------------- */

int FixSPH3DDt::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DDt::init()
{
  pair = PairSPH3D::require(lmp, "fix sph3d/dt", groupbit, group->names[igroup]);
  SPH3D::refuse_fix_move(lmp, "fix sph3d/dt", "changes the time step");
  const SPH3D::Params &p = pair->params();
  h = p.h;
  c0max = numax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    if (p.is_fluid(i)) {
      c0max = std::fmax(c0max, p.c0[i]);
      numax = std::fmax(numax, p.nu[i]);
    }
  // the largest step it can take, as a CFL coefficient, against the density diffusion's limit
  double cmax = c_cfl;
  if (dtmax > 0.0) cmax = std::fmin(cmax, dtmax * c0max / h);
  pair->check_ddiff_step(-cmax, "fix sph3d/dt's largest step");
}

/* ---------------------------------------------------------------------- */

void FixSPH3DDt::setup(int /*vflag*/)
{
  end_of_step();
}

/* ---------------------------------------------------------------------- */

void FixSPH3DDt::choose()
{
  const double *const *f = atom->f;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double amax2 = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    const double im = 1.0 / mass[type[i]];
    const double a2 = (f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) * im * im;
    amax2 = std::fmax(amax2, a2);
  }
  double all;
  MPI_Allreduce(&amax2, &all, 1, MPI_DOUBLE, MPI_MAX, world);

  const double big = 1.0e300;
  dt_parts[0] = c_cfl * h / c0max;                                        // Eq. (10)
  dt_parts[1] = (all > 0.0) ? c_force * std::sqrt(h / std::sqrt(all)) : big;    // Eq. (11)
  dt_parts[2] = (numax > 0.0) ? c_visc * h * h / numax : big;             // Eq. (12)
  active = 1;
  for (int k = 1; k < 3; k++)
    if (dt_parts[k] < dt_parts[active - 1]) active = k + 1;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DDt::end_of_step()
{
  choose();
  double dt = dt_parts[active - 1];    // Eq. (9)
  if (dtmin > 0.0 && dt < dtmin) { dt = dtmin; active = 0; }
  if (dtmax > 0.0 && dt > dtmax) { dt = dtmax; active = 0; }
  SPH3D::set_timestep(lmp, dt);
}

/* ---------------------------------------------------------------------- */

double FixSPH3DDt::compute_scalar()
{
  return update->dt;
}

/* vector: 1 dt, 2 active criterion (1 CFL, 2 force, 3 viscous, 0 a bound),
   3 dt_CFL, 4 dt_forces, 5 dt_visc */
double FixSPH3DDt::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 1) return active;
  return dt_parts[n - 2];
}
