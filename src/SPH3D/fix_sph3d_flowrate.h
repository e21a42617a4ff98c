/* SPH3D: fix sph3d/flowrate -- a uniform body force updated every step so that
   the bulk velocity of a fluid group holds a target. See docs/fix_sph3d_flowrate.md. */

#ifndef LMP_FIX_SPH3D_FLOWRATE_H
#define LMP_FIX_SPH3D_FLOWRATE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSPH3DFlowrate : public Fix {
 public:
  FixSPH3DFlowrate(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  int dir;             // 0, 1, 2
  double target;       // U0
  double alpha, beta;  // relaxation of the correction, smoothing of the drag estimate
  double fbody;        // F^n, per unit mass
  double ubar, ubar_prev, dt_prev, drag;    // controller memory
  int started;
  class PairSPH3D *pair;
  double bulk_velocity();
  double bulk_velocity_exact();    // summation ordered: in fixed point
};

}    // namespace LAMMPS_NS

#endif
