/* observer.h: how an observer plugs into the engine: a const type object, one per file. */
#ifndef BL_OBSERVER_H
#define BL_OBSERVER_H

#include "sim_internal.h"

typedef struct {
  const char *name, *doc;
  size_t ncolumns;              /* column 0 is always "time" */
  const char *const *columns;
  void (*sample)(bl_sim *sim, const bl_observer_opts *opts, double *row);
} bl_observer_type;

struct bl_observer {
  const bl_observer_type *type;
  bl_observer_opts opts;
  double next;                  /* time of the next sample */
  size_t rows, cap;
  double *data;                 /* column-major: column c at data + c * cap */
};

extern const bl_observer_type bl_obs_energy;

#endif
