/* SPH3D: atom_style sph3d -- point particles with per-type mass, velocity,
   density rho and density rate drho (the state of Eqs. (7)-(8)). */

#ifndef LMP_ATOM_VEC_SPH3D_H
#define LMP_ATOM_VEC_SPH3D_H

#include "atom_vec.h"

namespace LAMMPS_NS {

class AtomVecSPH3D : public AtomVec {
 public:
  AtomVecSPH3D(class LAMMPS *);

  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(char *) override;
  void pack_property_atom(int, double *, int, int) override;

 private:
  double *rho, *drho;
};

}    // namespace LAMMPS_NS

#endif
