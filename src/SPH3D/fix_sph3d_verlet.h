/* SPH3D: fix sph3d/verlet -- kick-drift-kick (velocity Verlet) with a
   predicted density and velocity: one traversal of the pairs a step.
   See docs/fix_sph3d_verlet.md. */

#ifndef LMP_FIX_SPH3D_VERLET_H
#define LMP_FIX_SPH3D_VERLET_H

#include "fix_sph3d_euler.h"

namespace LAMMPS_NS {

class FixSPH3DVerlet : public FixSPH3DEuler {
 public:
  FixSPH3DVerlet(class LAMMPS *, int, char **);
  ~FixSPH3DVerlet() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void adopt(int) override;    // f^n, drho^n of a particle that joins the fluid (fix sph3d/open)
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  // per particle: [0..2] u^{n+1/2}, [3] rho^n, [4] drho^n, [5..7] f^n (the last two kept from one
  // step to the next and in restart files, so that a new run or a restart continues the step exactly)
  double **state;
  bigint saved_step;    // the step whose drho^n and f^n state holds (-1: none; then atom->drho, atom->f)
};

}    // namespace LAMMPS_NS

#endif
