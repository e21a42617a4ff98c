/* SPH3D: fix sph3d/dt -- adaptive time step of Eqs. (9)-(12). See docs/fix_sph3d_dt.md. */

#ifndef LMP_FIX_SPH3D_DT_H
#define LMP_FIX_SPH3D_DT_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSPH3DDt : public Fix {
 public:
  FixSPH3DDt(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;

 protected:
  double c_cfl, c_force, c_visc, dtmin, dtmax;
  double h, c0max, numax;
  double dt_parts[3];    // CFL, force, viscous candidates of the last evaluation
  int active;            // 1, 2, 3: which criterion set dt (0: a bound)
  class PairSPH3D *pair;
  void choose();
};

}    // namespace LAMMPS_NS

#endif
