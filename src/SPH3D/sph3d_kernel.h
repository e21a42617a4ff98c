/* SPH3D: the "fourth order spline" kernel of the paper (§3), read as the
   Schoenberg quartic B-spline M5 with support 2.5 h (see docs/pair_sph3d.md).

     w(q) = a^4 - 5 b^4 + 10 c^4,   q = r/h,
     a = max(5/2 - q, 0), b = max(3/2 - q, 0), c = max(1/2 - q, 0),
     W(r) = sigma_3 w(q) / h^3,    sigma_3 = 1/(20 pi)   (integral of W over R^3 = 1)

   The max() form evaluates every piece without branches: each bracket switches
   itself off beyond its knot, and W, W', W'' are continuous at the knots.
   max(x, 0) is computed as (x + |x|)/2, exact in floating point (x + |x| is
   2x or 0): without -ffast-math GCC calls libm's fmax through the PLT for
   std::fmax (2.6 % of a dam-break step in the profile, see
   docs/benchmarks/README.md) and keeps std::max a branch, which stops the
   pair loops from vectorising; |x| is one bit operation. */

#ifndef SPH3D_KERNEL_H
#define SPH3D_KERNEL_H

#include <cmath>

namespace SPH3D {

struct KernelM5 {
  static inline double pos(double x) { return 0.5 * (x + std::fabs(x)); }    // max(x, 0), exactly

  static constexpr double support = 2.5;    // in units of h
  static constexpr double sigma3 = 0.015915494309189534;    // 1/(20 pi)

  // dimensionless shape w(q) and its derivatives with respect to q
  static inline double w(double q)
  {
    const double a = pos(2.5 - q), b = pos(1.5 - q), c = pos(0.5 - q);
    const double a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * a2 - 5.0 * b2 * b2 + 10.0 * c2 * c2;
  }
  static inline double dw(double q)
  {
    const double a = pos(2.5 - q), b = pos(1.5 - q), c = pos(0.5 - q);
    return -4.0 * a * a * a + 20.0 * b * b * b - 40.0 * c * c * c;
  }
  static inline double d2w(double q)
  {
    const double a = pos(2.5 - q), b = pos(1.5 - q), c = pos(0.5 - q);
    return 12.0 * a * a - 60.0 * b * b + 120.0 * c * c;
  }

  // dimensional kernel in 3-D: W(r,h), dW/dr(r,h)
  static inline double W(double r, double h) { return sigma3 * w(r / h) / (h * h * h); }
  static inline double dWdr(double r, double h) { return sigma3 * dw(r / h) / (h * h * h * h); }
  // W'(r)/r of a pair, as the pair loops use it: grad_over_r in sph3d_pair_terms.h
};

}    // namespace SPH3D

#endif
