/* SPH3D: pair_style sph3d. See docs/pair_sph3d.md for the equations.

   For each pair (a,b) within the support 2.5h, with r_ab = r_a - r_b,
   u_ab = u_a - u_b and grad_a w_ab = W'(r_ab) r_ab / r_ab:

     Eq. (7)  drho_a/dt += m_b u_ab . grad_a w_ab
     Eq. (8)  du_a/dt   -= m_b [ (p_a+p_b)/(rho_a rho_b)
                                 - K nu/(rho_a+rho_b) (u_ab.r_ab)/(r_ab^2+eta^2) ] grad_a w_ab

   The bracket is symmetric in a,b and grad_b w_ba = -grad_a w_ab, so the force
   m_a du_a/dt is a central pair force applied with Newton's third law: total
   momentum is conserved to round-off. The pressure p = EOS(rho), Eq. (2), is
   computed once per particle (owned and ghost) before the pair loop.

   With fix sph3d/euler, Eq. (7) is evaluated by continuity(), which the fix
   calls before the forces (pre_force), so that the density of step n+1 comes
   from the velocities of step n+1 and the pressure force of step n+1 from that
   density (the stable, symplectic ordering; see fix_sph3d_euler.cpp). Without
   it, compute() evaluates Eq. (7) in the same loop as Eq. (8).
   Boundary (wall, fictitious) particles take part as particle b of fluid a and
   get drho from their fluid neighbours (Eq. 13); boundary-boundary pairs are
   never listed nor computed.

   Pair lists. With newton on (the default) and the default summation, the
   style builds its own half list at each LAMMPS neighbour build
   (build_own_list): only fluid particles are the first particle of a pair,
   so the boundary particles (most of the particles of a tank) cost nothing in
   the list build. continuity() stores W'(r)/r of every entry and the force
   loop of the same step reuses it (the positions have not moved in between).
   Otherwise (newton off, summation ordered, or exclusions of the user's that
   involve fluid particles) it asks LAMMPS for a list, with the boundary pairs
   excluded. docs/benchmarks/README.md has the measured gains. */

#include "pair_sph3d.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "sph3d_kernel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using SPH3D::KernelM5;

/* ----------------------------------------------------------------------
   density rates of one pair (a,b): Eq. (7), and with DD the density
   diffusion of the delta-SPH family,
     drho_a/dt += delta h cbar sum_b 2 psi_ab F r^2/(r^2+eta^2) m_b/rho_b,
   a Laplacian of rho (F = W'/r < 0); ddpref = 2 delta h cbar, 0 unless a and
   b are both fluid. DD = 1 (Molteni & Colagrossi 2009): psi_ab = rho_a - rho_b.
   DD = 2 (after Fourtakas et al. 2019): psi_ab = rho_a - rho_b - hyd, where
   hyd = rho_a^H - rho_b^H = (rho/c^2)_ab g.r_ab is the difference of the
   hydrostatic densities of a and b (dp = rho g.dr, drho = dp/c^2, the pair's
   mean of rho/c^2: exact to second order in r), so that water at rest under
   gravity is a steady state of the diffusion. The (b,a) diffusion term is
   exactly minus the (a,b) one.
------------------------------------------------------------------------- */

template <int DD>
static inline void density_rates(double ur, double F, double rsq_reg, double mi, double mj,
                                 double rhoi, double rhoj, double irhoi, double irhoj, double ddpref,
                                 double hyd, double &dri, double &drj)
{
  dri = mj * ur * F;    // Eq. (7)
  drj = mi * ur * F;    // Eq. (7) for b, Eq. (13) when b is a boundary particle
  if (DD) {    // rsq_reg = r^2/(r^2+eta^2)
    const double psi = (DD == 2) ? (rhoi - rhoj) - hyd : (rhoi - rhoj);
    const double g = ddpref * psi * F * rsq_reg;
    dri += g * mj * irhoj;
    drj -= g * mi * irhoi;
  }
}

/* ---------------------------------------------------------------------- */

PairSPH3D::PairSPH3D(LAMMPS *lmp) :
    Pair(lmp), h(0.0), kvisc(0.0), eta(0.1), kvisc_user(0), viscosity_form(VISC_MONAGHAN), kind(nullptr), rho0(nullptr),
    c0(nullptr), gamma(nullptr), nu(nullptr), eos(nullptr), kvisc_nu(nullptr), nu_pair(nullptr),
    avisc_pref(nullptr), ddiff_pref(nullptr),
    any_viscosity(0),
    nmax(0), press(nullptr), inv_rho(nullptr), ddk(nullptr)
{
  ddiff_form = DD_MOLTENI;
  wall_slip = wall_tension = 0;
  cavitation = 0.0;
  has_cavitation = 0;
  gvec = nullptr;
  gzero[0] = gzero[1] = gzero[2] = 0.0;
  restartinfo = 1;
  single_enable = 0;
  one_coeff = 0;
  no_virial_fdotr_compute = 1;    // the virial is tallied per pair (ev_tally)
  comm_forward = 1;               // rho
  comm_reverse = 1;               // drho
  external_continuity = 0;
  warned_integrator = 0;
  ordered = 0;
  sorted_at = -1;
  background = 0.0;
  avisc = ddiff = 0.0;
  own_list = 0;
  own_built = F_step = F_built = -1;
  own_seconds = 0.0;
  own_builds = 0;
  entries = 0;
  entries_at = -1;
  npairs = 0;
  // compute pair sph3d: pairs within the support in the last force computation,
  // entries of the pair list, own-list builds, seconds spent building it
  nextra = 4;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

PairSPH3D::~PairSPH3D()
{
  if (copymode) return;
  delete[] pvector;
  memory->destroy(press);
  memory->destroy(inv_rho);
  memory->destroy(ddk);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kvisc_nu);
    memory->destroy(nu_pair);
    memory->destroy(avisc_pref);
    memory->destroy(ddiff_pref);
    memory->destroy(kind);
    memory->destroy(rho0);
    memory->destroy(c0);
    memory->destroy(gamma);
    memory->destroy(nu);
    delete[] eos;
  }
}

/* ----------------------------------------------------------------------
   p and 1/rho of every owned and ghost particle, once per step (Eq. 2)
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
    memory->create(ddk, nmax, "pair:sph3d:ddk");
    std::fill(ddk, ddk + nmax, 0.0);    // stays 0 for the Molteni form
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
  if (!external_continuity && !warned_integrator) {
    if (comm->me == 0)
      error->warning(FLERR, "pair_style sph3d: no fix sph3d/euler: the densities are not integrated (Eq. 7), "
                     "only their rates computed");
    warned_integrator = 1;
  }
  particle_state();
  if (!external_continuity && ddiff > 0.0) diffusion_state();

  const int newton = force->newton_pair;
  const int visc = any_viscosity ? viscosity_form : VISC_NONE;
  npairs = 0;
  if (visc == VISC_MONAGHAN) dispatch<VISC_MONAGHAN>(newton, evflag);
  else if (visc == VISC_MORRIS) dispatch<VISC_MORRIS>(newton, evflag);
  else dispatch<VISC_NONE>(newton, evflag);
  if (entries_at != neighbor->ncalls) {    // the list changes only when LAMMPS rebuilds
    const Lists L = lists();
    entries = 0;
    for (int ii = 0; ii < L.inum; ii++) entries += L.numneigh[L.ilist[ii]];
    entries_at = neighbor->ncalls;
  }
  pvector[0] = (double) npairs;
  pvector[1] = (double) entries;
  pvector[2] = (double) own_builds;
  pvector[3] = own_seconds;
}

/* ----------------------------------------------------------------------
   the lists of the loops: SPH3D's own (rebuilt after each LAMMPS neighbour
   build) or LAMMPS's
------------------------------------------------------------------------- */

PairSPH3D::Lists PairSPH3D::lists()
{
  if (own_list) {
    if (own_built != neighbor->ncalls) build_own_list();
    return {(int) own_ilist.size(), own_ilist.data(), own_numneigh.data(), own_firstneigh.data()};
  }
  return {list->inum, list->ilist, list->numneigh, list->firstneigh};
}

/* ----------------------------------------------------------------------
   the fluid-centred half list, newton on. Every owned and ghost particle is
   binned into cells of about (2.5h + skin)/2; each owned fluid particle i
   lists, within 2.5h + skin,
     - every boundary particle (a fluid-boundary pair is listed only by the
       rank that owns the fluid particle: boundary particles are never first),
     - owned fluid j > i, and ghost fluid j above i (z, then y, then x larger:
       LAMMPS's own rule for half lists with newton on),
   so each pair of the system appears once on one rank, as in LAMMPS's half
   lists; ghost forces and drho go back to their owners by reverse
   communication.
------------------------------------------------------------------------- */

// room for at least n elements, with a quarter more (std::vector would double:
// the lists are most of the style's memory, docs/benchmarks/README.md)
template <class T> static void grow(std::vector<T> &vec, size_t n)
{
  const size_t cap = n + n / 4 + 1024;
  vec.reserve(cap);
  vec.resize(cap);
}

/* ----------------------------------------------------------------------
   the candidates of build_own_list, cell row by cell row, tested without
   branches: each is written at the end of the list and kept (the end
   advanced) only when it passes. WRITE = 0 only counts. Returns the entries.
------------------------------------------------------------------------- */

template <int WRITE>
size_t PairSPH3D::scan_cells(const double *const *x, const int *type, int nlocal, const int *n,
                             const std::vector<int> &rows, double rl2)
{
  size_t end = 0;
  int sink = 0;
  if (WRITE) own_ilist.clear();
  for (int i = 0; i < nlocal; i++) {
    if (kind[type[i]] != FLUID) continue;
    if (WRITE) {
      own_ilist.push_back(i);
      own_first[i] = (int) end;
    }
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int c = bin_of[i];
    const int cx = c % n[0], cy = (c / n[0]) % n[1], cz = c / (n[0] * n[1]);
    for (size_t s3 = 0; s3 < rows.size(); s3 += 3) {
      const int Y = cy + rows[s3], Z = cz + rows[s3 + 1];
      if (Y < 0 || Y >= n[1] || Z < 0 || Z >= n[2]) continue;
      const int X0 = std::max(cx - rows[s3 + 2], 0), X1 = std::min(cx + rows[s3 + 2], n[0] - 1);
      const int crow = (Z * n[1] + Y) * n[0];
      const int k0 = bin_start[crow + X0], k1 = bin_start[crow + X1 + 1];
      if (WRITE && end + (k1 - k0) > own_j.size()) grow(own_j, end + (k1 - k0));
      int *const out = WRITE ? own_j.data() : &sink;
      for (int k = k0; k < k1; k++) {
        const double dx = xi - bin_x[3 * k], dy = yi - bin_x[3 * k + 1], dz = zi - bin_x[3 * k + 2];
        const int j = bin_atom[k];
        // fluid j: owned j > i, or ghost j above i (dz < 0, then dy, then dx)
        const bool above = (dz < 0.0) | ((dz == 0.0) & ((dy < 0.0) | ((dy == 0.0) & (dx <= 0.0))));
        const bool fluid_ok = (j < nlocal) ? (j > i) : above;
        const bool keep = (dx * dx + dy * dy + dz * dz <= rl2) & (j != i) & (!bin_fluid[k] | fluid_ok);
        out[WRITE ? end : 0] = j;
        end += keep;
      }
    }
    if (WRITE) own_numneigh[i] = (int) end - own_first[i];
  }
  return end;
}

void PairSPH3D::build_own_list()
{
  const auto t0 = std::chrono::steady_clock::now();
  own_built = neighbor->ncalls;
  own_builds++;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double *const *const x = atom->x;
  const int *const type = atom->type;
  const double rl = KernelM5::support * h + neighbor->skin;
  const double rl2 = rl * rl;

  own_numneigh.assign(nlocal, 0);
  own_first.assign(nlocal, 0);
  own_firstneigh.assign(nlocal, nullptr);
  if (nall == 0) return;

  double lo[3] = {x[0][0], x[0][1], x[0][2]}, hi[3] = {x[0][0], x[0][1], x[0][2]};
  for (int i = 1; i < nall; i++)
    for (int d = 0; d < 3; d++) {
      lo[d] = std::min(lo[d], x[i][d]);
      hi[d] = std::max(hi[d], x[i][d]);
    }
  // cells of rl/2, larger if the particles are so sparse that cells would outnumber them
  double cell = 0.5 * rl;
  int n[3];
  for (;;) {
    bigint ncell = 1;
    for (int d = 0; d < 3; d++) {
      n[d] = (int) ((hi[d] - lo[d]) / cell) + 1;
      ncell *= n[d];
    }
    if (ncell <= 8 * (bigint) nall + 1000) break;
    cell *= 1.5;
  }
  const double inv_cell = 1.0 / cell;
  const int ncell = n[0] * n[1] * n[2];
  auto coord = [&](double v, int d) { return std::min((int) ((v - lo[d]) * inv_cell), n[d] - 1); };

  bin_of.resize(nall);
  bin_start.assign(ncell + 1, 0);
  for (int i = 0; i < nall; i++) {
    const int c = (coord(x[i][2], 2) * n[1] + coord(x[i][1], 1)) * n[0] + coord(x[i][0], 0);
    bin_of[i] = c;
    bin_start[c + 1]++;
  }
  for (int c = 0; c < ncell; c++) bin_start[c + 1] += bin_start[c];
  bin_count.assign(bin_start.begin(), bin_start.end() - 1);    // fill cursors
  bin_atom.resize(nall);
  bin_x.resize(3 * (size_t) nall);
  bin_fluid.resize(nall);
  for (int i = 0; i < nall; i++) {
    const int k = bin_count[bin_of[i]]++;
    bin_atom[k] = i;
    bin_x[3 * k] = x[i][0];
    bin_x[3 * k + 1] = x[i][1];
    bin_x[3 * k + 2] = x[i][2];
    bin_fluid[k] = kind[type[i]] == FLUID;
  }

  // stencil, by rows of cells along x (consecutive in memory): for each
  // (dy, dz), the cells dx = -r..r that can hold a particle within rl of the
  // cell's own
  const int R = (int) std::ceil(rl * inv_cell);
  std::vector<int> rows;    // dy, dz, r
  for (int dz = -R; dz <= R; dz++)
    for (int dy = -R; dy <= R; dy++) {
      const double gy = std::max(std::abs(dy) - 1, 0) * cell, gz = std::max(std::abs(dz) - 1, 0) * cell;
      int r = -1;
      for (int dx = 0; dx <= R; dx++) {
        const double gx = std::max(dx - 1, 0) * cell;
        if (gx * gx + gy * gy + gz * gz < rl2) r = dx;
      }
      if (r < 0) continue;
      rows.push_back(dy);
      rows.push_back(dz);
      rows.push_back(r);
    }

  // the first build counts its entries before it stores them, so that the
  // list is allocated once at its size (growing it step by step touched
  // several times its size: the peak memory, docs/benchmarks/README.md)
  if (own_j.empty()) {
    const size_t count = scan_cells<0>(x, type, nlocal, n, rows, rl2);
    own_j.reserve(count + count / 8 + 1024);
    own_j.resize(own_j.capacity());
  }
  const size_t end = scan_cells<1>(x, type, nlocal, n, rows, rl2);
  for (const int i : own_ilist) own_firstneigh[i] = own_j.data() + own_first[i];
  near_first.resize(own_ilist.size());
  near_num.resize(own_ilist.size());
  // the pairs within the support: at most the entries; allocated once at the
  // first build from the volume ratio (2.5h / (2.5h + skin))^3 with a margin,
  // grown by a quarter in continuity() if ever short
  if (near_j.empty()) {
    const double ratio = std::min(1.0, 1.1 * std::pow(KernelM5::support * h / rl, 3.0));
    const size_t cap = (size_t) (ratio * (double) end) + 1024;
    near_j.reserve(cap);
    near_j.resize(cap);
    near_F.reserve(cap);
    near_F.resize(cap);
  }
  own_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/* ---------------------------------------------------------------------- */

template <int VISC> void PairSPH3D::dispatch(int newton, int ev)
{
  if (ordered) sort_neighbors();
  int mode = ordered ? 2 : (newton ? 1 : 0);
  // W'(r)/r from continuity() of this step, on the list of this build
  if (mode == 1 && own_list && external_continuity && F_step == update->ntimestep &&
      F_built == own_built && own_built == neighbor->ncalls)
    mode = 3;
  if (external_continuity) {
    if (ev) dispatch_list<1, VISC, 0>(mode); else dispatch_list<0, VISC, 0>(mode);
  } else {
    if (ev) dispatch_list<1, VISC, 1>(mode); else dispatch_list<0, VISC, 1>(mode);
    if (mode == 1) comm->reverse_comm_pair(this);    // drho of ghosts back to owners
  }
}

template <int EVFLAG, int VISC, int CONT> void PairSPH3D::dispatch_list(int mode)
{
  // artificial viscosity and (when Eq. 7 is evaluated here) density diffusion
  const int opts = (avisc > 0.0 ? OPT_AV : 0) | (CONT && ddiff > 0.0 ? OPT_DD : 0);
  switch (opts) {
    case OPT_AV | OPT_DD: dispatch_opts<EVFLAG, VISC, CONT, OPT_AV | OPT_DD>(mode); break;
    case OPT_AV: dispatch_opts<EVFLAG, VISC, CONT, OPT_AV>(mode); break;
    case OPT_DD: dispatch_opts<EVFLAG, VISC, CONT, OPT_DD>(mode); break;
    default: dispatch_opts<EVFLAG, VISC, CONT, 0>(mode);
  }
}

template <int EVFLAG, int VISC, int CONT, int OPTS> void PairSPH3D::dispatch_opts(int mode)
{
  const Lists L = lists();
  if (mode == 3) eval<CONT ? 1 : 3, EVFLAG, VISC, CONT, OPTS>(L);    // mode 3 only when !CONT
  else if (mode == 2) eval<2, EVFLAG, VISC, CONT, OPTS>(L);
  else if (mode == 1) eval<1, EVFLAG, VISC, CONT, OPTS>(L);
  else eval<0, EVFLAG, VISC, CONT, OPTS>(L);
}

/* ----------------------------------------------------------------------
   summation ordered: every particle sums its neighbours in the order of their
   atom IDs (then positions, for periodic images of one particle), over a full
   list, and only into itself. Each sum is then the same sequence of floating-
   point operations whatever the decomposition, the number of ranks or the
   local order of atoms: runs on 1 and N ranks agree bit for bit. The pair
   terms are written so that the (b,a) term is exactly minus the (a,b) term.
   Sorted once per neighbour list build.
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
   Eq. (7) alone: drho/dt of owned particles from the current x and v
   (drho was zeroed with the forces). Called by fix sph3d/euler.
------------------------------------------------------------------------- */

template <int LIST> void PairSPH3D::continuity_form(const Lists &L)
{
  const int dd = ddiff > 0.0 ? ddiff_form : 0;
  if (dd == DD_FOURTAKAS) continuity_eval<LIST, 2>(L);
  else if (dd) continuity_eval<LIST, 1>(L);
  else continuity_eval<LIST, 0>(L);
}

void PairSPH3D::continuity()
{
  grow_particle_arrays();
  if (ddiff > 0.0) diffusion_state();
  const Lists L = lists();
  if (ordered) {
    sort_neighbors();
    continuity_form<2>(L);
  } else if (force->newton_pair) {
    if (own_list) {    // also stores W'(r)/r for the force loop of this step
      continuity_form<3>(L);
      F_step = update->ntimestep;
      F_built = own_built;
    } else {
      continuity_form<1>(L);
    }
    comm->reverse_comm_pair(this);
  } else {
    continuity_form<0>(L);
  }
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
  if (ddiff_form == DD_FOURTAKAS)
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

void PairSPH3D::update_density(double dt, int groupbit)
{
  double *const rho = atom->rho;
  const double *const drho = atom->drho;
  const int *const mask = atom->mask;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    rho[i] += dt * drho[i];
    if (rho[i] < rho_floor[type[i]]) rho[i] = rho_floor[type[i]];
  }
  forward_density();
}

/* ----------------------------------------------------------------------
   the arithmetic of continuity_eval for the n pairs of one particle a, from
   buffers (restrict parameters: GCC vectorises the loop only so):
   W'(r)/r into F, the rates of a and of each b into dri, drj
------------------------------------------------------------------------- */

template <int DD>
static void continuity_pairs(int n, const double *__restrict dx, const double *__restrict dy,
                             const double *__restrict dz, const double *__restrict ur, const double *__restrict mj,
                             const double *__restrict rhoj, const double *__restrict irhoj,
                             const double *__restrict ddpref, const double *__restrict kj, double *__restrict F,
                             double *__restrict dri, double *__restrict drj, double rmin2, double eta2, double inv_h,
                             double grad_pref, double mi, double rhoi, double irhoi, double ki, const double *g)
{
  const double gx = g[0], gy = g[1], gz = g[2];
  for (int k = 0; k < n; k++) {
    const double rsq = dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k];
    // 1/r and r^2/(r^2+eta^2) from one division, 1/(r (r^2+eta^2)). No
    // branch: rmin2 = (1e-12 h)^2, below the last bit of r^2 for any pair
    // not closer than 1e-4 h, keeps F finite for coincident particles, where
    // every term F enters also carries r_ab = 0
    const double r = std::sqrt(rsq + rmin2), e = rsq + eta2, inv = 1.0 / (r * e);
    const double Fk = grad_pref * KernelM5::dw(r * inv_h) * (e * inv);
    F[k] = Fk;
    const double hyd = (DD == 2) ? 0.5 * (ki + kj[k]) * (gx * dx[k] + gy * dy[k] + gz * dz[k]) : 0.0;
    density_rates<DD>(ur[k], Fk, rsq * r * inv, mi, mj[k], rhoi, rhoj[k], irhoi, irhoj[k], ddpref[k], hyd, dri[k],
                      drj[k]);
  }
}

// LIST: 0 half list newton off, 1 half list newton on, 2 full list (ordered),
// 3 SPH3D's own half list (newton on), the pairs within the support written
// with their W'(r)/r to near_j/near_F for the force loop of the step (a
// branch-free loop over every entry, W'(r)/r being 0 beyond the support, was
// measured 15 % slower: the entries beyond it are 30 %)
template <int LIST, int DD> void PairSPH3D::continuity_eval(const Lists &L)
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
  const double inv_h = 1.0 / h;
  const double cut2 = (KernelM5::support * h) * (KernelM5::support * h);
  const double grad_pref = KernelM5::sigma3 * inv_h * inv_h * inv_h * inv_h;
  const double eta2 = eta * eta * h * h;

  const double rmin2 = 1.0e-24 * h * h;
  const double *const g = gravity();
  const double *const kk = ddk;    // rho/c^2, DD == 2 only
  int *nj = near_j.data();
  double *nF = near_F.data();
  int pos = 0;
  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const double xi = xa[3 * i], yi = xa[3 * i + 1], zi = xa[3 * i + 2];
    const double vxi = va[3 * i], vyi = va[3 * i + 1], vzi = va[3 * i + 2];
    const double mi = mass[type[i]], rhoi = rho[i], iri = irho[i];
    const double ki = (DD == 2) ? kk[i] : 0.0;
    const double *const dd_i = ddiff_pref[type[i]];
    double drhoi = 0.0;
    const int *jlist = L.firstneigh[i];
    int jnum = L.numneigh[i];
    if (LIST == 3) {
      // pass 1, without branches: the entries within the support, into near_j
      // (a branch on r < 2.5h mispredicts on a third of the entries)
      near_first[ii] = pos;
      if ((size_t) (pos + jnum) > near_j.size()) {
        grow(near_j, pos + jnum);
        grow(near_F, pos + jnum);
        nj = near_j.data();
        nF = near_F.data();
      }
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj];
        const double dx = xi - xa[3 * j], dy = yi - xa[3 * j + 1], dz = zi - xa[3 * j + 2];
        nj[pos] = j;
        pos += (dx * dx + dy * dy + dz * dz < cut2);
      }
      jlist = nj + near_first[ii];
      jnum = near_num[ii] = pos - near_first[ii];
    }
    if (LIST == 3) {
      // pass 2 in three loops, so that the arithmetic vectorises: gather the
      // pair data, compute (no memory but the buffers), scatter
      const int n = jnum;
      if ((int) cbuf.size() < 11 * n) cbuf.resize(11 * n);
      double *__restrict const bdx = cbuf.data(), *__restrict const bdy = bdx + n, *__restrict const bdz = bdy + n;
      double *__restrict const bur = bdz + n, *__restrict const bmj = bur + n, *__restrict const brj = bmj + n;
      double *__restrict const birj = brj + n, *__restrict const bdd = birj + n, *__restrict const bri = bdd + n;
      double *__restrict const brj_out = bri + n, *__restrict const bkj = brj_out + n;
      double *__restrict const Fo = nF + near_first[ii];
      for (int k = 0; k < n; k++) {
        const int j = jlist[k];
        bdx[k] = xi - xa[3 * j];
        bdy[k] = yi - xa[3 * j + 1];
        bdz[k] = zi - xa[3 * j + 2];
        bur[k] = (vxi - va[3 * j]) * bdx[k] + (vyi - va[3 * j + 1]) * bdy[k] + (vzi - va[3 * j + 2]) * bdz[k];
        bmj[k] = mass[type[j]];
        brj[k] = rho[j];
        birj[k] = irho[j];
        bdd[k] = dd_i[type[j]];
        if (DD == 2) bkj[k] = kk[j];
      }
      continuity_pairs<DD>(n, bdx, bdy, bdz, bur, bmj, brj, birj, bdd, bkj, Fo, bri, brj_out, rmin2, eta2, inv_h,
                           grad_pref, mi, rhoi, iri, ki, g);
      for (int k = 0; k < n; k++) {
        drho[jlist[k]] += brj_out[k];
        drhoi += bri[k];
      }
    } else {
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = xi - xa[3 * j], dy = yi - xa[3 * j + 1], dz = zi - xa[3 * j + 2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        if (rsq >= cut2) continue;
        double F, rsq_reg = 0.0;
        if (DD) {    // 1/r and r^2/(r^2+eta^2) from one division: 1/(r (r^2+eta^2))
          const double r = std::sqrt(rsq), e = rsq + eta2, inv = 1.0 / (r * e);
          F = (r > 0.0) ? grad_pref * KernelM5::dw(r * inv_h) * (e * inv) : 0.0;
          rsq_reg = rsq * r * inv;
        } else {
          F = KernelM5::grad_over_r(rsq, inv_h, grad_pref);
        }
        const double ur = (vxi - va[3 * j]) * dx + (vyi - va[3 * j + 1]) * dy + (vzi - va[3 * j + 2]) * dz;
        const double hyd = (DD == 2) ? 0.5 * (ki + kk[j]) * (g[0] * dx + g[1] * dy + g[2] * dz) : 0.0;
        double dri, drj;
        density_rates<DD>(ur, F, rsq_reg, mi, mass[type[j]], rhoi, rho[j], iri, irho[j], dd_i[type[j]], hyd, dri,
                          drj);
        drhoi += dri;
        if (LIST == 1 || (LIST == 0 && j < nlocal)) drho[j] += drj;
      }
    }
    drho[i] += drhoi;
  }
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::forward_density()
{
  comm->forward_comm_pair(this);
}

int PairSPH3D::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  const double *rho = atom->rho;
  for (int i = 0; i < n; i++) buf[i] = rho[list_[i]];
  return n;
}

void PairSPH3D::unpack_forward_comm(int n, int first, double *buf)
{
  double *rho = atom->rho;
  for (int i = 0; i < n; i++) rho[first + i] = buf[i];
}

int PairSPH3D::pack_reverse_comm(int n, int first, double *buf)
{
  const double *drho = atom->drho;
  for (int i = 0; i < n; i++) buf[i] = drho[first + i];
  return n;
}

void PairSPH3D::unpack_reverse_comm(int n, int *list_, double *buf)
{
  double *drho = atom->drho;
  for (int i = 0; i < n; i++) drho[list_[i]] += buf[i];
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the force of one pair (a,b) on a, Eq. (8) with the viscous form and the
   artificial viscosity of the scene; F = W'(r)/r, d = r_ab, dv = u_ab.
   Symmetric in (a,b) up to the sign of d and dv, bit for bit.
------------------------------------------------------------------------- */

template <int VISC, int AV>
static inline void pair_force(double dx, double dy, double dz, double dvx, double dvy, double dvz, double F,
                              double mi, double mj, double pi, double pj, double iri, double irj, double rhoi,
                              double rhoj, double kvnu, double nuij, double avp, double eta2, double &fx, double &fy,
                              double &fz, double &fpair)
{
  const double rsq = dx * dx + dy * dy + dz * dz;
  const double ur = dvx * dx + dvy * dy + dvz * dz;
  double bracket = (pi + pj) * (iri * irj);    // Eq. (8), pressure
  if (VISC == PairSPH3D::VISC_MONAGHAN)    // Eq. (8), viscous: central, K nu/(rho_a+rho_b) (u.r)/(r^2+eta^2)
    bracket -= kvnu * ur / ((rhoi + rhoj) * (rsq + eta2));
  if (AV)    // Monaghan (1992): Pi_ab = -alpha cbar mu_ab / rhobar, approaching pairs only: min(u.r, 0), exactly
    bracket -= avp * (0.5 * (ur - std::fabs(ur))) / ((rhoi + rhoj) * (rsq + eta2));
  fpair = -mi * mj * bracket * F;
  fx = fpair * dx;
  fy = fpair * dy;
  fz = fpair * dz;
  if (VISC == PairSPH3D::VISC_MORRIS) {
    // Morris, Fox, Zhu (1997): m_b nu (rho_a+rho_b)/(rho_a rho_b) F r^2/(r^2+eta^2) u_ab
    const double fv = mi * mj * nuij * (rhoi + rhoj) * (iri * irj) * F * rsq / (rsq + eta2);
    fx += fv * dvx;
    fy += fv * dvy;
    fz += fv * dvz;
  }
}

template <int LIST, int EVFLAG, int VISC, int CONT, int OPTS> void PairSPH3D::eval(const Lists &L)
{
  const double *const xa = atom->x[0];    // LAMMPS's 2-d arrays are contiguous
  const double *const va = atom->v[0];
  double *const fa = atom->f[0];
  const double *const rho = atom->rho;
  double *const drho = atom->drho;
  const int *const type = atom->type;
  const double *const mass = atom->mass;
  const double *const prs = press;
  const double *const irho = inv_rho;
  const int nlocal = atom->nlocal;
  constexpr int AV = (OPTS & OPT_AV) != 0;

  const double inv_h = 1.0 / h;
  const double cut2 = (KernelM5::support * h) * (KernelM5::support * h);
  const double grad_pref = KernelM5::sigma3 * inv_h * inv_h * inv_h * inv_h;    // sigma_3/h^4
  const double eta2 = eta * eta * h * h;
  const double *const gdd = (ddiff_form == DD_FOURTAKAS) ? gravity() : gzero;

  bigint np = 0;

  for (int ii = 0; ii < L.inum; ii++) {
    const int i = L.ilist[ii];
    const int itype = type[i];
    const double xi = xa[3 * i], yi = xa[3 * i + 1], zi = xa[3 * i + 2];
    const double vxi = va[3 * i], vyi = va[3 * i + 1], vzi = va[3 * i + 2];
    const double mi = mass[itype], pi = prs[i], iri = irho[i], rhoi = rho[i];
    const double *const kvnu_i = kvisc_nu[itype];
    const double *const nu_i = nu_pair[itype];
    const double *const av_i = avisc_pref[itype];
    const double *const dd_i = ddiff_pref[itype];
    const double ki = (CONT && (OPTS & OPT_DD)) ? ddk[i] : 0.0;
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0;

    {
      // LIST 3: the pairs within the support and their W'(r)/r, from continuity()
      // (a buffered, vectorised form of this loop, as in continuity_eval, was
      // measured 50 % slower: the force loop has little arithmetic per gathered value)
      const int *const jlist = (LIST == 3) ? near_j.data() + near_first[ii] : L.firstneigh[i];
      const double *const Fnear = (LIST == 3) ? near_F.data() + near_first[ii] : nullptr;
      const int jnum = (LIST == 3) ? near_num[ii] : L.numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double dx = xi - xa[3 * j], dy = yi - xa[3 * j + 1], dz = zi - xa[3 * j + 2];
        double F;    // grad_a w_ab = F r_ab
        if (LIST == 3) {
          F = Fnear[jj];
        } else {
          const double rsq = dx * dx + dy * dy + dz * dz;
          if (rsq >= cut2) continue;
          F = KernelM5::grad_over_r(rsq, inv_h, grad_pref);
        }
        np++;
        const int jtype = type[j];
        const double dvx = vxi - va[3 * j], dvy = vyi - va[3 * j + 1], dvz = vzi - va[3 * j + 2];
        const double mj = mass[jtype];
        double fx, fy, fz, fpair;
        pair_force<VISC, AV>(dx, dy, dz, dvx, dvy, dvz, F, mi, mj, pi, prs[j], iri, irho[j], rhoi, rho[j],
                             kvnu_i[jtype], nu_i[jtype], av_i[jtype], eta2, fx, fy, fz, fpair);
        fxi += fx;
        fyi += fy;
        fzi += fz;
        if (CONT) {
          const double rsq = dx * dx + dy * dy + dz * dz;
          const double ur = dvx * dx + dvy * dy + dvz * dz;
          // the hydrostatic form's hyd term (g is zero for the Molteni form)
          const double hyd = (OPTS & OPT_DD) ? 0.5 * (ki + ddk[j]) * (gdd[0] * dx + gdd[1] * dy + gdd[2] * dz) : 0.0;
          double dri, drj;
          density_rates<(OPTS & OPT_DD) ? 2 : 0>(ur, F, rsq / (rsq + eta2), mi, mj, rhoi, rho[j], iri, irho[j],
                                                  dd_i[jtype], hyd, dri, drj);
          drhoi += dri;
          if (LIST == 1 || (LIST == 0 && j < nlocal)) drho[j] += drj;
        }
        if (LIST == 1 || LIST == 3 || (LIST == 0 && j < nlocal)) {
          fa[3 * j] -= fx;
          fa[3 * j + 1] -= fy;
          fa[3 * j + 2] -= fz;
        }
        if (EVFLAG) {
          if (LIST == 2) {
            // each pair is met from both sides: tally half
            if (VISC == VISC_MORRIS) ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
            else ev_tally_full(i, 0.0, 0.0, fpair, dx, dy, dz);
          } else if (VISC == VISC_MORRIS) {
            ev_tally_xyz(i, j, nlocal, LIST != 0, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
          } else {
            ev_tally(i, j, nlocal, LIST != 0, 0.0, 0.0, fpair, dx, dy, dz);
          }
        }
      }
    }
    fa[3 * i] += fxi;
    fa[3 * i + 1] += fyi;
    fa[3 * i + 2] += fzi;
    if (CONT) drho[i] += drhoi;
  }
  npairs += np;
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(kvisc_nu, n + 1, n + 1, "pair:sph3d:kvisc_nu");
  memory->create(nu_pair, n + 1, n + 1, "pair:sph3d:nu_pair");
  memory->create(avisc_pref, n + 1, n + 1, "pair:sph3d:avisc_pref");
  memory->create(ddiff_pref, n + 1, n + 1, "pair:sph3d:ddiff_pref");
  memory->create(kind, n + 1, "pair:sph3d:kind");
  memory->create(rho0, n + 1, "pair:sph3d:rho0");
  memory->create(c0, n + 1, "pair:sph3d:c0");
  memory->create(gamma, n + 1, "pair:sph3d:gamma");
  memory->create(nu, n + 1, "pair:sph3d:nu");
  eos = new SPH3D::EOSMonaghan[n + 1];
  for (int i = 0; i <= n; i++) {
    kind[i] = UNSET;
    rho0[i] = c0[i] = gamma[i] = nu[i] = 0.0;
    for (int j = 0; j <= n; j++) {
      // coefficients are per type; Pair::init() checks setflag[i][i] with a
      // generic message, so every entry is marked and init_style() names the
      // type that has no pair_coeff instead.
      setflag[i][j] = 1;
      kvisc_nu[i][j] = nu_pair[i][j] = avisc_pref[i][j] = ddiff_pref[i][j] = 0.0;
      cutsq[i][j] = 0.0;
    }
  }
}

/* ----------------------------------------------------------------------
   pair_style sph3d h [viscosity monaghan|morris] [kvisc K] [eta E] [summation fast|ordered]
                      [background P] [avisc alpha] [ddiff delta] [ddiff_form molteni|fourtakas]
                      [wall noslip|slip] [walltension no|yes] [cavitation P]
------------------------------------------------------------------------- */

void PairSPH3D::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal pair_style sph3d command: expected the smoothing length h");
  h = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(h > 0.0)) error->all(FLERR, "pair_style sph3d: smoothing length h must be > 0, got {}", arg[0]);

  kvisc_user = 0;
  eta = 0.1;
  viscosity_form = VISC_MONAGHAN;
  ordered = 0;
  background = 0.0;
  avisc = ddiff = 0.0;
  ddiff_form = DD_MOLTENI;
  wall_slip = wall_tension = 0;
  cavitation = 0.0;
  has_cavitation = 0;
  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "pair_style sph3d: keyword '{}' needs a value", key);
    if (key == "kvisc") {
      if (strcmp(arg[iarg + 1], "lattice") == 0) {
        kvisc_user = 2;    // from the lattice sum at init (lattice_kvisc)
      } else {
        kvisc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(kvisc > 0.0))
          error->all(FLERR, "pair_style sph3d: kvisc must be > 0 or lattice, got {}", arg[iarg + 1]);
        kvisc_user = 1;
      }
    } else if (key == "viscosity") {
      const std::string form = arg[iarg + 1];
      if (form == "monaghan") viscosity_form = VISC_MONAGHAN;
      else if (form == "morris") viscosity_form = VISC_MORRIS;
      else error->all(FLERR, "pair_style sph3d: viscosity must be monaghan or morris, got '{}'", form);
    } else if (key == "summation") {
      const std::string how = arg[iarg + 1];
      if (how == "fast") ordered = 0;
      else if (how == "ordered") ordered = 1;
      else error->all(FLERR, "pair_style sph3d: summation must be fast or ordered, got '{}'", how);
    } else if (key == "avisc") {
      avisc = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(avisc >= 0.0)) error->all(FLERR, "pair_style sph3d: avisc alpha must be >= 0, got {}", arg[iarg + 1]);
    } else if (key == "ddiff") {
      ddiff = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(ddiff >= 0.0)) error->all(FLERR, "pair_style sph3d: ddiff delta must be >= 0, got {}", arg[iarg + 1]);
    } else if (key == "ddiff_form") {
      const std::string form = arg[iarg + 1];
      if (form == "molteni") ddiff_form = DD_MOLTENI;
      else if (form == "fourtakas") ddiff_form = DD_FOURTAKAS;
      else error->all(FLERR, "pair_style sph3d: ddiff_form must be molteni or fourtakas, got '{}'", form);
    } else if (key == "wall") {
      const std::string how = arg[iarg + 1];
      if (how == "noslip") wall_slip = 0;
      else if (how == "slip") wall_slip = 1;
      else error->all(FLERR, "pair_style sph3d: wall must be noslip or slip, got '{}'", how);
    } else if (key == "walltension") {
      const std::string how = arg[iarg + 1];
      if (how == "no") wall_tension = 0;
      else if (how == "yes") wall_tension = 1;
      else error->all(FLERR, "pair_style sph3d: walltension must be no or yes, got '{}'", how);
    } else if (key == "cavitation") {
      cavitation = utils::numeric(FLERR, arg[iarg + 1], false, lmp);    // checked in init_style
      has_cavitation = 1;
    } else if (key == "background") {
      background = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(background >= 0.0))
        error->all(FLERR, "pair_style sph3d: background pressure must be >= 0, got {}", arg[iarg + 1]);
    } else if (key == "eta") {
      eta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(eta > 0.0)) error->all(FLERR, "pair_style sph3d: eta must be > 0, got {}", arg[iarg + 1]);
    } else {
      error->all(FLERR, "pair_style sph3d: unknown keyword '{}'", key);
    }
    iarg += 2;
  }
  if (kvisc_user && viscosity_form == VISC_MORRIS)
    error->all(FLERR, "pair_style sph3d: kvisc sets K of viscosity monaghan; viscosity morris has no K");
}

/* ----------------------------------------------------------------------
   pair_coeff I J fluid rho0 c0 gamma nu
   pair_coeff I J wall|fictitious rho0 c0 gamma
   coefficients are per type: the diagonal types I == J of the ranges are set
------------------------------------------------------------------------- */

void PairSPH3D::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "pair_coeff sph3d: expected I J kind rho0 c0 gamma [nu], got {} arguments", narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::string k = arg[2];
  int kd;
  if (k == "fluid") kd = FLUID;
  else if (k == "wall") kd = WALL;
  else if (k == "fictitious") kd = FICTITIOUS;
  else
    error->all(FLERR, "pair_coeff sph3d: unknown particle kind '{}', expected fluid, wall or fictitious", k);

  const int nexpect = (kd == FLUID) ? 7 : 6;
  if (narg != nexpect)
    error->all(FLERR, "pair_coeff sph3d: kind {} takes {} arguments ({}), got {}", k, nexpect,
               (kd == FLUID) ? "I J fluid rho0 c0 gamma nu" : "I J wall|fictitious rho0 c0 gamma", narg);

  const double rho0_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double c0_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double gamma_one = utils::numeric(FLERR, arg[5], false, lmp);
  const double nu_one = (kd == FLUID) ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
  if (!(rho0_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: rho0 must be > 0, got {}", arg[3]);
  if (!(c0_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: c0 must be > 0, got {}", arg[4]);
  if (!(gamma_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: gamma must be > 0, got {}", arg[5]);
  if (!(nu_one >= 0.0)) error->all(FLERR, "pair_coeff sph3d: nu must be >= 0, got {}", arg[6]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    if (i < jlo || i > jhi) continue;
    kind[i] = kd;
    rho0[i] = rho0_one;
    c0[i] = c0_one;
    gamma[i] = gamma_one;
    nu[i] = nu_one;
    eos[i].set(rho0_one, c0_one, gamma_one, background);
    count++;
  }
  if (count == 0)
    error->all(FLERR,
               "pair_coeff sph3d: coefficients are per type, give the same type twice "
               "(I I or * *), got {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::init_style()
{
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
  for (int i = 1; i <= ntypes; i++)    // settings may have changed after pair_coeff
    if (kind[i] != UNSET) eos[i].set(rho0[i], c0[i], gamma[i], background);
  int nfluid = 0;
  for (int i = 1; i <= ntypes; i++) {
    if (kind[i] == UNSET)
      error->all(FLERR, "pair_style sph3d: type {} has no pair_coeff (each type needs one: "
                 "fluid, wall or fictitious)", i);
    if (!atom->mass_setflag[i] || !(atom->mass[i] > 0.0))
      error->all(FLERR, "pair_style sph3d: type {} has no positive mass (use the mass command)", i);
    if (kind[i] == FLUID) nfluid++;
  }
  if (nfluid == 0) error->all(FLERR, "pair_style sph3d: no type is declared fluid");

  // h against the particle spacing dr = (m/rho0)^(1/3) of each fluid type:
  // the support 2.5 h holds about (4 pi/3)(2.5 h/dr)^3 neighbours: 113 at the
  // paper's 1.2, 33 at 0.8 (too few for the sums), 1,000 at 2.5 (a high cost)
  for (int i = 1; i <= ntypes; i++) {
    if (kind[i] != FLUID || comm->me != 0) continue;
    const double dr = std::cbrt(atom->mass[i] / rho0[i]);
    if (h < 0.8 * dr || h > 2.5 * dr)
      error->warning(FLERR, "pair_style sph3d: h = {:.6g} is {:.3g} times the spacing (m/rho0)^(1/3) = {:.6g} "
                     "of fluid type {} (the paper: 1.2; 0.8 to 2.5 expected)", h, h / dr, dr, i);
  }

  // the density floors of update_density: rho0 on boundary types (unless
  // walltension yes); on fluid types with cavitation P the density at which
  // Eq. (2) gives p = P
  rho_floor.assign(ntypes + 1, -HUGE_VAL);
  for (int i = 1; i <= ntypes; i++) {
    if (kind[i] != FLUID) {
      if (!wall_tension) rho_floor[i] = rho0[i];
    } else if (has_cavitation) {
      const double s = 1.0 + (cavitation - eos[i].pb) / eos[i].B;
      if (!(s > 0.0) || cavitation > eos[i].pb)
        error->all(FLERR, "pair_style sph3d: cavitation pressure {} must lie in ({:.6g}, {:.6g}] for fluid "
                   "type {} (the pressures of Eq. 2 from rho -> 0 to rho0)", cavitation, eos[i].pb - eos[i].B,
                   eos[i].pb, i);
      rho_floor[i] = rho0[i] * std::pow(s, 1.0 / eos[i].gamma);
      if (comm->me == 0)
        utils::logmesg(lmp, "pair sph3d: cavitation at p = {:.6g}: fluid type {} held at rho >= {:.6g}\n",
                       cavitation, i, rho_floor[i]);
    }
  }

  if (!kvisc_user) kvisc = 4.0 * (domain->dimension + 2);    // 20 in 3-D (the paper's 16 is 2-D)
  if (kvisc_user == 2) kvisc = lattice_kvisc();

  // a cutoff that reaches a particle's own periodic image means h is out of
  // scale with the box (often a unit mistake)
  const double reach = KernelM5::support * h + neighbor->skin;
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  const int *periodic = domain->periodicity;
  for (int d = 0; d < 3; d++)
    if (periodic[d] && reach >= prd[d])
      error->all(FLERR,
                 "pair_style sph3d: cutoff 2.5h + skin = {:.6g} is not smaller than the periodic box "
                 "length {:.6g} in {}: reduce h or the skin, or enlarge the box",
                 reach, prd[d], "xyz"[d]);

  external_continuity = 0;    // fix sph3d/euler claims Eq. (7) again in its init()
  warned_integrator = 0;
  own_list = !ordered && force->newton_pair && !foreign_exclusions();
  own_built = F_step = F_built = -1;
  if (!own_list) ensure_boundary_exclusions();
  fill_unset_density();
  find_gravity();

  any_viscosity = 0;
  for (int i = 1; i <= ntypes; i++)
    if (kind[i] == FLUID && nu[i] > 0.0) any_viscosity = 1;

  if (!own_list) {
    const int irequest = neighbor->request(this, instance_me);
    if (ordered) {
      neighbor->requests[irequest]->half = 0;
      neighbor->requests[irequest]->full = 1;
    }
  }
  sorted_at = -1;
  entries_at = -1;
}

/* ----------------------------------------------------------------------
   kvisc lattice: the K that makes the viscous term of Eq. (8) exact for a
   quadratic velocity on the scene's lattice. For u_x = y^2 (nu lap u_x =
   2 nu) at a particle of a simple cubic lattice of spacing dr, the term sums
   to -(K nu/2) S with S = sum_b V_b F(r_b) x_b^2 y_b^2/(r_b^2 + eta^2),
   F = W'(r)/r, V_b = dr^3; so K = -4/S (20 in the continuum limit; 21.5 at
   h/dr = 1.2, docs/pair_sph3d.md). dr = (m/rho0)^(1/3) of the first fluid type.
------------------------------------------------------------------------- */

double PairSPH3D::lattice_kvisc()
{
  int t = 0;
  for (int i = 1; i <= atom->ntypes && !t; i++)
    if (kind[i] == FLUID) t = i;
  const double dr = std::cbrt(atom->mass[t] / rho0[t]);
  const double cut = KernelM5::support * h, eta2 = eta * eta * h * h;
  const double inv_h = 1.0 / h, grad_pref = KernelM5::sigma3 * inv_h * inv_h * inv_h * inv_h;
  const int n = (int) std::ceil(cut / dr);
  double S = 0.0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int k = -n; k <= n; k++) {
        const double x = i * dr, y = j * dr, z = k * dr, r2 = x * x + y * y + z * z;
        if (r2 == 0.0 || r2 >= cut * cut) continue;
        S += dr * dr * dr * KernelM5::grad_over_r(r2, inv_h, grad_pref) * x * x * y * y / (r2 + eta2);
      }
  if (!(S < 0.0))
    error->all(FLERR, "pair_style sph3d: kvisc lattice: no lattice neighbour within the support "
               "(h = {} against the spacing {} of type {}'s mass)", h, dr, t);
  const double K = -4.0 / S;
  if (comm->me == 0)
    utils::logmesg(lmp, "pair sph3d: kvisc lattice = {:.6g} (h/dr = {:.4g}, dr = {:.6g} from type {})\n", K, h / dr,
                   dr, t);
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
  if (ddiff > 0.0 && ddiff_form == DD_FOURTAKAS && !gvec && comm->me == 0)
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
    if (kind[neighbor->ex1_type[m]] == FLUID || kind[neighbor->ex2_type[m]] == FLUID) return 1;
  return 0;
}

/* ----------------------------------------------------------------------
   boundary-boundary pairs are never needed: keep them out of the lists
------------------------------------------------------------------------- */

void PairSPH3D::ensure_boundary_exclusions()
{
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    if (kind[i] == FLUID) continue;
    for (int j = i; j <= ntypes; j++) {
      if (kind[j] == FLUID) continue;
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
  const int nlocal = atom->nlocal;
  bigint nset = 0, nbad = 0;
  for (int i = 0; i < nlocal; i++) {
    if (rho[i] == 0.0) {
      rho[i] = rho0[type[i]];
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

/* ----------------------------------------------------------------------
   for the fixes of the package: the pair style, or an error naming the fix;
   optionally also an error when the fix's group holds no fluid particle
------------------------------------------------------------------------- */

PairSPH3D *PairSPH3D::require(LAMMPS *lmp, const char *fixstyle, int groupbit, const char *groupname)
{
  PairSPH3D *pair = dynamic_cast<PairSPH3D *>(lmp->force->pair_match("^sph3d", 0));
  if (!pair) lmp->error->all(FLERR, "{} requires pair_style sph3d", fixstyle);
  if (groupname && pair->count_fluid(groupbit) == 0)
    lmp->error->all(FLERR, "{}: group {} has no fluid particle", fixstyle, groupname);
  return pair;
}

/* ---------------------------------------------------------------------- */

bigint PairSPH3D::count_fluid(int groupbit)
{
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && kind[atom->type[i]] == FLUID) mine++;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

double PairSPH3D::init_one(int i, int j)
{
  // nu of a pair: the mean of two fluids; the fluid's own with a boundary particle
  double nu_ij = 0.0;
  if (kind[i] == FLUID && kind[j] == FLUID) nu_ij = 0.5 * (nu[i] + nu[j]);
  else if (kind[i] == FLUID) nu_ij = nu[i];
  else if (kind[j] == FLUID) nu_ij = nu[j];
  const double nu_visc = (wall_slip && (kind[i] != FLUID || kind[j] != FLUID)) ? 0.0 : nu_ij;    // wall slip
  kvisc_nu[i][j] = kvisc_nu[j][i] = kvisc * nu_visc;
  // 2 alpha cbar h (the 2 of 1/rhobar), and 2 delta h cbar between fluids only
  const double cbar = 0.5 * (c0[i] + c0[j]);
  avisc_pref[i][j] = avisc_pref[j][i] = 2.0 * avisc * cbar * h;
  ddiff_pref[i][j] = ddiff_pref[j][i] = (kind[i] == FLUID && kind[j] == FLUID) ? 2.0 * ddiff * h * cbar : 0.0;
  nu_pair[i][j] = nu_pair[j][i] = nu_visc;
  return KernelM5::support * h;
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::write_restart_settings(FILE *fp)
{
  fwrite(&h, sizeof(double), 1, fp);
  fwrite(&kvisc, sizeof(double), 1, fp);
  fwrite(&eta, sizeof(double), 1, fp);
  fwrite(&kvisc_user, sizeof(int), 1, fp);
  fwrite(&viscosity_form, sizeof(int), 1, fp);
  fwrite(&ordered, sizeof(int), 1, fp);
  fwrite(&background, sizeof(double), 1, fp);
  fwrite(&avisc, sizeof(double), 1, fp);
  fwrite(&ddiff, sizeof(double), 1, fp);
  fwrite(&ddiff_form, sizeof(int), 1, fp);
  fwrite(&wall_slip, sizeof(int), 1, fp);
  fwrite(&wall_tension, sizeof(int), 1, fp);
  fwrite(&cavitation, sizeof(double), 1, fp);
  fwrite(&has_cavitation, sizeof(int), 1, fp);
}

void PairSPH3D::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &h, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &kvisc, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &eta, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &kvisc_user, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &viscosity_form, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &ordered, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &background, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &avisc, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &ddiff, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &ddiff_form, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &wall_slip, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &wall_tension, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &cavitation, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &has_cavitation, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&h, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&kvisc, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&eta, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&kvisc_user, 1, MPI_INT, 0, world);
  MPI_Bcast(&viscosity_form, 1, MPI_INT, 0, world);
  MPI_Bcast(&ordered, 1, MPI_INT, 0, world);
  MPI_Bcast(&background, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&avisc, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&ddiff, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&ddiff_form, 1, MPI_INT, 0, world);
  MPI_Bcast(&wall_slip, 1, MPI_INT, 0, world);
  MPI_Bcast(&wall_tension, 1, MPI_INT, 0, world);
  MPI_Bcast(&cavitation, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&has_cavitation, 1, MPI_INT, 0, world);
}

void PairSPH3D::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&kind[i], sizeof(int), 1, fp);
    fwrite(&rho0[i], sizeof(double), 1, fp);
    fwrite(&c0[i], sizeof(double), 1, fp);
    fwrite(&gamma[i], sizeof(double), 1, fp);
    fwrite(&nu[i], sizeof(double), 1, fp);
  }
}

void PairSPH3D::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++) {
    if (comm->me == 0) {
      utils::sfread(FLERR, &kind[i], sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &rho0[i], sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &c0[i], sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &gamma[i], sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &nu[i], sizeof(double), 1, fp, nullptr, error);
    }
    MPI_Bcast(&kind[i], 1, MPI_INT, 0, world);
    MPI_Bcast(&rho0[i], 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&c0[i], 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&gamma[i], 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&nu[i], 1, MPI_DOUBLE, 0, world);
    if (kind[i] != UNSET) eos[i].set(rho0[i], c0[i], gamma[i], background);
  }
}

/* ---------------------------------------------------------------------- */

void *PairSPH3D::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "h") == 0) return (void *) &h;
  if (strcmp(str, "kvisc") == 0) return (void *) &kvisc;
  dim = 1;
  if (strcmp(str, "kind") == 0) return (void *) kind;
  if (strcmp(str, "rho0") == 0) return (void *) rho0;
  if (strcmp(str, "c0") == 0) return (void *) c0;
  if (strcmp(str, "gamma") == 0) return (void *) gamma;
  if (strcmp(str, "nu") == 0) return (void *) nu;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairSPH3D::memory_usage()
{
  double bytes = Pair::memory_usage() + 3.0 * nmax * sizeof(double);
  bytes += (own_ilist.capacity() + own_numneigh.capacity() + own_j.capacity() + own_first.capacity() +
            bin_count.capacity() + bin_start.capacity() + bin_atom.capacity() + bin_of.capacity()) * sizeof(int);
  bytes += own_firstneigh.capacity() * sizeof(int *) + bin_fluid.capacity();
  bytes += (near_j.capacity() + near_first.capacity() + near_num.capacity()) * sizeof(int);
  bytes += (bin_x.capacity() + near_F.capacity()) * sizeof(double);
  return bytes;
}
