/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_collisions.c: collisions of one species' particles, from first overlap to separation, by
 * partner (each species, and the plate): counts, rates, the distribution of the number of
 * collisions with other species between two successive same-species collisions of a particle,
 * and an event log with the velocities v before and v* after. */
#include "collision_track.h"

#include <math.h>
#include <string.h>

#define MAX_RUN 64 /* "other-species collisions between two same-species ones", 0 .. 63 */

enum { L_PART, L_CAT, L_T0, L_T1, L_VX, L_VY, L_VZ, L_SX, L_SY, L_SZ, L_N };
static const char *const log_names[L_N] = {"particle", "partner", "t_start", "t_end",
                                           "vx",       "vy",      "vz",      "vx_after",
                                           "vy_after", "vz_after"};

typedef struct {
  bl_tracker track;
  bl_series log[L_N];
  double counts[64 + 1]; /* per partner category (species..., plate) */
  double between[MAX_RUN], t_first;
  unsigned *run;       /* per particle: other-species collisions since its last same one */
  unsigned char *seen; /* per particle: had a same-species collision */
  double catv[65], ratev[65], betweenx[MAX_RUN];
  size_t max_events;
} collisions;

static bl_status init(bl_observer *o, bl_sim *sim) {
  if (o->species < 0)
    return bl_fail(sim, BL_EINVAL, "observer 'collisions' needs species= (the tagged one)");
  if (sim->nspecies > 64) return bl_fail(sim, BL_EINVAL, "collisions: at most 64 species");
  collisions *c = calloc(1, sizeof *c);
  if (!c) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = c;
  c->run = calloc(sim->p.n, sizeof *c->run);
  c->seen = calloc(sim->p.n, 1);
  if (!c->run || !c->seen) return bl_fail(sim, BL_ENOMEM, "out of memory");
  c->t_first = -1;
  c->max_events = (size_t)bl_option(o, "max_events");
  return bl_tracker_init(&c->track, sim, o->species);
}

static void on_collision(void *ctx, bl_sim *sim, const bl_collision *k) {
  bl_observer *o = ctx;
  collisions *c = o->state;
  (void)sim;
  if (c->t_first < 0) c->t_first = k->t0;
  c->counts[k->category]++;
  if (k->category == o->species) {
    if (c->seen[k->a]) c->between[c->run[k->a] < MAX_RUN ? c->run[k->a] : MAX_RUN - 1]++;
    c->seen[k->a] = 1, c->run[k->a] = 0;
  } else if (k->partner != BL_NONE) {
    c->run[k->a]++;
  }
  if (c->log[0].n >= c->max_events) return;
  double row[L_N] = {(double)k->a + 1,
                     (double)k->category + 1,
                     k->t0,
                     k->t1,
                     k->v[0],
                     k->v[1],
                     k->v[2],
                     k->vs[0],
                     k->vs[1],
                     k->vs[2]};
  for (int f = 0; f < L_N; f++) bl_series_push(&c->log[f], row[f]);
}

static void event(bl_observer *o, bl_sim *sim, const bl_event *ev) {
  collisions *c = o->state;
  bl_tracker_event(&c->track, sim, ev, on_collision, o);
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  collisions *c = o->state;
  double tagged = 0,
         span = sim->time - (c->t_first >= 0 ? fmax(c->t_first, o->opts.start) : sim->time);
  for (size_t i = 0; i < sim->p.n; i++) tagged += bl_observed(sim, i, o->species);
  int ncat = sim->nspecies + 1;
  for (int k = 0; k < ncat; k++) {
    c->catv[k] = c->counts[k];
    c->ratev[k] = span > 0 && tagged > 0 ? c->counts[k] / (tagged * span) : 0;
  }
  for (int k = 0; k < MAX_RUN; k++) c->betweenx[k] = k;
  bl_result_array(r, "count", c->catv, (size_t)ncat);
  bl_result_array(r, "rate", c->ratev, (size_t)ncat);
  bl_result_array(r, "between_n", c->betweenx, MAX_RUN);
  bl_result_array(r, "between_count", c->between, MAX_RUN);
  double sum = 0, w = 0;
  for (int k = 0; k < MAX_RUN; k++) sum += k * c->between[k], w += c->between[k];
  bl_result_scalar(r, "between_mean", w > 0 ? sum / w : NAN);
  bl_result_group(r, "events");
  for (int f = 0; f < L_N; f++) bl_result_series(r, log_names[f], &c->log[f]);
  bl_result_scalar(r, "dropped_contacts", c->track.dropped);
  bl_result_scalar(r, "tagged_particles", tagged);
  bl_result_scalar(r, "observed_time", span);
  bl_result_attr(r, "partner", "1-based species index of the partner; nspecies + 1 is the plate");
  bl_result_attr(r, "rate", "collisions per tagged particle per second, by partner");
  bl_result_attr(r, "between",
                 "number of collisions with other species between two "
                 "successive same-species collisions of a particle");
}

static void release(bl_observer *o) {
  collisions *c = o->state;
  if (!c) return;
  bl_tracker_free(&c->track);
  for (int f = 0; f < L_N; f++) bl_series_free(&c->log[f]);
  free(c->run), free(c->seen);
}

static void state(bl_observer *o, bl_state_io *io) {
  collisions *c = o->state;
  bl_io_tracker(io, "track", &c->track);
  bl_io_series_n(io, "log", c->log, L_N);
  bl_io_doubles(io, "counts", c->counts, 64 + 1);
  bl_io_doubles(io, "between", c->between, MAX_RUN);
  bl_io_doubles(io, "t_first", &c->t_first, 1);
  bl_io_bytes(io, "run", c->run, c->track.n * sizeof *c->run);
  bl_io_bytes(io, "seen", c->seen, c->track.n);
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the tagged species (required)"},
    {"max_events", BL_OPT_INTEGER, 1e6, 0, 1e9, "collisions kept in the event log"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_collisions = {
    .options = options,
    .name = "collisions",
    .doc = "collisions of species= by partner: counts, rates, other-species collisions between "
           "same-species ones, event log with v and v*",
    .needs_events = 1,
    .init = init,
    .event = event,
    .result = result,
    .free = release,
    .state = state,
};
