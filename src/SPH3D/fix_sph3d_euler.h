/* SPH3D: fix sph3d/euler -- first-order explicit Euler time integration (§4.2).
   See docs/fix_sph3d_euler.md. */

#ifndef LMP_FIX_SPH3D_EULER_H
#define LMP_FIX_SPH3D_EULER_H

#include "fix.h"

#include <cmath>

namespace LAMMPS_NS {

class FixSPH3DEuler : public Fix {
 public:
  FixSPH3DEuler(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void reset_dt() override;
  double compute_vector(int) override;
  // a particle that joins the group as fluid after its step's forces (fix sph3d/open): what the
  // integrator keeps of it; nothing for Euler (f and rho are the particle's own)
  virtual void adopt(int) {}

 protected:
  double dt;
  class PairSPH3D *pair;
  double ext[2];            // this rank's running largest, smallest rho/rho0 - 1 of the fluid (since the fix was defined)
  double ext_all[2];        // the ranks' extremes at ext_step
  bigint ext_step;
  int one_traversal;     // 0: Eq. (7) in pre_force (this fix); 1: the pair's rates with its forces (sph3d/verlet)
  void box_faces(double *lo, double *hi) const;    // the fixed faces' bounds (+-inf where not fixed)
  // the guard of one fluid particle after its move: one sum (non-finite if any term is), six comparisons
  static bool broken_state(const double *x, const double *v, double rho, const double *lo, const double *hi)
  {
    return !std::isfinite(x[0] + x[1] + x[2] + v[0] + v[1] + v[2] + rho) || x[0] < lo[0] || x[0] > hi[0] ||
        x[1] < lo[1] || x[1] > hi[1] || x[2] < lo[2] || x[2] > hi[2];
  }
  void broken(int i);    // error->one: ends the run
};

}    // namespace LAMMPS_NS

#endif
