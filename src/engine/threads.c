/* threads.c: OpenMP, kept to one place: the thread count of a simulation and the buffers its
 * threaded force loop needs. Built without OpenMP, everything runs on one thread. */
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
