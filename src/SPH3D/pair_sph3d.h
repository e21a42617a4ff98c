/* SPH3D: pair_style sph3d -- weakly compressible SPH with the M5 kernel,
   the Monaghan EOS (Eq. 2), continuity (Eq. 7) and momentum (Eq. 8), and
   wall/fictitious boundary particles (§4.5). See docs/pair_sph3d.md for the
   physics and docs/design.md for the layout of the files:

     pair_sph3d.cpp             lifecycle, arguments, coefficients, restart
     pair_sph3d_init.cpp        init_style and its checks
     pair_sph3d_continuity.cpp  Eq. (7) (and Eq. 13), the density update, rho/drho communication
     pair_sph3d_force.cpp       Eq. (2) per particle, Eq. (8), the table of force loops
     pair_sph3d_transport.cpp   transport P_b: the transport velocity and its terms
     sph3d_boundary.*           the walls: slip, pull, the density floors, wallrho extrapolate
     sph3d_pair_terms.h         the terms of one pair (W'(r)/r, Eq. 7, Eq. 8)
     sph3d_half_list.*          SPH3D's own fluid-centred half list
     sph3d_simd.*               the hot inner loops on the vector path picked at run time

   One time step with fix sph3d/euler (LAMMPS's Verlet order), the contract
   between the integrator and this pair:
     1. fix sph3d/euler initial_integrate: u += dt f/m, r += dt u (fluid)   Eqs. (8), (3)
     2. LAMMPS: ghosts' r and u (forward communication), lists if due
     3. fix sph3d/euler pre_force: continuity()          drho/dt(r, u)      Eqs. (7), (13)
                                   update_density(dt)    rho += dt drho, floors, to ghosts
     4. compute(): p = EOS(rho) per particle, then the forces               Eqs. (2), (8)
   A fix that integrates rho calls integrate_density_by_fix() in its init();
   without one, compute() evaluates Eq. (7) itself before the forces (rates
   only: rho is not integrated, and a warning says so). */

#ifndef LMP_PAIR_SPH3D_H
#define LMP_PAIR_SPH3D_H

#include "pair.h"
#include "sph3d_eos.h"
#include "sph3d_half_list.h"
#include "sph3d_pair_terms.h"
#include "sph3d_params.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairSPH3D : public Pair {
 public:
  PairSPH3D(class LAMMPS *);
  ~PairSPH3D() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // ---- for the fixes and computes of the package ----
  // the pair style of the run, or an error naming the fix; with a group, also
  // an error when the group holds no fluid particle
  static PairSPH3D *require(class LAMMPS *, const char *fixstyle, int groupbit = 0,
                            const char *groupname = nullptr);
  const SPH3D::Params &params() const { return par; }    // final after init_style
  int is_fluid(int itype) const { return par.kind[itype] == SPH3D::FLUID; }
  const SPH3D::EOSMonaghan &eos_of(int itype) const { return eos[itype]; }    // Eq. (2) of a type, after init
  bigint count_fluid(int groupbit);    // fluid particles in a group, all ranks
  // from a fix's init(): it calls the two below each step (one_pass 0), or it integrates rho itself
  // from the rates compute() leaves in atom->drho (one_pass 1: compute() makes one traversal of the
  // pairs for Eq. 7 and Eq. 8, pair_sph3d_fused.cpp); a second fix is an error
  void integrate_density_by_fix(const char *fix_id, int one_pass = 0);
  // the density diffusion's explicit limit, delta dt c0/h <= DDIFF_LIMIT, for a step dt (or a CFL
  // coefficient C = dt c0/h when dt < 0); an error naming who set the step
  void check_ddiff_step(double dt_or_cfl, const char *who);
  void continuity();                   // step 3: Eq. (7) into atom->drho of owned particles
  // step 3: rho += dt drho of the owned particles in groupbit (Eqs. 7 and 13),
  // boundary particles held at rho >= rho0 unless 'walltension yes', fluid ones
  // at the cavitation pressure with 'cavitation P'; then rho to the ghosts;
  // with 'wallrho extrapolate' the boundary densities then from the fluid's pressure
  // ext[0], ext[1]: the running largest and smallest rho/rho0 - 1 of the fluid
  // particles updated (this rank's; the caller keeps them between steps)
  void update_density(double dt, int groupbit, double *ext);
  // the floors, the density bound and ext of update_density on the densities atom->rho now holds
  // (the owned particles in groupbit); no communication
  void limit_density(int groupbit, double *ext);
  void forward_density();    // rho to the ghosts
  int wallrho_extrapolate() const { return par.wall_rho; }
  void extrapolate_boundary_density(int groupbit);    // wallrho extrapolate (after rho reached the ghosts)
  void density_extremes(int groupbit, double *ext) const;    // ext widened to the present densities
  // EOS pressure of owned and ghost particles, from the last force computation
  const double *particle_pressure() const { return press; }
  // transport P_b (pair_sph3d_transport.cpp): the particles' shift du = u~ - u (3 per particle, owned
  // and ghost; set by fix sph3d/euler, zero for boundary particles), and the force of the uniform
  // pressure P_b on each owned particle from the last force computation (empty before one)
  int transport_on() const { return par.transport > 0.0; }
  double **transport_shift() const;
  const std::vector<double> &transport_force() const { return tforce; }
  // the scene's gravity (fix gravity's vector, zero without one), after init
  const double *gravity() const { return gvec ? gvec : gzero; }

 protected:
  SPH3D::Params par;
  int said_simd = 0;    // the path written to the log
  int simd_path;    // the vector path of the hot loops (sph3d_simd.h), from 'simd' (default: the widest)
  std::vector<SPH3D::EOSMonaghan> eos;       // per type, Eq. (2)
  std::vector<SPH3D::ForceCoeffs> fcoeff;    // per type pair (i, j): fcoeff[i * (ntypes+1) + j]
  std::vector<double> ddiff_pref;            // per type pair: 2 delta h cbar between fluids, else 0
  std::vector<double> rho_floor;             // per type: the floors of update_density (init_style)
  std::vector<double> warn_lo, warn_hi, hard_lo, hard_hi;    // per type: densitybound's densities
  int warned_density;       // the densitybound warning given this run
  // the walls and the density limits (sph3d_boundary.cpp): the floors and bounds per type, set by init_style
  void set_density_floors();
  void density_beyond_bound(int i);
  // wallrho extrapolate: the boundary particles' densities from the fluid around them
  std::vector<double> wsum;    // per particle (owned + ghost): the hydrostatic carry's sums (sph3d_boundary.h)
  int reverse_stage;           // what pack/unpack_reverse_comm carry: 0 drho, 1 wsum, 2 tforce
  int forward_stage = 0;       // what pack/unpack_forward_comm carry: 0 rho, 1 transport's du
  std::vector<int> bpairs;     // the own list's (boundary, fluid) pairs, and the build they are of
  bigint bpairs_built = -1;
  // transport P_b
  int tdu_index = -1;             // atom->darray index of du (fix property/atom, made by init_style)
  std::vector<double> tforce;     // 3 per particle (owned + ghost)
  std::vector<double> vsave;      // the velocities while continuity() reads u~
  void transport_init();
  void transport_begin_continuity();    // du to the ghosts, v -> u~ = v + du
  void transport_end_continuity();      // v back
  void transport_terms(const SPH3D::PairList &, int mode);
  std::vector<char> fluid_type;              // per type: 1 if fluid (for the own list)
  std::vector<double> intrusion2;            // per type: (0.75 spacing)^2 for fictitious types, else 0
  std::vector<double> no_intrusion;          // per type: 0 (the builds that do not check)
  void fluid_in_wall(int i, int j);
  int any_viscosity;
  int fix_integrates;       // 1: a fix calls continuity() and update_density() (step 3)
  int one_pass = 0;         // 1: the fix integrates rho from compute()'s rates (one traversal a step)
  std::string integrator_id;    // that fix's ID
  int warned_integrator;    // the no-integrator warning given this run
  const double *gvec;       // fix gravity's acceleration vector, or nullptr
  double gzero[3];

  // per particle (owned + ghost)
  int nmax;
  double *press, *inv_rho;    // p (Eq. 2) and 1/rho
  double *ddk;                // rho/c^2 = rho drho/dp (the hydrostatic density diffusion only)
  int nddk = 0;               // its length
  void grow_particle_arrays();
  void particle_state();      // press and inv_rho
  void diffusion_state();     // inv_rho and ddk

  // the lists the loops run over: LAMMPS's, or SPH3D's own
  int own_list;                    // 1: SPH3D's fluid-centred half list (newton on, summation fast)
  bigint own_built;                // neighbor->ncalls at its last build
  SPH3D::FluidHalfList half;
  bigint builds_at_init;           // half.builds when init_style ran (its next build is the run's first)
  SPH3D::SupportPairs support;     // from continuity(), for the force loop of the same step
  std::vector<double> cbuf;        // per-particle pair buffers of the vectorised continuity loop
  std::vector<int> sbuf;
  bigint sorted_at;                // neighbour build whose lists were last sorted (ordered)
  bigint npairs;                   // pairs within the support in the last compute()
  bigint npips;                    // the same as DualSPHysics counts interactions (both sides of each pair)
  bigint entries, entries_at;      // entries of the pair list, and the neighbour build they count
  SPH3D::PairList lists();
  void sort_neighbors();

  // LIST: the list and how its pairs are summed (pair_sph3d_force.cpp)
  enum ListMode { HALF_NEWTON_OFF = 0, HALF_NEWTON_ON = 1, FULL_ORDERED = 2, OWN_SUPPORT = 3 };
  int list_mode() const;
  template <int LIST, int DD> void continuity_loop(const SPH3D::PairList &);
  template <int LIST, int EVFLAG, int VISC, int AV> void force_loop(const SPH3D::PairList &);
  // the energy/virial tally of one pair of a loop (LAMMPS's ev_tally family; the full list meets each
  // pair from both sides and tallies half; the Morris force is not central: its components)
  template <int LIST, int VISC>
  void tally_pair(int i, int j, int nlocal, double fx, double fy, double fz, double fpair, double dx, double dy,
                  double dz)
  {
    if (LIST == FULL_ORDERED) {
      if (VISC == SPH3D::VISC_MORRIS) ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
      else ev_tally_full(i, 0.0, 0.0, fpair, dx, dy, dz);
    } else if (VISC == SPH3D::VISC_MORRIS) {
      ev_tally_xyz(i, j, nlocal, LIST != HALF_NEWTON_OFF, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
    } else {
      ev_tally(i, j, nlocal, LIST != HALF_NEWTON_OFF, 0.0, 0.0, fpair, dx, dy, dz);
    }
  }
  // one traversal: Eq. (7) with the density diffusion and Eq. (8) together (pair_sph3d_fused.cpp)
  void rates_and_forces();
  void force_terms();    // Eq. (8) alone, after continuity() (pair_sph3d_force.cpp)
  template <int LIST, int EVFLAG, int VISC, int AV, int DD> void fused_loop(const SPH3D::PairList &);

  // init_style's parts (pair_sph3d_init.cpp)
  void allocate();
  void check_spacing();
  double lattice_kvisc();
  void find_gravity();
  int foreign_exclusions();
  void ensure_boundary_exclusions();
  void fill_unset_density();
};

}    // namespace LAMMPS_NS

#endif
