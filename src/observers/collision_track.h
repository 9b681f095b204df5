/* SPDX-License-Identifier: GPL-3.0-or-later */
/* collision_track.h: turns contact starts and ends into collisions of tagged particles
 * (first overlap to separation), with the tagged particle's velocity before (v) and after (v*). */
#ifndef BL_COLLISION_TRACK_H
#define BL_COLLISION_TRACK_H

#include "observer.h"

#define BL_TRACK_SLOTS 16 /* simultaneous contacts kept per particle */

typedef struct {
  size_t partner; /* BL_NONE: the plate; BL_NONE - 1: a free slot */
  double t0, v[3];
} bl_open_contact;

typedef struct {
  size_t a, partner; /* the tagged particle and its partner (BL_NONE: the plate) */
  int category;      /* partner's species, or nspecies for the plate */
  double t0, t1, v[3], vs[3];
} bl_collision;

typedef void (*bl_collision_fn)(void *ctx, bl_sim *sim, const bl_collision *c);

typedef struct {
  int species;           /* tagged species */
  size_t n;              /* particles when allocated */
  bl_open_contact *open; /* n x BL_TRACK_SLOTS */
  double dropped;        /* contacts beyond the slots */
} bl_tracker;

bl_status bl_tracker_init(bl_tracker *t, bl_sim *sim, int species);
void bl_tracker_event(bl_tracker *t, bl_sim *sim, const bl_event *ev, bl_collision_fn fn,
                      void *ctx);
void bl_tracker_free(bl_tracker *t);
/* The open contacts, for checkpoints (state_io.c). */
void bl_io_tracker(bl_state_io *io, const char *name, bl_tracker *t);

#endif
