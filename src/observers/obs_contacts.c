/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_contacts.c: the contacts observer: contact counts, the coordination number per species,
 * the force the plate exerts on the layers and the mean normal force per contact type. */
#include "observer.h"

#include <stdio.h>

enum { T, PAIRS, PLATE, FX, FY, FZ, FIXED };

typedef struct {
  bl_named_columns c;
  int ns, ntypes, *type; /* species, then the contact types in column order */
  double *coord, *fn;    /* the engine's sums: per species, per type */
  size_t *count;
} contacts_state;

static bl_status init(bl_observer *o, bl_sim *sim) {
  contacts_state *s = calloc(1, sizeof *s);
  if (!s) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = s;
  s->ns = bl_species_count(sim);
  s->ntypes = bl_contact_type_names(sim, NULL, NULL, "");
  const size_t all = (size_t)bl_contact_types(sim);
  s->type = calloc((size_t)s->ntypes, sizeof *s->type);
  s->coord = calloc((size_t)s->ns + 1, sizeof *s->coord);
  s->fn = calloc(all, sizeof *s->fn), s->count = calloc(all, sizeof *s->count);
  if (!s->type || !s->coord || !s->fn || !s->count) return bl_fail(sim, BL_ENOMEM, "out of memory");
  bl_status st = bl_named_columns_init(&s->c, sim, FIXED + s->ns + s->ntypes);
  if (st != BL_OK) return st;
  static const char *const fixed[FIXED] = {"time",          "contacts",      "plate_contacts",
                                           "plate_force_x", "plate_force_y", "plate_force_z"};
  for (int k = 0; k < FIXED; k++) snprintf(s->c.text[k], BL_COLUMN_NAME, "%s", fixed[k]);
  for (int a = 0; a < s->ns; a++)
    snprintf(s->c.text[FIXED + a], BL_COLUMN_NAME, "coordination_%s", bl_species_name(sim, a));
  bl_contact_type_names(sim, s->type, s->c.text + FIXED + s->ns, "fn_mean_");
  return BL_OK;
}

static void sample(bl_observer *o, bl_sim *sim) {
  contacts_state *s = o->state;
  bl_contact_sums sums = {.coordination = s->coord, .normal_force = s->fn, .count = s->count};
  if (bl_sim_contact_sums(sim, &sums) != BL_OK) return; /* (forces are valid within a run) */
  const double row[FIXED] = {
      sim->time,           (double)sums.contacts, (double)sums.plate_contacts,
      sums.plate_force[0], sums.plate_force[1],   sums.plate_force[2]};
  for (int k = 0; k < FIXED; k++) bl_series_push(&s->c.col[k], row[k]);
  for (int a = 0; a < s->ns; a++) bl_series_push(&s->c.col[FIXED + a], s->coord[a]);
  for (int k = 0; k < s->ntypes; k++) {
    const int t = s->type[k];
    bl_series_push(&s->c.col[FIXED + s->ns + k], s->count[t] ? s->fn[t] / (double)s->count[t] : 0);
  }
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  contacts_state *s = o->state;
  for (int k = 0; k < s->c.n; k++) bl_result_series(r, s->c.names[k], &s->c.col[k]);
  bl_result_attr(r, "coordination",
                 "particle contacts per mobile particle of the species (plate "
                 "excluded; a glued partner counts)");
  bl_result_attr(r, "plate_force",
                 "N, on the mobile particles, from the plate and the particles "
                 "glued to it");
  bl_result_attr(r, "fn_mean", "N, the mean normal force of the type's contacts (0: none)");
}

static void release(bl_observer *o) {
  contacts_state *s = o->state;
  if (!s) return;
  bl_named_columns_free(&s->c);
  free(s->type), free(s->coord), free(s->fn), free(s->count); /* s: the engine */
}

static void state(bl_observer *o, bl_state_io *io) {
  contacts_state *s = o->state;
  bl_io_series_n(io, "column", s->c.col, s->c.n);
}

static const bl_option_decl options[] = {{NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_contacts = {
    .options = options,
    .name = "contacts",
    .doc = "contact counts, coordination number per species, the plate's force on the layers "
           "(N) and the mean normal force per contact type",
    .default_interval = 0.01,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
