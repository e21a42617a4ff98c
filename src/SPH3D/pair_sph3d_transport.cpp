/* SPH3D: pair_style sph3d, transport P_b: the transport-velocity formulation
   (after Adami, Hu and Adams 2013, J. Comput. Phys. 241, 292), for Euler in
   time and the continuity equation. The particles move with a transport
   velocity instead of the fluid's:

     u~_a = u_a + dt a_b,a,   a_b,a = - sum_b m_b 2 P_b/(rho_a rho_b) grad_a w_ab

   a_b is what Eq. (8)'s pressure term gives a uniform pressure P_b: zero on a
   regular arrangement, and on a disordered one a push towards a regular one
   (the zeroth-order error of Eq. 8's pressure gradient, which otherwise lets
   the fluid's pressure carry part of the shear stress). The fluid's velocity
   u is then carried along u~, which Eq. (8) corrects by the divergence of
   A = rho u (u~ - u)  (Adami et al.'s Eq. 10, their transport term):

     du_a/dt += sum_b m_b [ u_a (du_a . grad_a w_ab)/rho_a + u_b (du_b . grad_a w_ab)/rho_b ],  du = u~ - u

   and Eq. (7) is evaluated with u~ (the particles' own motion, so that the
   densities follow the arrangement, as Adami et al.'s summation density
   does). Both pair terms are antisymmetric in a,b: momentum is conserved.

   The step (pair_sph3d.h) with transport: fix sph3d/euler sets
   du = dt F_b/m from the last force computation and moves r += dt (u + du);
   continuity() sends du to the ghosts and reads u~; compute() adds the
   transport term to the forces and sums F_b = m a_b for the next step. du
   lives in a fix property/atom (ID SPH3D_TRANSPORT, array d2_sph3d_du), so it
   migrates with its particle and is in restart files. */

#include "pair_sph3d.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ----------------------------------------------------------------------
   init_style: the per-particle du (zero until fix sph3d/euler sets it)
------------------------------------------------------------------------- */

void PairSPH3D::transport_init()
{
  tdu_index = -1;
  if (!transport_on()) return;
  int flag = -1, cols = -1;
  int index = atom->find_custom("sph3d_du", flag, cols);
  if (index < 0) {
    // no border communication: continuity() sends du to the ghosts each step before any use
    modify->add_fix("SPH3D_TRANSPORT all property/atom d2_sph3d_du 3");
    index = atom->find_custom("sph3d_du", flag, cols);
  }
  if (index < 0 || flag != 1 || cols != 3)
    error->all(FLERR, "pair_style sph3d: transport: the per-atom array sph3d_du exists but is not 3 doubles "
               "a particle (a fix property/atom of the deck's own with that name?)");
  tdu_index = index;
}

double **PairSPH3D::transport_shift() const
{
  return tdu_index >= 0 ? atom->darray[tdu_index] : nullptr;
}

/* ----------------------------------------------------------------------
   continuity() with transport: Eq. (7) from u~ = u + du, for owned and
   ghost particles (du of the ghosts by forward communication)
------------------------------------------------------------------------- */

void PairSPH3D::transport_begin_continuity()
{
  forward_stage = 1;
  comm->forward_comm_pair(this);
  forward_stage = 0;
  const int nall = atom->nlocal + atom->nghost;
  double *const v = atom->v[0];
  const double *const du = atom->darray[tdu_index][0];
  vsave.assign(v, v + 3 * (size_t) nall);
  for (size_t k = 0; k < 3 * (size_t) nall; k++) v[k] += du[k];
}

void PairSPH3D::transport_end_continuity()
{
  double *const v = atom->v[0];
  std::copy(vsave.begin(), vsave.end(), v);
}

/* ----------------------------------------------------------------------
   compute() with transport, after Eq. (8): the transport term into atom->f,
   and F_b = m a_b into tforce (ghosts' parts summed back to their owners).
   mode is the force loop's ListMode; a plain loop over the same list.
------------------------------------------------------------------------- */

void PairSPH3D::transport_terms(const PairList &L, int mode)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const double *const xa = atom->x[0];
  const double *const va = atom->v[0];
  double *const fa = atom->f[0];
  const double *const du = atom->darray[tdu_index][0];
  const int *const type = atom->type;
  const double *const mass = atom->mass;
  const double *const irho = inv_rho;
  const double pb2 = 2.0 * par.transport;
  const PairConstants kc(par.h, par.eta);
  tforce.assign(3 * (size_t) nall, 0.0);
  double *const fb = tforce.data();
  const bool full = (mode == FULL_ORDERED);
  const bool third = (mode == HALF_NEWTON_ON || mode == OWN_SUPPORT);
  const bool tally = vflag_either;

  // OWN_SUPPORT: the entries continuity() found within the support, with r_ab and W'(r)/r from the
  // force loop's geometry (sph3d_simd.cpp; its buffers, sized by the force loop of this step)
  const ForceGeometryFn geometry = (mode == OWN_SUPPORT) ? force_geometry(simd_path) : nullptr;
  int *const gj = sbuf.data();
  const int maxnum = (mode == OWN_SUPPORT) ? half.max_entries() : 0;
  double *const gx = cbuf.data(), *const gy = gx + maxnum, *const gz = gy + maxnum, *const gw = gz + maxnum;

  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const double xi = xa[3 * i], yi = xa[3 * i + 1], zi = xa[3 * i + 2];
    const double mi = mass[type[i]], iri = irho[i];
    const double *const ui = va + 3 * i, *const dui = du + 3 * i;
    const int *const jlist = L.firstneigh[i];
    const int jnum = L.numneigh[i];
    // the pair (i, j) within the support, r_ab = (dx, dy, dz), grad_a w_ab = dwr r_ab
    auto pair = [&](int j, double dx, double dy, double dz, double dwr) {
      const double mij = mi * mass[type[j]], irj = irho[j];
      const double *const uj = va + 3 * j, *const duj = du + 3 * j;
      // the uniform pressure's force fpb r_ab and the transport term t (sph3d_pair_terms.h)
      double fpb, tx, ty, tz;
      transport_pair(dx, dy, dz, dwr, mij, iri, irj, ui, uj, dui, duj, pb2, fpb, tx, ty, tz);
      fa[3 * i] += tx;
      fa[3 * i + 1] += ty;
      fa[3 * i + 2] += tz;
      fb[3 * i] += fpb * dx;
      fb[3 * i + 1] += fpb * dy;
      fb[3 * i + 2] += fpb * dz;
      // its virial: per pair where LAMMPS's F.r sum does not take it (init_style)
      if (tally) {
        if (full) ev_tally_xyz_full(i, 0.0, 0.0, tx, ty, tz, dx, dy, dz);
        else ev_tally_xyz(i, j, nlocal, third, 0.0, 0.0, tx, ty, tz, dx, dy, dz);
      }
      if (!full && (third || j < nlocal)) {
        fa[3 * j] -= tx;
        fa[3 * j + 1] -= ty;
        fa[3 * j + 2] -= tz;
        fb[3 * j] -= fpb * dx;
        fb[3 * j + 1] -= fpb * dy;
        fb[3 * j + 2] -= fpb * dz;
      }
    };
    support_pairs(geometry ? support.mask.data() + support.first[ii] : nullptr, geometry, jlist, jnum, xa, xi, yi,
                  zi, kc, gj, gx, gy, gz, gw, pair);
  }
  if (third) {
    reverse_stage = 2;
    comm->reverse_comm_pair(this);
    reverse_stage = 0;
  }
}
