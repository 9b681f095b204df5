/* SPDX-License-Identifier: GPL-3.0-or-later */
/* observer.c: the engine's side of observers: attaching one of a given type, scheduling
 * samples, delivering contact events, results. Observers sample between steps at their own
 * interval; contact events are collected only while some observer asks for them, so a
 * simulation without observers never enters this file. The types are the observers ring's. */
#include "observer_type.h"

#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void bl_observer_opts_default(bl_observer_opts *o) { memset(o, 0, sizeof *o); }

bl_status bl_observer_opts_set(bl_observer_opts *o, const char *name, double value) {
  for (int k = 0; k < o->nvalues; k++)
    if (strcmp(o->values[k].name, name) == 0) return o->values[k].value = value, BL_OK;
  if (o->nvalues == BL_OPTION_VALUES_MAX) return BL_EINVAL;
  o->values[o->nvalues++] = (bl_option_value){name, value};
  return BL_OK;
}

static const bl_option_decl *declared(const bl_observer_type *type, const char *name) {
  for (const bl_option_decl *d = type->options; d && d->name; d++)
    if (strcmp(d->name, name) == 0) return d;
  return NULL;
}

static const bl_option_value *given(const bl_observer_opts *opts, const char *name) {
  for (int k = 0; k < opts->nvalues; k++)
    if (strcmp(opts->values[k].name, name) == 0) return &opts->values[k];
  return NULL;
}

double bl_option(const bl_observer *o, const char *name) {
  const bl_option_value *v = given(&o->opts, name);
  if (v) return v->value;
  const bl_option_decl *d = declared(o->type, name);
  return d ? d->dflt : 0;
}

int bl_option_given(const bl_observer *o, const char *name) {
  return given(&o->opts, name) != NULL;
}

/* The type's option names, for an error message. */
static void option_names(const bl_observer_type *type, char *buf, size_t len) {
  snprintf(buf, len, "interval, start");
  for (const bl_option_decl *d = type->options; d && d->name; d++)
    snprintf(buf + strlen(buf), len - strlen(buf), ", %s", d->name);
}

/* One given value against its declaration. */
static bl_status check_value(bl_sim *sim, const bl_observer_type *type, const bl_option_value *v) {
  const bl_option_decl *d = declared(type, v->name);
  char names[512];
  if (!d || d->kind == BL_OPT_PARTICLES) {
    option_names(type, names, sizeof names);
    return bl_fail(sim, BL_EINVAL, "observer '%s' has no option '%s' (its options: %s%s)",
                   type->name, v->name, names, d ? "; particles is a list" : "");
  }
  double x = v->value;
  if (d->kind == BL_OPT_SPECIES)
    return x >= 0 && x < sim->nspecies && x == floor(x)
               ? BL_OK
               : bl_fail(sim, BL_EINVAL, "observer '%s': %s is not a species", type->name, v->name);
  if (!isfinite(x) || (d->kind == BL_OPT_INTEGER && x != floor(x)))
    return bl_fail(sim, BL_EINVAL, "observer '%s': %s must be %s (got %g)", type->name, d->name,
                   d->kind == BL_OPT_INTEGER ? "an integer" : "a finite number", x);
  if (x < d->min || x > d->max)
    return bl_fail(sim, BL_EINVAL, "observer '%s': %s must be in [%g, %g] (got %g)", type->name,
                   d->name, d->min, d->max, x);
  return BL_OK;
}

static bl_status check_options(bl_sim *sim, const bl_observer_type *type,
                               const bl_observer_opts *opts) {
  if (!(opts->interval >= 0) || !isfinite(opts->interval) || !isfinite(opts->start))
    return bl_fail(sim, BL_EINVAL, "observer '%s': interval must be >= 0", type->name);
  for (int k = 0; k < opts->nvalues; k++) {
    bl_status st = check_value(sim, type, &opts->values[k]);
    if (st != BL_OK) return st;
  }
  const bl_option_decl *list = declared(type, "particles");
  if (opts->nparticles && !list)
    return bl_fail(sim, BL_EINVAL, "observer '%s' has no option 'particles'", type->name);
  return BL_OK;
}

bl_observer *bl_observe_type(bl_sim *sim, const bl_observer_type *type,
                             const bl_observer_opts *opts) {
  if (check_options(sim, type, opts) != BL_OK) return NULL;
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
  o->species = declared(type, "species") ? (int)bl_option(o, "species") : -1;
  o->partner = declared(type, "partner") ? (int)bl_option(o, "partner") : -1;
  if (o->opts.interval == 0)
    o->opts.interval = type->default_interval > 0 ? type->default_interval : 100 * sim->cfg.dt;
  o->next = fmax(opts->start, sim->time);
  if (type->init && type->init(o, sim) != BL_OK) {
    if (type->free) type->free(o);
    free(o->state); /* as bl_observers_free does */
    free(o);
    return NULL;
  }
  sim->observers[sim->nobservers++] = o;
  sim->want_events += type->needs_events;
  return o;
}

/* The next sampling time, a whole number of intervals after the last. A time that falls on a
 * step (every = N, or 0.01 s at dt = 1e-5) is put exactly on it: added up again and again, the
 * interval drifts by round-off, and after some 10^5 samples a sample lands just past its step
 * time and is skipped a step (every = 1 then loses samples). */
static void schedule_next(bl_observer *o, const bl_sim *sim, double eps) {
  const double now = sim->time + eps;
  if (o->next <= now) { /* (one interval, as a sum always did; more in one jump, not a loop) */
    const double n =
        o->next + o->opts.interval > now ? 1 : floor((now - o->next) / o->opts.interval) + 1;
    o->next += n * o->opts.interval;
    /* an interval below the round-off of a late time would leave next where it was */
    if (!(o->next > now)) o->next = nextafter(now, HUGE_VAL);
  }
  const double step = rint(o->next / sim->cfg.dt) * sim->cfg.dt; /* as sim->time is formed */
  if (fabs(o->next - step) < eps) o->next = step;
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
    if (o->opts.interval < sim->cfg.dt)
      o->next = sim->time + eps;
    else
      schedule_next(o, sim, eps);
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

/* Room for one more entry in a growable list (doubling); 0 when out of memory. */
static int room(void **list, int n, int *cap, size_t size) {
  if (n < *cap) return 1;
  int c = *cap ? 2 * *cap : 16;
  void *grown = realloc(*list, (size_t)c * size);
  if (!grown) return 0;
  *list = grown, *cap = c;
  return 1;
}

void bl_result_array(bl_result *r, const char *name, const double *data, size_t len) {
  if (!room((void **)&r->arrays, r->narrays, &r->arrays_cap, sizeof *r->arrays)) {
    r->failed = 1;
    return;
  }
  r->arrays[r->narrays++] = (bl_array){name, data, len, r->group};
}
void bl_result_group(bl_result *r, const char *group) { r->group = group; }
void bl_result_series(bl_result *r, const char *name, const bl_series *s) {
  bl_result_array(r, name, s->v, s->n);
}
void bl_result_scalar(bl_result *r, const char *name, double value) {
  if (!room((void **)&r->scalars, r->nscalars, &r->scalars_cap, sizeof *r->scalars)) {
    r->failed = 1;
    return;
  }
  r->scalars[r->nscalars++] = (bl_scalar){name, value};
}
void bl_result_attr(bl_result *r, const char *name, const char *value) {
  if (!room((void **)&r->attrs, r->nattrs, &r->attrs_cap, sizeof *r->attrs)) {
    r->failed = 1;
    return;
  }
  r->attrs[r->nattrs++] = (bl_attr){name, value};
}
void bl_result_free(bl_result *r) {
  free(r->arrays), free(r->scalars), free(r->attrs);
  memset(r, 0, sizeof *r);
}

void bl_event_push(bl_sim *sim, int start, size_t i, size_t j) {
  if (sim->nevents == sim->events_cap) { /* grows to the largest step's count, then stays */
    size_t cap = sim->events_cap ? 2 * sim->events_cap : 1024;
    bl_event *e = realloc(sim->events, cap * sizeof *e);
    if (!e) return; /* out of memory: the event is lost, the run goes on */
    sim->events = e, sim->events_cap = cap;
  }
  /* by id: the observers keep per-particle state by id, and a sort may come before the events
   * are delivered (those of a run's first evaluation, in bl_sim_prepare) */
  const bl_particles *p = &sim->p;
  sim->events[sim->nevents++] = (bl_event){start, bl_id(p, i), j == BL_NONE ? j : bl_id(p, j)};
}
