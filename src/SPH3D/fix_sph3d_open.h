/* SPH3D: fix sph3d/open -- an inlet or an outlet: a planar buffer of particles
   whose velocity and density are imposed, through which particles enter or
   leave the fluid. See docs/fix_sph3d_open.md. */

#ifndef LMP_FIX_SPH3D_OPEN_H
#define LMP_FIX_SPH3D_OPEN_H

#include "atom.h"
#include "fix.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixSPH3DOpen : public Fix {
 public:
  FixSPH3DOpen(class LAMMPS *, int, char **);
  ~FixSPH3DOpen() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_exchange() override;
  void initial_integrate(int) override;
  void pre_exchange() override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  // one column of the inlet's lattice: its transverse position, the outward distance e of its
  // rear-most particle now and at the start, and its particles' type
  struct Column {
    double t1, t2, e, e0;
    int type;
  };
  int inlet;                  // 1: inlet, 0: outlet
  int axis, t1axis, t2axis;   // the normal axis and the two transverse ones
  double out_sign;            // +1: the buffer on the hi side of the plane, -1: lo
  double plane, depth, dr;
  double uconst;              // the inlet's speed (m/s inward), unless a variable gives it
  char *uvar;                 // equal- or atom-style variable of the speed (or null)
  int ivar;
  int atomvar;                // 1: uvar is atom-style (the speed at each buffer particle)
  std::vector<double> uatom;  // its values at the particles
  int profile;                // 0 uniform, 1 parabolic across t1, 2 parabolic across t1 and t2
  double plo[2], phi[2];      // the parabola's bounds on t1 (and t2)
  int extrapolate;            // 1: the buffer's density the mean of the fluid within the support
  double pset;                // else the pressure the buffer's density is set at (EOS inverse)
  class PairSPH3D *pair;
  class FixSPH3DEuler *integ; // the integrator whose group the fluid is
  int igbit;                  // its groupbit
  int joinbits;               // the groups of fluidgroup: joined and left with the integrator's
  double rho_buffer;          // the density the buffer's particles carry this step
  double reach;               // the kernel's support, support * h
  std::vector<Column> cols;   // inlet only; the same on every rank
  std::map<std::pair<long long, long long>, int> colkey;    // a column's index by its transverse position
  int cols_ready;
  int resumed;                // 1 after a run's setup or a restart: a later run goes on from its state
  double through[2];          // this rank's particles and mass that went through the plane (net)
  double made, removed;       // this rank's particles created, deleted
  double speed() const;                          // the inlet's speed now (the number, or the variable)
  double shape(const double *x) const;           // the profile at a position (1 on the axis of uniform)
  double mass_of(int i) const { return atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]]; }
  double outward(const double *x) const { return out_sign * (x[axis] - plane); }
  void build_columns();
  std::pair<long long, long long> key_of(double t1, double t2) const
  {
    return {std::llround(t1 / (0.1 * dr)), std::llround(t2 / (0.1 * dr))};
  }
  void index_columns();
  void speeds_at_particles();    // atom-style: uatom at every particle of the group
  void move_columns_atom();      // atom-style: each column's rear where its rear particle is
  void measure_density(int check);
  void check_buffer();
  int delete_gone();                 // the particles past an outlet's end or back out of an inlet
  void recount(int ndel, int owned);
};

}    // namespace LAMMPS_NS

#endif
