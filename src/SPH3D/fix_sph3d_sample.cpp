/* SPH3D: fix sph3d/sample. With a time step that changes every step
   (fix sph3d/dt), "every N steps" is not "every T seconds". After each step's
   time step is chosen (end_of_step, after fix sph3d/dt), this fix looks at the
   next sample time t_k = start + k T:
     remaining r = t_k - t;  r <= dt      -> the next step is r (it lands on t_k)
                             dt < r < 2dt -> the next step is r/2 (two equal steps,
                                             never a sliver)
   and when the coming step lands on t_k it schedules the listed dumps and
   thermo for that step (and the computes they use), through LAMMPS's own
   output schedule. With a fixed timestep the shortened step is undone
   afterwards. Its scalar is 1 on a step that is a sample time, so variables,
   fix print and fix ave/time can test it too. */

#include "fix_sph3d_sample.h"
#include "sph3d_args.h"

#include "comm.h"
#include "compute.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "variable.h"
#include "output.h"
#include "sph3d_timestep.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixSPH3DSample::FixSPH3DSample(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), interval(0.0), start(0.0), thermo_flag(0), has_dt_fix(0), dt_user(0.0),
    shortened(0), sample_step(-1), last_sample_step(-1), restore_after(-1), nsamples(0), next_time(0.0),
    fp(nullptr), last_written(-1.0e300)
{
  if (narg < 4) error->all(FLERR, "fix sph3d/sample: expected fix ID group sph3d/sample T [keyword ...]");
  interval = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(interval > 0.0)) error->all(FLERR, "fix sph3d/sample: interval T must be > 0, got {}", arg[3]);
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "start") {
      if (iarg + 2 > narg) error->all(FLERR, "fix sph3d/sample: keyword 'start' needs a value");
      start = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(start >= 0.0)) error->all(FLERR, "fix sph3d/sample: start must be >= 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "thermo") {
      if (iarg + 2 > narg) error->all(FLERR, "fix sph3d/sample: keyword 'thermo' needs yes or no");
      thermo_flag = 1 - SPH3D::word_choice(error, "fix sph3d/sample", key, arg[iarg + 1], {"yes", "no"});
      iarg += 2;
    } else if (key == "file") {
      if (iarg + 3 > narg) error->all(FLERR, "fix sph3d/sample: keyword 'file' needs a name and values");
      filename = arg[iarg + 1];
      iarg += 2;
      while (iarg < narg && (utils::strmatch(arg[iarg], "^c_") || utils::strmatch(arg[iarg], "^f_") ||
                             utils::strmatch(arg[iarg], "^v_")))
        values.emplace_back(arg[iarg++]);
      if (values.empty())
        error->all(FLERR, "fix sph3d/sample: 'file' needs values (c_ID, c_ID[i], f_ID, f_ID[i] or v_name)");
    } else if (key == "dump") {
      iarg++;
      while (iarg < narg && strcmp(arg[iarg], "start") != 0 && strcmp(arg[iarg], "thermo") != 0 &&
             strcmp(arg[iarg], "dump") != 0 && strcmp(arg[iarg], "file") != 0)
        dump_ids.emplace_back(arg[iarg++]);
      if (dump_ids.empty()) error->all(FLERR, "fix sph3d/sample: keyword 'dump' needs at least one dump ID");
    } else {
      error->all(FLERR, "fix sph3d/sample: unknown keyword '{}'", key);
    }
  }
  if (!filename.empty() && comm->me == 0) {
    fp = fopen(filename.c_str(), "w");
    if (!fp) error->one(FLERR, "fix sph3d/sample: cannot open file {}", filename);
    fprintf(fp, "# fix %s sph3d/sample: values at the physical times %g + k %g\n# time", id, start, interval);
    for (const auto &v : values) fprintf(fp, " %s", v.c_str());
    fprintf(fp, "\n");
    fflush(fp);
  }
  scalar_flag = vector_flag = global_freq = 1;    // a global scalar and 3-vector, every step
  size_vector = 3;
  extscalar = extvector = 0;
}

/* ---------------------------------------------------------------------- */

FixSPH3DSample::~FixSPH3DSample()
{
  if (fp) fclose(fp);
}

/* ----------------------------------------------------------------------
   one line of the time-series file: time and the values, now
------------------------------------------------------------------------- */

void FixSPH3DSample::write_values()
{
  if (values.empty()) return;
  const double now = SPH3D::current_time(lmp);
  if (now == last_written) return;
  last_written = now;
  std::vector<double> row;
  for (const auto &name : values) {
    if (name[0] == 'v') {
      const int ivar = input->variable->find(name.c_str() + 2);
      if (ivar < 0) error->all(FLERR, "fix sph3d/sample: no variable {}", name.substr(2));
      row.push_back(input->variable->compute_equal(ivar));
      continue;
    }
    std::string cid = name.substr(2);
    int index = 0;
    const size_t b = cid.find('[');
    if (b != std::string::npos) {
      index = utils::inumeric(FLERR, cid.substr(b + 1, cid.size() - b - 2).c_str(), false, lmp);
      cid = cid.substr(0, b);
    }
    if (name[0] == 'f') {    // a fix's global scalar or vector, at this step
      const int ifix = modify->find_fix(cid);
      if (ifix < 0) error->all(FLERR, "fix sph3d/sample: no fix {}", cid);
      Fix *f = modify->fix[ifix];
      if (!f->scalar_flag && !f->vector_flag)
        error->all(FLERR, "fix sph3d/sample: fix {} has no global scalar or vector", cid);
      if (update->ntimestep % f->global_freq)
        error->all(FLERR, "fix sph3d/sample: fix {} gives its values every {} steps, not at step {}", cid,
                   f->global_freq, update->ntimestep);
      if (index == 0 && f->scalar_flag) row.push_back(f->compute_scalar());
      else if (!f->vector_flag) error->all(FLERR, "fix sph3d/sample: fix {} has no global vector", cid);
      else if (index > f->size_vector) error->all(FLERR, "fix sph3d/sample: {} has no element {}", cid, index);
      else if (index) row.push_back(f->compute_vector(index - 1));
      else for (int k = 0; k < f->size_vector; k++) row.push_back(f->compute_vector(k));
      continue;
    }
    const int ic = modify->find_compute(cid);
    if (ic < 0) error->all(FLERR, "fix sph3d/sample: no compute {}", cid);
    Compute *c = modify->compute[ic];
    if (index == 0 && c->scalar_flag) {
      if (c->invoked_scalar != update->ntimestep) c->compute_scalar();
      row.push_back(c->scalar);
    } else if (c->vector_flag) {
      if (c->invoked_vector != update->ntimestep) c->compute_vector();
      if (index > c->size_vector) error->all(FLERR, "fix sph3d/sample: {} has no element {}", cid, index);
      if (index) row.push_back(c->vector[index - 1]);
      else for (int k = 0; k < c->size_vector; k++) row.push_back(c->vector[k]);
    } else {
      error->all(FLERR, "fix sph3d/sample: compute {} has no global scalar or vector", cid);
    }
  }
  if (fp) {
    fprintf(fp, "%.10g", now);
    for (double x : row) fprintf(fp, " %.10g", x);
    fprintf(fp, "\n");
    fflush(fp);
  }
}

/* ---------------------------------------------------------------------- */

int FixSPH3DSample::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DSample::init()
{
  dump_index.clear();
  for (const auto &id : dump_ids) {
    const int k = output->find_dump(id.c_str());
    if (k < 0) error->all(FLERR, "fix sph3d/sample: no dump with ID {}", id);
    dump_index.push_back(k);
  }
  has_dt_fix = 0;
  for (int i = 0; i < modify->nfix; i++) {
    if (strcmp(modify->fix[i]->style, "sph3d/dt") != 0) continue;
    if (modify->fix[i] == this) break;
    has_dt_fix = 1;
  }
  for (int i = modify->find_fix(id) + 1; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "sph3d/dt") == 0)
      error->all(FLERR, "fix sph3d/sample {} must be defined after fix sph3d/dt {}", id, modify->fix[i]->id);
  // with a fixed step that the sampling times fall on (start and interval whole numbers of steps) no
  // step is shortened, so fix move (which refuses a changing step) may move walls; else refused
  const double dt = update->dt;
  auto whole = [dt](double t) { return std::fabs(t / dt - std::round(t / dt)) <= 1.0e-9 * std::max(1.0, t / dt); };
  if (has_dt_fix || !whole(interval) || !whole(start)) {
    const std::string why = has_dt_fix ? std::string("shortens steps to land on the sampling times (after fix sph3d/dt)")
                                       : fmt::format("shortens steps to land on the sampling times ({} s from {} s is "
                                                     "not a whole number of steps of {} s)", interval, start, dt);
    SPH3D::refuse_fix_move(lmp, "fix sph3d/sample", why.c_str());
  }
  dt_user = update->dt;
  shortened = 0;
  sample_step = -1;
  restore.clear();
}

/* ---------------------------------------------------------------------- */

double FixSPH3DSample::next_sample_after(double t) const
{
  // smallest start + k T later than t by more than round-off
  const double eps = 1.0e-9 * interval;
  double k = std::ceil((t - start) / interval - 1.0e-9);
  if (k < 0.0) k = 0.0;
  double tk = start + k * interval;
  if (tk - t <= eps) tk += interval;
  return tk;
}

/* ---------------------------------------------------------------------- */

void FixSPH3DSample::setup(int /*vflag*/)
{
  const double t = SPH3D::current_time(lmp);
  const double k = std::round((t - start) / interval);
  const bool on = (k >= 0.0) && std::fabs(t - start - k * interval) <= 1.0e-9 * interval;
  last_sample_step = on ? update->ntimestep : -1;
  nsamples = on ? 1 : 0;
  restore.clear();
  if (on) write_values();
  plan();
}

/* ---------------------------------------------------------------------- */

void FixSPH3DSample::end_of_step()
{
  const bigint step = update->ntimestep;
  if (step == sample_step) {
    last_sample_step = step;
    nsamples++;
    write_values();
  }
  // a dump moved forward for the last sample goes back to its own schedule
  // (Output::write advanced it from the sample step, which comes after this)
  if (!restore.empty() && step > restore_after) {
    for (const auto &r : restore)
      if (r.second > step) output->next_dump[r.first] = r.second;
    restore.clear();
    output->next_dump_any = output->next_dump[0];
    for (int k = 1; k < output->ndump; k++) output->next_dump_any = MIN(output->next_dump_any, output->next_dump[k]);
    output->next = MIN(output->next, output->next_dump_any);
  }
  plan();
}

/* ----------------------------------------------------------------------
   choose the next step so that a sample time is hit, and schedule output
------------------------------------------------------------------------- */

void FixSPH3DSample::plan()
{
  const bigint step = update->ntimestep;
  // the step the integrator would take next, before this fix shortens it
  if (!has_dt_fix && !shortened) dt_user = update->dt;
  const double dt = has_dt_fix ? update->dt : dt_user;

  const double t = SPH3D::current_time(lmp);
  next_time = next_sample_after(t);
  const double r = next_time - t;
  double dt_next = dt;
  sample_step = -1;
  // a sample one step away within round-off of the step (1e-9) keeps the step as it is: a fixed step
  // that the sampling times fall on is never changed (fix move, init)
  if (r <= dt * (1.0 + 1.0e-9)) {
    dt_next = (r >= dt * (1.0 - 1.0e-9)) ? dt : r;
    sample_step = step + 1;
  } else if (r < 2.0 * dt * (1.0 - 1.0e-9)) {
    dt_next = 0.5 * r;
  }
  shortened = (dt_next != dt);
  SPH3D::set_timestep(lmp, dt_next);

  if (sample_step < 0) return;
  // put the coming step on LAMMPS's output schedule
  bool any = false;
  for (int k : dump_index) {
    if (output->next_dump[k] > sample_step) {
      if (restore.empty() || restore_after != sample_step) restore.emplace_back(k, output->next_dump[k]);
      output->next_dump[k] = sample_step;
      any = true;
    }
  }
  if (any) {
    output->next_dump_any = MIN(output->next_dump_any, sample_step);
    restore_after = sample_step;
  }
  if (thermo_flag && output->next_thermo > sample_step) {
    output->next_thermo = sample_step;
    any = true;
  }
  if (any) {
    output->next = MIN(output->next, sample_step);
    modify->addstep_compute(sample_step);
  }
}

/* ---------------------------------------------------------------------- */

double FixSPH3DSample::compute_scalar()
{
  return (update->ntimestep == last_sample_step) ? 1.0 : 0.0;
}

/* vector: 1 on a sample step, 2 next sample time, 3 samples reached so far */
double FixSPH3DSample::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  if (n == 1) return next_time;
  return (double) nsamples;
}
