/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_mixing.c: the mixing observer: the order parameter of two species, their mean heights and
 * the plate's Gamma at each sample (mixing is studied against a ramp of Gamma). */
#include "observer.h"

enum { M_T, M_ORDER, M_HB, M_HT, M_GAMMA, M_N };
static const char *const mixing_names[M_N] = {"time", "mixing", "height_bottom", "height_top",
                                              "gamma"};

static bl_status mixing_init(bl_observer *o, bl_sim *sim) {
  if (o->species < 0 || o->partner < 0 || o->species == o->partner)
    return bl_fail(sim, BL_EINVAL,
                   "observer 'mixing' needs species= (the bottom layer) and partner= (the top)");
  return bl_columns_init(o, sim, M_N);
}

static double mean_height(const bl_sim *sim, int s) {
  double sum = 0, n = 0;
  BL_FOR_IDS(&sim->p, q, i) /* (in id order: the sums whatever the storage order) */
  if (sim->p.species[i] == s) sum += sim->p.z[i], n++;
  return n ? sum / n : 0;
}

/* The fraction of top-species centres below the bottom layer's mean height plus its radius. */
static void mixing_sample(bl_observer *o, bl_sim *sim) {
  int b = o->species, t = o->partner;
  double hb = mean_height(sim, b), ht = mean_height(sim, t);
  double level = hb + sim->species[b].radius, below = 0, n = 0;
  for (size_t i = 0; i < sim->p.n; i++)
    if (sim->p.species[i] == t) below += sim->p.z[i] < level, n++;
  double a, f, w, g = sim->cfg.gravity;
  bl_plate_now(sim, &a, &f);
  w = 2 * M_PI * f;
  double row[M_N] = {sim->time, n ? below / n : 0, hb, ht, g > 0 ? a * w * w / g : 0};
  bl_columns_push(o, row, M_N);
}

static void mixing_result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  bl_columns_result(o, mixing_names, M_N, r);
  bl_result_attr(r, "mixing", "fraction of partner centres below <z_species> + R_species");
}

static void mixing_free(bl_observer *o) { bl_columns_free(o, M_N); }

static void mixing_state(bl_observer *o, bl_state_io *io) { bl_columns_state(o, io, M_N); }

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the bottom species (required)"},
    {"partner", BL_OPT_SPECIES, -1, 0, 0, "the top species (required)"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_mixing = {
    .options = options,
    .name = "mixing",
    .doc = "mixing order parameter (top-layer fraction below the bottom layer's mean height + "
           "R), both mean heights and the plate's Gamma (species= bottom, partner= top)",
    .default_interval = 0.01,
    .init = mixing_init,
    .sample = mixing_sample,
    .result = mixing_result,
    .free = mixing_free,
    .state = mixing_state,
};
