/* SPH3D: changing the time step between two steps, the way fix dt/reset does
   it: the elapsed time is accumulated first (so thermo's time stays the sum of
   the steps), then every class that caches dt is told. Used by fix sph3d/dt
   and fix sph3d/sample. */

#ifndef SPH3D_TIMESTEP_H
#define SPH3D_TIMESTEP_H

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

// physical time at the current step
inline double current_time(LAMMPS_NS::LAMMPS *lmp)
{
  const LAMMPS_NS::Update *u = lmp->update;
  return u->atime + (double) (u->ntimestep - u->atimestep) * u->dt;
}

}    // namespace SPH3D

#endif
