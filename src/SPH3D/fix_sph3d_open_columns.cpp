/* SPH3D: fix sph3d/open, the buffer's particles: the inlet's columns, the
   particles made at their rear and those deleted (at a list build the fix
   asks for), the check that the deck's buffer is where the fix says. The
   fix's physics and its state: fix_sph3d_open.cpp. */
#include "fix_sph3d_open.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "pair_sph3d.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the inlet's columns from the particles the deck put in the buffer, once
   (a restart brings them back instead)
------------------------------------------------------------------------- */

void FixSPH3DOpen::build_columns()
{
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      const double *x = atom->x[i];
      mine.insert(mine.end(), {x[t1axis], x[t2axis], outward(x), (double) atom->type[i]});
    }
  int n = (int) mine.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<double> every(offsets[nprocs - 1] + counts[nprocs - 1]);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, every.data(), counts.data(), offsets.data(), MPI_DOUBLE, world);
  std::map<std::pair<long long, long long>, Column> found;
  for (size_t k = 0; k < every.size(); k += 4) {
    const double e = every[k + 2];    // in the buffer: check_buffer() came first
    const auto id = key_of(every[k], every[k + 1]);
    auto it = found.find(id);
    if (it == found.end()) found[id] = Column{every[k], every[k + 1], e, e, (int) every[k + 3]};
    else if (e > it->second.e) it->second.e = it->second.e0 = e;
  }
  cols.clear();
  for (auto &c : found) cols.push_back(c.second);    // ordered by the key: the same on every rank
  if (cols.empty())
    error->all(FLERR, "fix sph3d/open: the inlet's group {} has no particles: fill the buffer (a lattice of "
               "spacing dr, {} deep)", group->names[igroup], depth);
  index_columns();
  cols_ready = 1;
}

void FixSPH3DOpen::index_columns()
{
  colkey.clear();
  for (size_t k = 0; k < cols.size(); k++) colkey[key_of(cols[k].t1, cols[k].t2)] = (int) k;
}

/* ----------------------------------------------------------------------
   an atom-style speed: its value at each particle of the group (an error
   where it is negative), and each column's rear where its rear-most
   particle now is (the columns move at their particles' own speeds)
------------------------------------------------------------------------- */

void FixSPH3DOpen::speeds_at_particles()
{
  if ((int) uatom.size() < atom->nmax) uatom.resize(atom->nmax);
  input->variable->compute_atom(ivar, igroup, uatom.data(), 1, 0);
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !(uatom[i] >= 0.0)) bad = 1;
  int all = 0;
  MPI_Allreduce(&bad, &all, 1, MPI_INT, MPI_MAX, world);
  if (all)
    error->all(FLERR, "fix sph3d/open: atom-style variable {} gives a buffer particle a negative (or NaN) inward "
               "speed at step {}: it must be >= 0", uvar, update->ntimestep);
}

void FixSPH3DOpen::move_columns_atom()
{
  std::vector<double> rear(cols.size(), -1e300), all(cols.size());
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      const double *x = atom->x[i];
      auto it = colkey.find(key_of(x[t1axis], x[t2axis]));
      if (it != colkey.end()) rear[it->second] = std::max(rear[it->second], outward(x));
    }
  MPI_Allreduce(rear.data(), all.data(), (int) rear.size(), MPI_DOUBLE, MPI_MAX, world);
  for (size_t k = 0; k < cols.size(); k++)
    if (all[k] > -1e300) cols[k].e = all[k];
}

/* ----------------------------------------------------------------------
   deletions (outlet: past the buffer's end; inlet: fluid gone back out) and
   the inlet's new particles, before LAMMPS exchanges and rebuilds the lists
   (delete_gone: the deletions, on this rank)
------------------------------------------------------------------------- */

int FixSPH3DOpen::delete_gone()
{
  int ndel = 0;
  for (int i = atom->nlocal - 1; i >= 0; i--) {
    const double e = outward(atom->x[i]);
    const bool gone = (atom->mask[i] & groupbit) ? e > depth
                                                 : inlet && (atom->mask[i] & igbit) && e > 0.0 &&
            pair->is_fluid(atom->type[i]);
    if (!gone) continue;
    if (inlet) {    // a fluid particle out through the inlet
      through[0] -= 1.0;
      through[1] -= mass_of(i);
    }
    atom->avec->copy(atom->nlocal - 1, i, 1);
    atom->nlocal--;
    ndel++;
  }
  return ndel;
}

void FixSPH3DOpen::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  const int ndel = delete_gone();
  int ncreate = 0, owned = 0;
  tagint maxtag = 0, maxtag_all = 0;
  for (int i = 0; i < atom->nlocal; i++) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (inlet) {
    const double u = atomvar ? 0.0 : speed();
    const int first = atom->nlocal;
    const double *lo = domain->sublo, *hi = domain->subhi;
    for (Column &c : cols)
      while (c.e0 - c.e >= dr) {
        c.e += dr;
        double r[3];
        r[axis] = plane + out_sign * c.e;
        r[t1axis] = c.t1;
        r[t2axis] = c.t2;
        const tagint tag = maxtag_all + (++ncreate);
        bool own = true;
        for (int k = 0; k < 3; k++) {
          // [lo, hi), and hi too on the sub-domains at the box's upper edge (brick or tiled layout)
          const bool top = comm->layout == Comm::LAYOUT_TILED ? comm->mysplit[k][1] == 1.0
                                                               : comm->myloc[k] == comm->procgrid[k] - 1;
          if (r[k] < lo[k] || r[k] > hi[k] || (r[k] == hi[k] && !top)) own = false;
        }
        if (!own) continue;
        atom->avec->create_atom(c.type, r);
        owned++;
        const int n = atom->nlocal - 1;
        atom->tag[n] = tag;
        atom->mask[n] = 1 | groupbit;
        atom->v[n][axis] = -out_sign * u * shape(r);
        atom->rho[n] = rho_buffer;
        atom->drho[n] = 0.0;
        modify->create_attribute(n);
      }
    if (atomvar) {    // the new particles' speeds from the variable at their positions
      speeds_at_particles();
      for (int i = first; i < atom->nlocal; i++) atom->v[i][axis] = -out_sign * uatom[i];
    }
  }
  if (comm->me == 0) made += ncreate;
  recount(ndel, owned);
}

// the counts, LAMMPS's atom count and its map after ndel particles deleted and owned made on this rank
void FixSPH3DOpen::recount(int ndel, int owned)
{
  removed += ndel;
  int counts[2] = {ndel, owned}, all[2];
  MPI_Allreduce(counts, all, 2, MPI_INT, MPI_SUM, world);
  atom->natoms += all[1] - all[0];    // (a position in no subdomain, outside the box, is not created)
  if ((all[1] || all[0]) && atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}

/* ----------------------------------------------------------------------
   at setup: the buffer's particles where the buffer is
------------------------------------------------------------------------- */

void FixSPH3DOpen::check_buffer()
{
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit)) {
      const double e = outward(atom->x[i]);
      if (e <= 0.0 || e > depth) bad = 1;
    }
  int all = 0;
  MPI_Allreduce(&bad, &all, 1, MPI_INT, MPI_MAX, world);
  if (all)
    error->all(FLERR, "fix sph3d/open: particles of group {} lie outside the buffer (0 to {} outward of the plane "
               "{})", group->names[igroup], depth, plane);
}
