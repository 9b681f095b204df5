/* SPDX-License-Identifier: GPL-3.0-or-later */
/* observer.h: what the observers share: the engine's observer interface (observer_type.h),
 * the helpers of their state and statistics, the field kinds of their checkpoints (state.c),
 * and the list of types (registry.c: one line per observer). */
#ifndef BL_OBSERVER_H
#define BL_OBSERVER_H

#include "bilayer_observers.h"
#include "observer_type.h"

#include <gsl/gsl_histogram.h>
#include <gsl/gsl_rstat.h>
#include <stdlib.h>

/* An observer whose state is n time series (a table of columns): allocate, append a row,
 * publish under names, free. */
bl_status bl_columns_init(bl_observer *o, bl_sim *sim, int n);
void bl_columns_push(bl_observer *o, const double *row, int n);
void bl_columns_result(bl_observer *o, const char *const *names, int n, bl_result *r);
void bl_columns_free(bl_observer *o, int n);

/* Columns whose names depend on the simulation (per species, per contact type): the observer
 * writes name k into text[k] at init. Published and checkpointed as the columns above. */
#define BL_COLUMN_NAME 80
typedef struct {
  int n;
  bl_series *col;
  char (*text)[BL_COLUMN_NAME];
  const char **names;
} bl_named_columns;
bl_status bl_named_columns_init(bl_named_columns *c, bl_sim *sim, int n);
void bl_named_columns_free(bl_named_columns *c);
/* The types of contact (a, b), a <= b, b = the plate last, in a fixed order: fills type[k]
 * with the bl_contact_type index and text with "prefix<a>_<b>" (b: "plate"); returns the count
 * (nspecies (nspecies + 3) / 2). */
int bl_contact_type_names(const bl_sim *sim, int *type, char (*text)[BL_COLUMN_NAME],
                          const char *prefix);

/* Checkpointing an observer's accumulators (state.c): each call stores the field, or, when
 * loading, fills it. Series are resized; buffers and histograms made on first use allocated. */
int bl_io_loading(const bl_state_io *io);
void bl_io_doubles(bl_state_io *io, const char *name, double *v, size_t n);
void bl_io_bytes(bl_state_io *io, const char *name, void *p, size_t n);
void bl_io_series(bl_state_io *io, const char *name, bl_series *s);
void bl_io_series_n(bl_state_io *io, const char *prefix, bl_series *s, int n);
void bl_io_buffer(bl_state_io *io, const char *name, void **p, size_t bytes);
void bl_io_histogram(bl_state_io *io, const char *name, gsl_histogram **h, size_t nbins);
void bl_io_rstat(bl_state_io *io, const char *name, gsl_rstat_workspace *w);
/* The columns of a bl_columns observer. */
void bl_columns_state(bl_observer *o, bl_state_io *io, int n);

/* Flatness F = <v^4>/<v^2>^2 with its block-averaged standard error, from per-sample
 * second and fourth moments (samples correlated in time: blocks of consecutive samples). */
void bl_flatness(const bl_series *m2, const bl_series *m4, double *f, double *err);
/* The mean of a series with its block-averaged standard error (16 blocks). */
void bl_block_mean(const bl_series *s, double *mean, double *err);

/* The observer types by name, in the order they are listed: adding an observer is its file
 * (obs_<name>.c, defining bl_obs_<name>) and one entry here. */
/* a list of names: clang-format 14 would wrap it anew on every run */
// clang-format off
#define BL_OBSERVER_TYPES(X) \
  X(energy) X(velocity) X(collisions) X(first_collision) X(trajectory) X(correlation) X(mixing) \
  X(snapshot) X(height_profile) X(contacts) X(power) X(contact_list)
// clang-format on

#define BL_DECLARE_OBSERVER(name) extern const bl_observer_type bl_obs_##name;
BL_OBSERVER_TYPES(BL_DECLARE_OBSERVER)
extern const bl_observer_type bl_obs_function; /* a callback: attached by bl_observe_fn */

#endif
