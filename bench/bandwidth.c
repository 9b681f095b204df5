/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bandwidth.c: what one core of this machine streams from memory, the floor under a large
 * system's cost per particle-step (docs/benchmarks.md, thirteenth round): a read (sum), a copy
 * and a triad (a = b + s c) over arrays of 128 MiB each, far beyond the last-level cache, best
 * of ROUNDS passes; bytes counted as the program reads and writes them (a write also reads its
 * line first: the "write-allocate" traffic is not counted, as STREAM does not).
 *   cc -O3 -march=native bench/bandwidth.c -o bandwidth && ./bandwidth [ROUNDS] */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { N = 1 << 24 }; /* doubles: 128 MiB an array */

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv) {
  const int rounds = argc > 1 ? atoi(argv[1]) : 7;
  double *a = malloc(N * sizeof *a), *b = malloc(N * sizeof *b), *c = malloc(N * sizeof *c);
  if (!a || !b || !c) return fprintf(stderr, "out of memory\n"), 1;
  for (size_t i = 0; i < N; i++) a[i] = 1, b[i] = 2, c[i] = 3;
  double best[3] = {1e30, 1e30, 1e30}, sink = 0;
  for (int r = 0; r < rounds; r++) {
    double t0 = now(), s = 0, part[8] = {0};
    for (size_t i = 0; i < N; i += 8) /* eight sums: one would be bound by the add's latency */
      for (int q = 0; q < 8; q++) part[q] += b[i + (size_t)q];
    for (int q = 0; q < 8; q++) s += part[q];
    double t1 = now();
    for (size_t i = 0; i < N; i++) a[i] = b[i];
    double t2 = now();
    for (size_t i = 0; i < N; i++) a[i] = b[i] + 0.5 * c[i];
    double t3 = now();
    sink += s + a[r];
    const double t[3] = {t1 - t0, t2 - t1, t3 - t2};
    for (int k = 0; k < 3; k++) best[k] = t[k] < best[k] ? t[k] : best[k];
  }
  const double mb = N * sizeof(double) / 1e9; /* GB an array */
  printf("read %.1f GB/s, copy %.1f GB/s, triad %.1f GB/s (one core, best of %d; %g)\n",
         mb / best[0], 2 * mb / best[1], 3 * mb / best[2], rounds, sink > 0 ? 1.0 : 0.0);
  free(a), free(b), free(c);
  return 0;
}
