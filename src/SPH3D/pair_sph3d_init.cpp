/* SPH3D: pair_style sph3d, init_style and its checks: the scene against the
   style's requirements, the EOS and density floors per type, K of Eq. (8),
   gravity, and which pair list the loops run over. */

#include "pair_sph3d.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ---------------------------------------------------------------------- */

void PairSPH3D::init_style()
{
  // every coefficient is taken in SI and no LAMMPS unit factor (ftm2v, nktv2p) is applied
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair_style sph3d: units {} is not supported: SPH3D takes lengths, times, masses and "
               "pressures in SI and applies no unit conversion (use units si)", update->unit_style);
  if (domain->dimension != 3)
    error->all(FLERR, "pair_style sph3d requires a 3d simulation (dimension 3), this one is {}d",
               domain->dimension);
  if (!atom->rho_flag || !atom->rho || !atom->drho)
    error->all(FLERR, "pair_style sph3d requires per-particle density and its rate: use atom_style sph3d");
  if (atom->rmass_flag)
    error->all(FLERR, "pair_style sph3d uses per-type masses; this atom style has per-atom masses");
  if (!comm->ghost_velocity)
    error->all(FLERR, "pair_style sph3d needs the velocities of ghost particles: add 'comm_modify vel yes'");
  if (domain->triclinic)
    error->all(FLERR, "pair_style sph3d supports orthogonal boxes only; this box is triclinic");

  const int ntypes = atom->ntypes;
  int nfluid = 0;
  fluid_type.assign(ntypes + 1, 0);
  for (int i = 1; i <= ntypes; i++) {
    if (par.kind[i] == UNSET)
      error->all(FLERR, "pair_style sph3d: type {} has no pair_coeff (each type needs one: "
                 "fluid, wall or fictitious)", i);
    if (!atom->mass_setflag[i] || !(atom->mass[i] > 0.0))
      error->all(FLERR, "pair_style sph3d: type {} has no positive mass (use the mass command)", i);
    eos[i].set(par.rho0[i], par.c0[i], par.gamma[i], par.background);    // Eq. (2)
    fluid_type[i] = is_fluid(i);
    nfluid += fluid_type[i];
  }
  if (nfluid == 0) error->all(FLERR, "pair_style sph3d: no type is declared fluid");
  intrusion2.assign(ntypes + 1, 0.0);
  no_intrusion.assign(ntypes + 1, 0.0);
  for (int i = 1; i <= ntypes; i++)
    if (par.intrusion && par.kind[i] == FICTITIOUS) intrusion2[i] = std::pow(0.75 * par.spacing(i, atom->mass[i]), 2);
  check_spacing();
  set_density_floors();

  if (!par.kvisc_user) par.kvisc = 4.0 * (domain->dimension + 2);    // 20 in 3-D (the paper's 16 is 2-D)
  if (par.kvisc_user == 2) par.kvisc = lattice_kvisc();

  // a cutoff that reaches a particle's own periodic image means h is out of
  // scale with the box (often a unit mistake)
  const double reach = KernelM5::support * par.h + neighbor->skin;
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  for (int d = 0; d < 3; d++)
    if (domain->periodicity[d] && reach >= prd[d])
      error->all(FLERR,
                 "pair_style sph3d: cutoff 2.5h + skin = {:.6g} is not smaller than the periodic box "
                 "length {:.6g} in {}: reduce h or the skin, or enlarge the box",
                 reach, prd[d], "xyz"[d]);

  fix_integrates = 0;    // fix sph3d/euler or sph3d/verlet claims Eq. (7) again in its init()
  one_pass = 0;
  integrator_id.clear();
  // the density diffusion's explicit limit at the step of the deck (an adaptive step checks its own)
  if (par.ddiff > 0.0 && modify->find_fix_by_style("^sph3d/dt") < 0) check_ddiff_step(update->dt, "timestep");
  warned_integrator = 0;
  own_list = !par.ordered && force->newton_pair && !foreign_exclusions();
  // the global virial: LAMMPS's F.r sum over owned and ghost particles wherever every pair force
  // reaches both particles (newton on, a half list: it then holds every force the pair adds, the
  // transport term's too); per pair (ev_tally) on the ordered full list, whose ghosts get no force
  no_virial_fdotr_compute = par.ordered ? 1 : 0;
  half.simd = simd_path;
  if (comm->me == 0 && !said_simd)    // once: the vector path (compute pair sph3d [6] gives it too)
    utils::logmesg(lmp, "pair_style sph3d: the hot loops on the {} path (this CPU's widest: {})\n",
                   simd_name(simd_path), simd_name(simd_best()));
  said_simd = 1;
  own_built = -1;
  builds_at_init = half.builds;
  support.step = support.build = -1;
  if (!own_list) ensure_boundary_exclusions();
  fill_unset_density();
  find_gravity();
  transport_init();

  any_viscosity = 0;
  for (int i = 1; i <= ntypes; i++)
    if (is_fluid(i) && par.nu[i] > 0.0) any_viscosity = 1;

  if (!own_list) {
    const int irequest = neighbor->request(this, instance_me);
    if (par.ordered) {
      neighbor->requests[irequest]->half = 0;
      neighbor->requests[irequest]->full = 1;
    }
  }
  sorted_at = -1;
  entries_at = -1;
}

/* ----------------------------------------------------------------------
   from a fix's init(): the fix integrates rho (continuity() and
   update_density() each step, pair_sph3d.h); compute() then leaves Eq. (7)
   to it. Reset by init_style, which runs before the fixes' init.
------------------------------------------------------------------------- */

void PairSPH3D::integrate_density_by_fix(const char *fix_id, int one_traversal)
{
  if (fix_integrates)
    error->all(FLERR, "fix {}: fix {} already integrates the densities and positions of pair_style sph3d: one "
               "SPH3D integrator a run (two would move each particle twice a step)", fix_id, integrator_id);
  fix_integrates = 1;
  one_pass = one_traversal;
  integrator_id = fix_id;
}

/* ----------------------------------------------------------------------
   the density diffusion term of Eq. (7), drho_a/dt = delta h c0 sum_b V_b
   psi_ab 2 F r^2/(r^2 + eta^2 h^2), is a diffusion whose largest eigenvalue
   on a cubic lattice is 4.74/h^2 (at the zone corner; 4.74 for h/dr = 1 to 2,
   docs/pair_sph3d.md): explicit Euler keeps it stable while
   dt delta h c0 4.74/h^2 <= 2, i.e. delta C <= 0.42 with C = dt c0/h
------------------------------------------------------------------------- */

static const double DDIFF_LIMIT = 2.0 / 4.74;

void PairSPH3D::check_ddiff_step(double dt_or_cfl, const char *who)
{
  if (!(par.ddiff > 0.0)) return;
  double c0max = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    if (is_fluid(i)) c0max = std::max(c0max, par.c0[i]);
  const double C = dt_or_cfl < 0.0 ? -dt_or_cfl : dt_or_cfl * c0max / par.h;
  if (par.ddiff * C > DDIFF_LIMIT)
    error->all(FLERR, "pair_style sph3d: ddiff {} with {} (dt c0/h = {:.4g}) is beyond the density "
               "diffusion's explicit limit ddiff dt c0/h <= {:.3f}: lower ddiff (0.05-0.2 is usual) or the step",
               par.ddiff, who, C, DDIFF_LIMIT);
}

/* ----------------------------------------------------------------------
   h against the particle spacing dr = (m/rho0)^(1/3) of each fluid type:
   the support 2.5 h holds about (4 pi/3)(2.5 h/dr)^3 neighbours: 113 at the
   paper's 1.2, 33 at 0.8 (too few for the sums), 1,000 at 2.5 (a high cost)
------------------------------------------------------------------------- */

void PairSPH3D::check_spacing()
{
  if (comm->me != 0) return;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (!is_fluid(i)) continue;
    const double dr = par.spacing(i, atom->mass[i]);
    if (par.h < 0.8 * dr || par.h > 2.5 * dr)
      error->warning(FLERR, "pair_style sph3d: h = {:.6g} is {:.3g} times the spacing (m/rho0)^(1/3) = {:.6g} "
                     "of fluid type {} (the paper: 1.2; 0.8 to 2.5 expected)", par.h, par.h / dr, dr, i);
  }
}

/* ----------------------------------------------------------------------
   kvisc lattice: the K that makes the viscous term of Eq. (8) exact for a
   quadratic velocity on the scene's lattice. For u_x = y^2 (nu lap u_x =
   2 nu) at a particle of a simple cubic lattice of spacing dr, the term sums
   to -(K nu/2) S with S = sum_b V_b dwr(r_b) x_b^2 y_b^2/(r_b^2 + eta^2),
   dwr = W'(r)/r, V_b = dr^3; so K = -4/S (20 in the continuum limit; 21.5 at
   h/dr = 1.2, docs/pair_sph3d.md). dr = (m/rho0)^(1/3) of the first fluid type.
------------------------------------------------------------------------- */

double PairSPH3D::lattice_kvisc()
{
  int t = 0;
  for (int i = 1; i <= atom->ntypes && !t; i++)
    if (is_fluid(i)) t = i;
  const double dr = par.spacing(t, atom->mass[t]);
  const PairConstants k(par.h, par.eta);
  const int n = (int) std::ceil(KernelM5::support * par.h / dr);
  double S = 0.0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int l = -n; l <= n; l++) {
        const double x = i * dr, y = j * dr, z = l * dr, r2 = x * x + y * y + z * z;
        if (r2 == 0.0 || r2 >= k.cut2) continue;
        S += dr * dr * dr * grad_over_r(r2, k) * x * x * y * y / (r2 + k.eta2);
      }
  if (!(S < 0.0))
    error->all(FLERR, "pair_style sph3d: kvisc lattice: no lattice neighbour within the support "
               "(h = {} against the spacing {} of type {}'s mass)", par.h, dr, t);
  const double K = -4.0 / S;
  if (comm->me == 0)
    utils::logmesg(lmp, "pair sph3d: kvisc lattice = {:.6g} (h/dr = {:.4g}, dr = {:.6g} from type {})\n", K,
                   par.h / dr, dr, t);
  return K;
}

/* ----------------------------------------------------------------------
   the scene's gravity: the acceleration vector of the fix gravity that acts
   on fluid particles (read through the pointer at each use: fix gravity
   sets it in its own init, after this, and again each step when it varies)
------------------------------------------------------------------------- */

void PairSPH3D::find_gravity()
{
  gvec = nullptr;
  int count = 0;
  for (int m = 0; m < modify->nfix; m++) {
    Fix *f = modify->fix[m];
    if (strcmp(f->style, "gravity") != 0) continue;
    int dim = 0;
    const double *g = (const double *) f->extract("gvec", dim);
    if (!g) continue;
    if (!gvec) gvec = g;
    count++;
  }
  if (count > 1 && comm->me == 0)
    error->warning(FLERR, "pair_style sph3d: {} fix gravity found; the hydrostatic terms use the first", count);
  // not given: the hydrostatic form under gravity (a column at rest stays at rest), else the same Molteni form
  par.ddiff_form = par.ddiff_form_set ? par.ddiff_form_set : (gvec ? DD_FOURTAKAS : DD_MOLTENI);
  if (par.ddiff > 0.0 && par.ddiff_form_set == DD_FOURTAKAS && !gvec && comm->me == 0)
    error->warning(FLERR, "pair_style sph3d: ddiff_form fourtakas without a fix gravity is the Molteni form");
}

/* ----------------------------------------------------------------------
   exclusions the own list would not honour: by group or molecule, or by type
   for a pair that involves a fluid type (boundary-boundary pairs are never
   listed anyway)
------------------------------------------------------------------------- */

int PairSPH3D::foreign_exclusions()
{
  // (neighbor->exclude is set by Neighbor::init, which runs after this)
  if (neighbor->nex_group || neighbor->nex_mol) return 1;
  for (int m = 0; m < neighbor->nex_type; m++)
    if (is_fluid(neighbor->ex1_type[m]) || is_fluid(neighbor->ex2_type[m])) return 1;
  return 0;
}

/* ----------------------------------------------------------------------
   boundary-boundary pairs are never needed: keep them out of LAMMPS's lists
------------------------------------------------------------------------- */

void PairSPH3D::ensure_boundary_exclusions()
{
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    if (is_fluid(i)) continue;
    for (int j = i; j <= ntypes; j++) {
      if (is_fluid(j)) continue;
      int present = 0;
      for (int m = 0; m < neighbor->nex_type; m++)
        if ((neighbor->ex1_type[m] == i && neighbor->ex2_type[m] == j) ||
            (neighbor->ex1_type[m] == j && neighbor->ex2_type[m] == i))
          present = 1;
      if (!present) neighbor->modify_params(fmt::format("exclude type {} {}", i, j));
    }
  }
}

/* ----------------------------------------------------------------------
   rho = 0 is "not set" (atom_style sph3d creates particles so): use rho0
------------------------------------------------------------------------- */

void PairSPH3D::fill_unset_density()
{
  double *rho = atom->rho;
  const int *type = atom->type;
  bigint nset = 0, nbad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (rho[i] == 0.0) {
      rho[i] = par.rho0[type[i]];
      nset++;
    } else if (!(rho[i] > 0.0) || !std::isfinite(rho[i])) {
      nbad++;
    }
  }
  bigint all[2], mine[2] = {nset, nbad};
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[1])
    error->all(FLERR, "pair_style sph3d: {} particles have a negative or non-finite density", all[1]);
  if (all[0] && comm->me == 0)
    utils::logmesg(lmp, "pair sph3d: set rho = rho0 of its type on {} particles created without a density\n",
                   all[0]);
}
