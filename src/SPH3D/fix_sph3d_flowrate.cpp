/* SPH3D: fix sph3d/flowrate. The paper drives its channel and hill flows with
   "an external horizontal force F^e updated at each temporal iteration in
   order to impose the correct mass flow rate" (Issa, Lee, Violeau, Laurence
   2005). Here, after the forces of step n (post_force):

     U^n   = sum m u_d / sum m over the fluid of the group        (mass-weighted bulk velocity)
     D^n   = (U^n - U^{n-1}) / dt^{n-1} - F^{n-1}                 (measured mean of the other accelerations)
     Dt^n  = (1 - beta) Dt^{n-1} + beta D^n                      (smoothed; Dt = D at the first update)
     F^n   = alpha (U0 - U^n) / dt^n - Dt^n

   and m F^n is added along d to every fluid particle of the group. With
   alpha = beta = 1 this is the dead-beat rule F^n = F^{n-1} + (U0-U^n)/dt^n
   - (U^n-U^{n-1})/dt^{n-1}, which asks the next step to land on U0 and so passes
   step-to-step noise straight into F; alpha < 1 relaxes the correction over
   about 1/alpha steps and beta < 1 averages the drag estimate over about 1/beta
   steps, so noise in U is not amplified. One MPI_Allreduce per step. F and the
   controller's memory are written to restart files. */

#include "fix_sph3d_flowrate.h"
#include "sph3d_args.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_sph3d.h"
#include "sph3d_restart.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPH3DFlowrate::FixSPH3DFlowrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dir(0), target(0.0), alpha(0.1), beta(0.02), fbody(0.0), ubar(0.0),
    ubar_prev(0.0), dt_prev(0.0), drag(0.0), started(0), pair(nullptr)
{
  if (narg < 5)
    error->all(FLERR, "fix sph3d/flowrate: expected fix ID group sph3d/flowrate x|y|z U0 [keyword value ...]");
  dir = SPH3D::word_choice(error, "fix sph3d/flowrate", "direction", arg[3], {"x", "y", "z"});
  target = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(target > 0.0))
    error->all(FLERR, "fix sph3d/flowrate: target bulk velocity U0 must be > 0, got {} "
               "(reverse the flow by the sign of the geometry, not of U0)", arg[4]);
  int iarg = 5;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "fix sph3d/flowrate: keyword '{}' needs a value", key);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(value > 0.0 && value <= 1.0))
      error->all(FLERR, "fix sph3d/flowrate: {} must be in (0, 1], got {}", key, arg[iarg + 1]);
    if (key == "relax") alpha = value;
    else if (key == "smooth") beta = value;
    else error->all(FLERR, "fix sph3d/flowrate: unknown keyword '{}'", key);
    iarg += 2;
  }
  scalar_flag = vector_flag = global_freq = 1;    // a global scalar and 3-vector, every step
  size_vector = 3;
  extscalar = extvector = 0;
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixSPH3DFlowrate::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DFlowrate::init()
{
  pair = PairSPH3D::require(lmp, "fix sph3d/flowrate", groupbit, group->names[igroup]);
  if (!domain->periodicity[dir])
    error->all(FLERR, "fix sph3d/flowrate: the box is not periodic in {}: a bulk velocity along it would push "
               "the fluid into the walls (make the box periodic in {}, or drive the flow by fix addforce)",
               "xyz"[dir], "xyz"[dir]);
}

/* ---------------------------------------------------------------------- */

void FixSPH3DFlowrate::setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

double FixSPH3DFlowrate::bulk_velocity()
{
  const double *const *v = atom->v;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  if (pair->params().ordered) return bulk_velocity_exact();
  double local[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    local[0] += mass[type[i]] * v[i][dir];
    local[1] += mass[type[i]];
  }
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[0] / all[1];
}

// summation ordered: the velocities summed in fixed point per type (2^-30 of U0 a unit; the masses are
// per type), then the types in their order: the same bits on any number of ranks and in any atom order.
// No sum can overflow while every |u| <= 2^10 U0 (2^40 units) and the group has at most 2^22 fluid
// particles (2^62 units in all); beyond either it is an error.
double FixSPH3DFlowrate::bulk_velocity_exact()
{
  const int nt = atom->ntypes;
  const double unit = std::ldexp(target, -30);
  std::vector<long long> local(2 * (nt + 1), 0), all(2 * (nt + 1), 0);
  int over = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !pair->is_fluid(atom->type[i])) continue;
    const double q = atom->v[i][dir] / unit;
    if (!(std::fabs(q) <= 0x1p40)) {
      over = 1;
      continue;
    }
    local[2 * atom->type[i]] += std::llround(q);
    local[2 * atom->type[i] + 1]++;
  }
  MPI_Allreduce(local.data(), all.data(), 2 * (nt + 1), MPI_LONG_LONG, MPI_SUM, world);
  int over_all = 0;
  MPI_Allreduce(&over, &over_all, 1, MPI_INT, MPI_MAX, world);
  long long n = 0;
  for (int t = 1; t <= nt; t++) n += all[2 * t + 1];
  if (over_all || n > (1LL << 22))
    error->all(FLERR, "fix sph3d/flowrate: with summation ordered the bulk velocity is summed in fixed point, "
               "for at most 2^22 fluid particles each within 2^10 U0 = {}: group {} has {} particles{}",
               std::ldexp(target, 10), group->names[igroup], n, over_all ? " and a velocity beyond it" : "");
  double mom = 0.0, m = 0.0;
  for (int t = 1; t <= nt; t++) {
    mom += atom->mass[t] * ((double) all[2 * t] * unit);
    m += atom->mass[t] * (double) all[2 * t + 1];
  }
  return mom / m;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DFlowrate::post_force(int /*vflag*/)
{
  const double dt = update->dt;
  ubar = bulk_velocity();
  // the force of this step is recomputed at setup (a run after a run, or a
  // restart): only a real step advances the controller's memory
  if (update->setupflag && started) {
  } else {
    if (started) {
      const double d = (ubar - ubar_prev) / dt_prev - fbody;
      drag = (started > 1) ? (1.0 - beta) * drag + beta * d : d;
    }
    fbody = alpha * (target - ubar) / dt - drag;
    ubar_prev = ubar;
    dt_prev = dt;
    started = (started > 1) ? started : started + 1;
  }

  double **f = atom->f;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && pair->is_fluid(type[i])) f[i][dir] += mass[type[i]] * fbody;
}

/* ---------------------------------------------------------------------- */

double FixSPH3DFlowrate::compute_scalar()
{
  return fbody;
}

/* vector: 1 F (per unit mass), 2 bulk velocity U, 3 target U0 */
double FixSPH3DFlowrate::compute_vector(int n)
{
  if (n == 0) return fbody;
  if (n == 1) return ubar;
  return target;
}

/* ---------------------------------------------------------------------- */

// restart data: a tag and the format's version first (sph3d_restart.h)
static const double FLOWRATE_TAG = 53504833.0, FLOWRATE_VERSION = 2.0;

void FixSPH3DFlowrate::write_restart(FILE *fp)
{
  SPH3D::write_fix_restart(fp, comm->me, FLOWRATE_TAG, FLOWRATE_VERSION,
                           {fbody, ubar, ubar_prev, dt_prev, drag, (double) started});
}

void FixSPH3DFlowrate::restart(char *buf)
{
  const double *list = SPH3D::read_fix_restart(buf, FLOWRATE_TAG, FLOWRATE_VERSION, this, error);
  fbody = list[0];
  ubar = list[1];
  ubar_prev = list[2];
  dt_prev = list[3];
  drag = list[4];
  started = (int) list[5];
}
