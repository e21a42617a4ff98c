/* SPH3D: fix sph3d/verlet. A second-order step that needs the pairs once:
   velocity Verlet (kick-drift-kick) for u and r, the trapezoidal rule for
   rho, with the rates of the step computed at predicted values. Each step
   n -> n+1, with f^n and drho^n from the step before (or from setup):

   initial_integrate, fluid particles:
       u^{n+1/2} = u^n + dt/2 f^n/m                        (Eq. 8)
       r^{n+1}   = r^n + dt u^{n+1/2}                      (Eq. 3)
       u*        = u^n + dt f^n/m                          the velocity the pair sees
   every particle of the group:
       rho*      = rho^n + dt drho^n                       (Eqs. 7, 13), floors
   pair sph3d, one traversal: f^{n+1}, drho^{n+1} from r^{n+1}, u*, rho*
   final_integrate:
       u^{n+1}   = u^{n+1/2} + dt/2 f^{n+1}/m
       rho^{n+1} = rho^n + dt/2 (drho^n + drho^{n+1}), floors

   LAMMPS's fix sph integrates rho and u in this way (the same predicted
   velocity, its "vest"), predicting rho over half a step where this fix
   predicts it over the whole step, the step's end. With rho* and u* the rates
   of a step are those of its end, so the pair needs no second pass over the
   pairs for Eq. (7) before the forces (fix sph3d/euler's order). Boundary particles keep the position and
   velocity the deck gives them (fix move, fix rigid); their densities are
   integrated as the fluid's (Eq. 13). */
#include "fix_sph3d_verlet.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "pair_sph3d.h"
#include "sph3d_restart.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int NSTATE = 8;     // doubles per particle in state
static constexpr int NRESTART = 4;   // of them in restart files: drho^n, f^n

/* ---------------------------------------------------------------------- */

FixSPH3DVerlet::FixSPH3DVerlet(LAMMPS *lmp, int narg, char **arg) :
    FixSPH3DEuler(lmp, narg, arg), state(nullptr), saved_step(-1)
{
  one_traversal = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < NSTATE; k++) state[i][k] = 0.0;
}

FixSPH3DVerlet::~FixSPH3DVerlet()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
}

int FixSPH3DVerlet::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DVerlet::init()
{
  FixSPH3DEuler::init();
  if (pair->transport_on())
    error->all(FLERR, "fix sph3d/verlet: pair_style sph3d transport is written for the Euler step: use fix "
               "sph3d/euler with transport (docs/fix_sph3d_verlet.md)");
}

/* ----------------------------------------------------------------------
   setup's force computation gave drho of the initial state (one traversal);
   rho is not changed at setup
------------------------------------------------------------------------- */

void FixSPH3DVerlet::setup_pre_force(int /*vflag*/)
{
  pair->density_extremes(groupbit, ext);
}

/* ---------------------------------------------------------------------- */

void FixSPH3DVerlet::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *const rho = atom->rho;
  const double *const drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dtl = dt, dth = 0.5 * dt;
  // f^n and drho^n: kept by the last step's final_integrate (a new run's setup recomputed atom->f
  // and atom->drho from u^n and rho^n, not from the predicted values the step used), else setup's
  const bool kept = saved_step == update->ntimestep - 1;
  double lo[3], hi[3];
  box_faces(lo, hi);
  int bad = -1;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *const s = state[i];
    if (!kept) {
      s[4] = drho[i];
      s[5] = f[i][0];
      s[6] = f[i][1];
      s[7] = f[i][2];
    }
    s[3] = rho[i];
    rho[i] += dtl * s[4];    // rho*, floored below
    if (!pair->is_fluid(type[i])) continue;
    const double dtm = dth / mass[type[i]];
    for (int k = 0; k < 3; k++) {
      const double a = dtm * s[5 + k];
      s[k] = v[i][k] + a;          // u^{n+1/2}
      x[i][k] += dtl * s[k];       // r^{n+1}
      v[i][k] = s[k] + a;          // u*
    }
    if (broken_state(x[i], v[i], rho[i], lo, hi) && bad < 0) bad = i;    // fix sph3d/euler's guards
  }
  if (bad >= 0) broken(bad);
  double unused[2] = {-HUGE_VAL, HUGE_VAL};
  pair->limit_density(groupbit, unused);    // the floors and bounds of rho*; LAMMPS sends it to the ghosts
}

/* ----------------------------------------------------------------------
   wallrho extrapolate: the boundary densities from the fluid's rho* (which
   reached the ghosts with the positions)
------------------------------------------------------------------------- */

void FixSPH3DVerlet::pre_force(int /*vflag*/)
{
  if (pair->wallrho_extrapolate()) pair->extrapolate_boundary_density(groupbit);
}

/* ---------------------------------------------------------------------- */

void FixSPH3DVerlet::final_integrate()
{
  double **v = atom->v, **f = atom->f;
  double *const rho = atom->rho;
  const double *const drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dth = 0.5 * dt;
  const bool extrapolated = pair->wallrho_extrapolate();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *const s = state[i];
    const bool fluid = pair->is_fluid(type[i]);
    // rho^{n+1}; with wallrho extrapolate a boundary density is the one taken from the fluid this step
    if (fluid || !extrapolated) rho[i] = s[3] + dth * (s[4] + drho[i]);
    s[4] = drho[i];
    s[5] = f[i][0];
    s[6] = f[i][1];
    s[7] = f[i][2];
    if (!fluid) continue;
    const double dtm = dth / mass[type[i]];
    v[i][0] = s[0] + dtm * f[i][0];
    v[i][1] = s[1] + dtm * f[i][1];
    v[i][2] = s[2] + dtm * f[i][2];
  }
  saved_step = update->ntimestep;
  pair->limit_density(groupbit, ext);
  pair->forward_density();    // the ghosts' rho^{n+1}, for what reads them at the end of the step
}

/* ----------------------------------------------------------------------
   a particle that joins the fluid at the end of a step (fix sph3d/open):
   its f and drho of this step, as final_integrate keeps them
------------------------------------------------------------------------- */

void FixSPH3DVerlet::adopt(int i)
{
  state[i][4] = atom->drho[i];
  for (int k = 0; k < 3; k++) state[i][5 + k] = atom->f[i][k];
}

/* ----------------------------------------------------------------------
   per-particle state: migrates with its particle, f^n and drho^n in restarts
------------------------------------------------------------------------- */

double FixSPH3DVerlet::memory_usage()
{
  return (double) atom->nmax * NSTATE * sizeof(double);
}

void FixSPH3DVerlet::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NSTATE, "fix_sph3d_verlet:state");
}

void FixSPH3DVerlet::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NSTATE; k++) state[j][k] = state[i][k];
}

int FixSPH3DVerlet::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSTATE; k++) buf[k] = state[i][k];
  return NSTATE;
}

int FixSPH3DVerlet::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSTATE; k++) state[nlocal][k] = buf[k];
  return NSTATE;
}

int FixSPH3DVerlet::pack_restart(int i, double *buf)
{
  buf[0] = NRESTART + 1;    // LAMMPS's convention: the count first
  for (int k = 0; k < NRESTART; k++) buf[1 + k] = state[i][4 + k];
  return NRESTART + 1;
}

void FixSPH3DVerlet::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NRESTART; k++) state[nlocal][4 + k] = extra[nlocal][m++];
}

int FixSPH3DVerlet::size_restart(int /*nlocal*/)
{
  return NRESTART + 1;
}

int FixSPH3DVerlet::maxsize_restart()
{
  return NRESTART + 1;
}

// the global part: a tag and the format's version (as fix sph3d/flowrate's), then the step whose f^n and
// drho^n the particles' parts hold
static const double VERLET_TAG = 53504833.0, VERLET_VERSION = 1.0;

void FixSPH3DVerlet::write_restart(FILE *fp)
{
  SPH3D::write_fix_restart(fp, comm->me, VERLET_TAG, VERLET_VERSION, {(double) saved_step});
}

void FixSPH3DVerlet::restart(char *buf)
{
  const double *list = SPH3D::read_fix_restart(buf, VERLET_TAG, VERLET_VERSION, this, error);
  saved_step = (bigint) list[0];
}
