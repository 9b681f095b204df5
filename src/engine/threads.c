/* SPDX-License-Identifier: GPL-3.0-or-later */
/* threads.c: the threads of a run: their count, the share of particles each owns
 * (bl_thread_range) and the buffers of the threaded force loop. omp.h and the OpenMP runtime
 * calls are here only; the parallel region is the run loop (sim.c, one region per bl_sim_run),
 * and its barriers and worksharing sit in the step (sim.c) and the pair kernel (pair_kernel.c).
 * Built without OpenMP, everything runs on one thread. */
#include "sim_internal.h"

#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

int bl_thread_id(void) {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

int bl_thread_team(void) {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

int bl_threads_available(void) {
#ifdef _OPENMP
  return omp_get_num_procs();
#else
  return 1;
#endif
}

bl_status bl_sim_set_threads(bl_sim *sim, int threads) {
  if (threads < 1 || threads > 256)
    return bl_fail(sim, BL_EINVAL, "threads must be in [1, 256] (got %d)", threads);
#ifndef _OPENMP
  if (threads > 1) return bl_fail(sim, BL_EINVAL, "this build has no OpenMP: threads = 1 only");
#endif
  sim->threads = threads;
  sim->forces_valid = 0;
  return BL_OK;
}

int bl_sim_threads(const bl_sim *sim) { return sim->threads; }

bl_status bl_sim_set_thread_min(bl_sim *sim, long per_thread) {
  if (per_thread < 0)
    return bl_fail(sim, BL_EINVAL, "thread_min must be >= 0 mobile particles (got %ld)",
                   per_thread);
  sim->thread_min = per_thread;
  return BL_OK;
}

long bl_sim_thread_min(const bl_sim *sim) { return sim->thread_min; }

static size_t mobile_count(const bl_particles *p) {
  size_t mobile = 0;
  for (size_t r = 0; r < p->nmobile_runs; r++)
    mobile += p->mobile_runs[2 * r + 1] - p->mobile_runs[2 * r];
  return mobile;
}

/* One thread where events are recorded (in order), or where the threads would get fewer than
 * thread_min mobile particles each; the runs of mobile particles are brought up to date first. */
int bl_sim_threads_used(bl_sim *sim) {
  if (sim->threads <= 1 || sim->want_events) return 1;
  if (bl_particles_runs(&sim->p) != BL_OK) return 1;
  const size_t need = (size_t)sim->thread_min * (size_t)sim->threads;
  return mobile_count(&sim->p) < need ? 1 : sim->threads;
}

/* Sizes the per-thread buffers for the current particle count and zeroes them, outside the step
 * loop (when the forces are evaluated anew: a new particle, a glue change, a new thread count,
 * a restore). The pair kernel adds into a buffer only for the mobile particles beyond its
 * share, and every step's bl_pair_reduce adds and zeroes exactly those, so the buffers are zero
 * there at every step in between (pair_kernel.c). */
bl_status bl_threads_prepare(bl_sim *sim) {
  if (sim->threads <= 1) return BL_OK;
  size_t need = (size_t)sim->threads * 6 * sim->p.n;
  if (need > sim->tbuf_n) {
    double *b = realloc(sim->tbuf, need * sizeof *b);
    if (!b) return bl_fail(sim, BL_ENOMEM, "out of memory for the thread buffers");
    sim->tbuf = b, sim->tbuf_n = need;
  }
  if (need) memset(sim->tbuf, 0, need * sizeof *sim->tbuf); /* (no particles: no buffer yet) */
  return BL_OK;
}

/* The index before which `target` mobile particles lie. */
static size_t mobile_boundary(const bl_particles *p, size_t target) {
  size_t count = 0;
  for (size_t r = 0; r < p->nmobile_runs; r++) {
    size_t a = p->mobile_runs[2 * r], len = p->mobile_runs[2 * r + 1] - a;
    if (count + len >= target) return a + (target - count);
    count += len;
  }
  return p->n;
}

/* Thread t's particles, [lo, hi): the same partition for every per-particle loop of a step,
 * so that a thread only ever touches its own particles between the step's barriers. */
void bl_thread_range(const bl_sim *sim, int t, int nt, size_t *lo, size_t *hi) {
  const bl_particles *p = &sim->p;
  if (nt <= 1) {
    *lo = 0, *hi = p->n;
    return;
  }
  const size_t mobile = mobile_count(p); /* equal shares: glued ones cost nothing */
  *lo = t == 0 ? 0 : mobile_boundary(p, mobile * (size_t)t / (size_t)nt);
  *hi = t == nt - 1 ? p->n : mobile_boundary(p, mobile * (size_t)(t + 1) / (size_t)nt);
}
