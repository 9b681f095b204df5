/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_power.c: the power observer: the power the plate (and what is glued to it) injects and the
 * power dissipated in the contacts, by contact type (src/engine/contacts.c says how each is
 * split). Sampled every step (every = 1) its means close the energy budget of a steady state:
 * <injected> = <dashpot + friction> + d<E>/dt. */
#include "observer.h"

#include <stdio.h>

enum { T, INJ, DISS, DASH, FRIC, FIXED };

typedef struct {
  bl_named_columns c;
  int ntypes, *type;      /* the contact types in column order */
  double *dashpot, *fric; /* the engine's per-type sums, bl_contact_types entries */
} power_state;

static bl_status init(bl_observer *o, bl_sim *sim) {
  power_state *s = calloc(1, sizeof *s);
  if (!s) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = s;
  s->ntypes = bl_contact_type_names(sim, NULL, NULL, "");
  const size_t all = (size_t)bl_contact_types(sim);
  s->type = calloc((size_t)s->ntypes, sizeof *s->type);
  s->dashpot = calloc(all, sizeof *s->dashpot), s->fric = calloc(all, sizeof *s->fric);
  if (!s->type || !s->dashpot || !s->fric) return bl_fail(sim, BL_ENOMEM, "out of memory");
  bl_status st = bl_named_columns_init(&s->c, sim, FIXED + 2 * s->ntypes);
  if (st != BL_OK) return st;
  static const char *const fixed[FIXED] = {"time", "injected", "dissipated", "dashpot", "friction"};
  for (int k = 0; k < FIXED; k++) snprintf(s->c.text[k], BL_COLUMN_NAME, "%s", fixed[k]);
  bl_contact_type_names(sim, s->type, s->c.text + FIXED, "dashpot_");
  bl_contact_type_names(sim, NULL, s->c.text + FIXED + s->ntypes, "friction_");
  return BL_OK;
}

static void sample(bl_observer *o, bl_sim *sim) {
  power_state *s = o->state;
  bl_contact_sums sums = {.dashpot = s->dashpot, .friction = s->fric};
  if (bl_sim_contact_sums(sim, &sums) != BL_OK) return; /* (forces are valid within a run) */
  double dash = 0, fric = 0;
  for (int k = 0; k < s->ntypes; k++) {
    dash += s->dashpot[s->type[k]], fric += s->fric[s->type[k]];
    bl_series_push(&s->c.col[FIXED + k], s->dashpot[s->type[k]]);
    bl_series_push(&s->c.col[FIXED + s->ntypes + k], s->fric[s->type[k]]);
  }
  const double row[FIXED] = {sim->time, sums.injected, dash + fric, dash, fric};
  for (int k = 0; k < FIXED; k++) bl_series_push(&s->c.col[k], row[k]);
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  power_state *s = o->state;
  for (int k = 0; k < s->c.n; k++) bl_result_series(r, s->c.names[k], &s->c.col[k]);
  static const char *const mean[] = {"injected_mean", "dissipated_mean"};
  static const char *const err[] = {"injected_err", "dissipated_err"};
  for (int k = 0; k < 2; k++) {
    double m, e;
    bl_block_mean(&s->c.col[INJ + k], &m, &e);
    bl_result_scalar(r, mean[k], m);
    bl_result_scalar(r, err[k], e);
  }
  bl_result_attr(r, "units", "W");
  bl_result_attr(r, "injected",
                 "sum over plate contacts of F_z v_plate, and over contacts with "
                 "glued particles of F . v_glued");
  bl_result_attr(r, "dissipated",
                 "dashpot (non-elastic normal force times the overlap rate) + "
                 "friction (-F_t . contact-point velocity), per contact type");
}

static void release(bl_observer *o) {
  power_state *s = o->state;
  if (!s) return;
  bl_named_columns_free(&s->c);
  free(s->type), free(s->dashpot), free(s->fric); /* s itself: the engine frees it */
}

static void state(bl_observer *o, bl_state_io *io) {
  power_state *s = o->state;
  bl_io_series_n(io, "column", s->c.col, s->c.n);
}

static const bl_option_decl options[] = {{NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_power = {
    .options = options,
    .name = "power",
    .doc = "power injected by the plate and dissipated in contacts (dashpot, friction) by contact "
           "type, W; every = 1 closes the energy budget",
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
