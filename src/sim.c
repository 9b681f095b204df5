/* sim.c: the simulation object, its error buffer and the time step as a table of contents. */
#include "observer.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile sig_atomic_t interrupt_requested; /* the one mutable global: set by signals */

void bl_interrupt(void) { interrupt_requested = 1; }
void bl_interrupt_clear(void) { interrupt_requested = 0; }

bl_status bl_fail(bl_sim *sim, bl_status st, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(sim->err, sizeof sim->err, fmt, ap);
  va_end(ap);
  return st;
}

const char *bl_sim_error(const bl_sim *sim) { return sim->err; }

static bl_status config_check(const bl_config *c, char *err, size_t len) {
  if (!(c->dt > 0) || !isfinite(c->dt))
    return snprintf(err, len, "dt must be a positive number (got %g)", c->dt), BL_EINVAL;
  if (!(c->gravity >= 0) || !isfinite(c->gravity))
    return snprintf(err, len, "gravity must be >= 0 (got %g)", c->gravity), BL_EINVAL;
  if (c->seed == 0)
    return snprintf(err, len, "seed must be a positive integer (GSL maps 0 to 4357)"), BL_EINVAL;
  if (!(c->lx >= 0 && c->ly >= 0) || !isfinite(c->lx) || !isfinite(c->ly))
    return snprintf(err, len, "box lengths must be positive"), BL_EINVAL;
  if (!(c->skin >= 0) || !isfinite(c->skin))
    return snprintf(err, len, "skin must be >= 0 (got %g)", c->skin), BL_EINVAL;
  return BL_OK;
}

bl_status bl_sim_new(const bl_config *cfg, bl_sim **out, char *err, size_t errlen) {
  *out = NULL;
  bl_status st = config_check(cfg, err, errlen);
  if (st != BL_OK) return st;
  gsl_set_error_handler_off(); /* GSL's default handler aborts; we check return codes */
  bl_sim *sim = calloc(1, sizeof *sim);
  if (!sim) return snprintf(err, errlen, "out of memory"), BL_ENOMEM;
  sim->cfg = *cfg;
  if (sim->cfg.skin == 0) sim->cfg.skin = 0.5e-3; /* see docs/benchmarks.md */
  sim->rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!sim->rng) {
    free(sim);
    return snprintf(err, errlen, "out of memory"), BL_ENOMEM;
  }
  gsl_rng_set(sim->rng, cfg->seed);
  *out = sim;
  return BL_OK;
}

void bl_sim_free(bl_sim *sim) {
  if (!sim) return;
  if (sim->output) bl_output_close(sim->output);
  bl_observers_free(sim);
  bl_particles_free(&sim->p);
  bl_nlist_free(&sim->nl);
  gsl_rng_free(sim->rng);
  free(sim->species);
  free(sim->laws);
  free(sim);
}

double bl_sim_time(const bl_sim *sim) { return sim->time; }
uint64_t bl_sim_step(const bl_sim *sim) { return sim->step; }
double bl_sim_dt(const bl_sim *sim) { return sim->cfg.dt; }
double bl_sim_gravity(const bl_sim *sim) { return sim->cfg.gravity; }
double bl_sim_skin(const bl_sim *sim) { return sim->cfg.skin; }

void bl_sim_box(const bl_sim *sim, double *lx, double *ly) {
  *lx = sim->cfg.lx;
  *ly = sim->cfg.ly;
}

bl_status bl_sim_set_box(bl_sim *sim, double lx, double ly) {
  if (!(lx > 0 && ly > 0) || !isfinite(lx) || !isfinite(ly))
    return bl_fail(sim, BL_EINVAL, "box lengths must be positive (got %g, %g)", lx, ly);
  sim->cfg.lx = lx;
  sim->cfg.ly = ly;
  sim->nl.valid = 0;
  sim->forces_valid = 0;
  return BL_OK;
}

void bl_sim_stats(const bl_sim *sim, bl_stats *st) {
  *st = sim->stats;
  st->list_pairs = sim->nl.npairs;
}

/* Makes the forces consistent with the current state before the first step of a run. */
static bl_status sim_prepare(bl_sim *sim) {
  if (sim->forces_valid) return BL_OK;
  if (!(sim->cfg.lx > 0 && sim->cfg.ly > 0))
    return bl_fail(sim, BL_EINVAL, "the box is not set: give box= or create a lattice first");
  bl_status st = bl_laws_check(sim);
  if (st == BL_OK) st = bl_plate_evaluate(sim);
  if (st != BL_OK) return st;
  if (bl_particles_runs(&sim->p) != BL_OK) return bl_fail(sim, BL_ENOMEM, "out of memory");
  bl_glued_follow_plate(sim);
  st = bl_nlist_build(sim);
  if (st != BL_OK) return st;
  bl_particles *p = &sim->p;
  size_t bytes = p->n * sizeof(double);
  memcpy(p->ex, p->vx, bytes), memcpy(p->ey, p->vy, bytes), memcpy(p->ez, p->vz, bytes);
  bl_forces_reset(sim);
  bl_forces(sim);
  sim->forces_valid = 1;
  return BL_OK;
}

static bl_status nonfinite(bl_sim *sim) {
  const bl_particles *p = &sim->p;
  for (size_t i = 0; i < p->n; i++)
    if (!isfinite(p->x[i] + p->y[i] + p->z[i] + p->vx[i] + p->vy[i] + p->vz[i]))
      return bl_fail(sim, BL_ENONFINITE,
                     "particle %zu has a non-finite position or velocity at t = %.6g s (step "
                     "%llu): dt too large for the contact stiffness, or particles placed on top of "
                     "each other",
                     i + 1, sim->time, (unsigned long long)sim->step);
  return bl_fail(sim, BL_ENONFINITE, "non-finite state at t = %.6g s", sim->time);
}

/* One velocity-Verlet step: kick-drift, move the plate, rebuild if needed, forces, kick. */
static bl_status sim_step(bl_sim *sim) {
  double disp2 = bl_integrate_first_half(sim);
  sim->step++;
  sim->time = (double)sim->step * sim->cfg.dt;
  bl_status st = bl_plate_advance(sim, sim->cfg.dt);
  if (st != BL_OK) return st;
  bl_glued_follow_plate(sim);
  if (!(disp2 < 1e300) || (sim->step % 64 == 0 && !bl_state_finite(sim))) return nonfinite(sim);
  if (bl_nlist_needs_rebuild(sim, disp2)) {
    st = bl_nlist_build(sim);
    if (st != BL_OK) return st;
  }
  bl_forces(sim);
  bl_integrate_second_half(sim);
  if (sim->nevents) bl_observers_events(sim);
  return BL_OK;
}

bl_status bl_sim_run(bl_sim *sim, uint64_t nsteps, uint64_t *done) {
  uint64_t k = 0;
  bl_status st = sim_prepare(sim);
  if (st == BL_OK && sim->nobservers && sim->step == 0) st = bl_observers_sample(sim);
  while (st == BL_OK && k < nsteps) {
    if (interrupt_requested) {
      st = bl_fail(sim, BL_INTERRUPTED, "interrupted at t = %.6g s (step %llu)", sim->time,
                   (unsigned long long)sim->step);
      break;
    }
    st = sim_step(sim);
    if (st != BL_OK) break;
    k++;
    if (sim->nobservers) st = bl_observers_sample(sim);
    if (st == BL_OK && sim->output) st = bl_output_tick(sim->output);
  }
  if (st == BL_OK && k && !bl_state_finite(sim)) st = nonfinite(sim);
  if (done) *done = k;
  return st;
}
