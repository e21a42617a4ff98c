/* SPH3D: fix sph3d/sample -- land steps on given physical times and write the
   chosen dumps and thermo there. See docs/fix_sph3d_sample.md. */

#ifndef LMP_FIX_SPH3D_SAMPLE_H
#define LMP_FIX_SPH3D_SAMPLE_H

#include "fix.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixSPH3DSample : public Fix {
 public:
  FixSPH3DSample(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  ~FixSPH3DSample() override;
  double compute_vector(int) override;

 protected:
  double interval, start;
  int thermo_flag;
  std::vector<std::string> dump_ids;
  std::vector<int> dump_index;
  int has_dt_fix;        // fix sph3d/dt chooses dt afresh every step (before this fix)
  double dt_user;        // the step to return to after a shortened one (fixed-dt runs)
  int shortened;         // 1 if the coming step was shortened by this fix
  bigint sample_step;         // the step that lands on the next sample time (-1: none planned)
  bigint last_sample_step;    // the last step that was a sample time
  std::vector<std::pair<int, bigint>> restore;    // dumps moved forward: index, own next step
  bigint restore_after;                           // ... restored after this (sample) step
  bigint nsamples;
  double next_time;
  double next_sample_after(double t) const;
  // optional time-series file: "time value ..." at every sample
  std::string filename;
  std::vector<std::string> values;    // c_ID, c_ID[i] or v_name
  FILE *fp;
  double last_written;    // time of the last line (a new run starting on a sample time repeats none)
  void write_values();
  void plan();
};

}    // namespace LAMMPS_NS

#endif
