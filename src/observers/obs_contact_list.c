/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_contact_list.c: the contact_list observer: every contact at every sample, one row each
 * (what a LAMMPS user gets from compute pair/local and property/local, or YADE from its
 * interactions): the pair, the overlap, the normal and the tangential force. Written to the
 * output file with the other observers' results; nothing is evaluated while it is not attached
 * (the contacts are re-evaluated from the state at each sample, contacts.c). */
#include "observer.h"

#include <stdio.h>

enum { T, I, J, OVERLAP, FN, NX, NY, NZ, FTX, FTY, FTZ, NCOL };

typedef struct {
  bl_named_columns c;
  double time;
} list_state;

static bl_status init(bl_observer *o, bl_sim *sim) {
  list_state *s = calloc(1, sizeof *s);
  if (!s) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = s;
  bl_status st = bl_named_columns_init(&s->c, sim, NCOL);
  if (st != BL_OK) return st;
  static const char *const names[NCOL] = {"time", "i",  "j",    "overlap", "fn",  "nx",
                                          "ny",   "nz", "ft_x", "ft_y",    "ft_z"};
  for (int k = 0; k < NCOL; k++) snprintf(s->c.text[k], BL_COLUMN_NAME, "%s", names[k]);
  return BL_OK;
}

static void one(void *user, const bl_contact *c) {
  list_state *s = user;
  const double row[NCOL] = {s->time,
                            (double)(c->i + 1),
                            c->j == BL_CONTACT_PLATE ? 0.0 : (double)(c->j + 1),
                            c->overlap,
                            c->fn,
                            c->normal[0],
                            c->normal[1],
                            c->normal[2],
                            c->ft[0],
                            c->ft[1],
                            c->ft[2]};
  for (int k = 0; k < NCOL; k++) bl_series_push(&s->c.col[k], row[k]);
}

static void sample(bl_observer *o, bl_sim *sim) {
  list_state *s = o->state;
  s->time = sim->time;
  (void)bl_sim_contacts(sim, one, s, NULL); /* (forces are valid within a run) */
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  list_state *s = o->state;
  for (int k = 0; k < s->c.n; k++) bl_result_series(r, s->c.names[k], &s->c.col[k]);
  bl_result_attr(r, "rows",
                 "one per contact per sample: time (s); i, j the particles (1-based, "
                 "j = 0 the plate); overlap (m); fn the normal force (N, repulsive > "
                 "0); nx, ny, nz the unit normal from i to j (the plate: -z); "
                 "ft_x, ft_y, ft_z the tangential force on i (N)");
}

static void release(bl_observer *o) {
  list_state *s = o->state;
  if (!s) return;
  bl_named_columns_free(&s->c); /* s: the engine */
}

static void state(bl_observer *o, bl_state_io *io) {
  list_state *s = o->state;
  bl_io_series_n(io, "column", s->c.col, s->c.n);
}

static const bl_option_decl options[] = {{NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_contact_list = {
    .options = options,
    .name = "contact_list",
    .doc = "every contact at every sample, a row each: time, i, j (0: the plate), overlap, fn, "
           "the normal nx ny nz and the tangential force ft_x ft_y ft_z on i",
    .default_interval = 0.05,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
