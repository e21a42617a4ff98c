/* SPH3D: the hot inner loops in their portable, AVX2 and AVX-512 builds (see
   sph3d_simd.h). The loops' bodies are written once (templates inlined into
   one function per path; the vectorised arithmetic as macro bodies of a
   noinline function per path, whose restrict parameters let GCC vectorise
   it); only the AVX-512 selections and gathers are intrinsics.
   Compiled with -ffp-contract=off (CMakeLists.txt): every path performs the
   same IEEE operations on each pair in the same order. */

#include "sph3d_simd.h"

#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#define SPH3D_X86 1
#include <immintrin.h>
#else
#define SPH3D_X86 0
#endif

#define SPH3D_INLINE inline __attribute__((always_inline))

using namespace SPH3D;

namespace {

/* ----------------------------------------------------------------------
   Eq. (7) (and the density diffusion) of n pairs from buffers: the rates of a
   and of each b into dri, drj (restrict: GCC vectorises it only so)
------------------------------------------------------------------------- */

#define SPH3D_CONTINUITY_PAIRS_ARGS                                                                            \
  int n, const double *__restrict dx, const double *__restrict dy, const double *__restrict dz,                \
      const double *__restrict ur, const double *__restrict mj, const double *__restrict rhoj,                  \
      const double *__restrict irhoj, const double *__restrict ddpref, const double *__restrict kj,             \
      double *__restrict dri, double *__restrict drj, const PairConstants &kc, double mi,                        \
      double rhoi, double irhoi, double ki, const double *g
#define SPH3D_CONTINUITY_PAIRS_BODY                                                                            \
  {                                                                                                             \
    const double gx = g[0], gy = g[1], gz = g[2];                                                               \
    for (int k = 0; k < n; k++) {                                                                               \
      double rsq_reg;                                                                                           \
      const double dwr_k = grad_over_r(dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k], kc, rsq_reg);             \
      const double hyd = (DD == DD_FOURTAKAS) ? 0.5 * (ki + kj[k]) * (gx * dx[k] + gy * dy[k] + gz * dz[k]) : 0.0; \
      density_rates<DD>(ur[k], dwr_k, rsq_reg, mi, mj[k], rhoi, rhoj[k], irhoi, irhoj[k], ddpref[k], hyd, dri[k], \
                        drj[k]);                                                                                \
    }                                                                                                           \
  }
// the arithmetic, a function of its own per path: GCC vectorises the loop only with
// the restrict parameters of a function (inlined into its caller it stayed scalar)
template <int DD> __attribute__((noinline)) void pairs_portable(SPH3D_CONTINUITY_PAIRS_ARGS)
SPH3D_CONTINUITY_PAIRS_BODY
#if SPH3D_X86
template <int DD> __attribute__((noinline, target("avx2"))) void pairs_avx2(SPH3D_CONTINUITY_PAIRS_ARGS)
SPH3D_CONTINUITY_PAIRS_BODY
template <int DD> __attribute__((noinline, target("avx512f,avx512vl"))) void pairs_avx512(SPH3D_CONTINUITY_PAIRS_ARGS)
SPH3D_CONTINUITY_PAIRS_BODY
#endif
typedef void (*PairsFn)(int, const double *, const double *, const double *, const double *, const double *,
                        const double *, const double *, const double *, const double *, double *, double *,
                        const PairConstants &, double, double, double, double, const double *);

// pass 1, without branches: the entries within the support and r_ab of each
SPH3D_INLINE int select_scalar(const ContinuityStep &s, const ContinuityRow &a, double *__restrict bdx,
                               double *__restrict bdy, double *__restrict bdz)
{
  const double *const xa = s.xa;
  const double cut2 = s.kc->cut2;
  int n = 0;
  for (int w = 0; w < (a.jnum + 63) / 64; w++) a.mask[w] = 0;
  for (int jj = 0; jj < a.jnum; jj++) {
    const int j = a.jlist[jj];
    const double dx = a.xi - xa[3 * j], dy = a.yi - xa[3 * j + 1], dz = a.zi - xa[3 * j + 2];
    const bool keep = dx * dx + dy * dy + dz * dz < cut2;
    a.sj[n] = j;
    bdx[n] = dx;
    bdy[n] = dy;
    bdz[n] = dz;
    a.mask[jj >> 6] |= (uint64_t) keep << (jj & 63);
    n += keep;
  }
  return n;
}

// pass 2: gather the pair data of the n entries, compute, scatter
template <int DD, PairsFn PAIRS>
SPH3D_INLINE double continuity_gather(const ContinuityStep &s, const ContinuityRow &a, int n, double *buf)
{
  const int jnum = a.jnum;
  double *__restrict const bdx = buf, *__restrict const bdy = bdx + jnum, *__restrict const bdz = bdy + jnum;
  double *__restrict const bur = bdz + jnum, *__restrict const bmj = bur + n, *__restrict const brj = bmj + n;
  double *__restrict const birj = brj + n, *__restrict const bdd = birj + n, *__restrict const bri = bdd + n;
  double *__restrict const brj_out = bri + n, *__restrict const bkj = brj_out + n;
  const int *const sj = a.sj;
  const double *const va = s.va;
  for (int k = 0; k < n; k++) {
    const int j = sj[k];
    bur[k] = (a.vxi - va[3 * j]) * bdx[k] + (a.vyi - va[3 * j + 1]) * bdy[k] + (a.vzi - va[3 * j + 2]) * bdz[k];
    bmj[k] = s.mass[s.type[j]];
    brj[k] = s.rho[j];
    birj[k] = s.irho[j];
    bdd[k] = a.dd_i[s.type[j]];
    if (DD == DD_FOURTAKAS) bkj[k] = s.kk[j];
  }
  PAIRS(n, bdx, bdy, bdz, bur, bmj, brj, birj, bdd, bkj, bri, brj_out, *s.kc, a.mi, a.rhoi,
                       a.iri, a.ki, s.g);
  double drhoi = 0.0;
  for (int k = 0; k < n; k++) {
    s.drho[sj[k]] += brj_out[k];
    drhoi += bri[k];
  }
  return drhoi;
}

template <int DD> int row_portable(const ContinuityStep &s, const ContinuityRow &a, double &drhoi)
{
  const int n = select_scalar(s, a, a.buf, a.buf + a.jnum, a.buf + 2 * a.jnum);
  drhoi = continuity_gather<DD, pairs_portable<DD>>(s, a, n, a.buf);
  return n;
}

/* ----------------------------------------------------------------------
   the force loop's pair geometry: the marked entries, r_ab, then W'(r)/r in
   a loop of its own per path (vectorised: restrict parameters)
------------------------------------------------------------------------- */

#define SPH3D_DWR_ARGS                                                                                        \
  int n, const double *__restrict dx, const double *__restrict dy, const double *__restrict dz,               \
      double *__restrict dwr, const PairConstants &kc
#define SPH3D_DWR_BODY                                                                                        \
  {                                                                                                            \
    for (int k = 0; k < n; k++) dwr[k] = grad_over_r(dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k], kc);        \
  }
__attribute__((noinline)) void dwr_portable(SPH3D_DWR_ARGS) SPH3D_DWR_BODY
#if SPH3D_X86
__attribute__((noinline, target("avx2"))) void dwr_avx2(SPH3D_DWR_ARGS) SPH3D_DWR_BODY
__attribute__((noinline, target("avx512f,avx512vl"))) void dwr_avx512(SPH3D_DWR_ARGS) SPH3D_DWR_BODY
#endif
typedef void (*DwrFn)(int, const double *, const double *, const double *, double *, const PairConstants &);

SPH3D_INLINE int marked_scalar(const int *jlist, int jnum, const uint64_t *mask, const double *xa, double xi,
                               double yi, double zi, int *sj, double *dx, double *dy, double *dz)
{
  int n = 0;
  for (int w = 0; w < (jnum + 63) / 64; w++)
    for (uint64_t bits = mask[w]; bits != 0; bits &= bits - 1) {
      const int j = jlist[64 * w + __builtin_ctzll(bits)];
      sj[n] = j;
      dx[n] = xi - xa[3 * j];
      dy[n] = yi - xa[3 * j + 1];
      dz[n] = zi - xa[3 * j + 2];
      n++;
    }
  return n;
}

template <DwrFn DWR>
SPH3D_INLINE int geometry_scalar(const int *jlist, int jnum, const uint64_t *mask, const double *xa, double xi,
                                 double yi, double zi, const PairConstants &kc, int *sj, double *dx, double *dy,
                                 double *dz, double *dwr)
{
  const int n = marked_scalar(jlist, jnum, mask, xa, xi, yi, zi, sj, dx, dy, dz);
  DWR(n, dx, dy, dz, dwr, kc);
  return n;
}

int geometry_portable(const int *jlist, int jnum, const uint64_t *mask, const double *xa, double xi, double yi,
                      double zi, const PairConstants &kc, int *sj, double *dx, double *dy, double *dz, double *dwr)
{
  return geometry_scalar<dwr_portable>(jlist, jnum, mask, xa, xi, yi, zi, kc, sj, dx, dy, dz, dwr);
}

/* ----------------------------------------------------------------------
   the one-traversal loop's geometry: every entry within the support, without
   branches, then W'(r)/r and r^2/(r^2+eta^2) in a vectorised loop
------------------------------------------------------------------------- */

#define SPH3D_DWR_RR_ARGS                                                                                     \
  int n, const double *__restrict dx, const double *__restrict dy, const double *__restrict dz,               \
      double *__restrict dwr, double *__restrict rr, const PairConstants &kc
#define SPH3D_DWR_RR_BODY                                                                                     \
  {                                                                                                            \
    for (int k = 0; k < n; k++) dwr[k] = grad_over_r(dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k], kc, rr[k]); \
  }
__attribute__((noinline)) void dwr_rr_portable(SPH3D_DWR_RR_ARGS) SPH3D_DWR_RR_BODY
#if SPH3D_X86
__attribute__((noinline, target("avx2"))) void dwr_rr_avx2(SPH3D_DWR_RR_ARGS) SPH3D_DWR_RR_BODY
__attribute__((noinline, target("avx512f,avx512vl"))) void dwr_rr_avx512(SPH3D_DWR_RR_ARGS) SPH3D_DWR_RR_BODY
#endif
typedef void (*DwrRrFn)(int, const double *, const double *, const double *, double *, double *,
                        const PairConstants &);

// entries jj0 .. jnum-1 of a row, each written at n and kept (n advanced) when within the support;
// returns the new n (the scalar selection, and the vector paths' tail)
SPH3D_INLINE int keep_within(const int *jlist, int jj0, int jnum, const double *xa, double xi, double yi, double zi,
                             double cut2, int *sj, double *dx, double *dy, double *dz, int n)
{
  for (int jj = jj0; jj < jnum; jj++) {
    const int j = jlist[jj];
    const double ddx = xi - xa[3 * j], ddy = yi - xa[3 * j + 1], ddz = zi - xa[3 * j + 2];
    sj[n] = j;
    dx[n] = ddx;
    dy[n] = ddy;
    dz[n] = ddz;
    n += ddx * ddx + ddy * ddy + ddz * ddz < cut2;
  }
  return n;
}

template <DwrRrFn DWR>
SPH3D_INLINE int within_scalar(const int *jlist, int jnum, const double *xa, double xi, double yi, double zi,
                               const PairConstants &kc, int *sj, double *dx, double *dy, double *dz, double *dwr,
                               double *rr)
{
  const int n = keep_within(jlist, 0, jnum, xa, xi, yi, zi, kc.cut2, sj, dx, dy, dz, 0);
  DWR(n, dx, dy, dz, dwr, rr, kc);
  return n;
}

int within_portable(const int *jlist, int jnum, const double *xa, double xi, double yi, double zi,
                    const PairConstants &kc, int *sj, double *dx, double *dy, double *dz, double *dwr, double *rr)
{
  return within_scalar<dwr_rr_portable>(jlist, jnum, xa, xi, yi, zi, kc, sj, dx, dy, dz, dwr, rr);
}

#if SPH3D_X86
/* AVX2 has no compress-store: 4 entries a vector (gathers of x, one compare), the kept lanes moved to
   the front by a permutation from a table of the 16 masks, then stored whole (the buffers have room
   for 4 more). The same IEEE operations on each pair as within_scalar: the same entries, the same bits. */
struct PackTable {
  int32_t d[16][8];    // for 4 doubles: the 32-bit lanes of the kept ones, in order
  int32_t i[16][8];    // for 4 ints (in the low half)
  PackTable()
  {
    for (int m = 0; m < 16; m++) {
      int n = 0;
      for (int k = 0; k < 4; k++)
        if (m >> k & 1) {
          d[m][2 * n] = 2 * k;
          d[m][2 * n + 1] = 2 * k + 1;
          i[m][n] = k;
          n++;
        }
      for (int k = n; k < 4; k++) d[m][2 * k] = d[m][2 * k + 1] = i[m][k] = 0;
      for (int k = 4; k < 8; k++) i[m][k] = 0;
    }
  }
};
static const PackTable pack_table;

__attribute__((target("avx2"))) int within_avx2(const int *jlist, int jnum, const double *xa, double xi, double yi,
                                                 double zi, const PairConstants &kc, int *sj, double *dx, double *dy,
                                                 double *dz, double *dwr, double *rr)
{
  const __m256d vxi = _mm256_set1_pd(xi), vyi = _mm256_set1_pd(yi), vzi = _mm256_set1_pd(zi);
  const __m256d cut2 = _mm256_set1_pd(kc.cut2);
  int n = 0, jj = 0;
  for (; jj + 4 <= jnum; jj += 4) {
    const __m128i j = _mm_loadu_si128((const __m128i *) (jlist + jj));
    // four loads of x, y, z each (AVX2's gathers were slower on Zen 3)
    const double *const p0 = xa + 3 * jlist[jj], *const p1 = xa + 3 * jlist[jj + 1];
    const double *const p2 = xa + 3 * jlist[jj + 2], *const p3 = xa + 3 * jlist[jj + 3];
    const __m256d ddx = _mm256_sub_pd(vxi, _mm256_set_pd(p3[0], p2[0], p1[0], p0[0]));
    const __m256d ddy = _mm256_sub_pd(vyi, _mm256_set_pd(p3[1], p2[1], p1[1], p0[1]));
    const __m256d ddz = _mm256_sub_pd(vzi, _mm256_set_pd(p3[2], p2[2], p1[2], p0[2]));
    const __m256d d2 =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ddx, ddx), _mm256_mul_pd(ddy, ddy)), _mm256_mul_pd(ddz, ddz));
    const int m = _mm256_movemask_pd(_mm256_cmp_pd(d2, cut2, _CMP_LT_OQ));
    const __m256i pd = _mm256_loadu_si256((const __m256i *) pack_table.d[m]);
    const __m256i pi = _mm256_loadu_si256((const __m256i *) pack_table.i[m]);
    _mm256_storeu_pd(dx + n, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(ddx), pd)));
    _mm256_storeu_pd(dy + n, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(ddy), pd)));
    _mm256_storeu_pd(dz + n, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(ddz), pd)));
    const __m256i jp = _mm256_permutevar8x32_epi32(_mm256_inserti128_si256(_mm256_setzero_si256(), j, 0), pi);
    _mm_storeu_si128((__m128i *) (sj + n), _mm256_castsi256_si128(jp));
    n += __builtin_popcount((unsigned) m);
  }
  n = keep_within(jlist, jj, jnum, xa, xi, yi, zi, kc.cut2, sj, dx, dy, dz, n);
  dwr_rr_avx2(n, dx, dy, dz, dwr, rr, kc);
  return n;
}

__attribute__((target("avx512f,avx512vl"))) int within_avx512(const int *jlist, int jnum, const double *xa,
                                                               double xi, double yi, double zi,
                                                               const PairConstants &kc, int *sj, double *dx,
                                                               double *dy, double *dz, double *dwr, double *rr)
{
  return within_scalar<dwr_rr_avx512>(jlist, jnum, xa, xi, yi, zi, kc, sj, dx, dy, dz, dwr, rr);
}
#endif

// the build's candidate test (sph3d_simd.h)
SPH3D_INLINE int scan_scalar(const ScanRow &r, int k0, int k1, int *__restrict out)
{
  int end = 0;
  for (int k = k0; k < k1; k++) end += scan_candidate(r, k, out + end);
  return end;
}

int scan_portable(const ScanRow &r, int k0, int k1, int *out) { return scan_scalar(r, k0, k1, out); }

#if SPH3D_X86

// AVX2: the portable source, compiled for 4 doubles a vector
template <int DD>
__attribute__((target("avx2"))) int row_avx2(const ContinuityStep &s, const ContinuityRow &a, double &drhoi)
{
  const int n = select_scalar(s, a, a.buf, a.buf + a.jnum, a.buf + 2 * a.jnum);
  drhoi = continuity_gather<DD, pairs_avx2<DD>>(s, a, n, a.buf);
  return n;
}

__attribute__((target("avx2"))) int scan_avx2(const ScanRow &r, int k0, int k1, int *out)
{
  return scan_scalar(r, k0, k1, out);
}

__attribute__((target("avx2"))) int geometry_avx2(const int *jlist, int jnum, const uint64_t *mask, const double *xa,
                                                   double xi, double yi, double zi, const PairConstants &kc, int *sj,
                                                   double *dx, double *dy, double *dz, double *dwr)
{
  return geometry_scalar<dwr_avx2>(jlist, jnum, mask, xa, xi, yi, zi, kc, sj, dx, dy, dz, dwr);
}

#define SPH3D_AVX512 __attribute__((target("avx512f,avx512vl")))

SPH3D_AVX512 static inline __mmask8 live_mask(int rem)
{
  return rem >= 8 ? (__mmask8) 0xFF : (__mmask8) ((1u << rem) - 1u);
}

// pass 1, 8 entries a vector: gathers of x, a compare, compress-stores (order kept)
SPH3D_AVX512 static int select_avx512(const ContinuityStep &s, const ContinuityRow &a, double *bdx, double *bdy,
                                      double *bdz)
{
  const double *const xa = s.xa;
  const __m512d xi = _mm512_set1_pd(a.xi), yi = _mm512_set1_pd(a.yi), zi = _mm512_set1_pd(a.zi);
  const __m512d cut2 = _mm512_set1_pd(s.kc->cut2), zero = _mm512_setzero_pd();
  int n = 0;
  for (int w = 0; w < (a.jnum + 63) / 64; w++) a.mask[w] = 0;
  for (int jj = 0; jj < a.jnum; jj += 8) {
    const __mmask8 live = live_mask(a.jnum - jj);
    const __m256i j = _mm256_maskz_loadu_epi32(live, a.jlist + jj);
    const __m256i j3 = _mm256_add_epi32(j, _mm256_add_epi32(j, j));
    const __m512d dx = _mm512_sub_pd(xi, _mm512_mask_i32gather_pd(zero, live, j3, xa, 8));
    const __m512d dy = _mm512_sub_pd(yi, _mm512_mask_i32gather_pd(zero, live, j3, xa + 1, 8));
    const __m512d dz = _mm512_sub_pd(zi, _mm512_mask_i32gather_pd(zero, live, j3, xa + 2, 8));
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, d2, cut2, _CMP_LT_OQ);
    a.mask[jj >> 6] |= (uint64_t) keep << (jj & 63);
    _mm256_mask_compressstoreu_epi32(a.sj + n, keep, j);
    _mm512_mask_compressstoreu_pd(bdx + n, keep, dx);
    _mm512_mask_compressstoreu_pd(bdy + n, keep, dy);
    _mm512_mask_compressstoreu_pd(bdz + n, keep, dz);
    n += __builtin_popcount((unsigned) keep);
  }
  return n;
}

template <int DD> SPH3D_AVX512 int row_avx512(const ContinuityStep &s, const ContinuityRow &a, double &drhoi)
{
  const int n = select_avx512(s, a, a.buf, a.buf + a.jnum, a.buf + 2 * a.jnum);
  drhoi = continuity_gather<DD, pairs_avx512<DD>>(s, a, n, a.buf);
  return n;
}

// the force loop's geometry: the marked entries of 8 at a time compressed, then gathered
SPH3D_AVX512 int geometry_avx512(const int *jlist, int jnum, const uint64_t *mask, const double *xa, double xi,
                                 double yi, double zi, const PairConstants &kc, int *sj, double *dx, double *dy,
                                 double *dz, double *dwr)
{
  int n = 0;
  for (int jj = 0; jj < jnum; jj += 8) {
    const __mmask8 keep = (__mmask8) (mask[jj >> 6] >> (jj & 63));
    _mm256_mask_compressstoreu_epi32(sj + n, keep, _mm256_maskz_loadu_epi32(live_mask(jnum - jj), jlist + jj));
    n += __builtin_popcount((unsigned) keep);
  }
  const __m512d vxi = _mm512_set1_pd(xi), vyi = _mm512_set1_pd(yi), vzi = _mm512_set1_pd(zi);
  for (int k = 0; k < n; k += 8) {
    const __mmask8 live = live_mask(n - k);
    const __m256i j = _mm256_maskz_loadu_epi32(live, sj + k);
    const __m256i j3 = _mm256_add_epi32(j, _mm256_add_epi32(j, j));
    const __m512d zero = _mm512_setzero_pd();
    _mm512_mask_storeu_pd(dx + k, live, _mm512_sub_pd(vxi, _mm512_mask_i32gather_pd(zero, live, j3, xa, 8)));
    _mm512_mask_storeu_pd(dy + k, live, _mm512_sub_pd(vyi, _mm512_mask_i32gather_pd(zero, live, j3, xa + 1, 8)));
    _mm512_mask_storeu_pd(dz + k, live, _mm512_sub_pd(vzi, _mm512_mask_i32gather_pd(zero, live, j3, xa + 2, 8)));
  }
  dwr_avx512(n, dx, dy, dz, dwr, kc);
  return n;
}

// the build's candidate test, 8 candidates a vector
SPH3D_AVX512 int scan_avx512(const ScanRow &r, int k0, int k1, int *out)
{
  const __m512d xi = _mm512_set1_pd(r.xi), yi = _mm512_set1_pd(r.yi), zi = _mm512_set1_pd(r.zi);
  const __m512d rl2 = _mm512_set1_pd(r.rl2), zero = _mm512_setzero_pd();
  const __m256i vi = _mm256_set1_epi32(r.i), vnlocal = _mm256_set1_epi32(r.nlocal), izero = _mm256_setzero_si256();
  int end = 0;
  for (int k = k0; k < k1; k += 8) {
    const __mmask8 live = live_mask(k1 - k);
    const __m512d dx = _mm512_sub_pd(xi, _mm512_maskz_loadu_pd(live, r.bx + k));
    const __m512d dy = _mm512_sub_pd(yi, _mm512_maskz_loadu_pd(live, r.by + k));
    const __m512d dz = _mm512_sub_pd(zi, _mm512_maskz_loadu_pd(live, r.bz + k));
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __m256i raw = _mm256_maskz_loadu_epi32(live, r.atom + k);
    const __mmask8 fluid = _mm256_cmplt_epi32_mask(raw, izero);
    const __m256i j = _mm256_xor_si256(raw, _mm256_srai_epi32(raw, 31));    // ~raw for a fluid one
    const __mmask8 above = _mm512_cmp_pd_mask(dz, zero, _CMP_LT_OQ) |
        (_mm512_cmp_pd_mask(dz, zero, _CMP_EQ_OQ) &
         (_mm512_cmp_pd_mask(dy, zero, _CMP_LT_OQ) |
          (_mm512_cmp_pd_mask(dy, zero, _CMP_EQ_OQ) & _mm512_cmp_pd_mask(dx, zero, _CMP_LE_OQ))));
    const __mmask8 owned = _mm256_cmplt_epi32_mask(j, vnlocal);
    const __mmask8 fluid_ok = (owned & _mm256_cmpgt_epi32_mask(j, vi)) | (__mmask8) (~owned & above);
    const __mmask8 keep = live & _mm512_cmp_pd_mask(d2, rl2, _CMP_LE_OQ) & _mm256_cmpneq_epi32_mask(j, vi) &
        ((__mmask8) ~fluid | fluid_ok);
    _mm256_mask_compressstoreu_epi32(out + end, keep, j);
    end += __builtin_popcount((unsigned) keep);
  }
  return end;
}

#endif    // SPH3D_X86

}    // namespace

/* ---------------------------------------------------------------------- */

int SPH3D::simd_best()
{
  int best = SIMD_PORTABLE;
#if SPH3D_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) best = SIMD_AVX512;
  else if (__builtin_cpu_supports("avx2")) best = SIMD_AVX2;
#endif
  // SPH3D_SIMD_LIMIT=portable|avx2: run as on a CPU without the wider units (the tests of an older CPU)
  if (const char *lim = getenv("SPH3D_SIMD_LIMIT"))
    for (int p = SIMD_PORTABLE; p < best; p++)
      if (!strcmp(lim, simd_name(p))) best = p;
  return best;
}

const char *SPH3D::simd_name(int path)
{
  return path == SIMD_AVX512 ? "avx512" : path == SIMD_AVX2 ? "avx2" : "portable";
}

int SPH3D::simd_parse(const char *s)
{
  if (!strcmp(s, "auto")) return simd_best();
  for (int p = SIMD_PORTABLE; p <= SIMD_AVX512; p++)
    if (!strcmp(s, simd_name(p))) return p;
  return -1;
}

// the function of a path: the widest one built that the path allows (the x86 paths exist only on x86)
#if SPH3D_X86
#define SPH3D_PICK(path, name) \
  ((path) == SIMD_AVX512 ? &name##_avx512 : (path) == SIMD_AVX2 ? &name##_avx2 : &name##_portable)
#else
#define SPH3D_PICK(path, name) (&name##_portable)
#endif

ContinuityRowFn SPH3D::continuity_row(int path, int dd)
{
  static const ContinuityRowFn portable[3] = {&row_portable<0>, &row_portable<1>, &row_portable<2>};
#if SPH3D_X86
  static const ContinuityRowFn avx2[3] = {&row_avx2<0>, &row_avx2<1>, &row_avx2<2>};
  static const ContinuityRowFn avx512[3] = {&row_avx512<0>, &row_avx512<1>, &row_avx512<2>};
  if (path == SIMD_AVX512) return avx512[dd];
  if (path == SIMD_AVX2) return avx2[dd];
#endif
  return portable[dd];
}

ForceGeometryFn SPH3D::force_geometry(int path)
{
  return SPH3D_PICK(path, geometry);
}

SupportGeometryFn SPH3D::support_geometry(int path)
{
  return SPH3D_PICK(path, within);
}

ScanRowFn SPH3D::scan_row(int path)
{
  return SPH3D_PICK(path, scan);
}
