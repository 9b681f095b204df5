/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_trajectory.c: positions of chosen particles at an interval (every step by default), and
 * the points where they start a collision, marked by the partner's species (or the plate). */
#include "observer.h"

#include <string.h>

enum { T_PART, T_T, T_X, T_Y, T_Z, NT };
enum { C_PART, C_T, C_X, C_Y, C_Z, C_CAT, NC };
static const char *const path_names[NT] = {"particle", "time", "x", "y", "z"};
static const char *const mark_names[NC] = {"mark_particle", "mark_time", "mark_x",
                                           "mark_y",        "mark_z",    "mark_partner"};

typedef struct {
  bl_series path[NT], mark[NC];
  unsigned char *followed; /* per particle */
  size_t n;
} trajectory;

static bl_status init(bl_observer *o, bl_sim *sim) {
  if (o->opts.nparticles == 0 || !o->opts.particles)
    return bl_fail(sim, BL_EINVAL, "observer 'trajectory' needs particles= {i, ...}");
  trajectory *t = calloc(1, sizeof *t);
  if (!t) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = t;
  t->n = sim->p.n;
  t->followed = calloc(t->n, 1);
  if (!t->followed) return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (size_t k = 0; k < o->opts.nparticles; k++) {
    if (o->opts.particles[k] >= t->n)
      return bl_fail(sim, BL_EINVAL, "trajectory: no particle %zu", o->opts.particles[k] + 1);
    t->followed[o->opts.particles[k]] = 1;
  }
  o->opts.particles = NULL; /* the caller's array is not kept */
  return BL_OK;
}

static void sample(bl_observer *o, bl_sim *sim) {
  trajectory *t = o->state;
  const bl_particles *p = &sim->p;
  for (size_t q = 0; q < t->n; q++) { /* (by id) */
    if (!t->followed[q]) continue;
    const size_t i = bl_slot(p, q);
    double row[NT] = {(double)q + 1, sim->time, p->x[i], p->y[i], p->z[i]};
    for (int c = 0; c < NT; c++) bl_series_push(&t->path[c], row[c]);
  }
}

static void mark(trajectory *t, const bl_sim *sim, size_t a, size_t b) {
  const bl_particles *p = &sim->p;
  const size_t i = bl_slot(p, a); /* (a, b: ids) */
  double cat = b == BL_NONE ? sim->nspecies + 1 : p->species[bl_slot(p, b)] + 1;
  double row[NC] = {(double)a + 1, sim->time, p->x[i], p->y[i], p->z[i], cat};
  for (int c = 0; c < NC; c++) bl_series_push(&t->mark[c], row[c]);
}

static void event(bl_observer *o, bl_sim *sim, const bl_event *ev) {
  trajectory *t = o->state;
  if (!ev->start) return;
  if (ev->i < t->n && t->followed[ev->i]) mark(t, sim, ev->i, ev->j);
  if (ev->j != BL_NONE && ev->j < t->n && t->followed[ev->j]) mark(t, sim, ev->j, ev->i);
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  trajectory *t = o->state;
  for (int c = 0; c < NT; c++) bl_result_series(r, path_names[c], &t->path[c]);
  bl_result_group(r, "events");
  for (int c = 0; c < NC; c++) bl_result_series(r, mark_names[c], &t->mark[c]);
  bl_result_attr(r, "mark_partner", "1-based species of the partner; nspecies + 1: the plate");
}

static void release(bl_observer *o) {
  trajectory *t = o->state;
  if (!t) return;
  for (int c = 0; c < NT; c++) bl_series_free(&t->path[c]);
  for (int c = 0; c < NC; c++) bl_series_free(&t->mark[c]);
  free(t->followed);
}

static void state(bl_observer *o, bl_state_io *io) {
  trajectory *t = o->state;
  bl_io_series_n(io, "path", t->path, NT);
  bl_io_series_n(io, "mark", t->mark, NC);
}

static const bl_option_decl options[] = {
    {"particles", BL_OPT_PARTICLES, 0, 0, 0, "the particles followed (indices, required)"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_trajectory = {
    .options = options,
    .name = "trajectory",
    .doc = "positions of particles= at an interval, with their collision points by partner",
    .needs_events = 1,
    .init = init,
    .sample = sample,
    .event = event,
    .result = result,
    .free = release,
    .state = state,
};
