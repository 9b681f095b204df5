/* SPDX-License-Identifier: GPL-3.0-or-later */
/* checkpoint.c: the engine's full state to an HDF5 file and back, so that a run continues
 * bit-identically: particles (with the forces of the last step, which velocity Verlet's next
 * half kick uses), the Verlet list with its spring histories and its order (the order of the
 * force sums), the plate's phase and ramp, the RNG state, time and step, the observers'
 * accumulators (state_io.c), the output's next frame, and what `bilayer resume` needs to run the
 * scenario again (its text, file and parameters). Scripted plate motions live in the script. */
#include "bilayer_io.h"
#include "io_internal.h"

#include <stdio.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

/* 4: the linear law's match_dt field, and the touch flags say sticking (1) or slipping (2), +4 where F_n <= 0;
 * 3: contact laws by model and field name (read too: the fields it lacks are 0, the law it
 * was written with); 2: by position */
#define CHECKPOINT_FORMAT 4

static int put(hid_t g, const char *name, hid_t type, const void *data, hsize_t n) {
  hsize_t dims = n ? n : 1;
  hid_t space = H5Screate_simple(1, &dims, NULL);
  hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  static const char zero[16] = {0};
  herr_t st = d >= 0 ? H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, n ? data : zero) : -1;
  if (d >= 0) H5Dclose(d);
  H5Sclose(space);
  return st >= 0;
}

/* Reads exactly n elements (a dataset of another size is an error). */
static int get(hid_t g, const char *name, hid_t type, void *data, hsize_t n) {
  hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return 0;
  hssize_t len = bl_h5_count(d);
  int ok = len >= 0 && (hsize_t)len == (n ? n : 1);
  if (ok && n) ok = H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
  H5Dclose(d);
  return ok;
}

/* The observers, the output's next frame and the scenario's text and parameters. */
static int write_run(hid_t f, bl_sim *sim) {
  hid_t g = H5Gcreate2(f, "observers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  char err[256];
  int ok = g >= 0 && bl_observers_state(sim, g, 0, err, sizeof err);
  if (g >= 0) H5Gclose(g);
  if (!ok) return 0;
  hid_t r = bl_h5_group_dense(f, "resume"); /* (the scenario's text, the early runs: any size) */
  if (r < 0) return 0;
  double next = bl_sim_output(sim) ? bl_output_next_frame(bl_sim_output(sim)) : -1;
  ok = put(r, "output_next_frame", H5T_NATIVE_DOUBLE, &next, 1);
  for (int k = 0; k < BL_META_MAX; k++)
    if (sim->meta_key[k]) bl_h5_attr_text(r, sim->meta_key[k], sim->meta_value[k]);
  H5Gclose(r);
  return ok;
}

/* The particle arrays saved, by name; radius, masses and inertia follow from the species. */
/* a list of names: clang-format 14 would wrap it anew on every run */
// clang-format off
#define CK_DOUBLES(X) \
  X(x) X(y) X(z) X(vx) X(vy) X(vz) X(wx) X(wy) X(wz) X(fx) X(fy) X(fz) X(tx) X(ty) X(tz) \
  X(glue_dz) X(x0) X(y0) X(z0) X(px) X(py)
// clang-format on

static int write_particles(hid_t f, const bl_particles *p) {
  hid_t g = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int ok = 1;
#define PUT(a) ok = ok && put(g, #a, H5T_NATIVE_DOUBLE, p->a, p->n);
  CK_DOUBLES(PUT)
#undef PUT
  ok = ok && put(g, "species", H5T_NATIVE_INT, p->species, p->n);
  ok = ok && put(g, "glued", H5T_NATIVE_UCHAR, p->glued, p->n);
  ok = ok && put(g, "plate_touch", H5T_NATIVE_UCHAR, p->plate_touch, p->n);
  /* the arrays are in storage order (the order of the force sums, for the bits of a resumed
   * run): the id of each slot, and the rebuilds since the last sort */
  unsigned age = p->order_age;
  ok = ok && put(g, "id", H5T_NATIVE_UINT32, p->id, p->n) &&
       put(g, "order_age", H5T_NATIVE_UINT, &age, 1);
  H5Gclose(g);
  return ok;
}

/* The list as its arrays, the image shifts as the lengths they add (ox, oy: the file's layout
 * since before the shifts were stored as one byte). */
static int write_list(hid_t f, const bl_sim *sim) {
  const bl_nlist *nl = &sim->nl;
  const size_t n = sim->p.n, np = nl->npairs;
  double *shift = malloc(2 * (np + 1) * sizeof *shift);
  if (!shift) return 0;
  for (size_t k = 0; k < np; k++) bl_nlist_shift(sim, k, shift + k, shift + np + 1 + k);
  hid_t g = H5Gcreate2(f, "neighbours", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  unsigned long long count[2] = {np, nl->built_n};
  double plate_z0 = nl->plate_z0;
  int ok =
      put(g, "counts", H5T_NATIVE_ULLONG, count, 2) &&
      put(g, "plate_z0", H5T_NATIVE_DOUBLE, &plate_z0, 1) &&
      put(g, "first", H5T_NATIVE_ULLONG, nl->first, n + 1) &&
      put(g, "nbr", H5T_NATIVE_UINT32, nl->nbr, np) && put(g, "ox", H5T_NATIVE_DOUBLE, shift, np) &&
      put(g, "oy", H5T_NATIVE_DOUBLE, shift + np + 1, np) &&
      put(g, "zx", H5T_NATIVE_DOUBLE, nl->zx, np) && put(g, "zy", H5T_NATIVE_DOUBLE, nl->zy, np) &&
      put(g, "zz", H5T_NATIVE_DOUBLE, nl->zz, np) &&
      put(g, "touch", H5T_NATIVE_UCHAR, nl->touch, np);
  H5Gclose(g);
  free(shift);
  return ok;
}

/* The contact laws, by model name and field name: "law_models" (a name per table entry, ""
 * where unset), "law_fields" (BL_LAW_FIELDS names per entry, "" after the last) and
 * "law_values". */
static int write_laws(hid_t g, const bl_sim *sim) {
  size_t nl = (size_t)sim->laws_dim * sim->laws_dim, nf = BL_LAW_FIELDS, n = nl ? nl : 1;
  char *models = calloc(n, BL_NAME_MAX), *fields = calloc(n * nf, BL_NAME_MAX);
  double *values = calloc(n * nf, sizeof *values);
  for (size_t k = 0; models && fields && values && k < nl; k++) {
    const bl_law *l = &sim->laws[k];
    if (!l->set) continue;
    snprintf(models + k * BL_NAME_MAX, BL_NAME_MAX, "%s", l->type->name);
    for (size_t f = 0; f < nf && l->type->fields[f]; f++) {
      snprintf(fields + (k * nf + f) * BL_NAME_MAX, BL_NAME_MAX, "%s", l->type->fields[f]);
      values[k * nf + f] = l->field[f];
    }
  }
  int ok = models && fields && values &&
           put(g, "law_models", H5T_NATIVE_CHAR, models, nl * BL_NAME_MAX) &&
           put(g, "law_fields", H5T_NATIVE_CHAR, fields, nl * nf * BL_NAME_MAX) &&
           put(g, "law_values", H5T_NATIVE_DOUBLE, values, nl * nf);
  free(models), free(fields), free(values);
  return ok;
}

/* Entry k's law: its model's fields looked up by name, then built (0: the sim's error says). */
static int read_law(bl_sim *sim, size_t k, char *model, char *names, const double *values,
                    int format) {
  model[BL_NAME_MAX - 1] = 0;
  if (!*model) return 1; /* unset */
  const bl_law_type *t = bl_law_type_find(model);
  if (!t) return bl_fail(sim, BL_EIO, "unknown contact model '%s'", model), 0;
  double field[BL_LAW_FIELDS] = {0};
  for (int f = 0; f < BL_LAW_FIELDS && t->fields[f]; f++) {
    int found = 0;
    for (int s = 0; s < BL_LAW_FIELDS && !found; s++) {
      char *name = names + s * BL_NAME_MAX;
      name[BL_NAME_MAX - 1] = 0;
      if (strcmp(name, t->fields[f]) == 0) field[f] = values[s], found = 1;
    }
    if (!found && format >= 4)
      return bl_fail(sim, BL_EIO, "model '%s' without field '%s'", model, t->fields[f]), 0;
  }
  int a, b;
  bl_law_pair(sim, k, &a, &b);
  return bl_law_install(sim, a, b, t, field) == BL_OK;
}

static int read_laws(hid_t g, bl_sim *sim, int format) {
  size_t nl = (size_t)sim->laws_dim * sim->laws_dim, nf = BL_LAW_FIELDS;
  char *models = malloc(nl * BL_NAME_MAX), *fields = malloc(nl * nf * BL_NAME_MAX);
  double *values = malloc(nl * nf * sizeof *values);
  int ok = models && fields && values &&
           get(g, "law_models", H5T_NATIVE_CHAR, models, nl * BL_NAME_MAX) &&
           get(g, "law_fields", H5T_NATIVE_CHAR, fields, nl * nf * BL_NAME_MAX) &&
           get(g, "law_values", H5T_NATIVE_DOUBLE, values, nl * nf);
  if (!ok) bl_fail(sim, BL_EIO, "its law tables are missing or of the wrong size");
  for (size_t k = 0; ok && k < nl; k++)
    ok = read_law(sim, k, models + k * BL_NAME_MAX, fields + k * nf * BL_NAME_MAX, values + k * nf,
                  format);
  free(models), free(fields), free(values);
  return ok;
}

static int write_setup(hid_t f, const bl_sim *sim) {
  hid_t g = H5Gcreate2(f, "simulation", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const bl_plate *pl = &sim->plate;
  double cfg[8] = {sim->cfg.lx,   sim->cfg.ly, sim->cfg.dt,          sim->cfg.gravity,
                   sim->cfg.skin, sim->time,   (double)sim->threads, (double)sim->cfg.seed};
  double plate[9] = {pl->amp,       pl->freq,  pl->amp_target, pl->freq_target, pl->amp_rate,
                     pl->freq_rate, pl->phase, pl->z,          pl->vz};
  unsigned long long step = sim->step;
  int format = CHECKPOINT_FORMAT, custom = pl->custom != NULL, ns = sim->nspecies;
  int ok =
      put(g, "format", H5T_NATIVE_INT, &format, 1) && put(g, "config", H5T_NATIVE_DOUBLE, cfg, 8) &&
      put(g, "step", H5T_NATIVE_ULLONG, &step, 1) && put(g, "plate", H5T_NATIVE_DOUBLE, plate, 9) &&
      put(g, "plate_custom", H5T_NATIVE_INT, &custom, 1) &&
      put(g, "nspecies", H5T_NATIVE_INT, &ns, 1);
  long long thread_min = sim->thread_min, sort_every = sim->sort_every;
  ok = ok && put(g, "thread_min", H5T_NATIVE_LLONG, &thread_min, 1) &&
       put(g, "sort_every", H5T_NATIVE_LLONG, &sort_every, 1);
  double *sp = malloc((size_t)(ns ? ns : 1) * 2 * sizeof *sp);
  char *names = calloc((size_t)(ns ? ns : 1), BL_NAME_MAX);
  for (int s = 0; sp && names && s < ns; s++) {
    sp[2 * s] = sim->species[s].mass, sp[2 * s + 1] = sim->species[s].radius;
    memcpy(names + s * BL_NAME_MAX, sim->species[s].name, BL_NAME_MAX);
  }
  ok = ok && sp && names && put(g, "species", H5T_NATIVE_DOUBLE, sp, 2 * (hsize_t)ns) &&
       put(g, "species_names", H5T_NATIVE_CHAR, names, (hsize_t)ns * BL_NAME_MAX);
  free(sp), free(names);
  ok = ok && write_laws(g, sim);
  size_t rs = gsl_rng_size(sim->rng);
  ok = ok && put(g, "rng", H5T_NATIVE_UCHAR, gsl_rng_state(sim->rng), rs);
  H5Gclose(g);
  return ok;
}

bl_status bl_sim_checkpoint(bl_sim *sim, const char *path) {
  if (!sim->forces_valid)
    return bl_fail(sim, BL_EINVAL,
                   "checkpoint: nothing has run since the scene changed; "
                   "run at least one step first");
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  /* the output first: every frame before the checkpoint is then on disk, so a run resumed from
   * it after a crash has no gap in its frames */
  if (bl_sim_output(sim) && bl_output_flush(bl_sim_output(sim)) != BL_OK) return BL_EIO;
  char tmp[1100];
  snprintf(tmp, sizeof tmp, "%s.tmp", path); /* written aside, then renamed: never half a file */
  hid_t f = bl_h5_create(tmp, 0);
  if (f < 0) return bl_fail(sim, BL_EIO, "checkpoint: cannot create '%s'", tmp);
  int ok =
      write_setup(f, sim) && write_particles(f, &sim->p) && write_list(f, sim) && write_run(f, sim);
  ok = H5Fclose(f) >= 0 && ok;
  if (!ok || rename(tmp, path) != 0) {
    remove(tmp);
    return bl_fail(sim, BL_EIO, "checkpoint: writing '%s' failed", path);
  }
  return BL_OK;
}

/* GSL's mt19937 state is {unsigned long mt[624]; int mti;} (gsl/rng/mt.c), and mt_get reads
 * mt[mti] for any mti below 624: a damaged index would read outside the state. */
static int rng_ok(const gsl_rng *r) {
  int mti;
  if (gsl_rng_size(r) < 624 * sizeof(unsigned long) + sizeof mti) return 0;
  memcpy(&mti, (const char *)gsl_rng_state(r) + 624 * sizeof(unsigned long), sizeof mti);
  return mti >= 0 && mti <= 624;
}

static bl_status read_setup(hid_t f, bl_sim **out, char *err, size_t errlen) {
  hid_t g = H5Gopen2(f, "simulation", H5P_DEFAULT);
  int format = 0, custom = 0, ns = 0;
  double cfg[8], plate[9];
  unsigned long long step;
  if (g >= 0 && get(g, "format", H5T_NATIVE_INT, &format, 1) && format != CHECKPOINT_FORMAT &&
      format != 3) {
    H5Gclose(g);
    return snprintf(err, errlen,
                    "checkpoint format %d is not readable by this bilayer (it reads formats 3 "
                    "and %d, which store contact laws by model and field name): rerun the "
                    "scenario to write a new checkpoint",
                    format, CHECKPOINT_FORMAT),
           BL_EIO;
  }
  if (g < 0 || !get(g, "format", H5T_NATIVE_INT, &format, 1) ||
      !get(g, "config", H5T_NATIVE_DOUBLE, cfg, 8) ||
      !get(g, "step", H5T_NATIVE_ULLONG, &step, 1) ||
      !get(g, "plate", H5T_NATIVE_DOUBLE, plate, 9) ||
      !get(g, "plate_custom", H5T_NATIVE_INT, &custom, 1) ||
      !get(g, "nspecies", H5T_NATIVE_INT, &ns, 1) || ns < 0 || ns > 1000) {
    if (g >= 0) H5Gclose(g);
    return snprintf(err, errlen, "not a bilayer checkpoint (format %d)", CHECKPOINT_FORMAT), BL_EIO;
  }
  if (!(cfg[6] >= 1 && cfg[6] <= BL_MAX_THREADS && cfg[7] >= 1 && cfg[7] < 1.8e19)) { /* casts */
    H5Gclose(g);
    return snprintf(err, errlen, "the checkpoint's setup is damaged (threads, seed)"), BL_EIO;
  }
  bl_config c = {cfg[0], cfg[1], cfg[2], cfg[3], (unsigned long)cfg[7], cfg[4]};
  bl_status st = bl_sim_new(&c, out, err, errlen);
  bl_sim *sim = *out;
  double *sp = malloc((size_t)(ns ? ns : 1) * 2 * sizeof *sp);
  char *names = malloc((size_t)(ns ? ns : 1) * BL_NAME_MAX);
  int ok = st == BL_OK && sp && names &&
           get(g, "species", H5T_NATIVE_DOUBLE, sp, 2 * (hsize_t)ns) &&
           get(g, "species_names", H5T_NATIVE_CHAR, names, (hsize_t)ns * BL_NAME_MAX);
  for (int s = 0; ok && s < ns; s++) {
    names[s * BL_NAME_MAX + BL_NAME_MAX - 1] = 0;
    ok = bl_species_add(sim, names + s * BL_NAME_MAX, sp[2 * s], sp[2 * s + 1], NULL) == BL_OK;
  }
  free(sp), free(names);
  if (ok && !read_laws(g, sim, format)) {
    H5Gclose(g);
    snprintf(err, errlen, "the checkpoint's contact laws are damaged: %s", bl_sim_error(sim));
    bl_sim_free(sim), *out = NULL;
    return BL_EIO;
  }
  size_t rs = ok ? gsl_rng_size(sim->rng) : 0;
  ok = ok && get(g, "rng", H5T_NATIVE_UCHAR, gsl_rng_state(sim->rng), rs) && rng_ok(sim->rng);
  /* (a checkpoint written before thread_min existed: its runs took every thread) */
  long long thread_min = 0;
  if (ok && H5Lexists(g, "thread_min", H5P_DEFAULT) > 0)
    ok = get(g, "thread_min", H5T_NATIVE_LLONG, &thread_min, 1) && thread_min >= 0 &&
         thread_min <= INT_MAX;
  /* (one written before the sorted storage: its particles were never sorted) */
  long long sort_every = 0;
  if (ok && H5Lexists(g, "sort_every", H5P_DEFAULT) > 0)
    ok = get(g, "sort_every", H5T_NATIVE_LLONG, &sort_every, 1) &&
         bl_sim_set_sort_every(
             sim, (long)(sort_every >= 0 && sort_every <= INT_MAX ? sort_every : -1)) == BL_OK;
  else if (ok)
    sim->sort_every = 0;
  H5Gclose(g);
  if (!ok) {
    if (st == BL_OK) bl_sim_free(sim), *out = NULL;
    return snprintf(err, errlen, "the checkpoint's setup is damaged"), BL_EIO;
  }
  sim->time = cfg[5], sim->step = step, sim->threads = (int)cfg[6];
  sim->thread_min = (long)thread_min;
  bl_plate *pl = &sim->plate;
  pl->amp = plate[0], pl->freq = plate[1], pl->amp_target = plate[2], pl->freq_target = plate[3];
  pl->amp_rate = plate[4], pl->freq_rate = plate[5], pl->phase = plate[6];
  pl->z = plate[7], pl->vz = plate[8];
  (void)custom; /* a scripted motion must be given again by the script */
  return BL_OK;
}

/* The storage order: each slot's id, a permutation of [0, n) (where the file has none, written
 * before the sorted storage, the identity), and the rebuilds since the last sort. */
static int read_order(hid_t g, bl_particles *p) {
  unsigned age = BL_ORDER_NEVER; /* (a file without ids: never sorted) */
  int ok = 1;
  if (H5Lexists(g, "id", H5P_DEFAULT) > 0)
    ok = get(g, "id", H5T_NATIVE_UINT32, p->id, p->n) &&
         get(g, "order_age", H5T_NATIVE_UINT, &age, 1);
  else
    for (size_t s = 0; s < p->n; s++) p->id[s] = (uint32_t)s;
  for (size_t s = 0; s < p->n; s++) p->slot[s] = UINT32_MAX;
  for (size_t s = 0; ok && s < p->n; s++) { /* each id once */
    ok = p->id[s] < p->n && p->slot[p->id[s]] == UINT32_MAX;
    if (ok) p->slot[p->id[s]] = (uint32_t)s;
  }
  p->order_age = age;
  return ok;
}

static int read_particles(hid_t f, bl_sim *sim) {
  hid_t g = H5Gopen2(f, "particles", H5P_DEFAULT);
  if (g < 0) return 0;
  hid_t d = H5Dopen2(g, "x", H5P_DEFAULT);
  hssize_t n = d >= 0 ? bl_h5_count(d) : -1; /* the count the file holds, not one it claims */
  if (d >= 0) H5Dclose(d);
  bl_particles *p = &sim->p;
  int ok = n >= 0 && bl_particles_reserve(p, (size_t)n + 1) == BL_OK;
  if (ok) p->n = (size_t)n;
#define GET(a) ok = ok && get(g, #a, H5T_NATIVE_DOUBLE, p->a, p->n);
  CK_DOUBLES(GET)
#undef GET
  ok = ok && get(g, "species", H5T_NATIVE_INT, p->species, p->n) &&
       get(g, "glued", H5T_NATIVE_UCHAR, p->glued, p->n) &&
       get(g, "plate_touch", H5T_NATIVE_UCHAR, p->plate_touch, p->n);
  ok = ok && read_order(g, p);
  for (size_t i = 0; ok && i < p->n; i++) {
    int s = p->species[i];
    if (s < 0 || s >= sim->nspecies || p->glued[i] > 1 || !bl_touch_valid(p->plate_touch[i]))
      ok = 0;
    else {
      const bl_species *sp = &sim->species[s];
      p->xyzr[4 * i + 3] = sp->radius;
    }
  }
  H5Gclose(g);
  return ok;
}

static int read_list(hid_t f, bl_sim *sim) {
  hid_t g = H5Gopen2(f, "neighbours", H5P_DEFAULT);
  bl_nlist *nl = &sim->nl;
  unsigned long long count[2];
  size_t n = sim->p.n;
  int ok = g >= 0 && get(g, "counts", H5T_NATIVE_ULLONG, count, 2) &&
           get(g, "plate_z0", H5T_NATIVE_DOUBLE, &nl->plate_z0, 1);
  hid_t d = ok ? H5Dopen2(g, "nbr", H5P_DEFAULT) : -1;
  hssize_t held = d >= 0 ? bl_h5_count(d) : -1;
  if (d >= 0) H5Dclose(d);
  ok = ok && held >= 0 && (unsigned long long)held == (count[0] ? count[0] : 1) &&
       count[1] <= n; /* the counts the file holds, before allocating */
  /* the particles added since the build are in their ids' slots (cells.c keeps springs by id) */
  for (size_t s = ok ? (size_t)count[1] : n; s < n; s++) ok = sim->p.id[s] == s;
  size_t np = ok ? (size_t)count[0] : 0, cap = np + 1;
  double *shift = ok ? malloc(2 * cap * sizeof *shift) : NULL;
  ok = ok && shift && (nl->first = malloc((n + 1) * sizeof *nl->first)) &&
       (nl->nbr = malloc(cap * sizeof *nl->nbr)) && (nl->zx = malloc(cap * sizeof *nl->zx)) &&
       (nl->zy = malloc(cap * sizeof *nl->zy)) && (nl->zz = malloc(cap * sizeof *nl->zz)) &&
       (nl->touch = malloc(cap));
  ok = ok && get(g, "first", H5T_NATIVE_ULLONG, nl->first, n + 1) &&
       get(g, "nbr", H5T_NATIVE_UINT32, nl->nbr, np) &&
       get(g, "ox", H5T_NATIVE_DOUBLE, shift, np) &&
       get(g, "oy", H5T_NATIVE_DOUBLE, shift + cap, np) &&
       get(g, "zx", H5T_NATIVE_DOUBLE, nl->zx, np) && get(g, "zy", H5T_NATIVE_DOUBLE, nl->zy, np) &&
       get(g, "zz", H5T_NATIVE_DOUBLE, nl->zz, np) &&
       get(g, "touch", H5T_NATIVE_UCHAR, nl->touch, np);
  for (size_t k = 0; ok && k < np; k++) ok = nl->nbr[k] < n;
  ok = ok && nl->first[0] == 0 && nl->first[n] == np; /* each particle's slice of nbr */
  for (size_t i = 0; ok && i < n; i++) ok = nl->first[i] <= nl->first[i + 1];
  /* the pairs the build makes (the kernels rely on it), with touch states the kernels write */
  for (size_t i = 0; ok && i < n; i++)
    for (size_t k = nl->first[i]; ok && k < nl->first[i + 1]; k++)
      ok = bl_nlist_owns(&sim->p, i, nl->nbr[k]) && bl_touch_valid(nl->touch[k]);
  if (ok) {
    nl->npairs = np, nl->cap = cap, nl->first_cap = n + 1;
    ok = bl_nlist_adopt(sim, shift, shift + cap); /* owners and image bytes; checks the shifts */
  }
  free(shift);
  if (ok) {
    nl->built_n = (size_t)count[1], nl->valid = 1;
    nl->cutoff = 2 * bl_max_radius(sim) + sim->cfg.skin;
  }
  if (g >= 0) H5Gclose(g);
  return ok;
}

/* The simulation checkpoint file f (open) holds, path naming it in errors. */
static bl_status restore_from(hid_t f, const char *path, bl_sim **out, char *err, size_t errlen) {
  *out = NULL;
  bl_sim *sim;
  bl_status st = read_setup(f, &sim, err, errlen);
  if (st == BL_OK && !(read_particles(f, sim) && read_list(f, sim))) {
    snprintf(err, errlen, "checkpoint '%s' is damaged (particles or neighbour list)", path);
    bl_sim_free(sim);
    st = BL_EIO;
  }
  if (st != BL_OK) return st;
  /* continue exactly where it stopped: the saved forces are a(t), the list is the saved one */
  if (bl_laws_check(sim) != BL_OK || bl_particles_runs(&sim->p) != BL_OK ||
      bl_threads_prepare(sim) != BL_OK) {
    snprintf(err, errlen, "%s", bl_sim_error(sim));
    bl_sim_free(sim);
    return BL_EIO;
  }
  bl_xyzr_sync(&sim->p, 0, sim->p.n);
  sim->forces_valid = 1;
  *out = sim;
  return BL_OK;
}

bl_status bl_sim_restore(const char *path, bl_sim **out, char *err, size_t errlen) {
  *out = NULL;
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return snprintf(err, errlen, "cannot open checkpoint '%s'", path), BL_EIO;
  bl_status st = restore_from(f, path, out, err, errlen);
  H5Fclose(f);
  return st;
}

/* The checkpointed state into a simulation that a scenario built again (bilayer resume): the
 * same species, particle count, box and time step; particles, list, plate, RNG, time, step,
 * the observers' accumulators (the same observers attached again) and the output's next frame. */
bl_status bl_sim_resume(bl_sim *sim, const char *path) {
  bl_sim *saved;
  char err[512];
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT); /* (once: opening is not cheap) */
  if (f < 0) return bl_fail(sim, BL_EIO, "cannot open checkpoint '%s'", path);
  if (restore_from(f, path, &saved, err, sizeof err) != BL_OK) {
    H5Fclose(f);
    return bl_fail(sim, BL_EIO, "%s", err);
  }
  const char *why = NULL;
  if (saved->nspecies != sim->nspecies)
    why = "a different number of species";
  else if (saved->p.n != sim->p.n)
    why = "a different number of particles";
  else if (saved->cfg.dt != sim->cfg.dt)
    why = "a different time step";
  else if (saved->cfg.lx != sim->cfg.lx || saved->cfg.ly != sim->cfg.ly)
    why = "a different box";
  for (int s = 0; !why && s < sim->nspecies; s++)
    if (strcmp(saved->species[s].name, sim->species[s].name) ||
        saved->species[s].mass != sim->species[s].mass ||
        saved->species[s].radius != sim->species[s].radius)
      why = "different species";
  if (why) {
    H5Fclose(f);
    bl_sim_free(saved);
    return bl_fail(sim, BL_EINVAL, "this simulation has %s than the checkpoint '%s' holds", why,
                   path);
  }
  bl_particles tp = sim->p;
  sim->p = saved->p, saved->p = tp;
  bl_nlist tn = sim->nl;
  sim->nl = saved->nl, saved->nl = tn;
  memcpy(sim->laws, saved->laws, (size_t)sim->laws_dim * sim->laws_dim * sizeof *sim->laws);
  bl_motion_fn custom = sim->plate.custom;
  void *user = sim->plate.custom_user;
  sim->plate = saved->plate;
  sim->plate.custom = custom, sim->plate.custom_user = user;
  gsl_rng_memcpy(sim->rng, saved->rng);
  sim->time = saved->time, sim->step = saved->step;
  bl_sim_free(saved);
  hid_t g = H5Gopen2(f, "observers", H5P_DEFAULT);
  hid_t r = H5Gopen2(f, "resume", H5P_DEFAULT);
  int ok = g >= 0 && bl_observers_state(sim, g, 1, err, sizeof err);
  double next = -1;
  if (ok && r >= 0 && get(r, "output_next_frame", H5T_NATIVE_DOUBLE, &next, 1) &&
      bl_sim_output(sim) && next >= 0)
    bl_output_set_next_frame(bl_sim_output(sim), next);
  if (r >= 0) H5Gclose(r);
  if (g >= 0) H5Gclose(g);
  H5Fclose(f);
  if (!ok) return bl_fail(sim, BL_EINVAL, "%s", g < 0 ? "no observers in the checkpoint" : err);
  if (bl_laws_check(sim) != BL_OK || bl_particles_runs(&sim->p) != BL_OK ||
      bl_threads_prepare(sim) != BL_OK)
    return BL_EINVAL;
  bl_xyzr_sync(&sim->p, 0, sim->p.n);
  sim->forces_valid = 1;
  /* the output is changed only now that the state is the checkpoint's */
  return bl_sim_output(sim) ? bl_output_resume_commit(bl_sim_output(sim)) : BL_OK;
}

bl_status bl_checkpoint_mark_finished(const char *path) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return BL_EIO;
  hid_t r = H5Gopen2(f, "resume", H5P_DEFAULT);
  int ok = r >= 0;
  if (ok) ok = bl_h5_attr_text(r, BL_CHECKPOINT_FINISHED, "1");
  if (r >= 0) H5Gclose(r);
  ok &= H5Fclose(f) >= 0;
  return ok ? BL_OK : BL_EIO;
}

char *bl_checkpoint_meta(const char *path, const char *key, unsigned long long *step) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return NULL;
  char *out = NULL;
  hid_t sg = H5Gopen2(f, "simulation", H5P_DEFAULT);
  if (step && sg >= 0 && !get(sg, "step", H5T_NATIVE_ULLONG, step, 1)) *step = 0;
  if (sg >= 0) H5Gclose(sg);
  hid_t r = H5Gopen2(f, "resume", H5P_DEFAULT);
  if (r >= 0 && H5Aexists(r, key) > 0) {
    hid_t a = H5Aopen(r, key, H5P_DEFAULT);
    hid_t type = H5Aget_type(a), space = H5Aget_space(a);
    size_t n = H5Tget_size(type);
    /* one fixed-length string of a sane size, or nothing: H5Aread writes every element */
    int one = H5Sget_simple_extent_npoints(space) == 1 && H5Tget_class(type) == H5T_STRING &&
              H5Tis_variable_str(type) == 0 && n > 0 && n < (1 << 26);
    H5Sclose(space);
    out = one ? calloc(n + 1, 1) : NULL;
    hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, n);
    if (out && H5Aread(a, mem, out) < 0) free(out), out = NULL;
    H5Tclose(mem), H5Tclose(type), H5Aclose(a);
  }
  if (r >= 0) H5Gclose(r);
  H5Fclose(f);
  return out;
}
