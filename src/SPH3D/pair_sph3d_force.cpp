/* SPH3D: pair_style sph3d, the force computation (step 4 of pair_sph3d.h):
   the pressure of every particle from its density (Eq. 2), then

     Eq. (8)  du_a/dt = - sum_b m_b [ (p_a+p_b)/(rho_a rho_b)
                                      - K nu/(rho_a+rho_b) (u_ab.r_ab)/(r_ab^2+eta^2) ] grad_a w_ab

   (or the Morris form of the viscous term, and the artificial viscosity).
   The bracket is symmetric in a,b and grad_b w_ba = -grad_a w_ab, so the force
   m_a du_a/dt is a central pair force applied with Newton's third law: total
   momentum is conserved to round-off.

   The loop runs over one of four lists (ListMode): LAMMPS's half list with
   newton off or on, LAMMPS's full list summed in atom-ID order (summation
   ordered), or, by default (newton on, summation fast), the entries of
   SPH3D's own half list that continuity() found within the support this
   step. */

#include "pair_sph3d.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "sph3d_timestep.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ----------------------------------------------------------------------
   per particle (owned and ghost): p (Eq. 2) and 1/rho, once per step
------------------------------------------------------------------------- */

void PairSPH3D::grow_particle_arrays()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(press);
    memory->destroy(inv_rho);
    memory->destroy(ddk);
    memory->create(press, nmax, "pair:sph3d:press");
    memory->create(inv_rho, nmax, "pair:sph3d:inv_rho");
    ddk = nullptr;
    nddk = 0;
  }
  // rho/c^2 only for the hydrostatic density diffusion (8 B a particle the others do not pay)
  if (par.ddiff > 0.0 && par.ddiff_form == DD_FOURTAKAS && nddk < nmax) {
    memory->destroy(ddk);
    memory->create(ddk, nmax, "pair:sph3d:ddk");
    nddk = nmax;
  }
}

void PairSPH3D::particle_state()
{
  const int nall = atom->nlocal + atom->nghost;
  grow_particle_arrays();
  const double *rho = atom->rho;
  const int *type = atom->type;
  for (int i = 0; i < nall; i++) {
    press[i] = eos[type[i]].pressure(rho[i]);
    inv_rho[i] = 1.0 / rho[i];
  }
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!fix_integrates) {
    if (!warned_integrator && comm->me == 0)
      error->warning(FLERR, "pair_style sph3d: no fix sph3d/euler or sph3d/verlet: the densities are not integrated (Eq. 7), "
                     "only their rates computed");
    warned_integrator = 1;
    continuity();    // the rates of this step, from the same x and v as the forces
  }
  if (one_pass) {
    rates_and_forces();    // Eqs. (7) and (8) in one traversal (pair_sph3d_fused.cpp)
  } else {
    particle_state();
    force_terms();
  }

  if (entries_at != neighbor->ncalls) {    // the list changes only when LAMMPS rebuilds
    const PairList L = lists();
    entries = 0;
    for (int ii = 0; ii < L.inum; ii++) entries += L.numneigh[L.ilist[ii]];
    entries_at = neighbor->ncalls;
  }
  if (vflag_fdotr) virial_fdotr_compute();    // every force of the pair is in f now (init_style)
  pvector[0] = (double) npairs;
  pvector[1] = (double) entries;
  pvector[2] = (double) half.builds;
  pvector[3] = half.seconds;
  pvector[4] = (double) npips;
  pvector[5] = (double) simd_path / comm->nprocs;    // compute pair sums over ranks: their mean path
}

/* ----------------------------------------------------------------------
   Eq. (8) of the two-traversal step, over the list continuity() used
------------------------------------------------------------------------- */

void PairSPH3D::force_terms()
{

  // the loops that exist: [list mode][per-pair virial][viscosity][terms: bit 0 artificial viscosity,
  // bit 1 wallpull no] (a scene without a term does not pay for it). The pair's energy is not
  // defined (0): only a per-pair virial (newton off, ordered, per atom) needs the tally.
  typedef void (PairSPH3D::*Loop)(const PairList &);
#define SPH3D_TERMS(LIST, EV, VISC)                                                                        \
  &PairSPH3D::force_loop<LIST, EV, VISC, 0>, &PairSPH3D::force_loop<LIST, EV, VISC, 1>,                    \
      &PairSPH3D::force_loop<LIST, EV, VISC, 2>, &PairSPH3D::force_loop<LIST, EV, VISC, 3>
#define SPH3D_LOOPS(LIST, EV) \
  { SPH3D_TERMS(LIST, EV, VISC_NONE), SPH3D_TERMS(LIST, EV, VISC_MONAGHAN), SPH3D_TERMS(LIST, EV, VISC_MORRIS) }
  static const Loop loops[4][2][12] = {{SPH3D_LOOPS(0, 0), SPH3D_LOOPS(0, 1)},
                                       {SPH3D_LOOPS(1, 0), SPH3D_LOOPS(1, 1)},
                                       {SPH3D_LOOPS(2, 0), SPH3D_LOOPS(2, 1)},
                                       {SPH3D_LOOPS(3, 0), SPH3D_LOOPS(3, 1)}};
#undef SPH3D_LOOPS
#undef SPH3D_TERMS
  const int visc = any_viscosity ? par.viscosity : VISC_NONE;
  const int av = (par.avisc > 0.0 ? 1 : 0) | (par.wall_nopull ? 2 : 0);
  const int mode = list_mode();
  if (mode == FULL_ORDERED) sort_neighbors();
  npairs = npips = 0;
  (this->*loops[mode][vflag_either ? 1 : 0][4 * visc + av])(lists());
  if (transport_on()) transport_terms(lists(), mode);    // pair_sph3d_transport.cpp
}

/* ----------------------------------------------------------------------
   the list of the force loop: the own list's entries within the support
   when continuity() marked them this step on the current list, else the
   list itself
------------------------------------------------------------------------- */

int PairSPH3D::list_mode() const
{
  if (par.ordered) return FULL_ORDERED;
  if (!force->newton_pair) return HALF_NEWTON_OFF;
  if (own_list && own_built == neighbor->ncalls && support.valid(update->ntimestep, own_built)) return OWN_SUPPORT;
  return HALF_NEWTON_ON;
}

/* ----------------------------------------------------------------------
   the lists of the loops: SPH3D's own (rebuilt after each LAMMPS neighbour
   build) or LAMMPS's
------------------------------------------------------------------------- */

PairList PairSPH3D::lists()
{
  if (own_list) {
    if (own_built != neighbor->ncalls) {
      own_built = neighbor->ncalls;
      // the first build of a run also looks for particles at one position (bad input); the
      // intrusion check runs at the first build and every tenth (a particle inside a wall stays
      // there for many builds; checking every build cost 2 % of a dam-break step, CHANGELOG.md 2026-12-16)
      const bool first = half.builds == builds_at_init;
      const double same2 = first ? 1.0e-12 * par.h * par.h : 0.0;
      const bool check = first || (half.builds - builds_at_init) % 10 == 0;
      half.build(atom->x, atom->type, atom->nlocal, atom->nlocal + atom->nghost, fluid_type,
                 KernelM5::support * par.h + neighbor->skin, check ? intrusion2 : no_intrusion, same2);
      if (half.same_i >= 0) {
        const int i = half.same_i, j = half.same_j;
        error->one(FLERR, "pair_style sph3d: particles {} and {} are at the same position ({:.8g}, {:.8g}, {:.8g}) "
                   "(closer than 1e-6 h): two particles created at one place", atom->tag[i], atom->tag[j],
                   atom->x[i][0], atom->x[i][1], atom->x[i][2]);
      }
      if (half.intruder >= 0) fluid_in_wall(half.intruder, half.intruder_j);
    }
    return half.list();
  }
  return {list->inum, list->ilist, list->numneigh, list->firstneigh};
}

/* ----------------------------------------------------------------------
   a fluid particle inside a wall (within 0.75 spacing of a fictitious
   particle, found at a build of the own list): stop the run and say which
------------------------------------------------------------------------- */

void PairSPH3D::fluid_in_wall(int i, int j)
{
  const double *const *x = atom->x, *const *v = atom->v;
  const double t = SPH3D::current_time(lmp);
  error->one(FLERR,
             "pair_style sph3d: fluid particle {} at step {}, t = {:.8g}, x = ({:.6g}, {:.6g}, {:.6g}), "
             "u = ({:.6g}, {:.6g}, {:.6g}) is inside a wall: {:.3g} spacings from fictitious particle {} at "
             "({:.6g}, {:.6g}, {:.6g}); a particle through a wall (docs/pair_sph3d.md, intrusion)",
             atom->tag[i], update->ntimestep, t, x[i][0], x[i][1], x[i][2], v[i][0], v[i][1], v[i][2],
             std::sqrt((x[i][0] - x[j][0]) * (x[i][0] - x[j][0]) + (x[i][1] - x[j][1]) * (x[i][1] - x[j][1]) +
                       (x[i][2] - x[j][2]) * (x[i][2] - x[j][2])) / std::sqrt(intrusion2[atom->type[j]]) * 0.75,
             atom->tag[j], x[j][0], x[j][1], x[j][2]);
}

/* ----------------------------------------------------------------------
   summation ordered: every particle sums its neighbours in the order of their
   atom IDs (then positions, for periodic images of one particle), over a full
   list, and only into itself. Each sum is then the same sequence of floating-
   point operations whatever the decomposition, the number of ranks or the
   local order of atoms: runs on 1 and N ranks agree bit for bit. Sorted once
   per neighbour list build.
------------------------------------------------------------------------- */

void PairSPH3D::sort_neighbors()
{
  if (sorted_at == neighbor->ncalls) return;
  sorted_at = neighbor->ncalls;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  auto before = [tag, x](int a, int b) {
    if (tag[a] != tag[b]) return tag[a] < tag[b];
    if (x[a][0] != x[b][0]) return x[a][0] < x[b][0];
    if (x[a][1] != x[b][1]) return x[a][1] < x[b][1];
    return x[a][2] < x[b][2];
  };
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    std::sort(jlist, jlist + list->numneigh[i], before);
  }
}

/* ----------------------------------------------------------------------
   Eq. (8) over one list. OWN_SUPPORT visits the entries that continuity()
   found within the support (a buffered, vectorised form of this loop, as in
   the continuity loop, was measured 50 % slower with SSE2 and again slower
   with AVX-512: the force loop has little arithmetic per gathered value).
------------------------------------------------------------------------- */

template <int LIST, int EVFLAG, int VISC, int AV> void PairSPH3D::force_loop(const PairList &L)
{
  const double *const xa = atom->x[0];    // LAMMPS's 2-d arrays are contiguous
  const double *const va = atom->v[0];
  double *const fa = atom->f[0];
  const double *const rho = atom->rho;
  const int *const type = atom->type;
  const double *const mass = atom->mass;
  const double *const prs = press;
  const double *const irho = inv_rho;
  const int nlocal = atom->nlocal;
  const int n1 = atom->ntypes + 1;
  const PairConstants kc(par.h, par.eta);
  // the (b,a) force goes to b too, but for pairs another rank also has
  constexpr bool third_law = (LIST == HALF_NEWTON_ON || LIST == OWN_SUPPORT);
  bigint np = 0, nghost = 0;    // pairs, and (newton off) those with a ghost
  const ForceGeometryFn geometry = force_geometry(simd_path);
  const int maxnum = (LIST == OWN_SUPPORT) ? half.max_entries() : 0;    // buffers for one particle's pairs
  if ((int) cbuf.size() < 4 * maxnum) cbuf.resize(4 * maxnum);
  if ((int) sbuf.size() < maxnum) sbuf.resize(maxnum);
  int *const gj = sbuf.data();
  double *const gx = cbuf.data(), *const gy = gx + maxnum, *const gz = gy + maxnum, *const gw = gz + maxnum;

  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const int itype = type[i];
    const ParticleA a(xa, va, i, mass[itype], prs, irho, rho);
    const ForceCoeffs *const c_i = &fcoeff[itype * n1];
    double fxi = 0.0, fyi = 0.0, fzi = 0.0;
    const int *const jlist = L.firstneigh[i];
    const int jnum = L.numneigh[i];
    // the pair (i, j) within the support, r_ab = (dx, dy, dz), grad_a w_ab = dwr r_ab
    auto pair = [&](int j, double dx, double dy, double dz, double dwr) {
      np++;
      const int jtype = type[j];
      const double dvx = a.vx - va[3 * j], dvy = a.vy - va[3 * j + 1], dvz = a.vz - va[3 * j + 2];
      double fx, fy, fz, fpair;
      pair_force<VISC, AV>(dx, dy, dz, dvx, dvy, dvz, dwr, a.m, mass[jtype], a.p, prs[j], a.ir, irho[j], a.rho, rho[j],
                           c_i[jtype], kc.eta2, fx, fy, fz, fpair);
      fxi += fx;
      fyi += fy;
      fzi += fz;
      if (LIST == HALF_NEWTON_OFF) nghost += (j >= nlocal);
      if (third_law || (LIST == HALF_NEWTON_OFF && j < nlocal)) {
        fa[3 * j] -= fx;
        fa[3 * j + 1] -= fy;
        fa[3 * j + 2] -= fz;
      }
      if (EVFLAG) tally_pair<LIST, VISC>(i, j, nlocal, fx, fy, fz, fpair, dx, dy, dz);
    };
    // OWN_SUPPORT: the entries the continuity loop of this step found within the support (a bit each)
    support_pairs(LIST == OWN_SUPPORT ? support.mask.data() + support.first[ii] : nullptr, geometry, jlist, jnum,
                  xa, a.x, a.y, a.z, kc, gj, gx, gy, gz, gw, pair);
    fa[3 * i] += fxi;
    fa[3 * i + 1] += fyi;
    fa[3 * i + 2] += fzi;
  }
  npairs += np;
  // DualSPHysics's unit of work: every particle's neighbours within the support (each pair seen from both
  // sides; the full list sees it so already; with newton off a pair with a ghost is computed by both owners)
  npips += (LIST == FULL_ORDERED) ? np : (LIST == HALF_NEWTON_OFF) ? 2 * (np - nghost) + nghost : 2 * np;
}
