/* SPDX-License-Identifier: GPL-3.0-or-later */
/* collision_track.c: pairs contact starts with their ends for the tagged particles. At a start
 * the velocity kept is the dashpot's estimate, v(t) + a(t) dt: the velocity before this step's
 * new contact acts. At an end it is v(t + dt) + a dt/2: the force of the step of separation
 * (which carries the edge correction) acts half in this step and half in the next one. */
#include "collision_track.h"

#include <stdlib.h>

#define FREE_SLOT (BL_NONE - 1)

bl_status bl_tracker_init(bl_tracker *t, bl_sim *sim, int species) {
  t->species = species;
  t->n = sim->p.n;
  t->dropped = 0;
  t->open = calloc(t->n * BL_TRACK_SLOTS, sizeof *t->open); /* all bytes defined: checkpointed */
  if (!t->open) return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (size_t k = 0; k < t->n * BL_TRACK_SLOTS; k++) t->open[k].partner = FREE_SLOT;
  return BL_OK;
}

static void begin(bl_tracker *t, bl_sim *sim, size_t a, size_t b) {
  bl_open_contact *slots = t->open + a * BL_TRACK_SLOTS;
  for (int k = 0; k < BL_TRACK_SLOTS; k++)
    if (slots[k].partner == FREE_SLOT) {
      const bl_particles *p = &sim->p;
      const size_t i = bl_slot(p, a);
      slots[k] = (bl_open_contact){b, sim->time, {p->ex[i], p->ey[i], p->ez[i]}};
      return;
    }
  t->dropped++;
}

static void end(bl_tracker *t, bl_sim *sim, size_t a, size_t b, bl_collision_fn fn, void *ctx) {
  bl_open_contact *slots = t->open + a * BL_TRACK_SLOTS;
  for (int k = 0; k < BL_TRACK_SLOTS; k++)
    if (slots[k].partner == b) {
      const bl_particles *p = &sim->p;
      const size_t i = bl_slot(p, a);
      const double h = 0.5 * sim->cfg.dt * sim->species[p->species[i]].inv_mass;
      bl_collision c = {
          a,
          b,
          b == BL_NONE ? sim->nspecies : p->species[bl_slot(p, b)],
          slots[k].t0,
          sim->time,
          {slots[k].v[0], slots[k].v[1], slots[k].v[2]},
          {p->vx[i] + h * p->fx[i], p->vy[i] + h * p->fy[i], p->vz[i] + h * p->fz[i]}};
      slots[k].partner = FREE_SLOT;
      fn(ctx, sim, &c);
      return;
    }
}

void bl_tracker_event(bl_tracker *t, bl_sim *sim, const bl_event *ev, bl_collision_fn fn,
                      void *ctx) {
  const bl_particles *p = &sim->p;
  size_t ends[2][2] = {{ev->i, ev->j}, {ev->j, ev->i}}; /* (ids) */
  for (int side = 0; side < 2; side++) {
    size_t a = ends[side][0], b = ends[side][1];
    if (a == BL_NONE || a >= t->n || p->glued[bl_slot(p, a)] ||
        p->species[bl_slot(p, a)] != t->species)
      continue;
    if (ev->start)
      begin(t, sim, a, b);
    else
      end(t, sim, a, b, fn, ctx);
  }
}

void bl_tracker_free(bl_tracker *t) {
  free(t->open);
  t->open = NULL;
}
