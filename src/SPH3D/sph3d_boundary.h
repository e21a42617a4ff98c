/* SPH3D: the walls in one place. What a wall does to the fluid next to it,
   apart from being particle b of Eqs. (7), (8) and (13):

     slip         (wall slip)        no viscous term between fluid and boundary particles
     pull         (wallpull no)      a fluid-boundary pressure term floored at 0: a push only
     floors       (walltension, cavitation, densitybound)   the densities a step may leave
     extrapolate  (wallrho extrapolate)  boundary densities from the fluid's pressure, carried
                                     to them hydrostatically (the same carry as the probe's)

   The pair coefficients of slip and pull (init_one) and the carry are here;
   the pair's members that apply the floors and the extrapolation are in
   sph3d_boundary.cpp. docs/design.md: the recipe for a new boundary condition. */

#ifndef SPH3D_BOUNDARY_H
#define SPH3D_BOUNDARY_H

#include "sph3d_eos.h"
#include "sph3d_params.h"

#include <algorithm>
#include <cmath>

namespace SPH3D {

// the pair (i, j) of types is one fluid and one boundary type
inline bool fluid_boundary(const Params &p, int i, int j)
{
  return (p.kind[i] == FLUID) != (p.kind[j] == FLUID);
}

// the viscosity nu of Eq. (8) for the pair of types (i, j), given the fluid's nu_ij: 0 between fluid
// and boundary particles with wall slip
inline double wall_viscosity(const Params &p, int i, int j, double nu_ij)
{
  return (p.wall_slip && (p.kind[i] != FLUID || p.kind[j] != FLUID)) ? 0.0 : nu_ij;
}

// the least p_a + p_b of Eq. (8)'s pressure term for the pair of types (i, j) (ForceCoeffs::pmin):
// 0 for a fluid-boundary pair with wallpull no, else -inf (no floor)
inline double wall_pressure_floor(const Params &p, int i, int j)
{
  return (p.wall_nopull && fluid_boundary(p, i, j)) ? 0.0 : -HUGE_VAL;
}

/* The hydrostatic carry (after Adami, Hu and Adams 2012): the pressure at a
   point r_s from the particles f around it, each one's pressure carried to
   r_s by grad p = rho a (a = g, or g - a_f for the probe's dynamic form):

     p(r_s) = [sum_f w_f p_f + sum_f w_f rho_f a.(r_s - r_f)] / sum_f w_f

   s holds the three sums (sum w, sum w p, sum w rho a.d); d = r_s - r_f.
   wallrho extrapolate (a boundary particle's density) and compute
   sph3d/probe (a wall sensor) both read it. */
inline void carry_add(double *s, double w, double p, double rho, const double *a, double dx, double dy, double dz)
{
  s[0] += w;
  s[1] += w * p;
  s[2] += w * rho * (a[0] * dx + a[1] * dy + a[2] * dz);
}

inline double carry_value(const double *s)
{
  return (s[1] + s[2]) / s[0];
}

// a boundary particle's density at the carried pressure p: Eq. (2) inverted, at least the type's floor
inline double boundary_density(const EOSMonaghan &e, double p, double floor)
{
  return std::max(e.density(p, 1.0e-6), floor);
}

}    // namespace SPH3D

#endif
