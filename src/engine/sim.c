/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim.c: the simulation object, its error buffer and the time step as a table of contents. */
#include "observer_type.h"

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
int bl_interrupt_pending(void) { return interrupt_requested != 0; }

bl_status bl_fail(bl_sim *sim, bl_status st, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(sim->err, sizeof sim->err, fmt, ap);
  va_end(ap);
  return st;
}

const char *bl_sim_error(const bl_sim *sim) { return sim->err; }

bl_status bl_sim_set_error(bl_sim *sim, bl_status st, const char *message) {
  return bl_fail(sim, st, "%s", message);
}

bl_status bl_sim_add_hook(bl_sim *sim, bl_hook hook) {
  if (!hook.after_step) return bl_fail(sim, BL_EINVAL, "a hook needs after_step");
  if (sim->nhooks == BL_HOOKS_MAX)
    return bl_fail(sim, BL_EINVAL, "at most %d hooks (outputs, views) per simulation",
                   BL_HOOKS_MAX);
  sim->hooks[sim->nhooks++] = hook;
  return BL_OK;
}

int bl_sim_remove_hook(bl_sim *sim, bl_status (*after_step)(void *, bl_sim *), void *user) {
  for (int k = 0; k < sim->nhooks; k++)
    if (sim->hooks[k].after_step == after_step && sim->hooks[k].user == user) {
      memmove(sim->hooks + k, sim->hooks + k + 1,
              (size_t)(sim->nhooks - k - 1) * sizeof *sim->hooks);
      sim->nhooks--;
      return 1;
    }
  return 0;
}

void *bl_sim_hook_user(const bl_sim *sim, bl_status (*after_step)(void *, bl_sim *)) {
  for (int k = 0; k < sim->nhooks; k++)
    if (sim->hooks[k].after_step == after_step) return sim->hooks[k].user;
  return NULL;
}

static bl_status config_check(const bl_config *c, char *err, size_t len) {
  if (!(c->dt > 0) || !isfinite(c->dt))
    return snprintf(err, len, "dt must be a positive number (got %g)", c->dt), BL_EINVAL;
  if (!(c->gravity >= 0) || !isfinite(c->gravity))
    return snprintf(err, len, "gravity must be >= 0 (got %g)", c->gravity), BL_EINVAL;
  if (c->seed == 0)
    return snprintf(err, len, "seed must be a positive integer (GSL maps 0 to 4357)"), BL_EINVAL;
  if (!(c->lx >= 0 && c->ly >= 0) || !isfinite(c->lx) || !isfinite(c->ly))
    return snprintf(err, len, "box lengths must be positive"), BL_EINVAL;
  if (c->lx > BL_BOX_MAX || c->ly > BL_BOX_MAX)
    return snprintf(err, len, "box lengths must be at most %g m (got %g, %g)", BL_BOX_MAX, c->lx,
                    c->ly),
           BL_EINVAL;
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
  sim->threads = 1;
  sim->thread_min = BL_THREAD_MIN;
  sim->prefetch_min = BL_PREFETCH_MIN;
  sim->sort_every = BL_SORT_EVERY;
  sim->p.order_age = BL_ORDER_NEVER;
  bl_guards_default(&sim->guards);
  if (sim->cfg.skin == 0) sim->cfg.skin = 0.5e-3; /* see docs/benchmarks.md */
  sim->rng = gsl_rng_alloc(gsl_rng_mt19937);
  /* the particle arrays exist from the start, so that a scene without particles (it may run)
   * never hands NULL to memcpy */
  if (!sim->rng || bl_particles_reserve(&sim->p, 16) != BL_OK) {
    bl_sim_free(sim);
    return snprintf(err, errlen, "out of memory"), BL_ENOMEM;
  }
  gsl_rng_set(sim->rng, cfg->seed);
  *out = sim;
  return BL_OK;
}

void bl_sim_free(bl_sim *sim) {
  if (!sim) return;
  while (sim->nhooks > 0) { /* the last installed closes first */
    bl_hook h = sim->hooks[--sim->nhooks];
    if (h.close) h.close(h.user);
  }
  bl_observers_free(sim);
  bl_particles_free(&sim->p);
  bl_nlist_free(&sim->nl);
  gsl_rng_free(sim->rng);
  free(sim->species);
  free(sim->laws);
  bl_threads_free(sim);
  for (int k = 0; k < BL_META_MAX; k++) free(sim->meta_key[k]), free(sim->meta_value[k]);
  free(sim);
}

bl_status bl_sim_set_meta(bl_sim *sim, const char *key, const char *value) {
  int k = 0;
  while (k < BL_META_MAX && sim->meta_key[k] && strcmp(sim->meta_key[k], key)) k++;
  if (k == BL_META_MAX) return bl_fail(sim, BL_EINVAL, "too many metadata keys");
  char *v = strdup(value);
  char *name = sim->meta_key[k] ? sim->meta_key[k] : strdup(key);
  if (!v || !name) return free(v), bl_fail(sim, BL_ENOMEM, "out of memory");
  free(sim->meta_value[k]);
  sim->meta_key[k] = name, sim->meta_value[k] = v;
  return BL_OK;
}

const char *bl_sim_meta(const bl_sim *sim, const char *key) {
  for (int k = 0; k < BL_META_MAX && sim->meta_key[k]; k++)
    if (!strcmp(sim->meta_key[k], key)) return sim->meta_value[k];
  return NULL;
}

void bl_sim_skip_to(bl_sim *sim, uint64_t step) {
  if (step <= sim->step) return;
  sim->step = step;
  sim->time = (double)sim->step * sim->cfg.dt;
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
  if (lx > BL_BOX_MAX || ly > BL_BOX_MAX)
    return bl_fail(sim, BL_EINVAL, "box lengths must be at most %g m (got %g, %g)", BL_BOX_MAX, lx,
                   ly);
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

/* Makes the forces consistent with the current state: before the first step of a run, and
 * before the contacts are read outside one (contacts.c). */
bl_status bl_sim_prepare(bl_sim *sim) {
  if (sim->forces_valid) return BL_OK;
  if (!(sim->cfg.lx > 0 && sim->cfg.ly > 0))
    return bl_fail(sim, BL_EINVAL, "the box is not set: give box= or create a lattice first");
  bl_status st = bl_laws_check(sim);
  if (st == BL_OK) st = bl_plate_evaluate(sim);
  if (st != BL_OK) return st;
  if (bl_particles_runs(&sim->p) != BL_OK) return bl_fail(sim, BL_ENOMEM, "out of memory");
  if ((st = bl_threads_prepare(sim)) != BL_OK) return st;
  bl_xyzr_sync(&sim->p, 0, sim->p.n); /* (anything may have changed since the last run) */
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
  BL_FOR_IDS(p, q, i) { /* (the first by index) */
    if (!isfinite(p->x[i] + p->y[i] + p->z[i] + p->vx[i] + p->vy[i] + p->vz[i]))
      return bl_fail(sim, BL_ENONFINITE,
                     "particle %zu has a non-finite position or velocity at t = %.6g s (step "
                     "%llu): dt too large for the contact stiffness, or particles placed on top "
                     "of each other",
                     q + 1, sim->time, (unsigned long long)sim->step);
  }
  return bl_fail(sim, BL_ENONFINITE, "non-finite state at t = %.6g s", sim->time);
}

/* What the threads of a run share: the statuses of the step's parts (each written by the master
 * and read by all after the next barrier, and never written again before another barrier), and
 * each thread's largest displacement. */
typedef struct {
  bl_status st;                   /* guards, the serial middle, the after-step part */
  bl_status plate_st;             /* the plate's advance, before the step's first barrier */
  bl_rebuild_inputs list;         /* taken then too, for every thread's rebuild decision */
  double plate_z[2], plate_vz[2]; /* the plate at the end of step s, in slot s % 2: the master
                                   * writes the next slot while others may still read this one */
  int stop; /* an interrupt seen before the first barrier: the step completes, then the run stops */
  int team; /* the threads the run asked for its team (OpenMP may give fewer) */
  int regroup; /* the scene wants another team (step_after): it ends after this step, and the run
                * goes on with a new one */
  double worst[BL_MAX_THREADS];
} run_shared;

/* The master's part before the step's first barrier, while the other threads still drift their
 * particles (none of which this touches): time, plate and the glued particles that ride it. An
 * interrupt is noted here, where every thread will see it after the barrier, and acted on once
 * the step is complete: a run stopped by a signal leaves the same state as one that ended there. */
static bl_status step_plate(bl_sim *sim, run_shared *sh) {
  if (interrupt_requested) sh->stop = 1;
  const double time = (double)(sim->step + 1) * sim->cfg.dt;
  if (!(time < HUGE_VAL)) /* dt = 1e308: the clock runs out */
    return bl_fail(sim, BL_EINVAL, "the simulated time overflows at step %llu (dt = %g s)",
                   (unsigned long long)sim->step + 1, sim->cfg.dt);
  sim->step++;
  sim->time = time;
  bl_status st = bl_plate_advance(sim, sim->cfg.dt);
  if (st == BL_OK) bl_glued_follow_plate(sim);
  sh->list = bl_nlist_rebuild_inputs(sim);
  sh->plate_z[sim->step % 2] = sim->plate.z, sh->plate_vz[sim->step % 2] = sim->plate.vz;
  return st;
}

/* Whether the step needs its serial middle (and a second barrier): a non-finite displacement,
 * the whole-state check every 64 steps, or a list rebuild. Every thread asks, after the first
 * barrier, and gets the same answer from the same shared values. */
static int step_serial_needed(double disp2, uint64_t step, int rebuild) {
  return !(disp2 < 1e300) || step % 64 == 0 || rebuild;
}

/* The serial middle, on the master, between two barriers: the checks, and the start of the
 * list rebuild where there is one (the team does the rest: step_rebuild). */
static bl_status step_serial(bl_sim *sim, double disp2, int rebuild, int nt) {
  if (!(disp2 < 1e300) || (sim->step % 64 == 0 && !bl_state_finite(sim))) return nonfinite(sim);
  return rebuild ? bl_nlist_build_begin(sim, nt) : BL_OK;
}

/* The rest of a list rebuild, shared by the team (cells.c): each thread builds its particles'
 * rows, the master sizes the list, each thread copies its rows in and carries their springs
 * over. Three barriers more (two here, the caller's after it: the pair shares read the whole
 * list), every ~90 steps, where the master alone had built the whole list while the others
 * waited (about 4 % of a step at 3000 particles). */
static bl_status step_rebuild(bl_sim *sim, run_shared *sh, int t, int nt) {
  bl_nlist_build_rows(sim, t, nt);
#pragma omp barrier
#pragma omp master
  sh->st = bl_nlist_build_join(sim, nt);
#pragma omp barrier
  if (sh->st != BL_OK) return sh->st;
  bl_nlist_build_finish(sim, t, nt);
  return BL_OK; /* (the caller's barrier follows) */
}

/* After a step, on the master thread (Lua lives there): events, observers, the caller's hooks
 * (output frames). A callback may change the scene (glue or add a particle, change a law, the
 * box or the thread count: whatever makes forces_valid 0): the run then goes on from the state
 * as a new sim:run would start from it, prepared anew (the runs of mobile and glued particles,
 * the laws' kernel, the threads' sums, the list and the forces), so that a run whose observer
 * glues a particle at step s is the run stopped at s, the particle glued, and run on, bit for
 * bit; where the new scene wants another number of threads than the team's (or an observer of
 * contact events, which are recorded in order, was attached), the team ends after this step
 * (sh->regroup) and bl_sim_run starts one of the right size. */
static bl_status step_after(bl_sim *sim, run_shared *sh) {
  if (sim->nevents) bl_observers_events(sim);
  bl_status st = BL_OK;
  const int events = sim->want_events;
  if (sim->nobservers) st = bl_observers_sample(sim);
  for (int k = 0; st == BL_OK && k < sim->nhooks; k++)
    st = sim->hooks[k].after_step(sim->hooks[k].user, sim);
  const int changed = !sim->forces_valid || sim->want_events != events; /* (most steps: no) */
  if (st == BL_OK && !sim->forces_valid) st = bl_sim_prepare(sim);
  sh->regroup = st == BL_OK && changed && bl_sim_threads_used(sim) != sh->team;
  return st;
}

/* The largest of the threads' displacements, NaN kept. */
static double largest(const run_shared *sh, int nt) {
  double disp2 = 0;
  for (int q = 0; q < nt; q++)
    disp2 = sh->worst[q] > disp2 || sh->worst[q] != sh->worst[q] ? sh->worst[q] : disp2;
  return disp2;
}

/* Whether anything reads the state after a step: contact events, observers, hooks. */
static int step_after_needed(const bl_sim *sim) {
  return sim->nevents || sim->nobservers || sim->nhooks;
}

/* Whether the end of this step may do the next step's first half too (bl_integrate_step_end):
 * only where nothing looks at the state between the two (no observer, hook or contact event;
 * not before the guards, which run between steps, nor after the run's last step or a step that
 * an interrupt ends). Every thread decides alike, from shared values read after the same
 * barrier. */
static int step_fuse_next(const bl_sim *sim, uint64_t next_step, int last, int stop) {
  return !last && !stop && next_step % 64 != 0 && !step_after_needed(sim);
}

/* One velocity-Verlet step, from step `step` to the next, as every thread of the run sees it (a
 * single thread runs the same code: the OpenMP constructs then bind to a team of one). Each
 * thread kicks, drifts, sums and kicks its own particles (bl_thread_range); the barriers guard
 * what is shared: the plate and the list, and the pair loop, which reads every particle. Most
 * steps meet at two barriers: the serial middle and its barrier come only with a rebuild (every
 * ~90 steps) and the checks every 64 steps. *kicked says that the last step's end did this
 * step's first half already (step_fuse_next), and is set for the next; `last`: the run's last
 * step. Returns the step's status, the same in every thread. */
static bl_status sim_step(bl_sim *sim, run_shared *sh, int t, int nt, uint64_t step, int last,
                          int *stop, int *kicked) {
  if (step % 64 == 0) { /* the guards, between steps: a stop leaves a resumable state */
#pragma omp barrier
#pragma omp master
    sh->st = bl_guards_check(sim);
#pragma omp barrier
    if (sh->st != BL_OK) return sh->st;
  }
  if (!*kicked) sh->worst[t] = bl_integrate_first_half(sim, t, nt);
  *kicked = 0;
  if (t == 0) sh->plate_st = step_plate(sim, sh);
#pragma omp barrier
  *stop = sh->stop; /* read now: the master may set it for the next step after the next barrier */
  if (sh->plate_st != BL_OK) return sh->plate_st;
  const double disp2 = largest(sh, nt);
  const int rebuild = bl_nlist_needs_rebuild(sim, disp2, sh->list); /* (alike in every thread) */
  if (step_serial_needed(disp2, step + 1, rebuild)) {
#pragma omp master
    sh->st = step_serial(sim, disp2, rebuild, nt);
#pragma omp barrier
    if (sh->st != BL_OK) return sh->st;
    if (rebuild) {
      const bl_status st = step_rebuild(sim, sh, t, nt);
#pragma omp barrier
      if (st != BL_OK) return st;
    }
  }
  bl_pair_forces(sim, t, nt);
#pragma omp barrier
  bl_pair_reduce(sim, t, nt);
  /* (the shared displacements were all read before the barrier above: this may write them) */
  const int fuse = step_fuse_next(sim, step + 1, last, *stop);
  const double w = bl_integrate_step_end(sim, t, nt, sh->plate_z[(step + 1) % 2],
                                         sh->plate_vz[(step + 1) % 2], fuse);
  if (fuse) sh->worst[t] = w, *kicked = 1;
  if (!step_after_needed(sim)) return BL_OK; /* nothing reads it: no barrier either */
#pragma omp barrier
#pragma omp master
  sh->st = step_after(sim, sh);
#pragma omp barrier
  return sh->st;
}

/* Steps [*k, nsteps) of a run on a team of nt threads, until the last, an interrupt, an error
 * or a scene that wants another team (sh->regroup); *k counts the steps done. */
static bl_status run_team(bl_sim *sim, run_shared *sh, int nt, uint64_t step0, uint64_t nsteps,
                          uint64_t *k) {
  bl_status st = BL_OK;
  const uint64_t k0 = *k;
  sh->team = nt, sh->regroup = 0;
  if (nt <= 1) {
    int stop = 0, kicked = 0;
    while (*k < nsteps && !stop && !sh->regroup) {
      if ((st = sim_step(sim, sh, 0, 1, step0 + *k, *k + 1 == nsteps, &stop, &kicked)) != BL_OK)
        break;
      ++*k;
    }
    return st;
  }
#pragma omp parallel num_threads(nt)
  {
    /* the shares follow the team OpenMP gave (fewer threads than asked where its limits say
     * so: OMP_THREAD_LIMIT), so that no share is left without a thread */
    const int t = bl_thread_id(), team = bl_thread_team();
    int stop = 0, kicked = 0;
    for (uint64_t j = k0; j < nsteps; j++) {
      const bl_status s = sim_step(sim, sh, t, team, step0 + j, j + 1 == nsteps, &stop, &kicked);
      if (s != BL_OK) { /* every thread has the same status, read after the same barrier */
        if (t == 0) st = s;
        break;
      }
      if (t == 0) *k = j + 1, sim->stats.threaded_steps += team > 1;
      /* as every thread read them after the step's last barrier (regroup: written only in the
       * next step's step_after, which no thread reaches before all have read this one) */
      if (stop || sh->regroup) break;
    }
  }
  return st;
}

bl_status bl_sim_run(bl_sim *sim, uint64_t nsteps, uint64_t *done) {
  uint64_t k = 0;
  run_shared sh = {.st = bl_sim_prepare(sim), .plate_st = BL_OK, .team = 1};
  if (sh.st == BL_OK && sim->nobservers && sim->step == 0) sh.st = bl_observers_sample(sim);
  /* the hooks see the state a run starts from: an output's first frame is the initial state */
  for (int h = 0; sh.st == BL_OK && h < sim->nhooks; h++)
    sh.st = sim->hooks[h].after_step(sim->hooks[h].user, sim);
  if (sh.st == BL_OK && !sim->forces_valid) sh.st = bl_sim_prepare(sim); /* (as step_after) */
  const uint64_t step0 = sim->step;
  bl_status st = sh.st;
  while (st == BL_OK && k < nsteps && !sh.stop)
    st = run_team(sim, &sh, bl_sim_threads_used(sim), step0, nsteps, &k);
  /* a step that failed before its pair loop did not complete; one that failed after it did */
  if (st == BL_OK && k && !bl_state_finite(sim)) st = nonfinite(sim);
  if (st == BL_OK && sh.stop)
    st = bl_fail(sim, BL_INTERRUPTED, "interrupted at t = %.6g s (step %llu)", sim->time,
                 (unsigned long long)sim->step);
  if (done) *done = k;
  return st;
}
