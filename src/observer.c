/* observer.c: the observer registry and scheduling. Observers sample between steps, at their
 * own interval; a simulation without observers never enters this file during a run. */
#include "observer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const bl_observer_type *const registry[] = {&bl_obs_energy};

static const bl_observer_type *find_type(const char *name) {
  for (size_t k = 0; k < sizeof registry / sizeof *registry; k++)
    if (strcmp(registry[k]->name, name) == 0) return registry[k];
  return NULL;
}

bl_observer *bl_observe(bl_sim *sim, const char *name, const bl_observer_opts *opts) {
  const bl_observer_type *type = find_type(name);
  if (!type) {
    bl_fail(sim, BL_EINVAL, "unknown observer '%s' (known: energy)", name);
    return NULL;
  }
  if (!(opts->interval > 0) || !isfinite(opts->interval)) {
    bl_fail(sim, BL_EINVAL, "observer '%s': interval must be positive (got %g)", name,
            opts->interval);
    return NULL;
  }
  if (opts->species < -1 || opts->species >= sim->nspecies) {
    bl_fail(sim, BL_EINVAL, "observer '%s': unknown species", name);
    return NULL;
  }
  if (sim->nobservers == sim->observers_cap) {
    int cap = sim->observers_cap ? 2 * sim->observers_cap : 4;
    bl_observer **list = realloc(sim->observers, (size_t)cap * sizeof *list);
    if (!list) return bl_fail(sim, BL_ENOMEM, "out of memory"), NULL;
    sim->observers = list;
    sim->observers_cap = cap;
  }
  bl_observer *o = calloc(1, sizeof *o);
  if (!o) return bl_fail(sim, BL_ENOMEM, "out of memory"), NULL;
  o->type = type;
  o->opts = *opts;
  o->next = fmax(opts->start, sim->time);
  sim->observers[sim->nobservers++] = o;
  return o;
}

static int grow(bl_observer *o) {
  size_t cap = o->cap ? 2 * o->cap : 256, nc = o->type->ncolumns;
  double *data = malloc(cap * nc * sizeof *data);
  if (!data) return 0;
  for (size_t c = 0; c < nc && o->rows; c++)
    memcpy(data + c * cap, o->data + c * o->cap, o->rows * sizeof *data);
  free(o->data);
  o->data = data;
  o->cap = cap;
  return 1;
}

void bl_observers_sample(bl_sim *sim) {
  double eps = 1e-6 * sim->cfg.dt;
  for (int k = 0; k < sim->nobservers; k++) {
    bl_observer *o = sim->observers[k];
    if (sim->time + eps < o->next) continue;
    if (o->rows == o->cap && !grow(o)) continue; /* out of memory: drop the sample */
    double row[16];
    row[0] = sim->time;
    o->type->sample(sim, &o->opts, row);
    for (size_t c = 0; c < o->type->ncolumns; c++) o->data[c * o->cap + o->rows] = row[c];
    o->rows++;
    while (o->next <= sim->time + eps) o->next += o->opts.interval;
  }
}

void bl_observers_free(bl_sim *sim) {
  for (int k = 0; k < sim->nobservers; k++) {
    free(sim->observers[k]->data);
    free(sim->observers[k]);
  }
  free(sim->observers);
  sim->observers = NULL;
  sim->nobservers = 0;
}

size_t bl_observer_columns(const bl_observer *o) { return o->type->ncolumns; }
const char *bl_observer_column_name(const bl_observer *o, size_t c) {
  return o->type->columns[c];
}
size_t bl_observer_rows(const bl_observer *o) { return o->rows; }
const double *bl_observer_column(const bl_observer *o, size_t c) {
  return o->data + c * o->cap;
}
const char *bl_observer_name(const bl_observer *o) { return o->type->name; }
