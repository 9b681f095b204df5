/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_energy.c: the energy observer: kinetic, rotational, potential and elastic energy. */
#include "observer.h"

enum { T, KIN, ROT, POT, EL, TOT, NCOL };
static const char *const names[NCOL] = {"time",      "kinetic", "rotational",
                                        "potential", "elastic", "total"};

static bl_status init(bl_observer *o, bl_sim *sim) { return bl_columns_init(o, sim, NCOL); }

static void sample(bl_observer *o, bl_sim *sim) {
  bl_energy e;
  bl_sim_energy(sim, o->species, &e);
  double row[NCOL] = {sim->time,   e.kinetic, e.rotational,
                      e.potential, e.elastic, e.kinetic + e.rotational + e.potential + e.elastic};
  bl_columns_push(o, row, NCOL);
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  bl_columns_result(o, names, NCOL, r);
  bl_result_attr(r, "units", "J; potential is m g z of the mobile particles");
}

static void release(bl_observer *o) { bl_columns_free(o, NCOL); }

static void state(bl_observer *o, bl_state_io *io) { bl_columns_state(o, io, NCOL); }

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the species (default: all)"}, {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_energy = {
    .options = options,
    .name = "energy",
    .doc = "kinetic, rotational, potential (m g z) and elastic (contact springs) energy, J",
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
