/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_thread_forces.c: the threaded pair forces (each thread writes its share's particles and
 * buffers the partners beyond it, pair_kernel.c) are the one-thread forces up to the order of
 * the sums, whatever the thread count and in any sequence of counts, and the same on every
 * evaluation; with every particle mobile, glued ones scattered among them (many mobile runs),
 * after a threaded run and after re-gluing. With OMP_THREAD_LIMIT=1 in the environment it
 * checks instead that a run asked for two threads, given one by OpenMP, is the one-thread run
 * bit for bit (no share left without a thread). */
#include "test_bilayer.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

static bl_sim *bilayer(void) { return test_bilayer(100, 0, 0); }

/* The pair forces of the current state with nt threads, into f (6 n: forces, torques); the
 * springs and touch states the evaluation changes are put back. */
static void evaluate(bl_sim *sim, int nt, double *f) {
  bl_nlist *nl = &sim->nl;
  const size_t np = nl->npairs, n = sim->p.n;
  double *z = malloc(3 * np * sizeof *z);
  unsigned char *t = malloc(np);
  memcpy(z, nl->zx, np * sizeof *z), memcpy(z + np, nl->zy, np * sizeof *z);
  memcpy(z + 2 * np, nl->zz, np * sizeof *z), memcpy(t, nl->touch, np);
  bl_forces_reset(sim);
  if (nt == 1)
    bl_pair_forces(sim, 0, 1);
  else {
#pragma omp parallel num_threads(nt)
    {
      const int th = omp_get_thread_num();
      bl_pair_forces(sim, th, nt);
#pragma omp barrier
      bl_pair_reduce(sim, th, nt);
    }
  }
  double *const src[6] = {sim->p.fx, sim->p.fy, sim->p.fz, sim->p.tx, sim->p.ty, sim->p.tz};
  for (int c = 0; c < 6; c++) memcpy(f + c * n, src[c], n * sizeof *f);
  memcpy(nl->zx, z, np * sizeof *z), memcpy(nl->zy, z + np, np * sizeof *z);
  memcpy(nl->zz, z + 2 * np, np * sizeof *z), memcpy(nl->touch, t, np);
  free(z), free(t);
}

static void compare_counts(bl_sim *sim, const char *state) {
  const size_t n = sim->p.n;
  double *one = malloc(6 * n * sizeof *one), *f = malloc(6 * n * sizeof *f),
         *again = malloc(6 * n * sizeof *again);
  evaluate(sim, 1, one);
  double scale = 0;
  for (size_t i = 0; i < 6 * n; i++)
    if (!sim->p.glued[i % n] && fabs(one[i]) > scale) scale = fabs(one[i]);
  const int counts[] = {2, 3, 4, 5, 3, 2, 5};
  for (size_t s = 0; s < sizeof counts / sizeof *counts; s++) {
    evaluate(sim, counts[s], f);
    evaluate(sim, counts[s], again);
    double worst = 0;
    int repeat = 1;
    for (size_t i = 0; i < 6 * n; i++) {
      if (sim->p.glued[i % n]) continue; /* (a glued particle's forces are not read) */
      const double d = fabs(f[i] - one[i]);
      worst = d > worst || d != d ? d : worst;
      repeat &= !memcmp(&f[i], &again[i], sizeof *f);
    }
    char what[160];
    snprintf(what, sizeof what,
             "%s, %d threads: |f - f(1 thread)| <= %.2g of the largest, the same twice", state,
             counts[s], worst / scale);
    check(scale > 0 && worst <= 1e-12 * scale && repeat, what);
  }
  free(one), free(f), free(again);
}

/* OMP_THREAD_LIMIT=1: two threads asked, one given, the one-thread run's bits. */
static int thread_limit(void) {
  bl_sim *one = bilayer(), *two = bilayer();
  const int ok = one && two && bl_sim_set_threads(two, 2) == BL_OK &&
                 bl_sim_run(one, 5000, NULL) == BL_OK && bl_sim_run(two, 5000, NULL) == BL_OK;
  const size_t n = ok ? one->p.n : 0;
  check(ok && !memcmp(one->p.x, two->p.x, n * sizeof(double)) &&
            !memcmp(one->p.vz, two->p.vz, n * sizeof(double)) &&
            !memcmp(one->p.wx, two->p.wx, n * sizeof(double)),
        "OMP_THREAD_LIMIT=1, threads = 2: the one-thread run bit for bit");
  bl_sim_free(one), bl_sim_free(two);
  return fails != 0;
}

int main(void) {
  if (getenv("OMP_THREAD_LIMIT")) return thread_limit();
  bl_sim *sim = bilayer();
  if (!sim || bl_sim_run(sim, 20000, NULL) != BL_OK || bl_sim_set_threads(sim, 5) != BL_OK ||
      bl_sim_prepare(sim) != BL_OK)
    return fprintf(stderr, "set-up failed\n"), 1;
  compare_counts(sim, "all mobile");
  for (size_t i = 0; i < 144; i += 5) bl_particle_glue(sim, i, 1); /* scattered glued ones */
  if (bl_sim_prepare(sim) != BL_OK) return fprintf(stderr, "%s\n", sim->err), 1;
  compare_counts(sim, "every fifth heavy glued");
  if (bl_sim_run(sim, 2000, NULL) != BL_OK) return fprintf(stderr, "%s\n", sim->err), 1;
  compare_counts(sim, "after a run at 5 threads");
  for (size_t i = 0; i < 144; i += 5) bl_particle_glue(sim, i, 0);
  for (size_t i = 2; i < 144; i += 3) bl_particle_glue(sim, i, 1);
  if (bl_sim_prepare(sim) != BL_OK) return fprintf(stderr, "%s\n", sim->err), 1;
  compare_counts(sim, "re-glued");
  bl_sim_free(sim);
  return fails != 0;
}
