/* SPH3D: atom_style sph3d. See docs/atom_style_sph3d.md. */

#include "atom_vec_sph3d.h"

#include "atom.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

AtomVecSPH3D::AtomVecSPH3D(LAMMPS *lmp) : AtomVec(lmp), rho(nullptr), drho(nullptr)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_TYPE;
  forceclearflag = 1;    // drho is zeroed with the forces every step
  atom->rho_flag = 1;

  // rho travels with every forward communication (ghosts need it for the EOS);
  // pair sph3d sums drho back from ghosts itself (it may do so before the forces).
  fields_grow = (char *) "rho drho";
  fields_copy = (char *) "rho drho";
  fields_comm = (char *) "rho";
  fields_comm_vel = (char *) "rho";
  fields_reverse = (char *) "";
  fields_border = (char *) "rho";
  fields_border_vel = (char *) "rho";
  fields_exchange = (char *) "rho";
  fields_restart = (char *) "rho";
  fields_create = (char *) "rho drho";
  fields_data_atom = (char *) "id type rho x";
  fields_data_vel = (char *) "id v";

  setup_fields();
}

/* ---------------------------------------------------------------------- */

void AtomVecSPH3D::grow_pointers()
{
  rho = atom->rho;
  drho = atom->drho;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPH3D::force_clear(int n, size_t nbytes)
{
  memset(&drho[n], 0, nbytes);
}

/* ----------------------------------------------------------------------
   rho = 0 marks "not set": pair sph3d replaces it by the type's rho0 at
   its first init and says how many it set.
------------------------------------------------------------------------- */

void AtomVecSPH3D::create_atom_post(int ilocal)
{
  rho[ilocal] = 0.0;
  drho[ilocal] = 0.0;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPH3D::data_atom_post(int ilocal)
{
  drho[ilocal] = 0.0;
}

/* ---------------------------------------------------------------------- */

int AtomVecSPH3D::property_atom(char *name)
{
  if (strcmp(name, "rho") == 0) return 0;
  if (strcmp(name, "drho") == 0) return 1;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecSPH3D::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double *src = (index == 0) ? rho : drho;
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues)
    buf[n] = (mask[i] & groupbit) ? src[i] : 0.0;
}
