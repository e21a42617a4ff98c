/* SPH3D: the global restart data of the fixes (sph3d/flowrate, sph3d/verlet, sph3d/open): a tag and
   the format's version, then the fix's values. A file of another format (an older SPH3D's, or another
   code's fix of the same name) is an error naming the fix, not values read as garbage. */

#ifndef LMP_SPH3D_RESTART_H
#define LMP_SPH3D_RESTART_H

#include "error.h"
#include "fix.h"

#include <cstdio>
#include <vector>

namespace SPH3D {

// LAMMPS calls write_restart on every rank; rank 0 writes
inline void write_fix_restart(FILE *fp, int me, double tag, double version, const std::vector<double> &values)
{
  if (me != 0) return;
  std::vector<double> list = {tag, version};
  list.insert(list.end(), values.begin(), values.end());
  const int n = (int) (list.size() * sizeof(double));
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

// the values after the tag and the version
inline const double *read_fix_restart(const char *buf, double tag, double version, LAMMPS_NS::Fix *fix,
                                      LAMMPS_NS::Error *error)
{
  const double *list = (const double *) buf;
  if (list[0] != tag || list[1] != version)
    error->all(FLERR, "fix {}: this restart file's state of fix {} is not of format {} (written by another SPH3D, "
               "or by another code's fix of that name): rerun from a data file", fix->style, fix->id, (int) version);
  return list + 2;
}

}    // namespace SPH3D

#endif
