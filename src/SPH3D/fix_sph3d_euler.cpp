/* SPH3D: fix sph3d/euler. The paper integrates with "the classical first order
   Euler explicit scheme" (§4.2). Each step n -> n+1, with f^n and (drho/dt)^n
   from the force computation that ended step n-1 (or from setup):

     fluid particles:     u^{n+1}   = u^n + dt f^n / m           (Eq. 8)
                          r^{n+1}   = r^n + dt u^{n+1}           (Eq. 3)
                          rho^{n+1} = rho^n + dt (drho/dt)^n     (Eq. 7)
     boundary particles:  rho^{n+1} = rho^n + dt (drho/dt)^n     (Eq. 13)

   Positions use the updated velocity (the semi-implicit, symplectic form of
   first-order Euler). Boundary particles keep the position and velocity that
   the deck gives them (at rest, or driven by a fix such as fix move). */

#include "fix_sph3d_euler.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "pair_sph3d.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPH3DEuler::FixSPH3DEuler(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dt(0.0), pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "fix sph3d/euler takes no arguments after the group (fix ID group sph3d/euler), got {}",
               narg - 3);
  time_integrate = 1;
}

/* ---------------------------------------------------------------------- */

int FixSPH3DEuler::setmask()
{
  return INITIAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DEuler::init()
{
  pair = dynamic_cast<PairSPH3D *>(force->pair_match("^sph3d", 0));
  if (!pair) error->all(FLERR, "fix sph3d/euler requires pair_style sph3d");
  if (!atom->rho_flag) error->all(FLERR, "fix sph3d/euler requires atom_style sph3d");
  dt = update->dt;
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
  double *rho = atom->rho;
  const double *drho = atom->drho;
  const double *mass = atom->mass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dtl = dt;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    rho[i] += dtl * drho[i];
    if (!pair->is_fluid(type[i])) continue;
    const double dtm = dtl / mass[type[i]];
    v[i][0] += dtm * f[i][0];
    v[i][1] += dtm * f[i][1];
    v[i][2] += dtm * f[i][2];
    x[i][0] += dtl * v[i][0];
    x[i][1] += dtl * v[i][1];
    x[i][2] += dtl * v[i][2];
  }
}
