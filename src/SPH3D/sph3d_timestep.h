/* SPH3D: changing the time step between two steps, the way fix dt/reset does
   it: the elapsed time is accumulated first (so thermo's time stays the sum of
   the steps), then every class that caches dt is told. Used by fix sph3d/dt
   and fix sph3d/sample. */

#ifndef SPH3D_TIMESTEP_H
#define SPH3D_TIMESTEP_H

#include "error.h"
#include "fix.h"
#include "force.h"
#include "integrate.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

namespace SPH3D {

inline void set_timestep(LAMMPS_NS::LAMMPS *lmp, double dt)
{
  LAMMPS_NS::Update *update = lmp->update;
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (LAMMPS_NS::utils::strmatch(update->integrate_style, "^respa")) update->integrate->reset_dt();
  if (lmp->force->pair) lmp->force->pair->reset_dt();
  for (int i = 0; i < lmp->modify->nfix; i++) lmp->modify->fix[i]->reset_dt();
}

// fix move (prescribed motion of walls) refuses a time step that changes: an error at init naming both
// fixes, rather than LAMMPS's own at the first change
inline void refuse_fix_move(LAMMPS_NS::LAMMPS *lmp, const char *fixstyle, const char *why)
{
  for (int i = 0; i < lmp->modify->nfix; i++)
    if (LAMMPS_NS::utils::strmatch(lmp->modify->fix[i]->style, "^move"))
      lmp->error->all(FLERR, "{} {}, which fix move {} does not allow in this LAMMPS: with moving walls use a fixed "
                      "timestep (docs/fix_sph3d_euler.md, moving walls)", fixstyle, why, lmp->modify->fix[i]->id);
}

// physical time at the current step
inline double current_time(LAMMPS_NS::LAMMPS *lmp)
{
  const LAMMPS_NS::Update *u = lmp->update;
  return u->atime + (double) (u->ntimestep - u->atimestep) * u->dt;
}

}    // namespace SPH3D

#endif
