/* SPH3D: pair_style sph3d, what the walls and the density limits do
   (sph3d_boundary.h has the pair coefficients of wall slip and wallpull no
   and the hydrostatic carry): the density floors per type (walls rho >= rho0,
   cavitation) and densitybound's bounds, set at init and applied after each
   density update; wallrho extrapolate, the boundary densities from the
   fluid's pressure. */

#include "pair_sph3d.h"
#include "sph3d_boundary.h"
#include "sph3d_kernel.h"
#include "sph3d_timestep.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ----------------------------------------------------------------------
   the density floors of update_density: rho0 on boundary types (unless
   walltension yes); on fluid types, unless cavitation none, the density at
   which Eq. (2) gives p = P (cavitation P, or by default the vapour pressure
   or half the EOS's limit, the higher). And the bounds of densitybound on fluid types.
------------------------------------------------------------------------- */

void PairSPH3D::set_density_floors()
{
  const int n1 = atom->ntypes + 1;
  rho_floor.assign(n1, -HUGE_VAL);
  warn_lo.assign(n1, -HUGE_VAL);
  hard_lo.assign(n1, -HUGE_VAL);
  warn_hi.assign(n1, HUGE_VAL);
  hard_hi.assign(n1, HUGE_VAL);
  warned_density = 0;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (is_fluid(i)) {    // densitybound W H
      warn_lo[i] = par.rho0[i] * (1.0 - par.dbound_warn);
      warn_hi[i] = par.rho0[i] * (1.0 + par.dbound_warn);
      if (par.dbound_hard > 0.0) {
        hard_lo[i] = par.rho0[i] * (1.0 - par.dbound_hard);
        hard_hi[i] = par.rho0[i] * (1.0 + par.dbound_hard);
      }
    }
    if (!is_fluid(i)) {
      if (!par.wall_tension) rho_floor[i] = par.rho0[i];
    } else if (par.has_cavitation) {
      // the default: the vapour pressure, or half the EOS's limit p_b - B where that is higher
      const double P = par.has_cavitation == 1 ? par.cavitation
                                               : std::max(CAVITATION_VAPOUR, eos[i].pb - 0.5 * eos[i].B);
      const double s = 1.0 + (P - eos[i].pb) / eos[i].B;
      if (!(s > 0.0) || P > eos[i].pb)
        error->all(FLERR, "pair_style sph3d: cavitation pressure {} must lie in ({:.6g}, {:.6g}] for fluid "
                   "type {} (the pressures of Eq. 2 from rho -> 0 to rho0)", P, eos[i].pb - eos[i].B,
                   eos[i].pb, i);
      rho_floor[i] = eos[i].density(P);    // Eq. (2) inverted
      if (comm->me == 0)
        utils::logmesg(lmp, "pair sph3d: cavitation at p = {:.6g}: fluid type {} held at rho >= {:.6g}\n", P, i,
                       rho_floor[i]);
    }
  }
}

/* ----------------------------------------------------------------------
   the floors and bounds of the densities just integrated (update_density,
   or fix sph3d/verlet's own updates): rho >= the type's floor, densitybound's
   warning and hard bound, ext widened to the fluid's extremes
------------------------------------------------------------------------- */

void PairSPH3D::limit_density(int groupbit, double *ext)
{
  double *const rho = atom->rho;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  int beyond = 0, hard = -1;
  double dmax = ext[0], dmin = ext[1];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int t = type[i];
    double r = rho[i];
    if (r < rho_floor[t]) r = rho_floor[t];
    rho[i] = r;
    beyond |= (r < warn_lo[t]) | (r > warn_hi[t]);
    if (((r < hard_lo[t]) | (r > hard_hi[t])) && hard < 0) hard = i;
    if (fluid_type[t]) {
      const double d = r * eos[t].inv_rho0 - 1.0;
      dmax = d > dmax ? d : dmax;
      dmin = d < dmin ? d : dmin;
    }
  }
  ext[0] = dmax;
  ext[1] = dmin;
  if (hard >= 0) density_beyond_bound(hard);
  if (!warned_density) {    // one reduction a step until the warning is given
    int any = 0;
    MPI_Allreduce(&beyond, &any, 1, MPI_INT, MPI_MAX, world);
    if (any) {
      warned_density = 1;
      if (comm->me == 0)
        error->warning(FLERR, "pair_style sph3d: at step {} a fluid density departs from rho0 by more than "
                       "densitybound W = {:g} (|rho/rho0 - 1| > W): with c0 = 10 U_max a flow compresses the water "
                       "by about 1 %, a splash by up to 10 %; the flow is faster than c0 allows: raise c0 (docs/pair_sph3d.md)",
                       update->ntimestep,
                       par.dbound_warn);
    }
  }
}

/* ----------------------------------------------------------------------
   wallrho extrapolate: the density of each boundary particle b of the group
   with fluid within the support, from the pressure of that fluid carried to b
   by the hydrostatic balance grad p = rho g (after Adami, Hu and Adams 2012,
   their wall pressure without the wall's own acceleration):

     p_b = sum_f W_bf [p_f + rho_f g.(r_b - r_f)] / sum_f W_bf,

   then rho_b from Eq. (2) inverted (and the floors of update_density). Eq. (13)
   lets a moving body's boundary densities drift from the pressure around it
   (they change only with the relative motion of the fluid next to them: a
   floating box's fictitious layers kept the pressure of the depth they were
   released at, docs/validation/floating); this takes them from the fluid each
   step. After the fluid's densities of this step reached the ghosts; the new
   boundary densities go to the ghosts too. Each pair fluid-boundary of the
   list adds to the boundary particle (owned or ghost; ghosts' sums are then
   summed to their owners), summation ordered only to the list's own particle,
   in the list's sorted order (bit-identical on any number of ranks).
------------------------------------------------------------------------- */

void PairSPH3D::extrapolate_boundary_density(int groupbit)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  grow_particle_arrays();
  double *const rho = atom->rho;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const double *const *const x = atom->x;
  for (int i = 0; i < nall; i++)
    if (fluid_type[type[i]]) press[i] = eos[type[i]].pressure(rho[i]);
  wsum.assign(3 * (size_t) nall, 0.0);
  const double *g = gravity();
  const double h = par.h, cut2 = KernelM5::support * KernelM5::support * h * h;
  const bool ordered = par.ordered, newton = force->newton_pair && !ordered;
  if (ordered) sort_neighbors();
  auto add = [&](int b, int f) {
    const double dx = x[b][0] - x[f][0], dy = x[b][1] - x[f][1], dz = x[b][2] - x[f][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (rsq >= cut2) return;
    carry_add(&wsum[3 * b], KernelM5::W(std::sqrt(rsq), h), press[f], rho[f], g, dx, dy, dz);
  };
  const PairList L = lists();
  if (own_list && newton) {
    // the own list's fluid-boundary pairs, gathered once per build (a scan of
    // every pair each step cost 40 % of a floating-box step)
    if (bpairs_built != own_built) {
      bpairs.clear();
      for (int ii = 0; ii < L.inum; ii++) {
        const int i = L.ilist[ii];
        for (int jj = 0; jj < L.numneigh[i]; jj++) {
          const int j = L.firstneigh[i][jj] & NEIGHMASK;
          if (!fluid_type[type[j]]) {
            bpairs.push_back(j);
            bpairs.push_back(i);
          }
        }
      }
      bpairs_built = own_built;
    }
    for (size_t k = 0; k < bpairs.size(); k += 2) add(bpairs[k], bpairs[k + 1]);
  } else {
    for (int ii = 0; ii < L.inum; ii++) {
      const int i = L.ilist[ii];
      const int *const jlist = L.firstneigh[i];
      const bool ifluid = fluid_type[type[i]];
      for (int jj = 0; jj < L.numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (ifluid == (bool) fluid_type[type[j]]) continue;    // one fluid and one boundary particle
        const int b = ifluid ? j : i;
        if (ordered ? b != i : (!newton && b >= nlocal)) continue;
        add(b, ifluid ? i : j);
      }
    }
  }
  if (newton) {
    reverse_stage = 1;
    comm->reverse_comm_pair(this);
    reverse_stage = 0;
  }
  for (int b = 0; b < nlocal; b++) {
    const int t = type[b];
    if (fluid_type[t] || !(mask[b] & groupbit) || !(wsum[3 * b] > 0.0)) continue;
    rho[b] = boundary_density(eos[t], carry_value(&wsum[3 * b]), rho_floor[t]);    // Eq. (2) inverted
  }
  comm->forward_comm_pair(this);
}

/* ----------------------------------------------------------------------
   ext[0], ext[1] widened to this rank's present largest and smallest
   rho/rho0 - 1 of the group's fluid particles (fix sph3d/euler's output)
------------------------------------------------------------------------- */

void PairSPH3D::density_extremes(int groupbit, double *ext) const
{
  const double *const rho = atom->rho;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !fluid_type[type[i]]) continue;
    const double d = rho[i] * eos[type[i]].inv_rho0 - 1.0;
    ext[0] = std::max(ext[0], d);
    ext[1] = std::min(ext[1], d);
  }
}

/* ----------------------------------------------------------------------
   a fluid density beyond densitybound's hard bound H: stop the run and say
   which particle, where and when
------------------------------------------------------------------------- */

void PairSPH3D::density_beyond_bound(int i)
{
  const double *const *x = atom->x, *const *v = atom->v;
  const double t = SPH3D::current_time(lmp);
  const double r0 = par.rho0[atom->type[i]];
  error->one(FLERR,
             "pair_style sph3d: fluid particle {} at step {}, t = {:.8g}: rho = {:.6g}, rho/rho0 - 1 = {:+.4g} "
             "beyond densitybound H = {:g}, at x = ({:.6g}, {:.6g}, {:.6g}), u = ({:.6g}, {:.6g}, {:.6g}); "
             "a blow-up, or c0 too low for the flow (docs/pair_sph3d.md)",
             atom->tag[i], update->ntimestep, t, atom->rho[i], atom->rho[i] / r0 - 1.0, par.dbound_hard, x[i][0],
             x[i][1], x[i][2], v[i][0], v[i][1], v[i][2]);
}
