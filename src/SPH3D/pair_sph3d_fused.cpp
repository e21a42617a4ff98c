/* SPH3D: pair_style sph3d, one traversal of the pairs for the whole step
   (with fix sph3d/verlet, docs/fix_sph3d_verlet.md): each pair within the
   support gives, from the same r_ab, u_ab and W'(r)/r,

     Eq. (7)   drho_a/dt += m_b u_ab . grad_a w_ab (with the density diffusion)
     Eq. (8)   du_a/dt   the pressure, viscous and artificial-viscosity terms

   (the terms themselves are sph3d_pair_terms.h's, the same functions as the
   two-traversal step's). The rates stay in atom->drho for the integrator;
   ghosts' parts are summed back to their owners here (drho) and by LAMMPS
   (the forces). Lists: LAMMPS's half list with newton off or on, SPH3D's own
   half list (newton on, summation fast: the entries within the support
   selected without branches, sph3d_simd.cpp), or LAMMPS's full list summed in
   atom-ID order (summation ordered: bit for bit on any number of ranks). */

#include "pair_sph3d.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ----------------------------------------------------------------------
   compute()'s step with one_pass: p and 1/rho of every particle (and rho/c^2
   for the hydrostatic density diffusion), then the loop of the scene's terms
------------------------------------------------------------------------- */

void PairSPH3D::rates_and_forces()
{
  particle_state();
  if (par.ddiff > 0.0 && par.ddiff_form == DD_FOURTAKAS) {
    const int nall = atom->nlocal + atom->nghost;
    for (int i = 0; i < nall; i++) ddk[i] = eos[atom->type[i]].rho_over_c2(atom->rho[i]);
  }
  // [list: newton off, newton on (LAMMPS's or the own list), ordered][per-pair virial (force_terms)][viscosity][terms][diffusion]
  typedef void (PairSPH3D::*Loop)(const PairList &);
#define SPH3D_DD(LIST, EV, VISC, AV)                                                                         \
  &PairSPH3D::fused_loop<LIST, EV, VISC, AV, DD_NONE>, &PairSPH3D::fused_loop<LIST, EV, VISC, AV, DD_MOLTENI>, \
      &PairSPH3D::fused_loop<LIST, EV, VISC, AV, DD_FOURTAKAS>
#define SPH3D_AV(LIST, EV, VISC) \
  SPH3D_DD(LIST, EV, VISC, 0), SPH3D_DD(LIST, EV, VISC, 1), SPH3D_DD(LIST, EV, VISC, 2), SPH3D_DD(LIST, EV, VISC, 3)
#define SPH3D_VISC(LIST, EV) \
  { SPH3D_AV(LIST, EV, VISC_NONE), SPH3D_AV(LIST, EV, VISC_MONAGHAN), SPH3D_AV(LIST, EV, VISC_MORRIS) }
  static const Loop loops[3][2][36] = {{SPH3D_VISC(0, 0), SPH3D_VISC(0, 1)},
                                       {SPH3D_VISC(1, 0), SPH3D_VISC(1, 1)},
                                       {SPH3D_VISC(2, 0), SPH3D_VISC(2, 1)}};
#undef SPH3D_VISC
#undef SPH3D_AV
#undef SPH3D_DD
  const int visc = any_viscosity ? par.viscosity : VISC_NONE;
  const int av = (par.avisc > 0.0 ? 1 : 0) | (par.wall_nopull ? 2 : 0);
  const int dd = par.ddiff > 0.0 ? par.ddiff_form : DD_NONE;
  const int mode = par.ordered ? FULL_ORDERED : force->newton_pair ? HALF_NEWTON_ON : HALF_NEWTON_OFF;
  if (mode == FULL_ORDERED) sort_neighbors();
  npairs = npips = 0;
  (this->*loops[mode][vflag_either ? 1 : 0][12 * visc + 3 * av + dd])(lists());
  if (mode == HALF_NEWTON_ON) comm->reverse_comm_pair(this);    // drho of ghosts (reverse_stage 0)
}

/* ----------------------------------------------------------------------
   Eqs. (7) and (8) over one list, each pair once
------------------------------------------------------------------------- */

template <int LIST, int EVFLAG, int VISC, int AV, int DD> void PairSPH3D::fused_loop(const PairList &L)
{
  const double *const xa = atom->x[0];    // LAMMPS's 2-d arrays are contiguous
  const double *const va = atom->v[0];
  double *const fa = atom->f[0];
  double *const drho = atom->drho;
  const double *const rho = atom->rho;
  const int *const type = atom->type;
  const double *const mass = atom->mass;
  const double *const prs = press;
  const double *const irho = inv_rho;
  const double *const kk = ddk;    // rho/c^2, DD_FOURTAKAS only
  const double *const g = gravity();
  const int nlocal = atom->nlocal;
  const int n1 = atom->ntypes + 1;
  const PairConstants kc(par.h, par.eta);
  constexpr bool third_law = (LIST == HALF_NEWTON_ON);
  bigint np = 0, nghost = 0;
  // the own list: the entries within the support gathered per particle (buffers for its longest row)
  const bool own = own_list && LIST == HALF_NEWTON_ON;
  const SupportGeometryFn within = support_geometry(simd_path);
  const int room = own ? half.max_entries() + 4 : 0;    // the vector paths store 4 beyond the last kept
  if ((int) cbuf.size() < 5 * room) cbuf.resize(5 * room);
  if ((int) sbuf.size() < room) sbuf.resize(room);
  int *const gj = sbuf.data();
  double *const gx = cbuf.data(), *const gy = gx + room, *const gz = gy + room, *const gw = gz + room;
  double *const gr = gw + room;

  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const int itype = type[i];
    const ParticleA a(xa, va, i, mass[itype], prs, irho, rho);
    const double ki = (DD == DD_FOURTAKAS) ? kk[i] : 0.0;
    const ForceCoeffs *const c_i = &fcoeff[itype * n1];
    const double *const dd_i = &ddiff_pref[itype * n1];
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0;
    const int *const jlist = L.firstneigh[i];
    const int jnum = L.numneigh[i];
    auto pair = [&](int j, double dx, double dy, double dz, double dwr, double rr) {
      np++;
      const int jtype = type[j];
      const double mj = mass[jtype];
      const double dvx = a.vx - va[3 * j], dvy = a.vy - va[3 * j + 1], dvz = a.vz - va[3 * j + 2];
      const double ur = dvx * dx + dvy * dy + dvz * dz;
      const double hyd = (DD == DD_FOURTAKAS) ? 0.5 * (ki + kk[j]) * (g[0] * dx + g[1] * dy + g[2] * dz) : 0.0;
      double dri, drj;
      density_rates<DD>(ur, dwr, rr, a.m, mj, a.rho, rho[j], a.ir, irho[j], dd_i[jtype], hyd, dri, drj);    // Eq. (7)
      double fx, fy, fz, fpair;
      pair_force<VISC, AV>(dx, dy, dz, dvx, dvy, dvz, dwr, a.m, mj, a.p, prs[j], a.ir, irho[j], a.rho, rho[j],
                           c_i[jtype], kc.eta2, fx, fy, fz, fpair);    // Eq. (8)
      drhoi += dri;
      fxi += fx;
      fyi += fy;
      fzi += fz;
      if (LIST == HALF_NEWTON_OFF) nghost += (j >= nlocal);
      if (third_law || (LIST == HALF_NEWTON_OFF && j < nlocal)) {
        drho[j] += drj;
        fa[3 * j] -= fx;
        fa[3 * j + 1] -= fy;
        fa[3 * j + 2] -= fz;
      }
      if (EVFLAG) tally_pair<LIST, VISC>(i, j, nlocal, fx, fy, fz, fpair, dx, dy, dz);
    };
    if (own) {
      const int n = within(jlist, jnum, xa, a.x, a.y, a.z, kc, gj, gx, gy, gz, gw, gr);
      for (int k = 0; k < n; k++) pair(gj[k], gx[k], gy[k], gz[k], gw[k], gr[k]);
    } else {
      within_pairs(jlist, jnum, xa, a.x, a.y, a.z, kc, pair);    // LAMMPS's lists: the distance test per entry
    }
    drho[i] += drhoi;
    fa[3 * i] += fxi;
    fa[3 * i + 1] += fyi;
    fa[3 * i + 2] += fzi;
  }
  npairs += np;
  npips += (LIST == FULL_ORDERED) ? np : (LIST == HALF_NEWTON_OFF) ? 2 * (np - nghost) + nghost : 2 * np;
}
