/* SPH3D benchmarks: registering LAMMPS's own SPH package (the peer) with the
   Debian LAMMPS, which is built without it.

   bench/peer/build.sh compiles the SPH package's sources, taken unchanged from
   the Debian source package of the installed LAMMPS (cached outside git), into
   libsphpeer.so together with this file. The styles are put into the instance's
   style maps exactly as sph3d_attach does for SPH3D's styles, so both codes run
   in the same lmp binary, the same LAMMPS library and with the same compiler
   flags. Only the styles the benchmarks use are registered. */

#include "atom.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "version.h"

#include "atom_vec_sph.h"
#include "fix_sph.h"
#include "fix_sph_stationary.h"
#include "pair_sph_taitwater.h"
#include "pair_sph_taitwater_morris.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {
AtomVec *atom_sph_creator(LAMMPS *lmp) { return new AtomVecSPH(lmp); }
Pair *pair_morris_creator(LAMMPS *lmp) { return new PairSPHTaitwaterMorris(lmp); }
Pair *pair_tait_creator(LAMMPS *lmp) { return new PairSPHTaitwater(lmp); }
template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }
}    // namespace

extern "C" int sphpeer_attach(void *handle)
{
  LAMMPS *lmp = static_cast<LAMMPS *>(handle);
  if (strcmp(lmp->version, LAMMPS_VERSION) != 0)
    lmp->error->all(FLERR, "sphpeer: built against LAMMPS {} but loaded into LAMMPS {}: rerun bench/peer/build.sh",
                    LAMMPS_VERSION, lmp->version);
  (*lmp->atom->avec_map)["sph"] = &atom_sph_creator;
  (*lmp->force->pair_map)["sph/taitwater/morris"] = &pair_morris_creator;
  (*lmp->force->pair_map)["sph/taitwater"] = &pair_tait_creator;
  (*lmp->modify->fix_map)["sph"] = &fix_creator<FixSPH>;
  (*lmp->modify->fix_map)["sph/stationary"] = &fix_creator<FixSPHStationary>;
  return 5;
}
