/* observer.c: the observer registry, scheduling, and the helpers observers share. Observers
 * sample between steps at their own interval; contact events are collected only while some
 * observer asks for them, so a simulation without observers never enters this file. */
#include "observer.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const bl_observer_type *const registry[] = {
    &bl_obs_energy,     &bl_obs_velocity,    &bl_obs_collisions, &bl_obs_first_collision,
    &bl_obs_trajectory, &bl_obs_correlation, &bl_obs_mixing,     &bl_obs_snapshot};
#define NTYPES (sizeof registry / sizeof *registry)

const char *const *bl_observer_types(void) {
  static const char *names[NTYPES + 1];
  for (size_t k = 0; k < NTYPES; k++) names[k] = registry[k]->name;
  return names;
}

const char *bl_observer_doc(const char *name) {
  for (size_t k = 0; k < NTYPES; k++)
    if (strcmp(registry[k]->name, name) == 0) return registry[k]->doc;
  return NULL;
}

void bl_observer_opts_default(bl_observer_opts *o) {
  memset(o, 0, sizeof *o);
  o->species = o->partner = -1;
}

static bl_observer *attach(bl_sim *sim, const bl_observer_type *type,
                           const bl_observer_opts *opts) {
  if (!(opts->interval >= 0) || !isfinite(opts->interval) || !isfinite(opts->start))
    return bl_fail(sim, BL_EINVAL, "observer '%s': interval must be >= 0", type->name), NULL;
  if (opts->species < -1 || opts->species >= sim->nspecies || opts->partner < -1 ||
      opts->partner >= sim->nspecies)
    return bl_fail(sim, BL_EINVAL, "observer '%s': unknown species", type->name), NULL;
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
  o->sim = sim;
  if (o->opts.interval == 0)
    o->opts.interval = type->default_interval > 0 ? type->default_interval : 100 * sim->cfg.dt;
  o->next = fmax(opts->start, sim->time);
  if (type->init && type->init(o, sim) != BL_OK) {
    if (type->free) type->free(o);
    free(o);
    return NULL;
  }
  sim->observers[sim->nobservers++] = o;
  sim->want_events += type->needs_events;
  return o;
}

bl_observer *bl_observe(bl_sim *sim, const char *name, const bl_observer_opts *opts) {
  for (size_t k = 0; k < NTYPES; k++)
    if (strcmp(registry[k]->name, name) == 0) return attach(sim, registry[k], opts);
  bl_fail(sim, BL_EINVAL,
          "unknown observer '%s' (known: energy, velocity, collisions, first_collision, "
          "trajectory, correlation, mixing, snapshot, or a function)", name);
  return NULL;
}

bl_observer *bl_observe_fn(bl_sim *sim, bl_observer_fn fn, void *user,
                           const bl_observer_opts *opts) {
  bl_observer *o = attach(sim, &bl_obs_function, opts);
  if (o) o->fn = fn, o->user = user;
  return o;
}

/* Samples every observer that is due; a function observer may fail the run. */
bl_status bl_observers_sample(bl_sim *sim) {
  double eps = 1e-6 * sim->cfg.dt;
  for (int k = 0; k < sim->nobservers; k++) {
    bl_observer *o = sim->observers[k];
    if (sim->time + eps < o->next || !o->type->sample) continue;
    sim->observer_failed = 0;
    o->type->sample(o, sim);
    /* shorter than a step: every step (adding interval = 5e-324 would never get past time) */
    if (o->opts.interval < sim->cfg.dt) o->next = sim->time + eps;
    else while (o->next <= sim->time + eps) o->next += o->opts.interval;
    if (sim->observer_failed)
      return bl_fail(sim, BL_EOBSERVER, "observer '%s' failed at t = %.6g s", o->type->name,
                     sim->time);
  }
  return BL_OK;
}

void bl_observers_events(bl_sim *sim) {
  for (int k = 0; k < sim->nobservers; k++) {
    bl_observer *o = sim->observers[k];
    if (!o->type->event || sim->time < o->opts.start) continue;
    for (size_t e = 0; e < sim->nevents; e++) o->type->event(o, sim, &sim->events[e]);
  }
  sim->nevents = 0;
}

void bl_observers_free(bl_sim *sim) {
  for (int k = 0; k < sim->nobservers; k++) {
    bl_observer *o = sim->observers[k];
    if (o->type->free) o->type->free(o);
    free(o->state);
    free(o);
  }
  free(sim->observers);
  free(sim->events);
  sim->observers = NULL;
  sim->nobservers = 0;
}

const char *bl_observer_name(const bl_observer *o) { return o->type->name; }
int bl_observer_count(const bl_sim *sim) { return sim->nobservers; }
bl_observer *bl_observer_at(const bl_sim *sim, int k) { return sim->observers[k]; }

void bl_observer_result(bl_observer *o, bl_result *r) {
  memset(r, 0, sizeof *r);
  if (o->type->result) o->type->result(o, o->sim, r);
}

int bl_series_push(bl_series *s, double x) {
  if (s->n == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 256;
    double *v = realloc(s->v, cap * sizeof *v);
    if (!v) return 0;
    s->v = v, s->cap = cap;
  }
  s->v[s->n++] = x;
  return 1;
}

void bl_series_free(bl_series *s) {
  free(s->v);
  memset(s, 0, sizeof *s);
}

void bl_result_array(bl_result *r, const char *name, const double *data, size_t len) {
  if (r->narrays < BL_RESULT_MAX) r->arrays[r->narrays++] = (bl_array){name, data, len, r->group};
}
void bl_result_group(bl_result *r, const char *group) { r->group = group; }
void bl_result_series(bl_result *r, const char *name, const bl_series *s) {
  bl_result_array(r, name, s->v, s->n);
}
void bl_result_scalar(bl_result *r, const char *name, double value) {
  if (r->nscalars < BL_RESULT_MAX) r->scalars[r->nscalars++] = (bl_scalar){name, value};
}
void bl_result_attr(bl_result *r, const char *name, const char *value) {
  if (r->nattrs < 8) r->attrs[r->nattrs][0] = name, r->attrs[r->nattrs++][1] = value;
}

/* Block averaging: 16 blocks of consecutive samples (fewer with few samples); F per block
 * from the block's mean moments; the error is the standard deviation of the block values
 * over sqrt(blocks). With N samples per block far beyond the correlation time, the blocks
 * are independent and this is the standard error of F. */
void bl_flatness(const bl_series *m2, const bl_series *m4, double *f, double *err) {
  size_t n = m2->n;
  double s2 = 0, s4 = 0;
  for (size_t k = 0; k < n; k++) s2 += m2->v[k], s4 += m4->v[k];
  *f = n && s2 > 0 ? (s4 / n) / ((s2 / n) * (s2 / n)) : NAN;
  size_t nb = n >= 64 ? 16 : n / 4;
  *err = NAN;
  if (nb < 2) return;
  double fb[16];
  size_t len = n / nb;
  for (size_t b = 0; b < nb; b++) {
    double a2 = 0, a4 = 0;
    for (size_t k = b * len; k < (b + 1) * len; k++) a2 += m2->v[k], a4 += m4->v[k];
    fb[b] = (a4 / len) / ((a2 / len) * (a2 / len));
  }
  *err = gsl_stats_sd(fb, 1, nb) / sqrt((double)nb);
}

void bl_event_push(bl_sim *sim, int start, size_t i, size_t j) {
  if (sim->nevents == sim->events_cap) { /* grows to the largest step's count, then stays */
    size_t cap = sim->events_cap ? 2 * sim->events_cap : 1024;
    bl_event *e = realloc(sim->events, cap * sizeof *e);
    if (!e) return; /* out of memory: the event is lost, the run goes on */
    sim->events = e, sim->events_cap = cap;
  }
  sim->events[sim->nevents++] = (bl_event){start, i, j};
}

void bl_block_mean(const bl_series *s, double *mean, double *err) {
  size_t n = s->n, nb = n >= 64 ? 16 : n / 4;
  double a = 0;
  for (size_t k = 0; k < n; k++) a += s->v[k];
  *mean = n ? a / n : NAN;
  *err = NAN;
  if (nb < 2) return;
  double mb[16];
  size_t len = n / nb;
  for (size_t b = 0; b < nb; b++) {
    double sum = 0;
    for (size_t k = b * len; k < (b + 1) * len; k++) sum += s->v[k];
    mb[b] = sum / len;
  }
  *err = gsl_stats_sd(mb, 1, nb) / sqrt((double)nb);
}

bl_status bl_columns_init(bl_observer *o, bl_sim *sim, int n) {
  o->state = calloc((size_t)n, sizeof(bl_series));
  return o->state ? BL_OK : bl_fail(sim, BL_ENOMEM, "out of memory");
}

void bl_columns_push(bl_observer *o, const double *row, int n) {
  bl_series *s = o->state;
  for (int c = 0; c < n; c++) bl_series_push(&s[c], row[c]);
}

void bl_columns_result(bl_observer *o, const char *const *names, int n, bl_result *r) {
  bl_series *s = o->state;
  for (int c = 0; c < n; c++) bl_result_series(r, names[c], &s[c]);
}

void bl_columns_free(bl_observer *o, int n) {
  bl_series *s = o->state;
  for (int c = 0; s && c < n; c++) bl_series_free(&s[c]);
}
