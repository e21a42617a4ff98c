/* SPH3D: the fluid-centred half list of pair_style sph3d (newton on), and the
   pairs of it within the support that one step's continuity loop leaves for
   the force loop of the same step. See sph3d_half_list.cpp. */

#ifndef SPH3D_HALF_LIST_H
#define SPH3D_HALF_LIST_H

#include "lmptype.h"

#include <algorithm>
#include <cstdint>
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
  // and that j; -1 if none (a pass over the new list, when a near2 is > 0)
  int intruder = -1, intruder_j = -1;
  // with same2 > 0: a listed pair closer than sqrt(same2) (two particles at one position); -1 if none
  int same_i = -1, same_j = -1;
  PairList list() const
  {
    return {(int) ilist.size(), ilist.data(), numneigh.data(), firstneigh.data()};
  }
  size_t entries() const { return nentries; }    // entries of the last build
  int max_entries() const { return maxnum; }     // the most entries of one particle in it
  int simd = 0;    // the path of the candidate test (sph3d_simd.h: SimdPath)
  LAMMPS_NS::bigint builds = 0;    // builds so far, and the seconds they took
  double seconds = 0.0;
  double memory_usage() const;

 private:
  std::vector<int> ilist, numneigh;
  static constexpr size_t PAGE = 1 << 18;    // entries of a page of the list (1 MiB)
  std::vector<std::vector<int>> pages;        // the entries, each particle's on one page
  std::vector<int *> firstneigh;
  // cell binning scratch: by cell, the particles' index (~index for a fluid one) and position
  std::vector<int> bin_count, bin_start, bin_atom;
  std::vector<double> bin_x, bin_y, bin_z;
  double cell_lo[3] = {0.0, 0.0, 0.0}, inv_cell = 1.0;
  int ncells[3] = {1, 1, 1};
  int coord(double v, int d) const { return std::min((int) ((v - cell_lo[d]) * inv_cell), ncells[d] - 1); }
  size_t nentries = 0;
  int maxnum = 0;
  size_t scan_cells(const double *const *x, const int *type, int nlocal, const std::vector<int> &rows, double rl2,
                    const std::vector<char> &fluid);
  void find_intruder(const double *const *x, const int *type, const std::vector<char> &fluid,
                     const std::vector<double> &near2);
  void find_coincident(const double *const *x, double same2);
};

/* which entries of the own half list lie within the support at one step:
   one bit per entry, written by the continuity loop (Eq. 7) of the step and
   read by the force loop (Eq. 8) of the same step (the positions do not move
   in between), which recomputes W'(r)/r of those pairs (storing it with the
   pair's index took 12 B a pair, the largest array of the style: 72 MB at the
   paper's resolution, docs/benchmarks/README.md). Valid only for the step
   and the list build it was made at. */
struct SupportPairs {
  std::vector<uint64_t> mask;    // per fluid particle (ilist order) from word first[ii]: bit k, its entry k
  std::vector<int> first;
  LAMMPS_NS::bigint step = -1, build = -1;
  bool valid(LAMMPS_NS::bigint now_step, LAMMPS_NS::bigint now_build) const
  {
    return step == now_step && build == now_build;
  }
  double memory_usage() const;
};

}    // namespace SPH3D

#endif
