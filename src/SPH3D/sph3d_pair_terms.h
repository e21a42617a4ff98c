/* SPH3D: the terms of one particle pair (a,b), shared by every loop of
   pair_style sph3d. With r_ab = r_a - r_b, u_ab = u_a - u_b and
   grad_a w_ab = dwr r_ab, dwr = W'(r)/r (sph3d_kernel.h):

     Eq. (7)  drho_a/dt += m_b u_ab . grad_a w_ab
     Eq. (8)  du_a/dt   -= m_b [ (p_a+p_b)/(rho_a rho_b)
                                 - K nu/(rho_a+rho_b) (u_ab.r_ab)/(r_ab^2+eta^2) ] grad_a w_ab

   Every term is written so that the (b,a) term is exactly minus the (a,b)
   one, bit for bit (summation ordered relies on it). */

#ifndef SPH3D_PAIR_TERMS_H
#define SPH3D_PAIR_TERMS_H

#include "sph3d_kernel.h"

#include <cmath>

namespace SPH3D {

enum Viscosity { VISC_NONE = 0, VISC_MONAGHAN = 1, VISC_MORRIS = 2 };
enum DiffusionForm { DD_NONE = 0, DD_MOLTENI = 1, DD_FOURTAKAS = 2 };

// the constants of the pair terms for one smoothing length h
struct PairConstants {
  double inv_h;        // 1/h
  double cut2;         // (2.5 h)^2, the support
  double grad_pref;    // sigma_3 / h^4
  double eta2;         // (eta h)^2, regularisation of r^2 in the viscous terms
  double rmin2;        // (1e-12 h)^2, keeps W'(r)/r finite at r = 0
  PairConstants(double h, double eta) :
      inv_h(1.0 / h), cut2(KernelM5::support * h * KernelM5::support * h),
      grad_pref(KernelM5::sigma3 / (h * h * h * h)), eta2(eta * eta * h * h), rmin2(1.0e-24 * h * h)
  {
  }
};

/* W'(r)/r of a pair from r^2: the one W'/r of the package. Also gives
   r^2/(r^2+eta^2) from the same division, 1/(r (r^2+eta^2)). No branch:
   rmin2 is below the last bit of r^2 for any pair not closer than 1e-4 h,
   and keeps dwr finite for coincident particles, where every term dwr enters
   also carries r_ab = 0. */
static inline double grad_over_r(double rsq, const PairConstants &k, double &rsq_reg)
{
  const double r = std::sqrt(rsq + k.rmin2), e = rsq + k.eta2, inv = 1.0 / (r * e);
  rsq_reg = rsq * r * inv;
  return k.grad_pref * KernelM5::dw(r * k.inv_h) * (e * inv);
}

static inline double grad_over_r(double rsq, const PairConstants &k)
{
  double unused;
  return grad_over_r(rsq, k, unused);
}

/* density rates of one pair: Eq. (7) for a, and for b (Eq. 13 when b is a
   boundary particle), and with DD the density diffusion of the delta-SPH family,
     drho_a/dt += delta h cbar sum_b 2 psi_ab dwr r^2/(r^2+eta^2) m_b/rho_b,
   a Laplacian of rho (dwr < 0); ddpref = 2 delta h cbar, 0 unless a and b are
   both fluid. DD_MOLTENI (Molteni & Colagrossi 2009): psi_ab = rho_a - rho_b.
   DD_FOURTAKAS (after Fourtakas et al. 2019): psi_ab = rho_a - rho_b - hyd,
   hyd = (rho/c^2)_ab g.r_ab the difference of the hydrostatic densities of a
   and b (dp = rho g.dr, drho = dp/c^2, the pair's mean of rho/c^2: exact to
   second order in r), so that water at rest under gravity is a steady state
   of the diffusion. */
template <int DD>
static inline void density_rates(double ur, double dwr, double rsq_reg, double mi, double mj, double rhoi,
                                 double rhoj, double irhoi, double irhoj, double ddpref, double hyd, double &dri,
                                 double &drj)
{
  dri = mj * ur * dwr;    // Eq. (7)
  drj = mi * ur * dwr;    // Eq. (7) for b, Eq. (13) when b is a boundary particle
  if (DD) {
    const double psi = (DD == DD_FOURTAKAS) ? (rhoi - rhoj) - hyd : (rhoi - rhoj);
    const double g = ddpref * psi * dwr * rsq_reg;
    dri += g * mj * irhoj;
    drj -= g * mi * irhoi;
  }
}

// particle a of a pair loop as its terms read it: r_a, u_a, m_a, p_a, 1/rho_a, rho_a (the force loop and
// the one-traversal loop load it once per row)
struct ParticleA {
  double x, y, z, vx, vy, vz, m, p, ir, rho;
  ParticleA(const double *xa, const double *va, int i, double mass, const double *prs, const double *irho,
            const double *rhoa) :
      x(xa[3 * i]), y(xa[3 * i + 1]), z(xa[3 * i + 2]), vx(va[3 * i]), vy(va[3 * i + 1]), vz(va[3 * i + 2]),
      m(mass), p(prs[i]), ir(irho[i]), rho(rhoa[i])
  {
  }
};

// the per-type-pair coefficients of the force terms
struct ForceCoeffs {
  double kvnu;    // K nu_ab (viscosity monaghan)
  double nu;      // nu_ab (viscosity morris)
  double avp;     // 2 alpha cbar h (artificial viscosity)
  double pmin;    // the least p_a + p_b of the pressure term: -inf, or 0 (wallpull no, fluid-boundary)
};

/* the force of one pair on a, Eq. (8) with the viscous form and the terms of
   the scene (AV: bit 0 the artificial viscosity, bit 1 wallpull no's floor);
   dwr = W'(r)/r, d = r_ab, dv = u_ab. fpair is the central part (for the
   virial), (fx, fy, fz) the whole force. */
template <int VISC, int AV>
static inline void pair_force(double dx, double dy, double dz, double dvx, double dvy, double dvz, double dwr,
                              double mi, double mj, double pi, double pj, double iri, double irj, double rhoi,
                              double rhoj, const ForceCoeffs &c, double eta2, double &fx, double &fy, double &fz,
                              double &fpair)
{
  const double rsq = dx * dx + dy * dy + dz * dz;
  const double ur = dvx * dx + dvy * dy + dvz * dz;
  double psum = pi + pj;
  if (AV & 2) psum = psum < c.pmin ? c.pmin : psum;    // wallpull no (a NaN passes: NaN < x is false)
  double bracket = psum * (iri * irj);                 // Eq. (8), pressure
  if (VISC == VISC_MONAGHAN)    // Eq. (8), viscous: central, K nu/(rho_a+rho_b) (u.r)/(r^2+eta^2)
    bracket -= c.kvnu * ur / ((rhoi + rhoj) * (rsq + eta2));
  if (AV & 1)    // Monaghan (1992): Pi_ab = -alpha cbar mu_ab / rhobar, approaching pairs only: min(u.r, 0), exactly
    bracket -= c.avp * (0.5 * (ur - std::fabs(ur))) / ((rhoi + rhoj) * (rsq + eta2));
  fpair = -mi * mj * bracket * dwr;
  fx = fpair * dx;
  fy = fpair * dy;
  fz = fpair * dz;
  if (VISC == VISC_MORRIS) {
    // Morris, Fox, Zhu (1997): m_b nu (rho_a+rho_b)/(rho_a rho_b) dwr r^2/(r^2+eta^2) u_ab
    const double fv = mi * mj * c.nu * (rhoi + rhoj) * (iri * irj) * dwr * rsq / (rsq + eta2);
    fx += fv * dvx;
    fy += fv * dvy;
    fz += fv * dvz;
  }
}

/* transport P_b (after Adami, Hu and Adams 2013; pair_sph3d_transport.cpp has
   the step): the two terms of the pair (a,b) with du = u~ - u, mij = m_a m_b,
   iri = 1/rho_a, irj = 1/rho_b, pb2 = 2 P_b.
     fpb: the uniform pressure P_b through Eq. (8)'s pressure term, a central
          force on a, fpb r_ab (F_b of the next step's du)
     t:   the transport term, the divergence of rho u (u~ - u) on a,
          m_a m_b [u_a (du_a . grad_a w_ab)/rho_a + u_b (du_b . grad_a w_ab)/rho_b]
   Both are minus themselves for (b,a): momentum is conserved. */
static inline void transport_pair(double dx, double dy, double dz, double dwr, double mij, double iri, double irj,
                                  const double *ui, const double *uj, const double *dui, const double *duj,
                                  double pb2, double &fpb, double &tx, double &ty, double &tz)
{
  fpb = -mij * pb2 * iri * irj * dwr;
  const double si = mij * dwr * (dui[0] * dx + dui[1] * dy + dui[2] * dz) * iri;
  const double sj = mij * dwr * (duj[0] * dx + duj[1] * dy + duj[2] * dz) * irj;
  tx = si * ui[0] + sj * uj[0];
  ty = si * ui[1] + sj * uj[1];
  tz = si * ui[2] + sj * uj[2];
}

}    // namespace SPH3D

#endif
