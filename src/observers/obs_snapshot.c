/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_snapshot.c: the snapshot observer: the latest full state of the observed particles. */
#include "observer.h"

#include <string.h>

enum { P_ID, P_SPECIES, P_X, P_Y, P_Z, P_VX, P_VY, P_VZ, P_WX, P_WY, P_WZ, P_N };
static const char *const snap_names[P_N] = {"index", "species", "x",  "y",  "z", "vx",
                                            "vy",    "vz",      "wx", "wy", "wz"};
typedef struct {
  bl_series col[P_N];
  double time, frames;
} snapshot;

static bl_status snapshot_init(bl_observer *o, bl_sim *sim) {
  o->state = calloc(1, sizeof(snapshot));
  return o->state ? BL_OK : bl_fail(sim, BL_ENOMEM, "out of memory");
}

static void snapshot_sample(bl_observer *o, bl_sim *sim) {
  snapshot *s = o->state;
  const bl_particles *p = &sim->p;
  for (int c = 0; c < P_N; c++) s->col[c].n = 0;
  BL_FOR_IDS(p, q, i) {
    if (o->species >= 0 && p->species[i] != o->species) continue;
    double row[P_N] = {(double)q + 1, (double)p->species[i] + 1,
                       p->x[i],       p->y[i],
                       p->z[i],       p->vx[i],
                       p->vy[i],      p->vz[i],
                       p->wx[i],      p->wy[i],
                       p->wz[i]};
    for (int c = 0; c < P_N; c++) bl_series_push(&s->col[c], row[c]);
  }
  s->time = sim->time, s->frames++;
}

static void snapshot_result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  snapshot *s = o->state;
  for (int c = 0; c < P_N; c++) bl_result_series(r, snap_names[c], &s->col[c]);
  bl_result_scalar(r, "time", s->time), bl_result_scalar(r, "frames", s->frames);
  bl_result_attr(r, "index", "1-based particle and species indices");
}

static void snapshot_free(bl_observer *o) {
  snapshot *s = o->state;
  for (int c = 0; s && c < P_N; c++) bl_series_free(&s->col[c]);
}

static void snapshot_state(bl_observer *o, bl_state_io *io) {
  snapshot *s = o->state;
  bl_io_series_n(io, "column", s->col, P_N);
  double tf[2] = {s->time, s->frames};
  bl_io_doubles(io, "time_frames", tf, 2);
  if (bl_io_loading(io)) s->time = tf[0], s->frames = tf[1];
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the species (default: all)"}, {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_snapshot = {
    .options = options,
    .name = "snapshot",
    .doc = "the full state (positions, velocities, spins) of every particle at the last sample",
    .default_interval = 0.01,
    .init = snapshot_init,
    .sample = snapshot_sample,
    .result = snapshot_result,
    .free = snapshot_free,
    .state = snapshot_state,
};
