/* SPH3D: fix sph3d/euler. The paper integrates with "the classical first order
   Euler explicit scheme" (§4.2). Each step n -> n+1, with f^n from the force
   computation of the step before (or from setup):

   initial_integrate, fluid particles:
       u^{n+1}   = u^n + dt f^n / m                          (Eq. 8)
       r^{n+1}   = r^n + dt u^{n+1}                          (Eq. 3)
   pre_force, after communication / neighbour lists, all particles of the group:
       rho^{n+1} = rho^n + dt (drho/dt)(r^{n+1}, u^{n+1})    (Eqs. 7 and 13)
   then pair sph3d computes f^{n+1} from rho^{n+1}, r^{n+1}, u^{n+1}.

   Each update uses the newest values of the others (a semi-implicit,
   symplectic first-order Euler). Taking drho/dt from the old velocities
   instead (plain forward Euler on the pair rho-u) amplifies every acoustic
   mode by sqrt(1 + (omega dt)^2) per step: a tank at rest blew up within
   0.1 s when run so. Boundary particles keep the position and velocity the
   deck gives them (at rest, or driven by e.g. fix move). */
#include "fix_sph3d_euler.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair_sph3d.h"
#include "update.h"
#include "sph3d_timestep.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPH3DEuler::FixSPH3DEuler(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dt(0.0), pair(nullptr), ext{-HUGE_VAL, HUGE_VAL}, ext_all{0.0, 0.0}, ext_step(-1),
    one_traversal(0)
{
  if (narg != 3)
    error->all(FLERR, "fix {} takes no arguments after the group (fix ID group {}), got {}", style, style,
               narg - 3);
  // not LAMMPS's time_integrate flag: this fix moves fluid particles only, and boundary particles of its
  // group may be moved by fix move or fix rigid (moving walls) without LAMMPS warning of a double
  // integration; init() warns itself when another integrator moves the group's fluid particles
  time_integrate = 0;
  // output: the largest and the smallest rho/rho0 - 1 any fluid particle of the group has had
  vector_flag = global_freq = 1;    // a global 2-vector, every step
  size_vector = 2;
  extvector = 0;
}

/* ---------------------------------------------------------------------- */

int FixSPH3DEuler::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DEuler::init()
{
  const std::string me = std::string("fix ") + style;
  pair = PairSPH3D::require(lmp, me.c_str());    // its init_style, run before this, required atom_style sph3d
  dt = update->dt;
  // Eq. (7): evaluated here, before the forces (Euler), or by the pair with them (one traversal); one such fix
  pair->integrate_density_by_fix(id, one_traversal);

  // boundary particles outside the group keep their density for ever (the
  // paper's walls evolve by Eq. 13): say so
  bigint outside = 0, local = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->mask[i] & groupbit) && !pair->is_fluid(atom->type[i])) local++;
  MPI_Allreduce(&local, &outside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (outside > 0 && comm->me == 0)
    error->warning(FLERR, "{}: {} wall or fictitious particles are not in group {}: their densities "
                   "stay fixed (Eq. 13 not integrated)", me, outside, group->names[igroup]);

  // a rigid body made of fluid particles is no floating body: its particles would take the
  // body's motion while Eqs. (7)-(8) treat them as water (a floating body is wall + fictitious)
  for (int m = 0; m < modify->nfix; m++) {
    Fix *f = modify->fix[m];
    if (strncmp(f->style, "rigid", 5) != 0) continue;
    // fix rigid/small finds its bodies (and its infile's lines) through molecule IDs, which atom_style
    // sph3d does not carry itself (LAMMPS crashed reading the infile without them)
    if (strncmp(f->style, "rigid/small", 11) == 0 && !atom->molecule_flag)
      error->all(FLERR, "{}: fix {} ({}) needs molecule IDs, which atom_style sph3d does not carry: add them with "
                 "fix property/atom mol ghost yes and give each body's particles its ID with set group G mol N "
                 "(examples/floating/rigid_small.lmp), or use fix rigid (docs/moving_walls.md)", me, f->id, f->style);
    const bigint nfluid = pair->count_fluid(f->groupbit);
    if (nfluid > 0)
      error->all(FLERR, "{}: fix {} ({}) group {} holds {} fluid particles: a floating body is made "
                 "of wall and fictitious particles only (docs/fix_sph3d_euler.md, Floating bodies)", me, f->id, f->style,
                 group->names[f->igroup], nfluid);
  }

  // another integrator moving the same fluid particles would move them twice a step: an error
  for (int m = 0; m < modify->nfix; m++) {
    Fix *f = modify->fix[m];
    if (f == this || !f->time_integrate) continue;
    bigint mine = 0, both = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & f->groupbit) && pair->is_fluid(atom->type[i])) mine++;
    MPI_Allreduce(&mine, &both, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (both > 0)
      error->all(FLERR, "{}: fix {} ({}) also integrates {} of its fluid particles: they would move "
                 "twice a step (give each particle one integrator)", me, f->id, f->style, both);
  }
}

/* ----------------------------------------------------------------------
   drho/dt of the initial state, for output; rho is not changed at setup
------------------------------------------------------------------------- */

void FixSPH3DEuler::setup_pre_force(int /*vflag*/)
{
  pair->continuity();
  pair->density_extremes(groupbit, ext);    // the output's extremes include the state a run starts from
}

/* ---------------------------------------------------------------------- */

void FixSPH3DEuler::pre_force(int /*vflag*/)
{
  pair->continuity();
  pair->update_density(dt, groupbit, ext);    // Eqs. (7), (13); boundary rho >= rho0
}

/* ----------------------------------------------------------------------
   [1] the largest, [2] the smallest rho/rho0 - 1 of the group's fluid
   particles, over the states each run started from and every step
   integrated since the fix was defined (0 before the first run); one
   reduction per step asked
------------------------------------------------------------------------- */

double FixSPH3DEuler::compute_vector(int n)
{
  if (ext_step != update->ntimestep) {
    const double mine[2] = {ext[0], -ext[1]};
    double all[2];
    MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MAX, world);
    ext_all[0] = std::isfinite(all[0]) ? all[0] : 0.0;
    ext_all[1] = std::isfinite(all[1]) ? -all[1] : 0.0;
    ext_step = update->ntimestep;
  }
  return ext_all[n];
}

/* ---------------------------------------------------------------------- */

void FixSPH3DEuler::reset_dt()
{
  dt = update->dt;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DEuler::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *mass = atom->mass;
  const double *rho = atom->rho;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dtl = dt;
  double lo[3], hi[3];
  box_faces(lo, hi);
  int bad = -1;
  // transport P_b (pair_sph3d_transport.cpp): r moves with u~ = u + du, du = dt F_b/m
  double **du = pair->transport_on() ? pair->transport_shift() : nullptr;
  const std::vector<double> &fb = pair->transport_force();
  const bool have_fb = du && fb.size() >= 3 * (size_t) nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->is_fluid(type[i])) continue;
    const double dtm = dtl / mass[type[i]];
    v[i][0] += dtm * f[i][0];
    v[i][1] += dtm * f[i][1];
    v[i][2] += dtm * f[i][2];
    if (du) {
      for (int k = 0; k < 3; k++) du[i][k] = have_fb ? dtm * fb[3 * i + k] : 0.0;
      x[i][0] += dtl * (v[i][0] + du[i][0]);
      x[i][1] += dtl * (v[i][1] + du[i][1]);
      x[i][2] += dtl * (v[i][2] + du[i][2]);
    } else {
      x[i][0] += dtl * v[i][0];
      x[i][1] += dtl * v[i][1];
      x[i][2] += dtl * v[i][2];
    }
    if (broken_state(x[i], v[i], rho[i], lo, hi) && bad < 0) bad = i;    // the guards
  }
  if (bad >= 0) broken(bad);
}

/* ----------------------------------------------------------------------
   the box's fixed ('f') faces: a fluid particle past one is lost
------------------------------------------------------------------------- */

void FixSPH3DEuler::box_faces(double *lo, double *hi) const
{
  for (int d = 0; d < 3; d++) {
    lo[d] = domain->boundary[d][0] == 1 ? domain->boxlo[d] : -HUGE_VAL;
    hi[d] = domain->boundary[d][1] == 1 ? domain->boxhi[d] : HUGE_VAL;
  }
}

/* ----------------------------------------------------------------------
   a fluid particle with a non-finite state or past the box: stop the run
   and say which, where and when (rather than LAMMPS's "Lost atoms" later)
------------------------------------------------------------------------- */

void FixSPH3DEuler::broken(int i)
{
  const double *const *x = atom->x, *const *v = atom->v;
  const double t = SPH3D::current_time(lmp);
  const bool finite = std::isfinite(x[i][0] + x[i][1] + x[i][2] + v[i][0] + v[i][1] + v[i][2] + atom->rho[i]);
  error->one(FLERR,
             "fix {}: fluid particle {} {} at step {}, t = {:.8g}: x = ({:.6g}, {:.6g}, {:.6g}), "
             "u = ({:.6g}, {:.6g}, {:.6g}), rho = {:.6g} (box {:.6g}..{:.6g} x {:.6g}..{:.6g} x {:.6g}..{:.6g}); "
             "a blow-up or a particle through a wall: see docs/fix_sph3d_euler.md",
             style, atom->tag[i], finite ? "left the box" : "has a non-finite position, velocity or density",
             update->ntimestep, t, x[i][0], x[i][1], x[i][2], v[i][0], v[i][1], v[i][2], atom->rho[i],
             domain->boxlo[0], domain->boxhi[0], domain->boxlo[1], domain->boxhi[1], domain->boxlo[2],
             domain->boxhi[2]);
}
