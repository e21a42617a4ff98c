/* SPH3D: the fluid-centred half list of pair_style sph3d (newton on), and the
   pairs of it within the support that one step's continuity loop leaves for
   the force loop of the same step. See sph3d_half_list.cpp. */

#ifndef SPH3D_HALF_LIST_H
#define SPH3D_HALF_LIST_H

#include "lmptype.h"

#include <vector>

namespace SPH3D {

// room for at least n elements, with a quarter more (std::vector would double:
// the lists are most of the style's memory, docs/benchmarks/README.md)
template <class T> inline void grow(std::vector<T> &vec, size_t n)
{
  const size_t cap = n + n / 4 + 1024;
  vec.reserve(cap);
  vec.resize(cap);
}

// the lists the pair loops run over: LAMMPS's or the one below
struct PairList {
  int inum;
  const int *ilist, *numneigh;
  int *const *firstneigh;
};

class FluidHalfList {
 public:
  /* build over the owned (0..nlocal-1) and ghost (..nall-1) particles;
     fluid[t] != 0 for the fluid types; pairs within rl = 2.5h + skin */
  void build(const double *const *x, const int *type, int nlocal, int nall, const std::vector<char> &fluid,
             double rl, const std::vector<double> &near2, double same2 = 0.0);
  // after a build: an owned fluid particle closer to a particle j of type t
  // than sqrt(near2[t]) (a fluid particle inside a wall's fictitious layers),
  // and that j; -1 if none (checked within the build's own scan: no pass more)
  int intruder = -1, intruder_j = -1;
  // with same2 > 0: a listed pair closer than sqrt(same2) (two particles at one position); -1 if none
  int same_i = -1, same_j = -1;
  PairList list() const
  {
    return {(int) ilist.size(), ilist.data(), numneigh.data(), firstneigh.data()};
  }
  size_t entries() const { return nentries; }    // entries of the last build
  int simd = 0;    // the path of the candidate test (sph3d_simd.h: SimdPath)
  LAMMPS_NS::bigint builds = 0;    // builds so far, and the seconds they took
  double seconds = 0.0;
  double memory_usage() const;

 private:
  std::vector<int> ilist, numneigh, jlist, first;
  std::vector<int *> firstneigh;
  std::vector<int> bin_count, bin_start, bin_atom, bin_of;    // cell binning scratch
  std::vector<double> bin_x, bin_y, bin_z, bin_n2;
  std::vector<int> bin_fluid;
  size_t nentries = 0;
  template <int WRITE, int CHECK>
  size_t scan_cells(const double *const *x, const int *type, int nlocal, const int *n, const std::vector<int> &rows,
                    double rl2, const std::vector<char> &fluid, const std::vector<double> &near2);
  void find_coincident(const double *const *x, double same2);
};

/* the pairs of a half list within the support, with W'(r)/r of each, written
   by the continuity loop (Eq. 7) of one step and read by the force loop
   (Eq. 8) of the same step: the positions do not move in between. Valid only
   for the step and the list build it was made at. */
struct SupportPairs {
  std::vector<int> j, first, num;    // per fluid particle (ilist order): first, count into j
  std::vector<double> dwr;             // W'(r)/r of each pair
  LAMMPS_NS::bigint step = -1, build = -1;
  bool valid(LAMMPS_NS::bigint now_step, LAMMPS_NS::bigint now_build) const
  {
    return step == now_step && build == now_build;
  }
  void reserve_for(size_t entries, double support_fraction);
  double memory_usage() const;
};

}    // namespace SPH3D

#endif
