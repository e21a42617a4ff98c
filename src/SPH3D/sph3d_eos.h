/* SPH3D: the Monaghan equation of state, Eq. (2) of the paper,
     p = B [ (rho/rho0)^gamma - 1 ] + p_b,   B = rho0 c0^2 / gamma,
   with an optional background pressure p_b (0 in the paper; a positive p_b
   keeps the pressure positive in confined flows, against the tensile
   instability; Morris, Fox, Zhu 1997 used the equivalent of p_b = rho0 c0^2). */

#ifndef SPH3D_EOS_H
#define SPH3D_EOS_H

#include <cmath>

namespace SPH3D {

struct EOSMonaghan {
  double rho0 = 0.0, B = 0.0, gamma = 0.0, inv_rho0 = 0.0, pb = 0.0;
  int igamma = 0;    // gamma when it is a small integer (7 for water): a product, not pow()

  void set(double rho0_, double c0, double gamma_, double pb_ = 0.0)
  {
    pb = pb_;
    rho0 = rho0_;
    gamma = gamma_;
    inv_rho0 = 1.0 / rho0_;
    B = rho0_ * c0 * c0 / gamma_;
    igamma = (gamma_ == std::floor(gamma_) && gamma_ >= 1.0 && gamma_ <= 16.0) ? (int) gamma_ : 0;
  }

  inline double pressure(double rho) const    // Eq. (2)
  {
    const double s = rho * inv_rho0;
    double sg;
    if (igamma) {
      sg = s;
      for (int k = 1; k < igamma; ++k) sg *= s;
    } else {
      sg = std::pow(s, gamma);
    }
    return B * (sg - 1.0) + pb;
  }

  // Eq. (2) inverted: the density at pressure p, with s = 1 + (p - p_b)/B held at >= smin (rho -> 0 as
  // p -> p_b - B; the one place of the inverse: the density floors, wallrho extrapolate)
  inline double density(double p, double smin = 0.0) const
  {
    const double s = std::fmax((p - pb) / B + 1.0, smin);
    return rho0 * std::pow(s, 1.0 / gamma);
  }

  // rho / c^2 with c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1): the density
  // change per unit of hydrostatic potential (drho = rho/c^2 g.dr)
  inline double rho_over_c2(double rho) const
  {
    const double s = rho * inv_rho0;
    const double c02 = B * gamma * inv_rho0;
    if (igamma == 2) return rho0 / c02;
    double sg = 1.0;
    if (igamma > 2) {
      for (int k = 2; k < igamma; ++k) sg *= s;
      return rho0 / (c02 * sg);
    }
    return rho0 / c02 * std::pow(s, 2.0 - gamma);
  }
};

}    // namespace SPH3D

#endif
