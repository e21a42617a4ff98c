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

#include "sph3d_pair_terms.h"

namespace SPH3D {

enum SimdPath { SIMD_PORTABLE = 0, SIMD_AVX2 = 1, SIMD_AVX512 = 2 };

int simd_best();                  // the widest path this CPU runs (capped by env SPH3D_SIMD_LIMIT)
const char *simd_name(int path);  // "portable", "avx2", "avx512"
int simd_parse(const char *);     // the path of a name ("auto": simd_best()), -1 if none

/* the continuity loop (Eq. 7) over one fluid particle's entries of the own
   half list: the entries within the support (into sj, with W'(r)/r into
   dwr, for the force loop), their rates into drho[j], the particle's own
   sum returned. buf holds at least 11 jnum doubles. */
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
  int *sj;               // out: the entries within the support
  double *dwr;           // out: their W'(r)/r
  double *buf;
};
// returns the number of entries within the support; drhoi: a's own rate
typedef int (*ContinuityRowFn)(const ContinuityStep &, const ContinuityRow &, double &drhoi);
ContinuityRowFn continuity_row(int path, int dd);

/* one row of cells of the own list's build: the candidates k0..k1-1 of the
   binned particles (SoA: bx, by, bz, bn2 the intrusion distance^2 of the
   candidate's type, atom its index, fluid 1 for a fluid one) tested against
   particle i; the kept ones' indices go to out (room for k1 - k0), their
   number is returned; inwall set when a candidate is closer than its bn2 */
struct ScanRow {
  const double *bx, *by, *bz, *bn2;
  const int *atom, *fluid;
  double xi, yi, zi, rl2;
  int i, nlocal;
};
typedef int (*ScanRowFn)(const ScanRow &, int k0, int k1, int *out, bool &inwall);
ScanRowFn scan_row(int path, int check);

}    // namespace SPH3D

#endif
