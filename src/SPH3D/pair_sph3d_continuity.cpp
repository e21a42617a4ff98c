/* SPH3D: pair_style sph3d, the continuity equation (Eq. 7) and the density
   update (step 3 of pair_sph3d.h), with the communication of rho and drho.

     Eq. (7)   drho_a/dt = sum_b m_b u_ab . grad_a w_ab
     Eq. (13)  the same sum for a boundary particle a over its fluid neighbours

   Boundary particles take part as particle b of fluid a and get drho from
   their fluid neighbours; boundary-boundary pairs are never listed. With the
   own half list the loop also marks the entries within the support
   (SupportPairs, a bit each) for the force loop of the same step. */

#include "pair_sph3d.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "error.h"
#include "update.h"
#include "sph3d_timestep.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ----------------------------------------------------------------------
   drho/dt of the owned particles from the current x and v into atom->drho
   (zeroed with the forces). Called by fix sph3d/euler in pre_force, or by
   compute() when no fix integrates rho.
------------------------------------------------------------------------- */

void PairSPH3D::continuity()
{
  grow_particle_arrays();
  if (par.ddiff > 0.0) diffusion_state();
  const PairList L = lists();
  const int mode = par.ordered ? FULL_ORDERED : force->newton_pair ? (own_list ? OWN_SUPPORT : HALF_NEWTON_ON)
                                                                    : HALF_NEWTON_OFF;
  const int dd = par.ddiff > 0.0 ? par.ddiff_form : DD_NONE;
  // the loops that exist: [list mode][density diffusion form]
  typedef void (PairSPH3D::*Loop)(const PairList &);
  static const Loop loops[4][3] = {
      {&PairSPH3D::continuity_loop<0, 0>, &PairSPH3D::continuity_loop<0, 1>, &PairSPH3D::continuity_loop<0, 2>},
      {&PairSPH3D::continuity_loop<1, 0>, &PairSPH3D::continuity_loop<1, 1>, &PairSPH3D::continuity_loop<1, 2>},
      {&PairSPH3D::continuity_loop<2, 0>, &PairSPH3D::continuity_loop<2, 1>, &PairSPH3D::continuity_loop<2, 2>},
      {&PairSPH3D::continuity_loop<3, 0>, &PairSPH3D::continuity_loop<3, 1>, &PairSPH3D::continuity_loop<3, 2>}};
  if (mode == FULL_ORDERED) sort_neighbors();
  if (transport_on()) transport_begin_continuity();    // Eq. (7) from u~ (pair_sph3d_transport.cpp)
  (this->*loops[mode][dd])(L);
  if (transport_on()) transport_end_continuity();
  if (mode == OWN_SUPPORT) {
    support.step = update->ntimestep;
    support.build = own_built;
  }
  if (mode == OWN_SUPPORT || mode == HALF_NEWTON_ON) comm->reverse_comm_pair(this);    // drho of ghosts
}

/* ----------------------------------------------------------------------
   per particle, for the density diffusion: 1/rho, and rho/c^2 for the
   hydrostatic form (the pressures are not needed for Eq. 7)
------------------------------------------------------------------------- */

void PairSPH3D::diffusion_state()
{
  const int nall = atom->nlocal + atom->nghost;
  const double *const rho = atom->rho;
  const int *const type = atom->type;
  for (int i = 0; i < nall; i++) inv_rho[i] = 1.0 / rho[i];
  if (par.ddiff_form == DD_FOURTAKAS)
    for (int i = 0; i < nall; i++) ddk[i] = eos[type[i]].rho_over_c2(rho[i]);
}

/* ----------------------------------------------------------------------
   rho^{n+1} = rho^n + dt drho/dt (Eqs. 7 and 13) for the owned particles of
   a group; boundary particles are held at rho >= rho0 (no tension: a wall
   cannot pull on the water; docs/pair_sph3d.md) unless walltension yes, and
   with 'cavitation P' fluid particles at rho >= rho(P), where the equation
   of state gives p = P (water cavitates: it holds no lower pressure; without
   the floor, continuity lowers a diverging fragment's density without bound
   and the pull m p/rho^2 of Eq. (8) grows as it falls, docs/pair_sph3d.md).
   Then the new densities go to the ghosts.
------------------------------------------------------------------------- */

void PairSPH3D::update_density(double dt, int groupbit, double *ext)
{
  double *const rho = atom->rho;
  const double *const drho = atom->drho;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) rho[i] += dt * drho[i];
  limit_density(groupbit, ext);
  comm->forward_comm_pair(this);
  if (par.wall_rho) extrapolate_boundary_density(groupbit);
}

void PairSPH3D::forward_density()
{
  comm->forward_comm_pair(this);
}

/* ----------------------------------------------------------------------
   LIST (ListMode): HALF_NEWTON_OFF, HALF_NEWTON_ON, FULL_ORDERED (each
   particle sums into itself only), OWN_SUPPORT: the own half list, whose
   entries within the support are marked in `support` for the force loop (a
   branch-free loop over every entry, W'(r)/r being 0 beyond the support, was
   measured 15 % slower: the entries beyond it are 30 %)
------------------------------------------------------------------------- */

template <int LIST, int DD> void PairSPH3D::continuity_loop(const PairList &L)
{
  // LAMMPS's 2-d arrays are contiguous: x[j][d] = xa[3 j + d]
  const double *const xa = atom->x[0];
  const double *const va = atom->v[0];
  double *const drho = atom->drho;
  const int *const type = atom->type;
  const double *const mass = atom->mass;
  const double *const rho = atom->rho;
  const double *const irho = inv_rho;
  const int nlocal = atom->nlocal;
  const int n1 = atom->ntypes + 1;
  const PairConstants kc(par.h, par.eta);
  const double *const g = gravity();
  const double *const kk = ddk;    // rho/c^2, DD_FOURTAKAS only
  if (LIST == OWN_SUPPORT) support.first.resize(L.inum);
  const ContinuityStep step = {xa, va, mass, rho, irho, kk, g, type, drho, &kc};
  const ContinuityRowFn row_fn = continuity_row(simd_path, DD);
  int words = 0;    // mask words so far
  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const double xi = xa[3 * i], yi = xa[3 * i + 1], zi = xa[3 * i + 2];
    const double vxi = va[3 * i], vyi = va[3 * i + 1], vzi = va[3 * i + 2];
    const double mi = mass[type[i]], rhoi = rho[i], iri = irho[i];
    const double ki = (DD == DD_FOURTAKAS) ? kk[i] : 0.0;
    const double *const dd_i = &ddiff_pref[type[i] * n1];
    double drhoi = 0.0;
    const int *jlist = L.firstneigh[i];
    const int jnum = L.numneigh[i];
    if (LIST == OWN_SUPPORT) {
      // the entries within the support (a bit each in support.mask, for the force
      // loop) and their rates (sph3d_simd.cpp: pass 1 selects without branches, a
      // branch on r < 2.5h mispredicting on a third of the entries; pass 2
      // gathers, computes, scatters)
      support.first[ii] = words;
      const int nw = (jnum + 63) / 64;
      if ((size_t) (words + nw) > support.mask.size()) grow(support.mask, words + nw);
      if ((int) cbuf.size() < 12 * jnum) cbuf.resize(12 * jnum);
      if ((int) sbuf.size() < jnum) sbuf.resize(jnum);
      const ContinuityRow row = {jlist, jnum, xi, yi, zi, vxi, vyi, vzi, mi, rhoi, iri, ki, dd_i,
                                 support.mask.data() + words, sbuf.data(), cbuf.data()};
      row_fn(step, row, drhoi);
      words += nw;
    } else {
      within_pairs(jlist, jnum, xa, xi, yi, zi, kc, [&](int j, double dx, double dy, double dz, double dwr,
                                                         double rsq_reg) {
        const double ur = (vxi - va[3 * j]) * dx + (vyi - va[3 * j + 1]) * dy + (vzi - va[3 * j + 2]) * dz;
        const double hyd = (DD == DD_FOURTAKAS) ? 0.5 * (ki + kk[j]) * (g[0] * dx + g[1] * dy + g[2] * dz) : 0.0;
        double dri, drj;
        density_rates<DD>(ur, dwr, rsq_reg, mi, mass[type[j]], rhoi, rho[j], iri, irho[j], dd_i[type[j]], hyd, dri,
                          drj);
        drhoi += dri;
        if (LIST == HALF_NEWTON_ON || (LIST == HALF_NEWTON_OFF && j < nlocal)) drho[j] += drj;
      });
    }
    drho[i] += drhoi;
  }
}

/* ---------------------------------------------------------------------- */

int PairSPH3D::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (forward_stage == 1) {    // transport's du (a velocity: no periodic shift)
    double **du = atom->darray[tdu_index];
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 3; k++) buf[3 * i + k] = du[list_[i]][k];
    return 3 * n;
  }
  const double *rho = atom->rho;
  for (int i = 0; i < n; i++) buf[i] = rho[list_[i]];
  return n;
}

void PairSPH3D::unpack_forward_comm(int n, int first, double *buf)
{
  if (forward_stage == 1) {
    double **du = atom->darray[tdu_index];
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 3; k++) du[first + i][k] = buf[3 * i + k];
    return;
  }
  double *rho = atom->rho;
  for (int i = 0; i < n; i++) rho[first + i] = buf[i];
}

int PairSPH3D::pack_reverse_comm(int n, int first, double *buf)
{
  if (reverse_stage == 1 || reverse_stage == 2) {    // wallrho extrapolate's sums, transport's F_b
    const double *src = (reverse_stage == 1 ? wsum.data() : tforce.data()) + 3 * (size_t) first;
    for (int i = 0; i < 3 * n; i++) buf[i] = src[i];
    return 3 * n;
  }
  const double *drho = atom->drho;
  for (int i = 0; i < n; i++) buf[i] = drho[first + i];
  return n;
}

void PairSPH3D::unpack_reverse_comm(int n, int *list_, double *buf)
{
  if (reverse_stage == 1 || reverse_stage == 2) {
    double *dst = reverse_stage == 1 ? wsum.data() : tforce.data();
    for (int i = 0; i < n; i++)
      for (int k = 0; k < 3; k++) dst[3 * (size_t) list_[i] + k] += buf[3 * i + k];
    return;
  }
  double *drho = atom->drho;
  for (int i = 0; i < n; i++) drho[list_[i]] += buf[i];
}
