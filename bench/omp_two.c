// SPDX-License-Identifier: GPL-3.0-or-later
/* omp_two.c: the smallest program shaped like bilayer's step, to tell whether two OpenMP threads
 * can pay on this machine at all: per step each thread updates its half of N particles (a few
 * flops each, as the integrator), meets the other at B barriers, and reads the whole array once
 * (as the pair loop reads every particle). No physics: if two threads of this program are not
 * near twice as fast as one, the host's scheduling of the second core bounds bilayer too.
 *   omp_two THREADS N STEPS BARRIERS   -> "threads T: S ns per step, P element-steps/s"
 * Built and run by bench/omp_two.sh; not part of the library. */
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: omp_two THREADS N STEPS BARRIERS\n");
    return 2;
  }
  const int nt = atoi(argv[1]), barriers = atoi(argv[4]);
  const long n = atol(argv[2]), steps = atol(argv[3]);
  if (nt < 1 || n < 2 || steps < 1 || barriers < 1) {
    fprintf(stderr, "omp_two: THREADS, N, STEPS and BARRIERS must be positive (N at least 2)\n");
    return 2;
  }
  double *x = malloc((size_t)n * sizeof *x), *v = malloc((size_t)n * sizeof *v);
  double *f = malloc((size_t)n * sizeof *f);
  if (!x || !v || !f) return 1;
  for (long i = 0; i < n; i++) x[i] = (double)i / (double)n, v[i] = 1e-3, f[i] = 0;
  double t0 = omp_get_wtime();
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num(), m = omp_get_num_threads();
    const long lo = n * t / m, hi = n * (t + 1) / m;
    for (long s = 0; s < steps; s++) {
      for (long i = lo; i < hi; i++) v[i] += 1e-6 * f[i], x[i] += 1e-5 * v[i]; /* the drift */
      for (int b = 1; b < barriers; b++) {
#pragma omp barrier
      }
#pragma omp barrier
      /* the "pair loop": each own particle reads its neighbours in index order, some of them
       * the other thread's, written before the barrier */
      for (long i = lo; i < hi; i++) {
        const long j = i + 1 < n ? i + 1 : 0, k = i > 0 ? i - 1 : n - 1;
        f[i] = (x[j] - x[i]) - (x[i] - x[k]);
      }
#pragma omp barrier
    }
  }
  double wall = omp_get_wtime() - t0, check = 0;
  for (long i = 0; i < n; i++) check += x[i];
  printf("threads %d: %.4g ns per step, %.4g element-steps/s (check %.6f)\n", nt,
         wall / (double)steps * 1e9, (double)n * (double)steps / wall, check);
  free(x), free(v), free(f);
  return 0;
}
