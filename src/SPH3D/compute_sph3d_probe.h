/* SPH3D: compute sph3d/probe -- free-surface heights along vertical lines and
   pressures at points, interpolated from the fluid. See docs/compute_sph3d_probe.md. */

#ifndef LMP_COMPUTE_SPH3D_PROBE_H
#define LMP_COMPUTE_SPH3D_PROBE_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPH3DProbe : public Compute {
 public:
  ComputeSPH3DProbe(class LAMMPS *, int, char **);
  ~ComputeSPH3DProbe() override;
  void init() override;
  void compute_vector() override;

 protected:
  enum Mode { TOP = 0, INTEGRAL = 1 };
  struct Probe {
    int height;    // 1: height along the vertical line (x,y); 0: pressure at (x,y,z)
    double x, y, z;
    double disc;      // a pressure probe's sensing disc: its diameter (0: the point alone)
    double n[3];      // the disc's normal (unit)
  };
  std::vector<Probe> probes;
  // the points a pressure probe reads (its point, or its disc's points): probe index, position, weight
  struct Point {
    int probe;
    double x, y, z, w;
  };
  std::vector<Point> points;
  void disc_points();
  double zlo, zhi, dz;    // search grid of the height probes
  int mode;               // TOP or INTEGRAL (of the height probes)
  int dynamic;            // 1: the pressure extrapolation uses rho (g - a_b), a_b = f_b/m_b
  void check_points();
  class PairSPH3D *pair;
  void heights(std::vector<double> &out);
  void pressures(std::vector<double> &out);
};

}    // namespace LAMMPS_NS

#endif
