/* SPH3D: the parameters of pair_style sph3d (its arguments and the per-type
   coefficients of pair_coeff), one struct that the pair owns and the fixes
   and computes of the package read through PairSPH3D::params(). */

#ifndef SPH3D_PARAMS_H
#define SPH3D_PARAMS_H

#include "sph3d_pair_terms.h"

#include <cmath>
#include <vector>

namespace SPH3D {

enum Kind { UNSET = 0, FLUID = 1, WALL = 2, FICTITIOUS = 3 };

// water's vapour pressure (2.3 kPa) less the atmosphere's (101.3 kPa): the lowest gauge pressure water holds
constexpr double CAVITATION_VAPOUR = -9.9e4;

struct Params {
  // pair_style sph3d h [keyword value ...] (docs/pair_sph3d.md)
  double h = 0.0;                 // smoothing length
  double kvisc = 0.0;             // K of the viscous term of Eq. (8), final after init
  int kvisc_user = 0;             // 0: 4(d+2) at init, 1: given, 2: kvisc lattice
  double eta = 0.1;               // eta/h, regularisation of r^2 in the viscous term
  int viscosity = VISC_MONAGHAN;  // VISC_MONAGHAN (the paper's Eq. 8) or VISC_MORRIS
  int ordered = 0;                // summation ordered: atom-ID order over a full list
  double background = 0.0;        // background pressure added to the EOS (Eq. 2)
  double avisc = 0.0;             // artificial viscosity alpha (0: off)
  double ddiff = 0.0;             // density diffusion delta (0: off)
  // ddiff_form as given: 0 (not given: the hydrostatic form with a fix gravity, else Molteni's), DD_MOLTENI
  // or DD_FOURTAKAS; ddiff_form the form in use, resolved at init (find_gravity)
  int ddiff_form_set = 0;
  int ddiff_form = DD_MOLTENI;
  int wall_slip = 0;              // 1: no viscous term between fluid and boundary particles
  int wall_tension = 0;           // 1: boundary densities may fall below rho0
  // wallpull yes|no: the pressure term of a fluid-boundary pair as Eq. (8) has it (yes, the paper's),
  // or never attractive, max(p_a + p_b, 0) (no: a wall pushes the fluid but cannot hold it)
  int wall_nopull = 0;
  // wallrho continuity|extrapolate: boundary densities by Eq. (13) (the paper), or each step from
  // the pressure of the fluid around them carried to them hydrostatically (moving bodies)
  int wall_rho = 0;
  double cavitation = 0.0;        // with has_cavitation 1: fluid held where Eq. (2) gives p >= cavitation
  // 0: cavitation none; 1: cavitation P; 2 (the default): P = max(CAVITATION_VAPOUR, p_b - B/2) per fluid
  // type, the vapour pressure of water against the atmosphere or half the EOS's limit, what the decks use
  int has_cavitation = 2;
  // densitybound W H: |rho/rho0 - 1| of a fluid particle beyond W warns once, beyond H
  // stops the run (H <= 0: no hard bound). c0 = 10 U_max: steady flow ~ M^2 = 1 %, a
  // splash's water hammer up to U/c0 = 10 % (docs/stability)
  double dbound_warn = 0.1, dbound_hard = 0.3;
  // intrusion error|ignore: a fluid particle within 0.75 spacing of a fictitious one
  // (inside a wall) stops the run, checked at each build of the own list
  int intrusion = 1;
  // transport P_b: the particles move with a transport velocity u~ = u + dt a_b, a_b the acceleration
  // Eq. (8)'s pressure term gives a uniform pressure P_b (0: off; Adami, Hu and Adams 2013)
  double transport = 0.0;

  // pair_coeff, per type 1..ntypes (index 0 unused)
  std::vector<int> kind;                   // Kind
  std::vector<double> rho0, c0, gamma, nu;

  int is_fluid(int itype) const { return kind[itype] == FLUID; }
  // the particle spacing (m/rho0)^(1/3) of a type of mass m
  double spacing(int itype, double mass) const { return std::cbrt(mass / rho0[itype]); }
};

}    // namespace SPH3D

#endif
