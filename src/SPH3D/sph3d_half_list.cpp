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
   the candidates, cell row by cell row, tested without branches: each is
   written at the end of the list and kept (the end advanced) only when it
   passes. WRITE = 0 only counts. Returns the entries.
------------------------------------------------------------------------- */

template <int WRITE, int CHECK>
size_t FluidHalfList::scan_cells(const double *const *x, const int *type, int nlocal, const int *n,
                                 const std::vector<int> &rows, double rl2, const std::vector<char> &fluid,
                                 const std::vector<double> &near2)
{
  size_t end = 0;
  if (WRITE) ilist.clear();
  // the candidate test of a row of cells, on the vector path of the build (sph3d_simd.h)
  ScanRow scan = {bin_x.data(), bin_y.data(), bin_z.data(), bin_n2.data(), bin_atom.data(), bin_fluid.data(),
                  0.0, 0.0, 0.0, rl2, 0, nlocal};
  const ScanRowFn row = scan_row(simd, CHECK);
  for (int i = 0; i < nlocal; i++) {
    if (!fluid[type[i]]) continue;
    if (WRITE) {
      ilist.push_back(i);
      first[i] = (int) end;
    }
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    bool inwall = false;    // closer to a particle than its type's intrusion distance (bin_n2)
    scan.xi = xi;
    scan.yi = yi;
    scan.zi = zi;
    scan.i = i;
    const int c = bin_of[i];
    const int cx = c % n[0], cy = (c / n[0]) % n[1], cz = c / (n[0] * n[1]);
    for (size_t s3 = 0; s3 < rows.size(); s3 += 3) {
      const int Y = cy + rows[s3], Z = cz + rows[s3 + 1];
      if (Y < 0 || Y >= n[1] || Z < 0 || Z >= n[2]) continue;
      const int X0 = std::max(cx - rows[s3 + 2], 0), X1 = std::min(cx + rows[s3 + 2], n[0] - 1);
      const int crow = (Z * n[1] + Y) * n[0];
      const int k0 = bin_start[crow + X0], k1 = bin_start[crow + X1 + 1];
      if (!WRITE) {
        for (int k = k0; k < k1; k++) {
          const double dx = xi - bin_x[k], dy = yi - bin_y[k], dz = zi - bin_z[k];
          const int j = bin_atom[k];
          const bool above = (dz < 0.0) | ((dz == 0.0) & ((dy < 0.0) | ((dy == 0.0) & (dx <= 0.0))));
          const bool fluid_ok = (j < nlocal) ? (j > i) : above;
          end += (dx * dx + dy * dy + dz * dz <= rl2) & (j != i) & (!bin_fluid[k] | fluid_ok);
        }
        continue;
      }
      if (end + (k1 - k0) > jlist.size()) grow(jlist, end + (k1 - k0));
      end += row(scan, k0, k1, jlist.data() + end, inwall);
    }
    if (WRITE) {
      numneigh[i] = (int) end - first[i];
      if (CHECK && inwall && intruder < 0) {    // rare: which particle (the list holds every boundary particle near i)
        for (size_t e = first[i]; e < end; e++) {
          const int j = jlist[e];
          const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
          if (!fluid[type[j]] && dx * dx + dy * dy + dz * dz < near2[type[j]]) {
            intruder = i;
            intruder_j = j;
            break;
          }
        }
      }
    }
  }
  return end;
}

void FluidHalfList::build(const double *const *x, const int *type, int nlocal, int nall,
                          const std::vector<char> &fluid, double rl, const std::vector<double> &near2,
                          double same2)
{
  const auto t0 = std::chrono::steady_clock::now();
  builds++;
  const double rl2 = rl * rl;
  numneigh.assign(nlocal, 0);
  first.assign(nlocal, 0);
  firstneigh.assign(nlocal, nullptr);
  ilist.clear();
  nentries = 0;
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
  const double inv_cell = 1.0 / cell;
  const int ncell = n[0] * n[1] * n[2];
  auto coord = [&](double v, int d) { return std::min((int) ((v - lo[d]) * inv_cell), n[d] - 1); };

  bin_of.resize(nall);
  bin_start.assign(ncell + 1, 0);
  for (int i = 0; i < nall; i++) {
    const int c = (coord(x[i][2], 2) * n[1] + coord(x[i][1], 1)) * n[0] + coord(x[i][0], 0);
    bin_of[i] = c;
    bin_start[c + 1]++;
  }
  for (int c = 0; c < ncell; c++) bin_start[c + 1] += bin_start[c];
  bin_count.assign(bin_start.begin(), bin_start.end() - 1);    // fill cursors
  bin_atom.resize(nall);
  // by bin: x, y, z, the intrusion distance^2 of the particle's type, fluid or not
  bin_x.resize(nall);
  bin_y.resize(nall);
  bin_z.resize(nall);
  bin_n2.resize(nall);
  bin_fluid.resize(nall);
  for (int i = 0; i < nall; i++) {
    const int k = bin_count[bin_of[i]]++;
    bin_atom[k] = i;
    bin_x[k] = x[i][0];
    bin_y[k] = x[i][1];
    bin_z[k] = x[i][2];
    bin_n2[k] = near2[type[i]];
    bin_fluid[k] = fluid[type[i]];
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

  // the first build counts its entries before it stores them, so that the
  // list is allocated once at its size (growing it step by step touched
  // several times its size: the peak memory, docs/benchmarks/README.md)
  if (jlist.empty()) {
    const size_t count = scan_cells<0, 0>(x, type, nlocal, n, rows, rl2, fluid, near2);
    jlist.reserve(count + count / 8 + 1024);
    jlist.resize(jlist.capacity());
  }
  bool check = false;
  for (const double v : near2) check |= v > 0.0;
  nentries = check ? scan_cells<1, 1>(x, type, nlocal, n, rows, rl2, fluid, near2)
                   : scan_cells<1, 0>(x, type, nlocal, n, rows, rl2, fluid, near2);
  for (const int i : ilist) firstneigh[i] = jlist.data() + first[i];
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
    const int *const js = jlist.data() + first[i];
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
  double bytes = (ilist.capacity() + numneigh.capacity() + jlist.capacity() + first.capacity() +
                  bin_count.capacity() + bin_start.capacity() + bin_atom.capacity() + bin_of.capacity()) *
      sizeof(int);
  bytes += firstneigh.capacity() * sizeof(int *) + bin_fluid.capacity() * sizeof(int);
  bytes += (bin_x.capacity() + bin_y.capacity() + bin_z.capacity() + bin_n2.capacity()) * sizeof(double);
  return bytes;
}

/* ----------------------------------------------------------------------
   the support pairs are at most the entries; allocated once, at the first
   build, from the volume ratio (2.5h / (2.5h + skin))^3 with a margin, and
   grown by a quarter in the continuity loop if ever short
------------------------------------------------------------------------- */

void SupportPairs::reserve_for(size_t entries, double support_fraction)
{
  if (!j.empty()) return;
  const size_t cap = (size_t) (std::min(1.0, 1.1 * support_fraction) * (double) entries) + 1024;
  j.reserve(cap);
  j.resize(cap);
  dwr.reserve(cap);
  dwr.resize(cap);
}

double SupportPairs::memory_usage() const
{
  return (j.capacity() + first.capacity() + num.capacity()) * sizeof(int) + dwr.capacity() * sizeof(double);
}
