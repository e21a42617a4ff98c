/* SPH3D: fix sph3d/open. An open boundary is a plane normal to a non-periodic
   axis with a buffer of particles behind it, at least the kernel's support
   deep, so that the fluid next to the plane sees a full support. The buffer's
   particles are of a fluid type (the pair computes their rates and forces as
   any fluid's) but outside the integrator's group; this fix moves them and
   sets their density. With e the outward distance from the plane (e > 0 in
   the buffer, e <= 0 in the fluid):

   inlet:  u = U(t) s(r) inward (U a number or an equal-style variable, s the
           profile: 1, or a parabola across one or two transverse axes),
           r += dt u; rho = rho(p) of the prescribed pressure, or the mean
           density of the fluid within the support of the plane (extrapolate:
           a zero normal gradient). A particle reaching e <= 0 joins the
           integrator's group (fluid from the next step); each column of the
           buffer's lattice gets a new particle at its rear once its rear has
           moved on by dr (created at the next neighbour-list build, which
           this fix then asks for). A fluid particle that goes back through
           the plane (e > 0) is deleted there: it left the domain.
   outlet: a fluid particle reaching e > 0 leaves the integrator's group and
           keeps the normal velocity it had then (a zero gradient along its
           path; the transverse components dropped, which would carry it
           through a wall),
           with rho = rho(p) of the prescribed pressure (default 0) or the
           extrapolated one; past e > depth it is deleted. One of the buffer
           that comes back to e <= 0 rejoins the fluid.

   Counts and masses through the plane, particles created and deleted: the
   fix's vector, for thermo. Particles are created on the rank that owns
   their position, with IDs given in the columns' order from the largest ID
   (the same IDs on any number of ranks: summation ordered stays bitwise). */
#include "fix_sph3d_open.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sph3d_euler.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "pair_sph3d.h"
#include "sph3d_restart.h"
#include "sph3d_kernel.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const double OPEN_TAG = 53504834.0, OPEN_VERSION = 1.0;

/* ---------------------------------------------------------------------- */

FixSPH3DOpen::FixSPH3DOpen(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), uconst(0.0), uvar(nullptr), ivar(-1), atomvar(0), profile(0), plo{0.0, 0.0}, phi{0.0, 0.0},
    extrapolate(0), pset(0.0), pair(nullptr), integ(nullptr), igbit(0), joinbits(0), rho_buffer(0.0), reach(0.0),
    cols_ready(0), resumed(0), through{0.0, 0.0}, made(0.0), removed(0.0)
{
  const char *usage = "fix ID group sph3d/open inlet|outlet x|y|z lo|hi plane depth dr [keyword value ...]";
  if (narg < 9) error->all(FLERR, "fix sph3d/open: too few arguments: {}", usage);
  if (strcmp(arg[3], "inlet") == 0) inlet = 1;
  else if (strcmp(arg[3], "outlet") == 0) inlet = 0;
  else error->all(FLERR, "fix sph3d/open: the kind is inlet or outlet, got '{}': {}", arg[3], usage);
  if (strlen(arg[4]) != 1 || arg[4][0] < 'x' || arg[4][0] > 'z')
    error->all(FLERR, "fix sph3d/open: the axis is x, y or z, got '{}'", arg[4]);
  axis = arg[4][0] - 'x';
  t1axis = (axis + 1) % 3;
  t2axis = (axis + 2) % 3;
  if (strcmp(arg[5], "lo") == 0) out_sign = -1.0;
  else if (strcmp(arg[5], "hi") == 0) out_sign = 1.0;
  else error->all(FLERR, "fix sph3d/open: the side is lo or hi (where the buffer lies), got '{}'", arg[5]);
  plane = utils::numeric(FLERR, arg[6], false, lmp);
  depth = utils::numeric(FLERR, arg[7], false, lmp);
  dr = utils::numeric(FLERR, arg[8], false, lmp);
  if (!(depth > 0.0)) error->all(FLERR, "fix sph3d/open: depth must be > 0, got {}", depth);
  if (!(dr > 0.0) || dr > depth)
    error->all(FLERR, "fix sph3d/open: dr (the buffer's lattice spacing) must be > 0 and <= depth, got {}", dr);
  if (domain->periodicity[axis])
    error->all(FLERR, "fix sph3d/open: the {} axis is periodic: an open boundary needs a non-periodic axis "
               "(boundary f on {})", arg[4], arg[4]);
  extrapolate = inlet;    // inlet: density from the fluid; outlet: the pressure 0
  int has_speed = 0, nparab = 0;
  for (int iarg = 9; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "velocity" && iarg + 1 < narg) {
      if (!inlet) error->all(FLERR, "fix sph3d/open: velocity is an inlet's keyword (an outlet keeps the fluid's)");
      if (strncmp(arg[iarg + 1], "v_", 2) == 0) uvar = utils::strdup(arg[iarg + 1] + 2);
      else {
        uconst = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (uconst < 0.0)
          error->all(FLERR, "fix sph3d/open: velocity is the inward speed and must be >= 0, got {}", uconst);
      }
      has_speed = 1;
      iarg += 2;
    } else if (key == "parabolic" && iarg + 3 < narg) {
      if (!inlet) error->all(FLERR, "fix sph3d/open: parabolic is an inlet's keyword");
      const int a = (strlen(arg[iarg + 1]) == 1) ? arg[iarg + 1][0] - 'x' : -1;
      if ((a != t1axis && a != t2axis) || nparab == 2 || (nparab == 1 && ((profile == 1) == (a == t1axis))))
        error->all(FLERR, "fix sph3d/open: parabolic takes a transverse axis (not {}), each at most once, got '{}'",
                   arg[4], arg[iarg + 1]);
      const int k = (a == t1axis) ? 0 : 1;
      plo[k] = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      phi[k] = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(phi[k] > plo[k])) error->all(FLERR, "fix sph3d/open: parabolic needs lo < hi, got {} {}", plo[k], phi[k]);
      profile |= (k == 0) ? 1 : 2;
      nparab++;
      iarg += 4;
    } else if (key == "pressure" && iarg + 1 < narg) {
      if (strcmp(arg[iarg + 1], "extrapolate") == 0) extrapolate = 1;
      else {
        extrapolate = 0;
        pset = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      }
      iarg += 2;
    } else if (key == "fluidgroup" && iarg + 1 < narg) {
      const int g = group->find(arg[iarg + 1]);
      if (g < 0) error->all(FLERR, "fix sph3d/open: fluidgroup: no group {}", arg[iarg + 1]);
      if (g == igroup || g == 0)
        error->all(FLERR, "fix sph3d/open: fluidgroup {} is the fix's own group or all", arg[iarg + 1]);
      joinbits |= group->bitmask[g];
      iarg += 2;
    } else {
      error->all(FLERR, "fix sph3d/open: unknown keyword or missing value '{}' (velocity, parabolic, pressure, "
                 "fluidgroup)", arg[iarg]);
    }
  }
  if (inlet && !has_speed) error->all(FLERR, "fix sph3d/open: an inlet needs velocity U (or v_name)");
  force_reneighbor = 1;
  next_reneighbor = -1;
  restart_global = 1;
  vector_flag = global_freq = 1;    // a global 6-vector, every step
  size_vector = 6;
  extvector = 0;
}

FixSPH3DOpen::~FixSPH3DOpen() { delete[] uvar; }

int FixSPH3DOpen::setmask()
{
  return INITIAL_INTEGRATE | PRE_EXCHANGE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DOpen::init()
{
  pair = PairSPH3D::require(lmp, "fix sph3d/open");
  integ = nullptr;
  for (int m = 0; m < modify->nfix; m++)
    if (auto *f = dynamic_cast<FixSPH3DEuler *>(modify->fix[m])) integ = f;
  if (!integ) error->all(FLERR, "fix sph3d/open: needs fix sph3d/euler or fix sph3d/verlet (the fluid's group)");
  igbit = integ->groupbit;
  if (igbit == 1 || integ->groupbit == groupbit)
    error->all(FLERR, "fix sph3d/open: the integrator fix {} is on group {}: give it the fluid's group, which "
               "particles of the buffer join and leave (not all)", integ->id, group->names[integ->igroup]);
  reach = SPH3D::KernelM5::support * pair->params().h;
  // twice the support: the boundary particles the fluid sees (e <= reach) are out of reach of the
  // points where particles are created or deleted (whose W, added or removed, Eq. 13 never sees);
  // an inlet's rear moves on by up to dr before it is refilled: dr more
  const double need = 2.0 * reach + (inlet ? dr : 0.0);
  if (depth < need * (1.0 - 1e-12))
    error->all(FLERR, "fix sph3d/open: the buffer's depth {} is thinner than twice the kernel's support {} h = {}{}: "
               "the boundary particles the fluid sees would be within reach of the particles created or deleted",
               depth, SPH3D::KernelM5::support, reach, inlet ? " plus dr (the rear's gap before a refill)" : "");
  const double end = plane + out_sign * depth;
  const double lo = domain->boxlo[axis], hi = domain->boxhi[axis];
  if (plane <= lo || plane >= hi || end - dr < lo || end + dr > hi)
    error->all(FLERR, "fix sph3d/open: the buffer from {} to {} (and dr beyond) is not inside the box on its "
               "axis ({} to {})", plane, end, lo, hi);
  if (uvar) {
    ivar = input->variable->find(uvar);
    if (ivar < 0) error->all(FLERR, "fix sph3d/open: variable {} does not exist", uvar);
    atomvar = input->variable->atomstyle(ivar);
    if (!atomvar && !input->variable->equalstyle(ivar))
      error->all(FLERR, "fix sph3d/open: variable {} is neither equal- nor atom-style", uvar);
    if (atomvar && profile)
      error->all(FLERR, "fix sph3d/open: parabolic with the atom-style variable {}: the variable gives the "
                 "profile (drop parabolic)", uvar);
  }
  int bad = 0, both = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (!pair->is_fluid(atom->type[i])) bad = 1;
    if (atom->mask[i] & igbit) both = 1;
  }
  int flags[2] = {bad, both}, all[2];
  MPI_Allreduce(flags, all, 2, MPI_INT, MPI_MAX, world);
  if (all[0])
    error->all(FLERR, "fix sph3d/open: group {} holds particles of a type that is not fluid (pair_coeff ... fluid)",
               group->names[igroup]);
  if (all[1])
    error->all(FLERR, "fix sph3d/open: particles of group {} are also in group {} of fix {}: a particle is "
               "either buffer or fluid", group->names[igroup], group->names[integ->igroup], integ->id);
}

/* ----------------------------------------------------------------------
   rho of the buffer: the prescribed pressure's, or the fluid's within the
   support of the plane (with check, an inlet with no fluid there is an error)
------------------------------------------------------------------------- */

void FixSPH3DOpen::measure_density(int check)
{
  // the sum in fixed point (2^-40 of rho0 a unit, 2^63 over 2^40 rho/rho0 <= 2: 4 million particles in the
  // slab): the same bits on any number of ranks, so summation ordered stays bitwise
  long long sum[2] = {0, 0}, all[2];
  int type = 0;
  double unit = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & igbit) || !pair->is_fluid(atom->type[i])) continue;
    const double e = outward(atom->x[i]);
    if (e > 0.0 || e < -reach) continue;
    type = atom->type[i];
    unit = std::ldexp(pair->eos_of(type).rho0, -40);
    sum[0] += std::llround(atom->rho[i] / unit);
    sum[1]++;
  }
  MPI_Allreduce(sum, all, 2, MPI_LONG_LONG, MPI_SUM, world);
  int tall = 0;
  MPI_Allreduce(&type, &tall, 1, MPI_INT, MPI_MAX, world);
  if (check && inlet && all[1] == 0)
    error->all(FLERR, "fix sph3d/open: no fluid of group {} within the support ({}) of the inlet's plane: an "
               "inlet feeds fluid next to it", group->names[integ->igroup], reach);
  if (extrapolate) {
    if (all[1] > 0) rho_buffer = std::ldexp(pair->eos_of(tall).rho0, -40) * ((double) all[0] / (double) all[1]);
    else if (rho_buffer == 0.0) {    // an outlet before any fluid reached it: rho0 of the group's type
      int t = 0, tall = 0;
      for (int i = 0; i < atom->nlocal && !t; i++)
        if (atom->mask[i] & (groupbit | igbit)) t = atom->type[i];
      MPI_Allreduce(&t, &tall, 1, MPI_INT, MPI_MAX, world);
      rho_buffer = pair->eos_of(tall > 0 ? tall : 1).rho0;
    }
  } else {
    if (inlet && !cols.empty()) tall = cols[0].type;
    if (tall > 0) rho_buffer = pair->eos_of(tall).density(pset);
    else if (rho_buffer == 0.0) rho_buffer = pair->eos_of(1).density(pset);
  }
}

/* ---------------------------------------------------------------------- */

// a run after a run (or a restart): the particles due to go at the next list build (past an outlet's
// end, or back out through an inlet) go now, before the setup's check of the buffer. Nothing is made:
// the columns due are refilled at the list build the last step asked for, as in one longer run.
void FixSPH3DOpen::setup_pre_exchange()
{
  if (resumed) recount(delete_gone(), 0);
}

void FixSPH3DOpen::setup(int /*vflag*/)
{
  check_buffer();
  if (inlet && !cols_ready) build_columns();
  measure_density(1);
  resumed = 1;
}

// the inlet's speed now: the number, or the variable at this step (never negative)
double FixSPH3DOpen::speed() const
{
  if (ivar < 0) return uconst;
  const double u = input->variable->compute_equal(ivar);
  if (!(u >= 0.0))
    error->all(FLERR, "fix sph3d/open: variable {} gives the inlet's speed {} at step {}: it must be >= 0", uvar,
               u, update->ntimestep);
  return u;
}

double FixSPH3DOpen::shape(const double *x) const
{
  double s = 1.0;
  const int ax[2] = {t1axis, t2axis};
  for (int k = 0; k < 2; k++)
    if (profile & (1 << k)) {
      const double w = phi[k] - plo[k], q = x[ax[k]] - plo[k];
      s *= std::fmax(0.0, 4.0 * q * (w - q) / (w * w));
    }
  return s;
}

/* ----------------------------------------------------------------------
   the buffer's particles: inlet, moved at the prescribed velocity; both,
   their density set (the fluid's integrator does not touch them)
------------------------------------------------------------------------- */

void FixSPH3DOpen::initial_integrate(int /*vflag*/)
{
  const double dt = update->dt;
  double **x = atom->x, **v = atom->v;
  const int *mask = atom->mask;
  const double u = (inlet && !atomvar) ? speed() : 0.0;
  if (inlet && atomvar) speeds_at_particles();
  // end_of_step changes the groups only: what the step's particles carry changes here, before this step's
  // forces, so that a run's setup recomputes the last step's forces from the state they came from (a run
  // split in two is the run straight). A wall beyond the fluid's reach sees particles made and deleted:
  // held at rho0 (no drift).
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      if (!pair->is_fluid(atom->type[i]) && outward(x[i]) > reach) atom->rho[i] = pair->eos_of(atom->type[i]).rho0;
      continue;
    }
    atom->rho[i] = rho_buffer;
    if (!inlet) {
      // the normal component kept, the transverse ones dropped: moved on ballistically, a particle with
      // a transverse velocity would cross a wall along the buffer (a wake's at Re = 100 did)
      v[i][t1axis] = v[i][t2axis] = 0.0;
      for (int k = 0; k < 3; k++) x[i][k] += dt * v[i][k];
      continue;
    }
    v[i][axis] = -out_sign * (atomvar ? uatom[i] : u * shape(x[i]));
    v[i][t1axis] = v[i][t2axis] = 0.0;
    x[i][axis] += dt * v[i][axis];
  }
  if (inlet && atomvar) move_columns_atom();
  else if (inlet)
    for (Column &c : cols) {
      double r[3];
      r[t1axis] = c.t1;
      r[t2axis] = c.t2;
      c.e -= dt * u * shape(r);
    }
}

/* ----------------------------------------------------------------------
   after the step: particles through the plane change group; the buffer's
   density for the next step; a list build asked for when particles are due
   to be created or deleted
------------------------------------------------------------------------- */

void FixSPH3DOpen::end_of_step()
{
  int *mask = atom->mask;
  double **x = atom->x;
  int due = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double e = outward(x[i]);
    if (!pair->is_fluid(atom->type[i])) continue;
    if (mask[i] & groupbit) {
      if (e <= 0.0) {    // into the fluid: an inlet's particle, or an outlet's coming back
        mask[i] = (mask[i] & ~groupbit) | igbit | joinbits;
        integ->adopt(i);
        const double sgn = inlet ? 1.0 : -1.0;
        through[0] += sgn;
        through[1] += sgn * mass_of(i);
      } else if (e > depth) {
        due = 1;
      }
    } else if ((mask[i] & igbit) && e > 0.0) {
      if (inlet) {
        due = 1;    // back through the inlet: deleted at the next list build
      } else {
        mask[i] = (mask[i] & ~(igbit | joinbits)) | groupbit;    // its transverse velocity goes next step
        through[0] += 1.0;
        through[1] += mass_of(i);
      }
    }
  }
  if (inlet)
    for (const Column &c : cols)
      if (c.e0 - c.e >= dr) due = 1;    // the same on every rank
  int all = 0;
  MPI_Allreduce(&due, &all, 1, MPI_INT, MPI_MAX, world);
  if (all) next_reneighbor = update->ntimestep + 1;
  measure_density(0);
}

/* ----------------------------------------------------------------------
   [1] particles through the plane into the fluid (inlet) or out of it
   (outlet), net; [2] their mass; [3] created, [4] deleted; [5] the buffer's
   particles now; [6] the buffer's density
------------------------------------------------------------------------- */

double FixSPH3DOpen::compute_vector(int n)
{
  double mine[5] = {through[0], through[1], made, removed, 0.0}, all[5];
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine[4] += 1.0;
  MPI_Allreduce(mine, all, 5, MPI_DOUBLE, MPI_SUM, world);
  if (n < 5) return all[n];
  return rho_buffer;
}

/* ----------------------------------------------------------------------
   restart: a tag and the format's version, the counts, the inlet's columns
------------------------------------------------------------------------- */

void FixSPH3DOpen::write_restart(FILE *fp)
{
  double mine[4] = {through[0], through[1], made, removed}, all[4];
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  std::vector<double> list = {all[0], all[1], all[2], all[3], rho_buffer, (double) cols.size()};
  for (const Column &c : cols) list.insert(list.end(), {c.t1, c.t2, c.e, c.e0, (double) c.type});
  SPH3D::write_fix_restart(fp, comm->me, OPEN_TAG, OPEN_VERSION, list);
}

void FixSPH3DOpen::restart(char *buf)
{
  const double *list = SPH3D::read_fix_restart(buf, OPEN_TAG, OPEN_VERSION, this, error);
  if (comm->me == 0) {    // the counts are sums over the ranks: rank 0 carries them on
    through[0] = list[0];
    through[1] = list[1];
    made = list[2];
    removed = list[3];
  }
  rho_buffer = list[4];
  const int n = (int) list[5];
  cols.clear();
  for (int k = 0; k < n; k++) {
    const double *c = list + 6 + 5 * k;
    cols.push_back(Column{c[0], c[1], c[2], c[3], (int) c[4]});
  }
  index_columns();
  cols_ready = inlet;
  resumed = 1;
}
