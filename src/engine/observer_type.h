/* SPDX-License-Identifier: GPL-3.0-or-later */
/* observer_type.h: how an observer plugs into the engine: a const type object (the observers
 * ring defines them, src/observers/), the observer it attaches, the contact events of a step,
 * the results it publishes, and the visitor through which its accumulators are checkpointed
 * (implemented by the I/O ring). The engine schedules observers; it knows no observer type. */
#ifndef BL_OBSERVER_TYPE_H
#define BL_OBSERVER_TYPE_H

#include "sim_internal.h"

#include <stdlib.h>

/* A contact that started or ended this step; j == BL_NONE: with the plate. */
#define BL_NONE ((size_t)-1)
typedef struct bl_event_s {
  int start;
  size_t i, j;
} bl_event;

/* A growable series of doubles: the storage of time series and event logs. */
typedef struct {
  double *v;
  size_t n, cap;
} bl_series;
int bl_series_push(bl_series *s, double x);
void bl_series_free(bl_series *s);

/* What a checkpoint stores of an observer, element kinds of its fields. */
typedef enum { BL_IO_DOUBLE, BL_IO_UCHAR, BL_IO_ULLONG, BL_IO_INT, BL_IO_CHAR } bl_io_kind;
/* The checkpoint visitor: raw() stores n elements under name, or, when loading, fills them (a
 * stored length that differs clears ok). The I/O ring provides it; the observers ring builds
 * every field kind on it (src/observers/state.c). */
typedef struct bl_state_io bl_state_io;
struct bl_state_io {
  void (*raw)(bl_state_io *io, const char *name, bl_io_kind kind, void *p, size_t n);
  /* the elements stored under name (-1: none, or fewer than declared): asked before allocating */
  long long (*length)(bl_state_io *io, const char *name);
  int loading, ok;
  void *impl; /* the implementation's handle (an HDF5 group) */
};

typedef struct {
  const char *name, *doc;
  const bl_option_decl *options; /* the type's own options, ended by a NULL name */
  int needs_events;              /* contact starts and ends are delivered to event() */
  double default_interval;       /* s; 0: 100 steps */
  bl_status (*init)(bl_observer *o, bl_sim *sim); /* checks options, allocates state */
  void (*sample)(bl_observer *o, bl_sim *sim);    /* at each sampling time */
  void (*event)(bl_observer *o, bl_sim *sim, const bl_event *ev); /* after the step */
  void (*result)(bl_observer *o, bl_sim *sim, bl_result *r);
  void (*free)(bl_observer *o);
  /* Lists the accumulators for checkpoints; NULL: nothing accumulates. */
  void (*state)(bl_observer *o, bl_state_io *io);
} bl_observer_type;

struct bl_observer {
  const bl_observer_type *type;
  bl_observer_opts opts;
  int species, partner; /* the "species" and "partner" options (-1: not given) */
  double next;          /* time of the next sample */
  void *state;
  bl_observer_fn fn; /* the function observer */
  void *user;
  bl_sim *sim;
};

/* An option of the observer: the value given, else its declared default. */
double bl_option(const bl_observer *o, const char *name);
int bl_option_given(const bl_observer *o, const char *name);

/* Attaches an observer of this type (the observers ring looks types up by name); its options
 * are checked against the type's declarations (unknown name, integer, range, species). */
bl_observer *bl_observe_type(bl_sim *sim, const bl_observer_type *type,
                             const bl_observer_opts *opts);

/* Result building. */
void bl_result_array(bl_result *r, const char *name, const double *data, size_t len);
/* The arrays added from now on belong to a subgroup ("histograms", "events"; NULL: none). */
void bl_result_group(bl_result *r, const char *group);
void bl_result_series(bl_result *r, const char *name, const bl_series *s);
void bl_result_scalar(bl_result *r, const char *name, double value);
void bl_result_attr(bl_result *r, const char *name, const char *value);

/* Samples the observers that are due; delivers the step's events to those that asked. */
bl_status bl_observers_sample(bl_sim *sim);
void bl_observers_events(bl_sim *sim);
void bl_observers_free(bl_sim *sim);
/* Records a contact start or end during the force loop (only when want_events). */
void bl_event_push(bl_sim *sim, int start, size_t i, size_t j);

/* Mobile particles of species s (all when s < 0), as a loop condition. */
static inline int bl_observed(const bl_sim *sim, size_t i, int s) {
  return !sim->p.glued[i] && (s < 0 || sim->p.species[i] == s);
}

#endif
