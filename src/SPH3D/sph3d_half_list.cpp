/* SPH3D: the fluid-centred half list, newton on. Every owned and ghost
   particle is binned into cells of about (2.5h + skin)/2; each owned fluid
   particle i lists, within 2.5h + skin,
     - every boundary particle (a fluid-boundary pair is listed only by the
       rank that owns the fluid particle: boundary particles are never first),
     - owned fluid j > i, and ghost fluid j above i (z, then y, then x larger:
       LAMMPS's own rule for half lists with newton on),
   so each pair of the system appears once on one rank, as in LAMMPS's half
   lists; ghost forces and drho go back to their owners by reverse
   communication. The boundary particles (most of the particles of a tank)
   cost nothing in the build. pair_style sph3d rebuilds it after each LAMMPS
   neighbour build; docs/benchmarks/README.md has the measured gains. */

#include "sph3d_half_list.h"
#include "sph3d_simd.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

using namespace SPH3D;

/* ----------------------------------------------------------------------
   the candidates of each owned fluid particle, cell row by cell row, tested
   without branches (sph3d_simd.h: each is written at the end of the
   particle's entries and kept, the end advanced, only when it passes).
   Returns the entries.
------------------------------------------------------------------------- */

size_t FluidHalfList::scan_cells(const double *const *x, const int *type, int nlocal, const std::vector<int> &rows,
                                 double rl2, const std::vector<char> &fluid)
{
  size_t total = 0;
  ilist.clear();
  maxnum = 0;
  // the candidate test of a row of cells, on the vector path of the build (sph3d_simd.h)
  ScanRow scan = {bin_x.data(), bin_y.data(), bin_z.data(), bin_atom.data(), 0.0, 0.0, 0.0, rl2, 0, nlocal};
  const ScanRowFn row = scan_row(simd);
  size_t page = 0, used = 0;    // the page written, and its entries so far
  std::vector<int> ks;          // the rows' candidate ranges of particle i
  for (int i = 0; i < nlocal; i++) {
    if (!fluid[type[i]]) continue;
    ilist.push_back(i);
    scan.xi = x[i][0];
    scan.yi = x[i][1];
    scan.zi = x[i][2];
    scan.i = i;
    const int cx = coord(scan.xi, 0), cy = coord(scan.yi, 1), cz = coord(scan.zi, 2);
    ks.clear();
    size_t bound = 0;    // candidates: the scan writes each before it keeps or drops it
    for (size_t s3 = 0; s3 < rows.size(); s3 += 3) {
      const int Y = cy + rows[s3], Z = cz + rows[s3 + 1];
      if (Y < 0 || Y >= ncells[1] || Z < 0 || Z >= ncells[2]) continue;
      const int X0 = std::max(cx - rows[s3 + 2], 0), X1 = std::min(cx + rows[s3 + 2], ncells[0] - 1);
      const int crow = (Z * ncells[1] + Y) * ncells[0];
      ks.push_back(bin_start[crow + X0]);
      ks.push_back(bin_start[crow + X1 + 1]);
      bound += ks.back() - ks[ks.size() - 2];
    }
    // i's entries on one page: the next one if this one has no room for the candidates
    if (page < pages.size() && used + bound > pages[page].size()) {
      page++;
      used = 0;
    }
    if (page == pages.size()) pages.emplace_back(std::max(static_cast<size_t>(PAGE), bound));
    if (pages[page].size() < bound) pages[page].resize(bound);    // a page of its own for a huge neighbourhood
    int *const out = pages[page].data() + used;
    int n = 0;
    for (size_t r = 0; r < ks.size(); r += 2) n += row(scan, ks[r], ks[r + 1], out + n);
    firstneigh[i] = out;
    numneigh[i] = n;
    maxnum = std::max(maxnum, n);
    used += n;
    total += n;
  }
  return total;
}

/* ----------------------------------------------------------------------
   the first owned fluid particle (in list order) closer to a boundary
   particle j of type t than sqrt(near2[t]), and that j (its first such
   entry): a fluid particle inside a wall's fictitious layers. Every boundary
   particle near i is in i's list.
------------------------------------------------------------------------- */

void FluidHalfList::find_intruder(const double *const *x, const int *type, const std::vector<char> &fluid,
                                  const std::vector<double> &near2)
{
  for (const int i : ilist) {
    const int *const js = firstneigh[i];
    for (int k = 0; k < numneigh[i]; k++) {
      const int j = js[k], t = type[j];
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      if (!fluid[t] && dx * dx + dy * dy + dz * dz < near2[t]) {
        intruder = i;
        intruder_j = j;
        return;
      }
    }
  }
}

void FluidHalfList::build(const double *const *x, const int *type, int nlocal, int nall,
                          const std::vector<char> &fluid, double rl, const std::vector<double> &near2,
                          double same2)
{
  const auto t0 = std::chrono::steady_clock::now();
  builds++;
  const double rl2 = rl * rl;
  numneigh.assign(nlocal, 0);
  firstneigh.assign(nlocal, nullptr);
  ilist.clear();
  nentries = 0;
  maxnum = 0;
  intruder = intruder_j = same_i = same_j = -1;
  if (nall == 0) return;

  double lo[3] = {x[0][0], x[0][1], x[0][2]}, hi[3] = {x[0][0], x[0][1], x[0][2]};
  for (int i = 1; i < nall; i++)
    for (int d = 0; d < 3; d++) {
      lo[d] = std::min(lo[d], x[i][d]);
      hi[d] = std::max(hi[d], x[i][d]);
    }
  // cells of rl/2, larger if the particles are so sparse that cells would outnumber them
  double cell = 0.5 * rl;
  int n[3];
  for (;;) {
    LAMMPS_NS::bigint ncell = 1;
    for (int d = 0; d < 3; d++) {
      n[d] = (int) ((hi[d] - lo[d]) / cell) + 1;
      ncell *= n[d];
    }
    if (ncell <= 8 * (LAMMPS_NS::bigint) nall + 1000) break;
    cell *= 1.5;
  }
  inv_cell = 1.0 / cell;
  for (int d = 0; d < 3; d++) {
    cell_lo[d] = lo[d];
    ncells[d] = n[d];
  }
  const int ncell = n[0] * n[1] * n[2];
  auto cell_of = [&](int i) { return (coord(x[i][2], 2) * n[1] + coord(x[i][1], 1)) * n[0] + coord(x[i][0], 0); };

  bin_start.assign(ncell + 1, 0);
  for (int i = 0; i < nall; i++) bin_start[cell_of(i) + 1]++;
  for (int c = 0; c < ncell; c++) bin_start[c + 1] += bin_start[c];
  bin_count.assign(bin_start.begin(), bin_start.end() - 1);    // fill cursors
  bin_atom.resize(nall);
  // by bin: x, y, z, and the index (~index for a fluid particle: sph3d_simd.h)
  bin_x.resize(nall);
  bin_y.resize(nall);
  bin_z.resize(nall);
  for (int i = 0; i < nall; i++) {
    const int k = bin_count[cell_of(i)]++;
    bin_atom[k] = fluid[type[i]] ? ~i : i;
    bin_x[k] = x[i][0];
    bin_y[k] = x[i][1];
    bin_z[k] = x[i][2];
  }

  // stencil, by rows of cells along x (consecutive in memory): for each
  // (dy, dz), the cells dx = -r..r that can hold a particle within rl of the
  // cell's own
  const int R = (int) std::ceil(rl * inv_cell);
  std::vector<int> rows;    // dy, dz, r
  for (int dz = -R; dz <= R; dz++)
    for (int dy = -R; dy <= R; dy++) {
      const double gy = std::max(std::abs(dy) - 1, 0) * cell, gz = std::max(std::abs(dz) - 1, 0) * cell;
      int r = -1;
      for (int dx = 0; dx <= R; dx++) {
        const double gx = std::max(dx - 1, 0) * cell;
        if (gx * gx + gy * gy + gz * gz < rl2) r = dx;
      }
      if (r < 0) continue;
      rows.push_back(dy);
      rows.push_back(dz);
      rows.push_back(r);
    }

  // the entries go to pages of PAGE (or more) ints, added as the list grows and kept
  // (no copy: a list that grew in place had touched several times its size at the
  // peak, docs/benchmarks/README.md)
  nentries = scan_cells(x, type, nlocal, rows, rl2, fluid);
  bool check = false;
  for (const double v : near2) check |= v > 0.0;
  if (check) find_intruder(x, type, fluid, near2);
  if (same2 > 0.0) find_coincident(x, same2);
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/* ----------------------------------------------------------------------
   a listed pair closer than sqrt(same2): two particles created at one place
   (bad input; the first build of a run only)
------------------------------------------------------------------------- */

void FluidHalfList::find_coincident(const double *const *x, double same2)
{
  for (const int i : ilist) {
    const int *const js = firstneigh[i];
    for (int k = 0; k < numneigh[i]; k++) {
      const int j = js[k];
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz < same2) {
        same_i = i;
        same_j = j;
        return;
      }
    }
  }
}

double FluidHalfList::memory_usage() const
{
  double bytes = (ilist.capacity() + numneigh.capacity() + bin_count.capacity() + bin_start.capacity() +
                  bin_atom.capacity()) *
      sizeof(int);
  for (const auto &p : pages) bytes += p.capacity() * sizeof(int);
  bytes += firstneigh.capacity() * sizeof(int *);
  bytes += (bin_x.capacity() + bin_y.capacity() + bin_z.capacity()) * sizeof(double);
  return bytes;
}

double SupportPairs::memory_usage() const
{
  return mask.capacity() * sizeof(uint64_t) + first.capacity() * sizeof(int);
}
