/* SPH3D: registering the package's styles with a running LAMMPS instance.

   Debian's LAMMPS has no PLUGIN package, so the styles are put straight into
   the instance's style maps (what the PLUGIN package itself does):
     sph3d_attach(lmp)       -- called from Python (sph3d.attach), directly or
                                through the `python ... SELF` deck preamble;
     lammpsplugin_init(...)  -- the entry point of `plugin load` in LAMMPS builds
                                that have the PLUGIN package.
   Both check first that the running LAMMPS is the one the package was built
   against (version string and integer sizes). Attaching twice is harmless. */

#include "atom.h"
#include "error.h"
#include "force.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "library.h"
#include "modify.h"
#include "version.h"

#include "atom_vec_sph3d.h"
#include "compute_sph3d_probe.h"
#include "fix_sph3d_dt.h"
#include "fix_sph3d_euler.h"
#include "fix_sph3d_verlet.h"
#include "fix_sph3d_flowrate.h"
#include "fix_sph3d_open.h"
#include "fix_sph3d_sample.h"
#include "pair_sph3d.h"
#include "sph3d_kernel.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {

Pair *pair_sph3d_creator(LAMMPS *lmp) { return new PairSPH3D(lmp); }
Compute *compute_probe_creator(LAMMPS *lmp, int narg, char **arg) { return new ComputeSPH3DProbe(lmp, narg, arg); }
AtomVec *atom_sph3d_creator(LAMMPS *lmp) { return new AtomVecSPH3D(lmp); }
template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }

struct FixEntry {
  const char *name;
  Modify::FixCreator creator;
};
const FixEntry fix_styles[] = {
    {"sph3d/euler", &fix_creator<FixSPH3DEuler>},
    {"sph3d/verlet", &fix_creator<FixSPH3DVerlet>},
    {"sph3d/dt", &fix_creator<FixSPH3DDt>},
    {"sph3d/flowrate", &fix_creator<FixSPH3DFlowrate>},
    {"sph3d/sample", &fix_creator<FixSPH3DSample>},
    {"sph3d/open", &fix_creator<FixSPH3DOpen>},
};

// stops with a LAMMPS error when the running library is not the one built against
void check_compatible(LAMMPS *lmp)
{
  if (strcmp(lmp->version, LAMMPS_VERSION) != 0)
    lmp->error->all(FLERR, "SPH3D was built against LAMMPS {} but is loaded into LAMMPS {}: rebuild SPH3D",
                    LAMMPS_VERSION, lmp->version);
  const int sizes[3] = {lammps_extract_setting(lmp, "tagint"), lammps_extract_setting(lmp, "bigint"),
                        lammps_extract_setting(lmp, "imageint")};
  const int mine[3] = {(int) sizeof(tagint), (int) sizeof(bigint), (int) sizeof(imageint)};
  if (sizes[0] != mine[0] || sizes[1] != mine[1] || sizes[2] != mine[2])
    lmp->error->all(FLERR,
                    "SPH3D was built with integer sizes tagint/bigint/imageint = {}/{}/{} bytes, the running "
                    "LAMMPS uses {}/{}/{}: rebuild SPH3D with the LAMMPS size setting",
                    mine[0], mine[1], mine[2], sizes[0], sizes[1], sizes[2]);
}

void register_atom_style(LAMMPS *lmp)
{
  (*lmp->atom->avec_map)["sph3d"] = &atom_sph3d_creator;
}

}    // namespace

extern "C" {

/* attach all SPH3D styles to the instance; returns the number of styles */
int sph3d_attach(void *handle)
{
  LAMMPS *lmp = static_cast<LAMMPS *>(handle);
  check_compatible(lmp);
  register_atom_style(lmp);
  (*lmp->force->pair_map)["sph3d"] = &pair_sph3d_creator;
  for (const FixEntry &e : fix_styles) (*lmp->modify->fix_map)[e.name] = e.creator;
  (*lmp->modify->compute_map)["sph3d/probe"] = &compute_probe_creator;
  return 3 + (int) (sizeof(fix_styles) / sizeof(fix_styles[0]));
}

/* entry point of `plugin load libsph3d.so` (LAMMPS with the PLUGIN package).
   The PLUGIN package has no atom styles, so atom_style sph3d is put into the
   instance's map directly. */
void lammpsplugin_init(void *handle, void *dlhandle, void *regfunc)
{
  LAMMPS *lmp = static_cast<LAMMPS *>(handle);
  check_compatible(lmp);
  register_atom_style(lmp);
  lammpsplugin_regfunc register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "SPH3D developers";
  plugin.handle = dlhandle;

  plugin.style = "pair";
  plugin.name = "sph3d";
  plugin.info = "SPH3D weakly compressible SPH pair style";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_sph3d_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph3d/probe";
  plugin.info = "SPH3D probes: free-surface heights and pressures";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_probe_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  for (const FixEntry &e : fix_styles) {
    plugin.name = e.name;
    plugin.info = "SPH3D fix style";
    plugin.creator.v2 = (lammpsplugin_factory2 *) e.creator;
    (*register_plugin)(&plugin, lmp);
  }
}

/* the kernel, for tests and analysis tools (q = r/h) */
double sph3d_kernel_w(double q) { return SPH3D::KernelM5::w(q); }
double sph3d_kernel_dw(double q) { return SPH3D::KernelM5::dw(q); }
double sph3d_kernel_d2w(double q) { return SPH3D::KernelM5::d2w(q); }
double sph3d_kernel_W(double r, double h) { return SPH3D::KernelM5::W(r, h); }
double sph3d_kernel_dWdr(double r, double h) { return SPH3D::KernelM5::dWdr(r, h); }
double sph3d_kernel_support() { return SPH3D::KernelM5::support; }
const char *sph3d_lammps_version() { return LAMMPS_VERSION; }
}
