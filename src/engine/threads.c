/* SPDX-License-Identifier: GPL-3.0-or-later */
/* threads.c: the threads of a run: their count, the share of particles each owns
 * (bl_thread_range) and the buffers of the threaded force loop. omp.h and the OpenMP runtime
 * calls are here only; the parallel region is the run loop (sim.c, one region per bl_sim_run),
 * and its barriers and worksharing sit in the step (sim.c) and the pair kernel (contact.c).
 * Built without OpenMP, everything runs on one thread. */
#include "sim_internal.h"

#include <stdlib.h>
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

/* Sizes the per-thread buffers for the current particle count (outside the step loop). */
bl_status bl_threads_prepare(bl_sim *sim) {
  if (sim->threads <= 1) return BL_OK;
  size_t need = (size_t)sim->threads * 6 * sim->p.n;
  if (need <= sim->tbuf_n) return BL_OK;
  double *b = realloc(sim->tbuf, need * sizeof *b);
  if (!b) return bl_fail(sim, BL_ENOMEM, "out of memory for the thread buffers");
  sim->tbuf = b, sim->tbuf_n = need;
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
  size_t mobile = 0; /* equal shares of the mobile particles: glued ones cost nothing */
  for (size_t r = 0; r < p->nmobile_runs; r++)
    mobile += p->mobile_runs[2 * r + 1] - p->mobile_runs[2 * r];
  *lo = t == 0 ? 0 : mobile_boundary(p, mobile * (size_t)t / (size_t)nt);
  *hi = t == nt - 1 ? p->n : mobile_boundary(p, mobile * (size_t)(t + 1) / (size_t)nt);
}
