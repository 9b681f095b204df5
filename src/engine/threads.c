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
  if (threads < 1 || threads > BL_MAX_THREADS)
    return bl_fail(sim, BL_EINVAL, "threads must be in [1, %d] (got %d)", BL_MAX_THREADS, threads);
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

/* Frees the threads' partner sums (sim.c's free, and before they are sized anew). */
void bl_threads_free(bl_sim *sim) {
  if (sim->far) free(sim->far[0].sums), free(sim->far[0].list), free(sim->far[0].mark);
  free(sim->far);
  sim->far = NULL, sim->far_n = 0, sim->far_threads = 0;
}

/* Sizes the per-thread partner sums for the current particle count and zeroes them, outside
 * the step loop (when the forces are evaluated anew: a new particle, a glue change, a new
 * thread count, a restore). The pair kernel adds into a thread's sums only for the partners
 * beyond its share, and lists each; every step's bl_pair_reduce adds, zeroes and unlists
 * exactly those, so the sums are zero and the lists empty between steps (pair_kernel.c). */
bl_status bl_threads_prepare(bl_sim *sim) {
  if (sim->threads <= 1) return BL_OK;
  const size_t n = sim->p.n, nt = (size_t)sim->threads;
  if (n != sim->far_n || sim->threads != sim->far_threads) {
    bl_threads_free(sim);
    bl_far *far = aligned_alloc(64, nt * sizeof *far);
    double *sums = n ? malloc(nt * 6 * n * sizeof *sums) : NULL;
    uint32_t *list = n ? malloc(nt * n * sizeof *list) : NULL;
    unsigned char *mark = n ? malloc(nt * n) : NULL;
    if (!far || (n && (!sums || !list || !mark))) {
      free(far), free(sums), free(list), free(mark);
      return bl_fail(sim, BL_ENOMEM, "out of memory for the thread buffers");
    }
    for (size_t t = 0; t < nt; t++)
      far[t] = (bl_far){sums ? sums + t * 6 * n : NULL, list ? list + t * n : NULL,
                        mark ? mark + t * n : NULL, 0};
    sim->far = far, sim->far_n = n, sim->far_threads = sim->threads;
  }
  if (n) {
    memset(sim->far[0].sums, 0, nt * 6 * n * sizeof(double));
    memset(sim->far[0].mark, 0, nt * n);
  }
  for (size_t t = 0; t < nt; t++) sim->far[t].count = 0;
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
