/* SPH3D: the hot inner loops of pair_style sph3d in three builds, one picked
   at run time (issue 14: one binary for any x86-64 that uses the vector units
   it finds):

     portable  SSE2, what any x86-64 runs (and any other CPU: C++ only)
     avx2      the same source compiled for AVX2 (4 doubles a vector)
     avx512    AVX-512F/VL: 8 doubles a vector, and the selections of pairs
               (the list build's candidate test, the continuity loop's pairs
               within the support) as masked compares and compress-stores

   Every path gives the same bits: the same operations in the same order on
   each pair (this file is compiled with -ffp-contract=off: no fused
   multiply-adds), the sums over a particle's neighbours kept sequential, the
   compress-stores keeping the order of the entries. So a run's result does
   not depend on the machine's vector units, and summation ordered stays
   bit-exact on every rank count whichever path runs. See
   docs/benchmarks/README.md for what each path gains. */

#ifndef SPH3D_SIMD_H
#define SPH3D_SIMD_H

#include "lmptype.h"    // NEIGHMASK
#include "sph3d_pair_terms.h"

#include <cstdint>

namespace SPH3D {

enum SimdPath { SIMD_PORTABLE = 0, SIMD_AVX2 = 1, SIMD_AVX512 = 2 };

int simd_best();                  // the widest path this CPU runs (capped by env SPH3D_SIMD_LIMIT)
const char *simd_name(int path);  // "portable", "avx2", "avx512"
int simd_parse(const char *);     // the path of a name ("auto": simd_best()), -1 if none

/* the continuity loop (Eq. 7) over one fluid particle's entries of the own
   half list: which entries lie within the support (a bit each in mask, for
   the force loop; the words are zeroed here), their rates into drho[j], the
   particle's own sum returned. buf holds at least 12 jnum doubles, sj jnum
   ints. */
struct ContinuityStep {    // the same for every particle of a step
  const double *xa, *va, *mass, *rho, *irho, *kk, *g;
  const int *type;
  double *drho;
  const PairConstants *kc;
};
struct ContinuityRow {    // one particle a
  const int *jlist;
  int jnum;
  double xi, yi, zi, vxi, vyi, vzi, mi, rhoi, iri, ki;
  const double *dd_i;    // 2 delta h cbar per type of b (0 unless both fluid)
  uint64_t *mask;        // out: (jnum + 63) / 64 words, bit jj for entry jj within the support
  int *sj;               // scratch: the entries within the support
  double *buf;
};
// returns the number of entries within the support; drhoi: a's own rate
typedef int (*ContinuityRowFn)(const ContinuityStep &, const ContinuityRow &, double &drhoi);
ContinuityRowFn continuity_row(int path, int dd);

/* the geometry of one fluid particle's pairs for the force loop (Eq. 8): the
   entries marked in mask (by the continuity loop of the step) into sj, with
   r_ab into dx, dy, dz and W'(r)/r into dwr (each with room for jnum);
   returns their number. The same W'(r)/r, bit for bit, as the continuity
   loop's (recomputed: storing it took 8 B a pair). */
typedef int (*ForceGeometryFn)(const int *jlist, int jnum, const uint64_t *mask, const double *xa, double xi,
                               double yi, double zi, const PairConstants &kc, int *sj, double *dx, double *dy,
                               double *dz, double *dwr);
ForceGeometryFn force_geometry(int path);

/* the one-traversal loop's pair geometry (pair_sph3d_fused.cpp): the entries of one particle's list
   within the support (selected without branches, order kept) into sj, r_ab into dx, dy, dz, W'(r)/r
   into dwr and r^2/(r^2+eta^2) into rr (each with room for jnum + 4); returns their number */
typedef int (*SupportGeometryFn)(const int *jlist, int jnum, const double *xa, double xi, double yi, double zi,
                                 const PairConstants &kc, int *sj, double *dx, double *dy, double *dz, double *dwr,
                                 double *rr);
SupportGeometryFn support_geometry(int path);

/* every entry of a LAMMPS list within the support, in the list's order, as
   pair(j, dx, dy, dz, W'(r)/r, r^2/(r^2+eta^2)) (the entries carry LAMMPS's special bits: masked) */
template <class PairFn>
static inline void within_pairs(const int *jlist, int jnum, const double *xa, double xi, double yi, double zi,
                                const PairConstants &kc, PairFn &&pair)
{
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    const double dx = xi - xa[3 * j], dy = yi - xa[3 * j + 1], dz = zi - xa[3 * j + 2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    if (!(rsq < kc.cut2)) continue;
    double rr;
    const double dwr = grad_over_r(rsq, kc, rr);
    pair(j, dx, dy, dz, dwr, rr);
  }
}

/* the pairs of one particle's list entries within the support, in the list's
   order, each as pair(j, dx, dy, dz, W'(r)/r): with mask (the own list's
   entries marked by the continuity loop of the step) through geometry into
   the buffers g* (room for jnum each), else every entry with the distance test
   (LAMMPS's lists). The force loop's and the transport pass's one traversal. */
template <class PairFn>
static inline void support_pairs(const uint64_t *mask, ForceGeometryFn geometry, const int *jlist, int jnum,
                                 const double *xa, double xi, double yi, double zi, const PairConstants &kc,
                                 int *gj, double *gx, double *gy, double *gz, double *gw, PairFn &&pair)
{
  if (mask) {
    const int n = geometry(jlist, jnum, mask, xa, xi, yi, zi, kc, gj, gx, gy, gz, gw);
    for (int k = 0; k < n; k++) pair(gj[k], gx[k], gy[k], gz[k], gw[k]);
    return;
  }
  within_pairs(jlist, jnum, xa, xi, yi, zi, kc,
               [&](int j, double dx, double dy, double dz, double dwr, double) { pair(j, dx, dy, dz, dwr); });
}

/* one row of cells of the own list's build: the candidates k0..k1-1 of the
   binned particles (SoA: bx, by, bz, atom its index, ~index for a fluid one)
   tested against fluid particle i; the kept ones' indices go to out (room for
   k1 - k0), their number is returned. Fluid j is kept when owned and j > i,
   or a ghost above i (dz < 0, then dy, then dx); boundary j always (within
   rl). */
struct ScanRow {
  const double *bx, *by, *bz;
  const int *atom;
  double xi, yi, zi, rl2;
  int i, nlocal;
};
// one candidate, without branches: writes its index to out[0], returns 1 if kept
static inline int scan_candidate(const ScanRow &r, int k, int *out)
{
  const double dx = r.xi - r.bx[k], dy = r.yi - r.by[k], dz = r.zi - r.bz[k];
  const double d2 = dx * dx + dy * dy + dz * dz;
  const int raw = r.atom[k];
  const bool fluid = raw < 0;
  const int j = raw ^ (raw >> 31);    // ~raw for a fluid one
  const bool above = (dz < 0.0) | ((dz == 0.0) & ((dy < 0.0) | ((dy == 0.0) & (dx <= 0.0))));
  const bool fluid_ok = (j < r.nlocal) ? (j > r.i) : above;
  out[0] = j;
  return (d2 <= r.rl2) & (j != r.i) & (!fluid | fluid_ok);
}
typedef int (*ScanRowFn)(const ScanRow &, int k0, int k1, int *out);
ScanRowFn scan_row(int path);

}    // namespace SPH3D

#endif
