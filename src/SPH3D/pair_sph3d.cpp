/* SPH3D: pair_style sph3d, its lifecycle: arguments (settings), per-type
   coefficients (coeff, init_one), restart, extract. The physics is in
   pair_sph3d_continuity.cpp (Eq. 7) and pair_sph3d_force.cpp (Eqs. 2, 8);
   the step order is in pair_sph3d.h and docs/design.md. */

#include "pair_sph3d.h"
#include "sph3d_args.h"
#include "sph3d_boundary.h"
#include "sph3d_simd.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace SPH3D;

/* ---------------------------------------------------------------------- */

PairSPH3D::PairSPH3D(LAMMPS *lmp) :
    Pair(lmp), simd_path(SPH3D::simd_best()), warned_density(0), any_viscosity(0), fix_integrates(0), warned_integrator(0), gvec(nullptr), nmax(0),
    press(nullptr), inv_rho(nullptr), ddk(nullptr), own_list(0), own_built(-1), builds_at_init(0), sorted_at(-1), npairs(0), npips(0),
    entries(0), entries_at(-1)
{
  reverse_stage = 0;
  gzero[0] = gzero[1] = gzero[2] = 0.0;
  restartinfo = 1;
  single_enable = 0;
  one_coeff = 0;
  no_virial_fdotr_compute = 1;    // set by init_style: F.r on newton-on lists, else per pair (ev_tally)
  comm_forward = 3;               // rho; or transport's u~ - u
  comm_reverse = 3;               // drho; or the three sums of wallrho extrapolate
  // compute pair sph3d: pairs within the support in the last force computation,
  // entries of the pair list, own-list builds, seconds spent building it, and the
  // interactions as DualSPHysics counts them, and the vector path (sph3d_simd.h: 0 portable, 1 avx2, 2 avx512)
  nextra = 6;
  pvector = new double[nextra];
  for (int k = 0; k < nextra; k++) pvector[k] = 0.0;
}

/* ---------------------------------------------------------------------- */

PairSPH3D::~PairSPH3D()
{
  if (copymode) return;
  delete[] pvector;
  memory->destroy(press);
  memory->destroy(inv_rho);
  memory->destroy(ddk);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPH3D::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  // coefficients are per type; Pair::init() checks setflag[i][i] with a
  // generic message, so every entry is marked and init_style() names the
  // type that has no pair_coeff instead
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = 1;
      cutsq[i][j] = 0.0;
    }
  par.kind.assign(n + 1, UNSET);
  par.rho0.assign(n + 1, 0.0);
  par.c0.assign(n + 1, 0.0);
  par.gamma.assign(n + 1, 0.0);
  par.nu.assign(n + 1, 0.0);
  eos.assign(n + 1, EOSMonaghan());
  fcoeff.assign((n + 1) * (n + 1), ForceCoeffs{0.0, 0.0, 0.0, -HUGE_VAL});
  ddiff_pref.assign((n + 1) * (n + 1), 0.0);
}

/* ----------------------------------------------------------------------
   pair_style sph3d h [viscosity monaghan|morris] [kvisc K|lattice] [eta E]
                      [summation fast|ordered] [background P] [avisc alpha]
                      [ddiff delta] [ddiff_form molteni|fourtakas] [scheme sph3d|paper]
                      [wall noslip|slip] [walltension no|yes] [wallpull yes|no] [cavitation P|none]
                      [densitybound W H|none] [intrusion error|ignore]
                      [wallrho continuity|extrapolate] [simd auto|portable|avx2|avx512]
                      [transport P_b]
------------------------------------------------------------------------- */

void PairSPH3D::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal pair_style sph3d command: expected the smoothing length h");
  Params p;    // every keyword back at its default
  simd_path = simd_best();
  p.kind = par.kind;
  p.rho0 = par.rho0;
  p.c0 = par.c0;
  p.gamma = par.gamma;
  p.nu = par.nu;
  p.h = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(p.h > 0.0)) error->all(FLERR, "pair_style sph3d: smoothing length h must be > 0, got {}", arg[0]);

  // a keyword whose value is one of two or three words
  auto choice = [&](const std::string &key, const char *value, const std::vector<std::string> &words) {
    return SPH3D::word_choice(error, "pair_style sph3d", key, value, words);
  };
  for (int iarg = 1; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) error->all(FLERR, "pair_style sph3d: keyword '{}' needs a value", key);
    const char *val = arg[iarg + 1];
    if (key == "kvisc") {
      if (strcmp(val, "lattice") == 0) {
        p.kvisc_user = 2;    // from the lattice sum at init (lattice_kvisc)
      } else {
        p.kvisc = utils::numeric(FLERR, val, false, lmp);
        if (!(p.kvisc > 0.0)) error->all(FLERR, "pair_style sph3d: kvisc must be > 0 or lattice, got {}", val);
        p.kvisc_user = 1;
      }
    } else if (key == "viscosity") {
      p.viscosity = 1 + choice(key, val, {"monaghan", "morris"});    // VISC_MONAGHAN, VISC_MORRIS
    } else if (key == "summation") {
      p.ordered = choice(key, val, {"fast", "ordered"});
    } else if (key == "avisc") {
      p.avisc = utils::numeric(FLERR, val, false, lmp);
      if (!(p.avisc >= 0.0)) error->all(FLERR, "pair_style sph3d: avisc alpha must be >= 0, got {}", val);
    } else if (key == "ddiff") {
      p.ddiff = utils::numeric(FLERR, val, false, lmp);
      if (!(p.ddiff >= 0.0)) error->all(FLERR, "pair_style sph3d: ddiff delta must be >= 0, got {}", val);
      if (p.ddiff > 0.2 && comm->me == 0)
        error->warning(FLERR, "pair_style sph3d: ddiff {} is beyond the usual 0.05-0.2 (the validated decks use "
                       "0.1-0.2): the diffusion then damps the flow as well as the density noise", val);
    } else if (key == "ddiff_form") {
      p.ddiff_form_set = 1 + choice(key, val, {"molteni", "fourtakas"});    // DD_MOLTENI, DD_FOURTAKAS
    } else if (key == "wall") {
      p.wall_slip = choice(key, val, {"noslip", "slip"});
    } else if (key == "intrusion") {
      p.intrusion = choice(key, val, {"ignore", "error"});
    } else if (key == "wallrho") {
      p.wall_rho = choice(key, val, {"continuity", "extrapolate"});
    } else if (key == "walltension") {
      p.wall_tension = choice(key, val, {"no", "yes"});
    } else if (key == "wallpull") {
      p.wall_nopull = choice(key, val, {"yes", "no"});
    } else if (key == "cavitation") {
      if (strcmp(val, "none") == 0) {
        p.has_cavitation = 0;
      } else {
        p.cavitation = utils::numeric(FLERR, val, false, lmp);    // checked in init_style
        p.has_cavitation = 1;
      }
    } else if (key == "scheme") {
      // the paper's method exactly (keywords after it still apply); 'sph3d' is the defaults
      if (choice(key, val, {"sph3d", "paper"}) == 1) {
        p.viscosity = VISC_MONAGHAN;
        p.kvisc = 16.0;    // the value the paper prints (its 2-D 4(d+2)); 20 is the 3-D one
        p.kvisc_user = 1;
        p.eta = 0.1;
        p.avisc = p.ddiff = p.background = p.transport = 0.0;
        p.wall_slip = 0;
        p.wall_tension = 1;    // boundary densities by Eq. (13), free to fall below rho0
        p.wall_nopull = 0;
        p.wall_rho = 0;
        p.has_cavitation = 0;
      }
    } else if (key == "densitybound") {
      if (iarg + 3 > narg) error->all(FLERR, "pair_style sph3d: keyword 'densitybound' needs two values (W H)");
      p.dbound_warn = utils::numeric(FLERR, val, false, lmp);
      const char *hard = arg[iarg + 2];
      p.dbound_hard = (strcmp(hard, "none") == 0) ? 0.0 : utils::numeric(FLERR, hard, false, lmp);
      if (!(p.dbound_warn > 0.0))
        error->all(FLERR, "pair_style sph3d: densitybound W must be > 0, got {}", val);
      if (strcmp(hard, "none") != 0 && !(p.dbound_hard > p.dbound_warn))
        error->all(FLERR, "pair_style sph3d: densitybound H must be > W = {} or none, got {}", val, hard);
      iarg++;
    } else if (key == "background") {
      p.background = utils::numeric(FLERR, val, false, lmp);
      if (!(p.background >= 0.0))
        error->all(FLERR, "pair_style sph3d: background pressure must be >= 0, got {}", val);
    } else if (key == "transport") {
      p.transport = utils::numeric(FLERR, val, false, lmp);
      if (!(p.transport >= 0.0))
        error->all(FLERR, "pair_style sph3d: transport P_b (the background pressure of the transport velocity) "
                   "must be >= 0, got {}", val);
    } else if (key == "simd") {
      // the vector path of the hot loops (sph3d_simd.h); not in restart files: it is the machine's
      const int path = simd_parse(val);
      if (path < 0) error->all(FLERR, "pair_style sph3d: simd must be auto, portable, avx2 or avx512, got '{}'", val);
      if (path > simd_best())
        error->all(FLERR, "pair_style sph3d: simd {}: this CPU does not have it (its widest path: {})", val,
                   simd_name(simd_best()));
      simd_path = path;
    } else if (key == "eta") {
      p.eta = utils::numeric(FLERR, val, false, lmp);
      if (!(p.eta > 0.0)) error->all(FLERR, "pair_style sph3d: eta must be > 0, got {}", val);
    } else {
      error->all(FLERR, "pair_style sph3d: unknown keyword '{}'", key);
    }
  }
  if (p.kvisc_user && p.viscosity == VISC_MORRIS)
    error->all(FLERR, "pair_style sph3d: kvisc sets K of viscosity monaghan; viscosity morris has no K");
  par = p;
}

/* ----------------------------------------------------------------------
   pair_coeff I J fluid rho0 c0 gamma nu
   pair_coeff I J wall|fictitious rho0 c0 gamma
   coefficients are per type: the diagonal types I == J of the ranges are set
------------------------------------------------------------------------- */

void PairSPH3D::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "pair_coeff sph3d: expected I J kind rho0 c0 gamma [nu], got {} arguments", narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::string k = arg[2];
  int kd;
  if (k == "fluid") kd = FLUID;
  else if (k == "wall") kd = WALL;
  else if (k == "fictitious") kd = FICTITIOUS;
  else
    error->all(FLERR, "pair_coeff sph3d: unknown particle kind '{}', expected fluid, wall or fictitious", k);

  const int nexpect = (kd == FLUID) ? 7 : 6;
  if (narg != nexpect)
    error->all(FLERR, "pair_coeff sph3d: kind {} takes {} arguments ({}), got {}", k, nexpect,
               (kd == FLUID) ? "I J fluid rho0 c0 gamma nu" : "I J wall|fictitious rho0 c0 gamma", narg);

  const double rho0_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double c0_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double gamma_one = utils::numeric(FLERR, arg[5], false, lmp);
  const double nu_one = (kd == FLUID) ? utils::numeric(FLERR, arg[6], false, lmp) : 0.0;
  if (!(rho0_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: rho0 must be > 0, got {}", arg[3]);
  if (!(c0_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: c0 must be > 0, got {}", arg[4]);
  if (!(gamma_one > 0.0)) error->all(FLERR, "pair_coeff sph3d: gamma must be > 0, got {}", arg[5]);
  if (!(nu_one >= 0.0)) error->all(FLERR, "pair_coeff sph3d: nu must be >= 0, got {}", arg[6]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    if (i < jlo || i > jhi) continue;
    par.kind[i] = kd;
    par.rho0[i] = rho0_one;
    par.c0[i] = c0_one;
    par.gamma[i] = gamma_one;
    par.nu[i] = nu_one;
    count++;
  }
  if (count == 0)
    error->all(FLERR,
               "pair_coeff sph3d: coefficients are per type, give the same type twice "
               "(I I or * *), got {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

double PairSPH3D::init_one(int i, int j)
{
  const std::vector<int> &kind = par.kind;
  // nu of a pair: the mean of two fluids; the fluid's own with a boundary particle
  double nu_ij = 0.0;
  if (kind[i] == FLUID && kind[j] == FLUID) nu_ij = 0.5 * (par.nu[i] + par.nu[j]);
  else if (kind[i] == FLUID) nu_ij = par.nu[i];
  else if (kind[j] == FLUID) nu_ij = par.nu[j];
  const double nu_visc = wall_viscosity(par, i, j, nu_ij);    // wall slip (sph3d_boundary.h)
  // 2 alpha cbar h (the 2 of 1/rhobar), and 2 delta h cbar between fluids only
  const double cbar = 0.5 * (par.c0[i] + par.c0[j]);
  // wallpull no: the pressure term of a fluid-boundary pair floored at 0 (sph3d_boundary.h)
  const ForceCoeffs c = {par.kvisc * nu_visc, nu_visc, 2.0 * par.avisc * cbar * par.h,
                         wall_pressure_floor(par, i, j)};
  const double dd = (kind[i] == FLUID && kind[j] == FLUID) ? 2.0 * par.ddiff * par.h * cbar : 0.0;
  const int n1 = atom->ntypes + 1;
  fcoeff[i * n1 + j] = fcoeff[j * n1 + i] = c;
  ddiff_pref[i * n1 + j] = ddiff_pref[j * n1 + i] = dd;
  return KernelM5::support * par.h;
}

/* ----------------------------------------------------------------------
   restart: the settings, in the order they were added to the format, then
   the per-type coefficients
------------------------------------------------------------------------- */

namespace {
struct Field {
  void *p;
  size_t size;
  MPI_Datatype type;
};
std::vector<Field> setting_fields(Params &p)
{
  auto d = [](double &v) { return Field{&v, sizeof(double), MPI_DOUBLE}; };
  auto i = [](int &v) { return Field{&v, sizeof(int), MPI_INT}; };
  return {d(p.h),         d(p.kvisc),     d(p.eta),        i(p.kvisc_user),   i(p.viscosity),
          i(p.ordered),   d(p.background), d(p.avisc),     d(p.ddiff),        i(p.ddiff_form_set),
          i(p.wall_slip), i(p.wall_tension), d(p.cavitation), i(p.has_cavitation),
          d(p.dbound_warn), d(p.dbound_hard), i(p.intrusion), i(p.wall_rho), i(p.wall_nopull), d(p.transport)};
}
std::vector<Field> type_fields(Params &p, int t)
{
  return {{&p.kind[t], sizeof(int), MPI_INT},
          {&p.rho0[t], sizeof(double), MPI_DOUBLE},
          {&p.c0[t], sizeof(double), MPI_DOUBLE},
          {&p.gamma[t], sizeof(double), MPI_DOUBLE},
          {&p.nu[t], sizeof(double), MPI_DOUBLE}};
}
}    // namespace

// the restart data start with a tag and the format's version: a file of another format (one written
// before the version existed, whose first value is h, or of a later SPH3D) is an error, not garbage
static const int RESTART_TAG = 0x53504833;    // "SPH3"
static const int RESTART_VERSION = 2;         // 2: 2026-12-22, the first with the tag (1: the fields below, untagged)

void PairSPH3D::write_restart_settings(FILE *fp)
{
  const int head[2] = {RESTART_TAG, RESTART_VERSION};
  fwrite(head, sizeof(int), 2, fp);
  for (const Field &f : setting_fields(par)) fwrite(f.p, f.size, 1, fp);
}

void PairSPH3D::read_restart_settings(FILE *fp)
{
  int head[2] = {0, 0};
  if (comm->me == 0) utils::sfread(FLERR, head, sizeof(int), 2, fp, nullptr, error);
  MPI_Bcast(head, 2, MPI_INT, 0, world);
  if (head[0] != RESTART_TAG)
    error->all(FLERR, "pair_style sph3d: this restart file's pair data carry no SPH3D format tag: it was written "
               "by an SPH3D before 2026-12-22 (untagged format 1) and cannot be read by this one (format {}); "
               "rerun from a data file (write_data with the SPH3D that wrote it)", RESTART_VERSION);
  if (head[1] != RESTART_VERSION)
    error->all(FLERR, "pair_style sph3d: this restart file's pair data are of format {}, this SPH3D reads format {}",
               head[1], RESTART_VERSION);
  for (const Field &f : setting_fields(par)) {
    if (comm->me == 0) utils::sfread(FLERR, f.p, f.size, 1, fp, nullptr, error);
    MPI_Bcast(f.p, 1, f.type, 0, world);
  }
}

void PairSPH3D::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int t = 1; t <= atom->ntypes; t++)
    for (const Field &f : type_fields(par, t)) fwrite(f.p, f.size, 1, fp);
}

void PairSPH3D::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int t = 1; t <= atom->ntypes; t++)
    for (const Field &f : type_fields(par, t)) {
      if (comm->me == 0) utils::sfread(FLERR, f.p, f.size, 1, fp, nullptr, error);
      MPI_Bcast(f.p, 1, f.type, 0, world);
    }
}

/* ----------------------------------------------------------------------
   for LAMMPS's extract (the library interface, fix adapt): the smoothing
   length and K; the fixes of the package read params() instead
------------------------------------------------------------------------- */

void *PairSPH3D::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "h") == 0) return (void *) &par.h;
  if (strcmp(str, "kvisc") == 0) return (void *) &par.kvisc;
  dim = 1;
  if (strcmp(str, "kind") == 0) return (void *) par.kind.data();
  if (strcmp(str, "rho0") == 0) return (void *) par.rho0.data();
  if (strcmp(str, "c0") == 0) return (void *) par.c0.data();
  if (strcmp(str, "gamma") == 0) return (void *) par.gamma.data();
  if (strcmp(str, "nu") == 0) return (void *) par.nu.data();
  return nullptr;
}

/* ---------------------------------------------------------------------- */

PairSPH3D *PairSPH3D::require(LAMMPS *lmp, const char *fixstyle, int groupbit, const char *groupname)
{
  PairSPH3D *pair = dynamic_cast<PairSPH3D *>(lmp->force->pair_match("^sph3d", 0));
  if (!pair) lmp->error->all(FLERR, "{} requires pair_style sph3d", fixstyle);
  if (groupname && pair->count_fluid(groupbit) == 0)
    lmp->error->all(FLERR, "{}: group {} has no fluid particle", fixstyle, groupname);
  return pair;
}

bigint PairSPH3D::count_fluid(int groupbit)
{
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && is_fluid(atom->type[i])) mine++;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

double PairSPH3D::memory_usage()
{
  double bytes = Pair::memory_usage() + (2.0 * nmax + nddk) * sizeof(double);
  bytes += half.memory_usage() + support.memory_usage() + cbuf.capacity() * sizeof(double) +
           sbuf.capacity() * sizeof(int);
  bytes += wsum.capacity() * sizeof(double) + bpairs.capacity() * sizeof(int);    // wallrho extrapolate
  bytes += (tforce.capacity() + vsave.capacity()) * sizeof(double);    // transport (its du: the fix's)
  return bytes;
}
