/* observer.h: how an observer plugs into the engine: a const type object, one per file
 * (obs_<name>.c), listed once in observer.c. */
#ifndef BL_OBSERVER_H
#define BL_OBSERVER_H

#include "sim_internal.h"

#include <gsl/gsl_histogram.h>
#include <gsl/gsl_rstat.h>
#include <stdlib.h>

/* A contact that started or ended this step; j == BL_NONE: with the plate. */
#define BL_NONE ((size_t)-1)
typedef struct bl_event_s {
  int start;
  size_t i, j;
} bl_event;

typedef struct bl_state_io bl_state_io;

typedef struct {
  const char *name, *doc;
  int needs_events;              /* contact starts and ends are delivered to event() */
  double default_interval;       /* s; 0: 100 steps */
  bl_status (*init)(bl_observer *o, bl_sim *sim);  /* checks options, allocates state */
  void (*sample)(bl_observer *o, bl_sim *sim);      /* at each sampling time */
  void (*event)(bl_observer *o, bl_sim *sim, const bl_event *ev); /* after the step */
  void (*result)(bl_observer *o, bl_sim *sim, bl_result *r);
  void (*free)(bl_observer *o);
  /* Lists the accumulators for checkpoints (state_io.c); NULL: nothing accumulates. */
  void (*state)(bl_observer *o, bl_state_io *io);
} bl_observer_type;

struct bl_observer {
  const bl_observer_type *type;
  bl_observer_opts opts;
  double next;   /* time of the next sample */
  void *state;
  bl_observer_fn fn; /* the function observer */
  void *user;
  bl_sim *sim;
};

/* A growable series of doubles: the storage of time series and event logs. */
typedef struct {
  double *v;
  size_t n, cap;
} bl_series;
int bl_series_push(bl_series *s, double x);
void bl_series_free(bl_series *s);

/* An observer whose state is n time series (a table of columns): allocate, append a row,
 * publish under names, free. */
bl_status bl_columns_init(bl_observer *o, bl_sim *sim, int n);
void bl_columns_push(bl_observer *o, const double *row, int n);
void bl_columns_result(bl_observer *o, const char *const *names, int n, bl_result *r);
void bl_columns_free(bl_observer *o, int n);

/* Checkpointing an observer's accumulators (state_io.c): each call stores the field, or, when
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

/* Result building. */
void bl_result_array(bl_result *r, const char *name, const double *data, size_t len);
/* The arrays added from now on belong to a subgroup ("histograms", "events"; NULL: none). */
void bl_result_group(bl_result *r, const char *group);
void bl_result_series(bl_result *r, const char *name, const bl_series *s);
void bl_result_scalar(bl_result *r, const char *name, double value);
void bl_result_attr(bl_result *r, const char *name, const char *value);

/* Flatness F = <v^4>/<v^2>^2 with its block-averaged standard error, from per-sample
 * second and fourth moments (samples correlated in time: blocks of consecutive samples). */
void bl_flatness(const bl_series *m2, const bl_series *m4, double *f, double *err);
/* The mean of a series with its block-averaged standard error (16 blocks). */
void bl_block_mean(const bl_series *s, double *mean, double *err);

/* Mobile particles of species s (all when s < 0), as a loop condition. */
static inline int bl_observed(const bl_sim *sim, size_t i, int s) {
  return !sim->p.glued[i] && (s < 0 || sim->p.species[i] == s);
}

extern const bl_observer_type bl_obs_energy, bl_obs_velocity, bl_obs_collisions,
    bl_obs_first_collision, bl_obs_trajectory, bl_obs_correlation, bl_obs_mixing,
    bl_obs_snapshot, bl_obs_function;

/* Delivers the events collected during the step to the observers that asked for them. */
void bl_observers_events(bl_sim *sim);

#endif
