/* SPDX-License-Identifier: GPL-3.0-or-later */
/* guards.c: cheap checks every 64 steps that a run is still physical: no overlap beyond a
 * fraction of the smaller radius, no particle faster than a limit or higher than a limit above
 * the plate. A tripped guard stops the run with one line naming the time, the step, the
 * particles and the likely cause (its caller checkpoints the state for inspection), or only
 * warns. */
#include "sim_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void bl_guards_default(bl_guards *g) {
  g->overlap = 0.5; /* of the smaller radius: 25 times the baseline's largest (2 %) */
  g->speed = 10;    /* m/s: 50 times the plate's peak speed at Gamma = 6, f = 50 Hz */
  g->height = 1;    /* m above the plate: the open top */
  g->warn = 0;
  snprintf(g->checkpoint, sizeof g->checkpoint, "guard.ck.h5");
  g->warnings = 0;
  g->message[0] = 0;
}

bl_guards *bl_sim_guards(bl_sim *sim) { return &sim->guards; }

/* The worst overlap of the listed pairs and with the plate, as a fraction of the smaller radius. */
static double worst_overlap(const bl_sim *sim, size_t *wi, size_t *wj) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  double worst = 0;
  for (size_t i = 0; nl->valid && i < p->n; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) {
      if (!nl->touch[k]) continue; /* only touching pairs overlap */
      size_t j = nl->nbr[k];
      double dx = bl_min_image(p->x[j] - p->x[i], sim->cfg.lx);
      double dy = bl_min_image(p->y[j] - p->y[i], sim->cfg.ly), dz = p->z[j] - p->z[i];
      double s = bl_radius(p, i) + bl_radius(p, j), r = sqrt(dx * dx + dy * dy + dz * dz);
      double f = (s - r) / fmin(bl_radius(p, i), bl_radius(p, j));
      if (f > worst) worst = f, *wi = i, *wj = j;
    }
  for (size_t i = 0; i < p->n; i++) {
    double f = (bl_radius(p, i) - (p->z[i] - sim->plate.z)) / bl_radius(p, i);
    if (!p->glued[i] && f > worst) worst = f, *wi = i, *wj = SIZE_MAX;
  }
  return worst;
}

/* One sentence for a tripped guard, or 0 when all is well. */
static int diagnose(const bl_sim *sim, char *msg, size_t len) {
  const bl_guards *g = &sim->guards;
  const bl_particles *p = &sim->p;
  size_t i = 0, j = 0;
  double f = g->overlap > 0 ? worst_overlap(sim, &i, &j) : 0;
  if (g->overlap > 0 && f > g->overlap) {
    if (j == SIZE_MAX)
      snprintf(msg, len, "particle %zu overlaps the plate by %.0f %% of its radius (limit %.0f %%)",
               bl_id(p, i) + 1, 100 * f, 100 * g->overlap);
    else
      snprintf(msg, len,
               "particles %zu and %zu overlap by %.0f %% of the smaller radius (limit "
               "%.0f %%)",
               bl_id(p, i) + 1, bl_id(p, j) + 1, 100 * f, 100 * g->overlap);
    return 1;
  }
  BL_FOR_IDS(p, q, k) { /* (the first by index, whatever the storage order) */
    double v = sqrt(p->vx[k] * p->vx[k] + p->vy[k] * p->vy[k] + p->vz[k] * p->vz[k]);
    if (g->speed > 0 && v > g->speed)
      return snprintf(msg, len, "particle %zu moves at %.3g m/s (limit %.3g m/s)", q + 1, v,
                      g->speed),
             1;
    if (g->height > 0 && p->z[k] - sim->plate.z > g->height)
      return snprintf(msg, len, "particle %zu is %.3g m above the plate (limit %.3g m)", q + 1,
                      p->z[k] - sim->plate.z, g->height),
             1;
  }
  return 0;
}

bl_status bl_guards_check(bl_sim *sim) {
  bl_guards *g = &sim->guards;
  char what[256];
  if (!diagnose(sim, what, sizeof what)) return BL_OK;
  const char *cause = "dt too large for this t_n, a drive too strong, or particles placed too "
                      "close";
  if (g->warn) {
    g->warnings++;
    snprintf(g->message, sizeof g->message, "guard at t = %.6g s (step %llu): %s", sim->time,
             (unsigned long long)sim->step, what);
    return BL_OK;
  }
  /* the caller saves the state (g->checkpoint): the engine never writes files */
  return bl_fail(sim, BL_EGUARD,
                 "guard stopped the run at t = %.6g s (step %llu): %s; likely "
                 "cause: %s",
                 sim->time, (unsigned long long)sim->step, what, cause);
}
