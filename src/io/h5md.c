/* SPDX-License-Identifier: GPL-3.0-or-later */
/* h5md.c: HDF5 output laid out after H5MD 1.1 (the I/O ring, src/io/, is the only one that
 * includes hdf5.h). Particle frames of every species go to /particles/<species>/{position,velocity}/{step,time,value}
 * in chunked, extendable datasets; observers' results to /observables/<name>/; provenance
 * to /parameters. An XDMF version 2 side file lets ParaView read the particles. */
#include "bilayer_io.h"
#include "io_internal.h"
#include "observer.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

typedef struct {
  hid_t group;
  size_t count; /* particles of the species when the file was opened */
  hsize_t frames;
} species_out;

struct bl_output {
  bl_sim *sim;
  char path[1024];
  hid_t file;
  species_out *sp;
  int nsp;
  double interval, flush, next_frame, last_flush_wall;
  double *buf;
  char started[32];
  /* A resumed run's output before its checkpoint is restored (bl_output_reopen): nothing is
   * written, the attributes given meanwhile are kept here, and bl_output_resume_commit cuts the
   * frames and writes them; a resume refused before that leaves the file as it was. */
  int pending;
  uint64_t resume_step;
  char *held_key[8], *held_value[8];
  int nheld;
};

static double wall(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void now_iso(char *out, size_t len) {
  time_t t = time(NULL);
  struct tm tm;
  gmtime_r(&t, &tm);
  strftime(out, len, "%Y-%m-%dT%H:%M:%SZ", &tm);
}

static void attr_doubles(hid_t obj, const char *name, const double *v, hsize_t n) {
  hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  hid_t a = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, v);
  H5Aclose(a), H5Sclose(space);
}

static void attr_ints(hid_t obj, const char *name, const int *v, hsize_t n) {
  hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  hid_t a = H5Acreate2(obj, name, H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT, v);
  H5Aclose(a), H5Sclose(space);
}

/* An extendable dataset of rank 1 to 3 whose first dimension grows. */
static hid_t extendable(hid_t parent, const char *name, int rank, const hsize_t *inner,
                        hid_t type) {
  hsize_t dims[3] = {0, 0, 0}, maxd[3] = {H5S_UNLIMITED, 0, 0}, chunk[3] = {64, 0, 0};
  for (int k = 1; k < rank; k++) dims[k] = maxd[k] = chunk[k] = inner[k - 1];
  if (rank > 1) chunk[0] = 1;
  hid_t space = H5Screate_simple(rank, dims, maxd), plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, rank, chunk);
  hid_t d = H5Dcreate2(parent, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist), H5Sclose(space);
  return d;
}

/* Appends one row (of inner size) to an extendable dataset. */
static herr_t append(hid_t parent, const char *name, int rank, const hsize_t *inner, hsize_t row,
                     hid_t type, const void *data) {
  hid_t d = H5Dopen2(parent, name, H5P_DEFAULT);
  hsize_t dims[3] = {row + 1, 0, 0}, start[3] = {row, 0, 0}, count[3] = {1, 0, 0};
  for (int k = 1; k < rank; k++) dims[k] = count[k] = inner[k - 1];
  herr_t st = H5Dset_extent(d, dims);
  hid_t fs = H5Dget_space(d), ms = H5Screate_simple(rank, count, NULL);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
  if (st >= 0) st = H5Dwrite(d, type, ms, fs, H5P_DEFAULT, data);
  H5Sclose(ms), H5Sclose(fs), H5Dclose(d);
  return st;
}

static void time_series_group(hid_t parent, const char *name, size_t n) {
  hid_t g = H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hsize_t inner[2] = {n, 3};
  H5Dclose(extendable(g, "step", 1, NULL, H5T_NATIVE_LLONG));
  H5Dclose(extendable(g, "time", 1, NULL, H5T_NATIVE_DOUBLE));
  H5Dclose(extendable(g, "value", 3, inner, H5T_NATIVE_DOUBLE));
  H5Gclose(g);
}

static void write_h5md_header(bl_output *o) {
  hid_t h = H5Gcreate2(o->file, "h5md", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int version[2] = {1, 1};
  attr_ints(h, "version", version, 2);
  hid_t a = H5Gcreate2(h, "author", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bl_h5_attr_text(a, "name", "bilayer user");
  H5Gclose(a);
  hid_t c = H5Gcreate2(h, "creator", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bl_h5_attr_text(c, "name", "bilayer"), bl_h5_attr_text(c, "version", BL_VERSION);
  H5Gclose(c), H5Gclose(h);
}

/* A fixed-size rank-1 dataset of n values, written once. */
static herr_t fixed(hid_t g, const char *name, hid_t type, hsize_t n, const void *data) {
  hid_t space = H5Screate_simple(1, &n, NULL);
  hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = d < 0 ? -1 : H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (d >= 0) H5Dclose(d);
  H5Sclose(space);
  return st;
}

/* The time-independent per-particle data of species s as H5MD datasets beside position/: id
 * (the 1-based particle index of Lua and the observables), species (1-based index), mass and
 * radius. Readers that cannot reach HDF5 attributes (XDMF, hence ParaView) read these; files of
 * earlier versions lack them and get them when continued. */
static bl_status particle_data(bl_output *o, int s, hid_t g) {
  const bl_particles *p = &o->sim->p;
  size_t n = o->sp[s].count, k = 0;
  long long *id = malloc((n + 1) * sizeof *id);
  int *species = malloc((n + 1) * sizeof *species);
  double *mass = malloc((n + 1) * sizeof *mass), *radius = malloc((n + 1) * sizeof *radius);
  herr_t e = id && species && mass && radius ? 0 : -1;
  BL_FOR_IDS(p, q, i) /* (in id order, as the frames) */
  if (e >= 0 && k < n && p->species[i] == s)
    id[k] = (long long)q + 1, species[k] = s + 1, mass[k] = o->sim->species[s].mass,
    radius[k++] = bl_radius(p, i);
  static const char *const names[4] = {"id", "species", "mass", "radius"};
  const hid_t types[4] = {H5T_NATIVE_LLONG, H5T_NATIVE_INT, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE};
  const void *data[4] = {id, species, mass, radius};
  for (int q = 0; e >= 0 && q < 4; q++)
    if (H5Lexists(g, names[q], H5P_DEFAULT) <= 0) e = fixed(g, names[q], types[q], n, data[q]);
  free(id), free(species), free(mass), free(radius);
  if (e < 0)
    return bl_fail(o->sim, BL_EIO, "output: writing the particles' data to '%s' failed", o->path);
  return BL_OK;
}

static bl_status open_species(bl_output *o) {
  bl_sim *sim = o->sim;
  hid_t parts = H5Gcreate2(o->file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  o->nsp = sim->nspecies;
  o->sp = calloc((size_t)o->nsp + 1, sizeof *o->sp);
  if (!o->sp) return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (int s = 0; s < o->nsp; s++) {
    size_t n = 0;
    for (size_t i = 0; i < sim->p.n; i++) n += sim->p.species[i] == s;
    hid_t g = H5Gcreate2(parts, sim->species[s].name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    attr_doubles(g, "mass", &sim->species[s].mass, 1);
    attr_doubles(g, "radius", &sim->species[s].radius, 1);
    hid_t box = H5Gcreate2(g, "box", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int dim = 3;
    attr_ints(box, "dimension", &dim, 1);
    hsize_t three = 3;
    hid_t type = H5Tcopy(H5T_C_S1), space = H5Screate_simple(1, &three, NULL);
    H5Tset_size(type, 9);
    const char bnd[3][9] = {"periodic", "periodic", "none"};
    hid_t at = H5Acreate2(box, "boundary", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(at, type, bnd);
    H5Aclose(at), H5Sclose(space), H5Tclose(type);
    double edges[3] = {sim->cfg.lx, sim->cfg.ly, 0}; /* z is open: its edge is not used */
    hid_t es = H5Screate_simple(1, &three, NULL);
    hid_t ed =
        H5Dcreate2(box, "edges", H5T_NATIVE_DOUBLE, es, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ed, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, edges);
    H5Dclose(ed), H5Sclose(es), H5Gclose(box);
    time_series_group(g, "position", n);
    time_series_group(g, "velocity", n);
    time_series_group(g, "spin", n); /* angular velocity: with these, the full state */
    o->sp[s] = (species_out){g, n, 0};
    if (particle_data(o, s, g) != BL_OK) return H5Gclose(parts), BL_EIO;
  }
  H5Gclose(parts);
  return BL_OK;
}

/* Puts the file's groups and datasets on disk: without it, HDF5 writes its superblock and
 * object headers at the first flush, and a run killed before that (10 s of wall time with the
 * default `flush`) leaves a file that nothing can open. */
static bl_status flush_structure(bl_output *o) {
  if (H5Fflush(o->file, H5F_SCOPE_GLOBAL) >= 0) return BL_OK;
  return bl_fail(o->sim, BL_EIO, "output: flushing '%s' failed", o->path);
}

static bl_status output_tick(void *user, bl_sim *sim);
static void output_close_hook(void *user);

/* The engine reaches the output through a hook: frames after steps, the end at bl_sim_free. */
static bl_status install(bl_output *o) {
  bl_status st = bl_sim_add_hook(o->sim, (bl_hook){output_tick, output_close_hook, o});
  if (st != BL_OK) {
    H5Fclose(o->file);
    free(o->buf), free(o->sp), free(o);
    return st;
  }
  return flush_structure(o);
}

/* ParaView's side file of output `path` (legacy: the XDMF 2 one). */
static void side_path(const char *path, int legacy, char *out, size_t cap) {
  size_t len = strlen(path);
  if (len > 3 && !strcmp(path + len - 3, ".h5")) len -= 3;
  snprintf(out, cap, "%.*s%s", (int)len, path, legacy ? ".xdmf2.xmf" : ".xmf");
}

/* The side files made (empty: each flush writes them) when the output is, so that a name the
 * .h5 fits but not their longer suffixes is refused at once, not at the first flush. */
static bl_status make_side_files(bl_sim *sim, const char *path) {
  char side[2][1100];
  for (int legacy = 0; legacy < 2; legacy++) {
    side_path(path, legacy, side[legacy], sizeof side[legacy]);
    FILE *f = fopen(side[legacy], "w");
    if (!f) {
      const int why = errno;
      if (legacy) remove(side[0]);
      return bl_fail(sim, BL_EIO, "output: cannot create ParaView's side file '%s': %s",
                     side[legacy], strerror(why));
    }
    fclose(f);
  }
  return BL_OK;
}

bl_status bl_output_open(bl_sim *sim, const char *path, int overwrite, double interval,
                         double flush, bl_output **out) {
  *out = NULL;
  if (bl_sim_output(sim)) return bl_fail(sim, BL_EINVAL, "output: this simulation has one already");
  if (!(interval > 0) || !(flush > 0))
    return bl_fail(sim, BL_EINVAL, "output: interval and flush must be positive");
  FILE *probe = fopen(path, "r");
  if (probe) {
    fclose(probe);
    if (!overwrite)
      return bl_fail(sim, BL_EIO,
                     "output: '%s' exists; remove it, choose another file, or pass "
                     "overwrite = true",
                     path);
  }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors come back as status codes */
  bl_output *o = calloc(1, sizeof *o);
  if (!o) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->sim = sim;
  snprintf(o->path, sizeof o->path, "%s", path);
  errno = 0;
  o->file = bl_h5_create(path, 0);
  if (o->file < 0) {
    const int why = errno;
    free(o);
    return bl_fail(sim, BL_EIO, "output: cannot create '%s'%s%s", path, why ? ": " : "",
                   why ? strerror(why) : "");
  }
  if (make_side_files(sim, path) != BL_OK) { /* (nothing left on disk) */
    H5Fclose(o->file), remove(path), free(o);
    return BL_EIO;
  }
  o->interval = interval, o->flush = flush, o->next_frame = sim->time;
  o->last_flush_wall = wall();
  o->buf = malloc(3 * (sim->p.n + 1) * sizeof *o->buf);
  write_h5md_header(o);
  now_iso(o->started, sizeof o->started);
  hid_t par = bl_h5_group_dense(o->file, "parameters"); /* (the scenario's text: any size) */
  bl_h5_attr_text(par, "program_version", BL_VERSION);
  bl_h5_attr_text(par, "start_time", o->started);
  double seed = (double)sim->cfg.seed, dt = sim->cfg.dt, g = sim->cfg.gravity;
  attr_doubles(par, "seed", &seed, 1), attr_doubles(par, "dt", &dt, 1);
  attr_doubles(par, "gravity", &g, 1);
  H5Gclose(par);
  H5Gclose(H5Gcreate2(o->file, "observables", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  bl_status st = o->buf ? open_species(o) : bl_fail(sim, BL_ENOMEM, "out of memory");
  if (st != BL_OK) {
    for (int s = 0; o->sp && s < o->nsp; s++)
      if (o->sp[s].group > 0) H5Gclose(o->sp[s].group);
    H5Fclose(o->file);
    free(o->buf), free(o->sp), free(o);
    return st;
  }
  *out = o;
  return install(o);
}

/* Frames of one time series group beyond `step` are cut off; returns the frames kept. */
static hsize_t cut_frames(hid_t g, uint64_t step) {
  hid_t d = H5Dopen2(g, "step", H5P_DEFAULT);
  if (d < 0) return 0;
  hid_t sp = H5Dget_space(d);
  hssize_t n = H5Sget_simple_extent_npoints(sp);
  H5Sclose(sp);
  long long *steps = malloc((size_t)(n > 0 ? n : 1) * sizeof *steps);
  hsize_t keep = 0;
  if (steps && n > 0 && H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps) >= 0)
    while (keep < (hsize_t)n && steps[keep] <= (long long)step) keep++;
  free(steps);
  H5Dclose(d);
  static const char *const names[3] = {"step", "time", "value"};
  for (int k = 0; k < 3; k++) {
    hid_t ds = H5Dopen2(g, names[k], H5P_DEFAULT);
    if (ds < 0) continue;
    hid_t fs = H5Dget_space(ds);
    hsize_t dims[3] = {0, 0, 0};
    H5Sget_simple_extent_dims(fs, dims, NULL);
    dims[0] = keep;
    H5Dset_extent(ds, dims);
    H5Sclose(fs), H5Dclose(ds);
  }
  return keep;
}

/* Opens the existing output read-write, its species' groups and their frames up to `step`
 * (those after it cut off: they come again); 0 where the file is not this run's output. */
static int continue_file(bl_output *o, uint64_t step) {
  bl_sim *sim = o->sim;
  o->file = H5Fopen(o->path, H5F_ACC_RDWR, H5P_DEFAULT);
  o->nsp = sim->nspecies;
  o->sp = calloc((size_t)o->nsp + 1, sizeof *o->sp);
  o->buf = malloc(3 * (sim->p.n + 1) * sizeof *o->buf);
  hid_t parts = o->file >= 0 ? H5Gopen2(o->file, "particles", H5P_DEFAULT) : -1;
  int ok = parts >= 0 && o->sp && o->buf;
  for (int s = 0; ok && s < o->nsp; s++) {
    size_t n = 0;
    for (size_t i = 0; i < sim->p.n; i++) n += sim->p.species[i] == s;
    hid_t g = H5Gopen2(parts, sim->species[s].name, H5P_DEFAULT);
    if (g < 0) {
      ok = 0;
      break;
    }
    hsize_t frames = 0;
    static const char *const groups[3] = {"position", "velocity", "spin"};
    for (int q = 0; q < 3; q++) {
      hid_t tg = H5Gopen2(g, groups[q], H5P_DEFAULT);
      if (tg < 0) {
        ok = 0;
        continue;
      }
      frames = cut_frames(tg, step);
      H5Gclose(tg);
    }
    o->sp[s] = (species_out){g, n, frames};
    ok = ok && particle_data(o, s, g) == BL_OK;
  }
  if (parts >= 0) H5Gclose(parts);
  if (!ok) {
    for (int s = 0; o->sp && s < o->nsp; s++)
      if (o->sp[s].group > 0) H5Gclose(o->sp[s].group);
    if (o->file >= 0) H5Fclose(o->file);
    free(o->buf), free(o->sp);
    o->file = -1, o->sp = NULL, o->buf = NULL, o->nsp = 0;
  }
  return ok;
}

/* Whether path is an output that this run could continue: its species' groups there, each
 * with its time series and as many particles (read only: nothing is changed). */
static int continuable(const bl_sim *sim, const char *path) {
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t parts = f >= 0 ? H5Gopen2(f, "particles", H5P_DEFAULT) : -1;
  int ok = parts >= 0;
  for (int s = 0; ok && s < sim->nspecies; s++) {
    char name[3 * BL_NAME_MAX];
    snprintf(name, sizeof name, "%s/position/step", sim->species[s].name);
    ok = H5Lexists(parts, sim->species[s].name, H5P_DEFAULT) > 0 &&
         H5Lexists(parts, name, H5P_DEFAULT) > 0;
    snprintf(name, sizeof name, "%s/position/value", sim->species[s].name);
    hid_t d = ok ? H5Dopen2(parts, name, H5P_DEFAULT) : -1, sp = d >= 0 ? H5Dget_space(d) : -1;
    hsize_t dims[3] = {0, 0, 0};
    size_t n = 0;
    for (size_t i = 0; i < sim->p.n; i++) n += sim->p.species[i] == s;
    ok = sp >= 0 && H5Sget_simple_extent_ndims(sp) == 3 &&
         H5Sget_simple_extent_dims(sp, dims, NULL) == 3 && dims[1] == n;
    if (sp >= 0) H5Sclose(sp);
    if (d >= 0) H5Dclose(d);
  }
  if (parts >= 0) H5Gclose(parts);
  if (f >= 0) H5Fclose(f);
  return ok;
}

static bl_status not_this_run(bl_sim *sim, const char *path) {
  return bl_fail(sim, BL_EIO,
                 "resume: the output '%s' holds another scene than this one (other parameters, "
                 "or another run's file of that name?): left as it is",
                 path);
}

bl_status bl_output_reopen(bl_sim *sim, const char *path, uint64_t step, double interval,
                           double flush, bl_output **out) {
  *out = NULL;
  FILE *probe = fopen(path, "r");
  if (!probe) /* (a new file would hold the frames from the checkpoint on, apart from the rest) */
    return bl_fail(sim, BL_EIO, "resume: the output '%s' to continue is not here", path);
  fclose(probe);
  if (bl_sim_output(sim)) return bl_fail(sim, BL_EINVAL, "output: this simulation has one already");
  if (!(interval > 0) || !(flush > 0))
    return bl_fail(sim, BL_EINVAL, "output: interval and flush must be positive");
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (!continuable(sim, path)) return not_this_run(sim, path);
  bl_output *o = calloc(1, sizeof *o);
  if (!o) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->sim = sim;
  snprintf(o->path, sizeof o->path, "%s", path);
  o->file = -1, o->pending = 1, o->resume_step = step;
  o->interval = interval, o->flush = flush, o->next_frame = sim->time;
  o->last_flush_wall = wall();
  now_iso(o->started, sizeof o->started);
  bl_status st = bl_sim_add_hook(sim, (bl_hook){output_tick, output_close_hook, o});
  if (st != BL_OK)
    free(o);
  else
    *out = o;
  return st;
}

bl_status bl_output_resume_commit(bl_output *o) {
  if (!o->pending) return BL_OK;
  if (!continue_file(o, o->resume_step)) return not_this_run(o->sim, o->path);
  o->pending = 0;
  for (int k = 0; k < o->nheld; k++) {
    bl_output_attr(o, o->held_key[k], o->held_value[k]);
    free(o->held_key[k]), free(o->held_value[k]);
  }
  o->nheld = 0;
  return flush_structure(o); /* (the frames cut off are gone from the file now) */
}

bl_output *bl_sim_output(const bl_sim *sim) { return bl_sim_hook_user(sim, output_tick); }
double bl_output_next_frame(const bl_output *o) { return o->next_frame; }
void bl_output_set_next_frame(bl_output *o, double t) { o->next_frame = t; }

bl_status bl_output_attr(bl_output *o, const char *key, const char *value) {
  if (o->pending) { /* (kept for bl_output_resume_commit, the last value of a key winning) */
    int k = 0;
    while (k < o->nheld && strcmp(o->held_key[k], key)) k++;
    if (k == 8) return bl_fail(o->sim, BL_EINVAL, "output: too many attributes before a resume");
    char *v = strdup(value), *name = k < o->nheld ? o->held_key[k] : strdup(key);
    if (!v || !name) return free(v), bl_fail(o->sim, BL_ENOMEM, "out of memory");
    if (k < o->nheld) free(o->held_value[k]);
    o->held_key[k] = name, o->held_value[k] = v;
    if (k == o->nheld) o->nheld++;
    return BL_OK;
  }
  hid_t par = H5Gopen2(o->file, "parameters", H5P_DEFAULT);
  bl_h5_attr_text(par, key, value);
  H5Gclose(par);
  return BL_OK;
}

static bl_status write_frame(bl_output *o) {
  bl_sim *sim = o->sim;
  const bl_particles *p = &sim->p;
  long long step = (long long)sim->step;
  for (int s = 0; s < o->nsp; s++) {
    species_out *so = &o->sp[s];
    hsize_t inner[2] = {so->count, 3};
    const double *cols[3][3] = {{p->x, p->y, p->z}, {p->vx, p->vy, p->vz}, {p->wx, p->wy, p->wz}};
    static const char *const groups[3] = {"position", "velocity", "spin"};
    for (int q = 0; q < 3; q++) {
      size_t k = 0;
      BL_FOR_IDS(p, id, i) /* (in id order, whatever the storage order) */
      if (k < so->count && p->species[i] == s)
        for (int c = 0; c < 3; c++) o->buf[3 * k + c] = cols[q][c][i], c == 2 ? k++ : 0;
      hid_t g = H5Gopen2(so->group, groups[q], H5P_DEFAULT);
      herr_t e = append(g, "value", 3, inner, so->frames, H5T_NATIVE_DOUBLE, o->buf);
      e |= append(g, "time", 1, NULL, so->frames, H5T_NATIVE_DOUBLE, &sim->time);
      e |= append(g, "step", 1, NULL, so->frames, H5T_NATIVE_LLONG, &step);
      H5Gclose(g);
      if (e < 0) return bl_fail(sim, BL_EIO, "output: writing a frame to '%s' failed", o->path);
    }
    so->frames++;
  }
  return BL_OK;
}

/* A dataset of the observer's result, replaced at each flush (results grow). */
static void write_array(hid_t g, const bl_array *a) {
  if (H5Lexists(g, a->name, H5P_DEFAULT) > 0) H5Ldelete(g, a->name, H5P_DEFAULT);
  hsize_t n = a->len;
  hid_t space = H5Screate_simple(1, &n, NULL);
  hid_t d = H5Dcreate2(g, a->name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (n) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a->data);
  H5Dclose(d), H5Sclose(space);
}

static void group_name(const bl_sim *sim, int k, char *out, size_t len) {
  const bl_observer *o = sim->observers[k];
  int s = o->species, same = 0;
  for (int q = 0; q < k; q++)
    same += sim->observers[q]->type == o->type && sim->observers[q]->species == s;
  snprintf(out, len, "%s%s%s", o->type->name, s >= 0 ? "_" : "",
           s >= 0 ? sim->species[s].name : "");
  if (same) snprintf(out + strlen(out), len - strlen(out), "_%d", same + 1);
}

static void write_observers(bl_output *o) {
  bl_sim *sim = o->sim;
  hid_t obs = H5Gopen2(o->file, "observables", H5P_DEFAULT);
  for (int k = 0; k < sim->nobservers; k++) {
    if (sim->observers[k]->type == &bl_obs_function) continue;
    char name[128];
    group_name(sim, k, name, sizeof name);
    hid_t g = H5Lexists(obs, name, H5P_DEFAULT) > 0
                  ? H5Gopen2(obs, name, H5P_DEFAULT)
                  : H5Gcreate2(obs, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    bl_result r;
    bl_observer_result(sim->observers[k], &r);
    for (int a = 0; a < r.narrays; a++) {
      const char *sub = r.arrays[a].group;
      hid_t dst = !sub ? g
                  : H5Lexists(g, sub, H5P_DEFAULT) > 0
                      ? H5Gopen2(g, sub, H5P_DEFAULT)
                      : H5Gcreate2(g, sub, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      write_array(dst, &r.arrays[a]);
      if (dst != g) H5Gclose(dst);
    }
    for (int a = 0; a < r.nscalars; a++) attr_doubles(g, r.scalars[a].name, &r.scalars[a].value, 1);
    for (int a = 0; a < r.nattrs; a++) bl_h5_attr_text(g, r.attrs[a].name, r.attrs[a].value);
    bl_h5_attr_text(g, "observer", sim->observers[k]->type->name);
    H5Gclose(g);
    bl_result_free(&r); /* out of memory (r.failed): what fitted is written */
  }
  H5Gclose(obs);
}

/* One frame's slice of a [frames, n, 3] dataset, or a whole [n] dataset (frames == 0), as an
 * XDMF DataItem. ParaView has two readers that agree on no slicing syntax: its default Xdmf3
 * reader follows the `file:/path|start:stride:count:dims` form of Xdmf3 and not the HyperSlab
 * item, the legacy "XDMF Reader" the HyperSlab item and not the other. */
static void xdmf_item(FILE *f, int legacy, const char *base, const char *path, hsize_t t,
                      hsize_t frames, size_t n, int width, const char *type, int precision) {
  char dims[48];
  if (width > 1)
    snprintf(dims, sizeof dims, "%zu %d", n, width);
  else
    snprintf(dims, sizeof dims, "%zu", n);
  const char *fmt = "NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\"";
  if (!frames) {
    fprintf(f, "     <DataItem Dimensions=\"%s\" ", dims);
    fprintf(f, fmt, type, precision);
    fprintf(f, ">%s:%s</DataItem>\n", base, path);
  } else if (legacy) {
    fprintf(f,
            "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"%s\" Type=\"HyperSlab\">\n"
            "      <DataItem Dimensions=\"3 3\" Format=\"XML\">%llu 0 0 1 1 1 1 %zu %d</DataItem>\n"
            "      <DataItem Dimensions=\"%llu %zu %d\" ",
            dims, (unsigned long long)t, n, width, (unsigned long long)frames, n, width);
    fprintf(f, fmt, type, precision);
    fprintf(f, ">%s:%s</DataItem>\n     </DataItem>\n", base, path);
  } else {
    fprintf(f, "     <DataItem Dimensions=\"%s\" ", dims);
    fprintf(f, fmt, type, precision);
    fprintf(f, ">%s:%s|%llu 0 0:1 1 1:1 %zu %d:%llu %zu %d</DataItem>\n", base, path,
            (unsigned long long)t, n, width, (unsigned long long)frames, n, width);
  }
}

/* One species' frame t: points, velocity and spin, and its per-particle data. */
static void xdmf_frame(FILE *f, int legacy, const char *base, const char *name, hsize_t t,
                       hsize_t frames, size_t n, double time) {
  char path[160];
  fprintf(f, "   <Grid Name=\"%s\" GridType=\"Uniform\">\n    <Time Value=\"%.17g\"/>\n", name,
          time);
  fprintf(f, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\"/>\n", n);
  fprintf(f, "    <Geometry GeometryType=\"XYZ\">\n");
  snprintf(path, sizeof path, "/particles/%s/position/value", name);
  xdmf_item(f, legacy, base, path, t, frames, n, 3, "Float", 8);
  fprintf(f, "    </Geometry>\n");
  static const char *const vectors[2] = {"velocity", "spin"};
  for (int q = 0; q < 2; q++) {
    fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"Vector\" Center=\"Node\">\n",
            vectors[q]);
    snprintf(path, sizeof path, "/particles/%s/%s/value", name, vectors[q]);
    xdmf_item(f, legacy, base, path, t, frames, n, 3, "Float", 8);
    fprintf(f, "    </Attribute>\n");
  }
  static const struct {
    const char *name, *type;
    int precision;
  } scalars[4] = {
      {"id", "Int", 8}, {"species", "Int", 4}, {"mass", "Float", 8}, {"radius", "Float", 8}};
  for (int q = 0; q < 4; q++) {
    fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n",
            scalars[q].name);
    snprintf(path, sizeof path, "/particles/%s/%s", name, scalars[q].name);
    xdmf_item(f, legacy, base, path, 0, 0, n, 1, scalars[q].type, scalars[q].precision);
    fprintf(f, "    </Attribute>\n");
  }
  fprintf(f, "   </Grid>\n");
}

/* The frames' times of species s (the file holds them; the side file repeats them). */
static double *frame_times(const bl_output *o, int s) {
  double *times = malloc((o->sp[s].frames + 1) * sizeof *times);
  hid_t d = times ? H5Dopen2(o->sp[s].group, "position/time", H5P_DEFAULT) : -1;
  if (d < 0 || H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times) < 0)
    free(times), times = NULL;
  if (d >= 0) H5Dclose(d);
  return times;
}

/* An XDMF side file: one temporal collection of point clouds per species, with the particles'
 * velocity, spin, id, species, mass and radius, at the frames' times in seconds. Written to
 * PATH.xmf for ParaView's default (Xdmf3) reader, and to PATH.xdmf2.xmf for its legacy "XDMF
 * Reader". */
static bl_status write_xdmf(const bl_output *o, int legacy) {
  char path[1100];
  side_path(o->path, legacy, path, sizeof path);
  FILE *f = fopen(path, "w");
  if (!f) /* (a name the .h5 fits but not its side file's longer suffix, 255 bytes at most) */
    return bl_fail(o->sim, BL_EIO, "output: cannot write ParaView's side file '%s': %s", path,
                   strerror(errno));
  const char *base = strrchr(o->path, '/') ? strrchr(o->path, '/') + 1 : o->path;
  fprintf(f, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n");
  for (int s = 0; s < o->nsp; s++) {
    const species_out *so = &o->sp[s];
    const char *name = o->sim->species[s].name;
    double *times = frame_times(o, s);
    fprintf(f, "  <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name);
    for (hsize_t t = 0; times && t < so->frames; t++)
      xdmf_frame(f, legacy, base, name, t, so->frames, so->count, times[t]);
    fprintf(f, "  </Grid>\n");
    free(times);
  }
  fprintf(f, " </Domain>\n</Xdmf>\n");
  if (fclose(f) != 0)
    return bl_fail(o->sim, BL_EIO, "output: writing '%s' failed: %s", path, strerror(errno));
  return BL_OK;
}

bl_status bl_output_flush(bl_output *o) {
  if (o->pending) return BL_OK; /* (a resume not yet restored: the file as it was) */
  write_observers(o);
  char now[32];
  now_iso(now, sizeof now);
  bl_output_attr(o, "end_time", now);
  double t = o->sim->time;
  hid_t par = H5Gopen2(o->file, "parameters", H5P_DEFAULT);
  attr_doubles(par, "simulated_time", &t, 1);
  double f = bl_plate_frequency(o->sim); /* bilayer plot averages over one period */
  attr_doubles(par, "plate_frequency", &f, 1);
  H5Gclose(par);
  const bl_status side = write_xdmf(o, 0) == BL_OK ? write_xdmf(o, 1) : BL_EIO;
  o->last_flush_wall = wall();
  if (side != BL_OK) return side;
  if (H5Fflush(o->file, H5F_SCOPE_GLOBAL) < 0)
    return bl_fail(o->sim, BL_EIO, "output: flushing '%s' failed", o->path);
  return BL_OK;
}

static bl_status output_tick(void *user, bl_sim *sim) {
  bl_output *o = user;
  bl_status st = BL_OK;
  if (o->pending) return BL_OK;
  if (sim->time + 1e-6 * sim->cfg.dt >= o->next_frame) {
    size_t n = 0;
    for (int s = 0; s < o->nsp; s++) n += o->sp[s].count;
    if (n != sim->p.n || o->nsp != sim->nspecies)
      return bl_fail(sim, BL_EIO, "output: particles were added after the output was opened");
    st = write_frame(o);
    double now = sim->time + 1e-6 * sim->cfg.dt;
    /* shorter than a step: every step (adding interval = 1e-308 would never get past now) */
    if (o->interval < sim->cfg.dt)
      o->next_frame = now;
    else
      while (o->next_frame <= now) o->next_frame += o->interval;
  }
  if (st == BL_OK && wall() - o->last_flush_wall > o->flush) st = bl_output_flush(o);
  return st;
}

/* The output's end: results, last flush, file closed; the hook is already gone. */
static bl_status output_end(bl_output *o) {
  if (o->pending) { /* a resume that never restored its checkpoint: the file untouched */
    for (int k = 0; k < o->nheld; k++) free(o->held_key[k]), free(o->held_value[k]);
    free(o);
    return BL_OK;
  }
  bl_status st = bl_output_flush(o);
  for (int s = 0; s < o->nsp; s++) H5Gclose(o->sp[s].group);
  if (H5Fclose(o->file) < 0 && st == BL_OK) st = bl_fail(o->sim, BL_EIO, "output: close failed");
  free(o->buf), free(o->sp), free(o);
  return st;
}

static void output_close_hook(void *user) { output_end(user); }

bl_status bl_output_close(bl_output *o) {
  if (!o) return BL_OK;
  bl_sim_remove_hook(o->sim, output_tick, o);
  return output_end(o);
}
