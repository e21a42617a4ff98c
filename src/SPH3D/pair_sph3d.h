/* SPH3D: pair_style sph3d -- weakly compressible SPH with the M5 kernel,
   the Monaghan EOS (Eq. 2), continuity (Eq. 7) and momentum (Eq. 8), and
   wall/fictitious boundary particles (§4.5). See docs/pair_sph3d.md. */

#ifndef LMP_PAIR_SPH3D_H
#define LMP_PAIR_SPH3D_H

#include "pair.h"
#include "sph3d_eos.h"

#include <vector>

namespace LAMMPS_NS {

class PairSPH3D : public Pair {
 public:
  enum Kind { UNSET = 0, FLUID = 1, WALL = 2, FICTITIOUS = 3 };
  enum Viscosity { VISC_NONE = 0, VISC_MONAGHAN = 1, VISC_MORRIS = 2 };
  enum Options { OPT_AV = 1, OPT_DD = 2 };    // artificial viscosity, density diffusion
  enum DiffusionForm { DD_MOLTENI = 1, DD_FOURTAKAS = 2 };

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

  // for the fixes of the package
  int is_fluid(int itype) const { return kind[itype] == FLUID; }
  bigint count_fluid(int groupbit);    // fluid particles in a group, all ranks
  // EOS pressure of owned and ghost particles, from the last force computation
  const double *particle_pressure() const { return press; }
  static PairSPH3D *require(class LAMMPS *, const char *fixstyle, int groupbit = 0,
                            const char *groupname = nullptr);
  void continuity();          // Eq. (7) alone into atom->drho (owned particles)
  // rho += dt drho of the owned particles in groupbit (Eqs. 7 and 13), with the
  // floor rho >= rho0 on boundary particles unless 'walltension yes' (fluid ones at
  // the cavitation pressure with 'cavitation P'), then to ghosts
  void update_density(double dt, int groupbit);
  void forward_density();     // rho of owned particles to their ghosts
  // the gravity of the scene (fix gravity's acceleration vector, zero without
  // one), valid after init; for the hydrostatic terms
  const double *gravity() const { return gvec ? gvec : gzero; }
  int external_continuity;    // 1: a fix calls continuity(); compute() skips Eq. (7)

 protected:
  double h;          // smoothing length
  double kvisc;      // K of the viscous term of Eq. (8)
  double eta;        // eta/h, regularisation of r^2 in the viscous term
  int kvisc_user;    // 1 if K was given, 2 for kvisc lattice (else 4(d+2) at init)
  int viscosity_form;    // VISC_MONAGHAN (the paper's Eq. 8) or VISC_MORRIS
  int ordered;           // 1: summation in atom-ID order over a full list (reproducible)
  double background;     // background pressure added to the EOS
  double avisc, ddiff;   // artificial viscosity alpha, density diffusion delta (0: off)
  int ddiff_form;        // DD_MOLTENI or DD_FOURTAKAS (hydrostatic density removed)
  int wall_slip;         // 1: no viscous term between fluid and boundary particles
  int wall_tension;      // 1: boundary densities may fall below rho0 (tension on the fluid)
  double cavitation;     // cavitation P: fluid densities held where Eq. (2) gives p >= P
  int has_cavitation;
  int warned_integrator;    // the no-fix-sph3d/euler warning given this run
  std::vector<double> rho_floor;    // per type: the floors of update_density (init_style)
  const double *gvec;    // fix gravity's acceleration vector, or nullptr
  double gzero[3];
  bigint sorted_at;      // neighbour build whose lists were last sorted

  int *kind;                       // per type: Kind
  double *rho0, *c0, *gamma, *nu;  // per type coefficients
  SPH3D::EOSMonaghan *eos;         // per type EOS
  double **kvisc_nu;               // per type pair: K nu_ij
  double **nu_pair;                // per type pair: nu_ij
  double **avisc_pref, **ddiff_pref;    // per type pair: 2 alpha cbar h, 2 delta h cbar (fluid-fluid)
  int any_viscosity;

  int nmax;
  double *press, *inv_rho;    // per particle (owned + ghost): p and 1/rho
  double *ddk;                // per particle: rho/c^2 = rho drho/dp (hydrostatic diffusion)
  void find_gravity();
  double lattice_kvisc();
  void diffusion_state();

  // the pair lists the loops run over: LAMMPS's, or SPH3D's own (see build_own_list)
  struct Lists {
    int inum;
    const int *ilist, *numneigh;
    int *const *firstneigh;
  };
  Lists lists();
  int own_list;                          // 1: SPH3D builds its fluid-centred half list
  bigint own_built;                      // neighbor->ncalls at its last build
  std::vector<int> own_ilist, own_numneigh, own_j, own_first;
  std::vector<int *> own_firstneigh;
  std::vector<int> bin_count, bin_start, bin_atom, bin_of;    // cell binning scratch
  std::vector<double> bin_x;
  std::vector<char> bin_fluid;
  // from continuity(), for compute() of the same step: per fluid particle (ilist
  // order) the pairs within the support and W'(r)/r of each
  std::vector<int> near_j, near_first, near_num;
  std::vector<double> near_F;
  std::vector<double> cbuf;    // per-particle pair buffers of the vectorised loops
  bigint F_step, F_built;    // timestep and build of near_* (valid for compute() of that step)
  bigint npairs;                 // pairs within the support in the last compute()
  bigint entries, entries_at;    // entries of the pair list, and the neighbour build they count
  bigint own_builds;             // builds of the own list, and the seconds they took
  double own_seconds;
  void build_own_list();
  template <int WRITE>
  size_t scan_cells(const double *const *x, const int *type, int nlocal, const int *n, const std::vector<int> &rows,
                    double rl2);
  int foreign_exclusions();

  void allocate();
  void particle_state();
  void grow_particle_arrays();
  void ensure_boundary_exclusions();
  void fill_unset_density();
  template <int VISC> void dispatch(int newton, int ev);
  template <int EVFLAG, int VISC, int CONT> void dispatch_list(int mode);
  template <int EVFLAG, int VISC, int CONT, int OPTS> void dispatch_opts(int mode);
  template <int LIST, int EVFLAG, int VISC, int CONT, int OPTS> void eval(const Lists &);
  template <int LIST, int DD> void continuity_eval(const Lists &);
  template <int LIST> void continuity_form(const Lists &);
  void sort_neighbors();
};

}    // namespace LAMMPS_NS

#endif
