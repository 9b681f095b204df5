/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_layout.c: the particle arrays of a large system start in different L1 cache sets (a
 * loop over many of them would otherwise evict its own lines on every particle: arrays
 * allocated apart are page-aligned alike), and growing them keeps their values and zeroes the
 * new part. */
#include "sim_internal.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

int main(void) {
  bl_config cfg = {.lx = 0.1, .ly = 0.1, .dt = 1e-5, .gravity = 9.81, .seed = 1};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) return fprintf(stderr, "%s\n", err), 1;
  bl_particles *p = &sim->p;
#define ADDRESS(f) &p->f,
  double *const *fields[] = {BL_DOUBLE_FIELDS(ADDRESS)};
#undef ADDRESS
  const int nf = (int)(sizeof fields / sizeof *fields);
  /* values before growing */
  for (int f = 0; f < nf; f++)
    for (size_t i = 0; i < p->cap; i++) (*fields[f])[i] = f + 1e-3 * (double)i;
  const size_t old = p->cap, big = (size_t)1 << 18; /* 2 MiB per array: mmap'd by malloc */
  check(bl_particles_reserve(p, big) == BL_OK, "reserve 262144 particles");
  int kept = 1, zero = 1;
  for (int f = 0; f < nf; f++) {
    for (size_t i = 0; i < old; i++) kept &= (*fields[f])[i] == f + 1e-3 * (double)i;
    for (size_t i = old; i < big; i++) zero &= (*fields[f])[i] == 0;
  }
  check(kept, "values kept across the growth");
  check(zero, "the new part zeroed");
  /* the L1 set (64-byte line, 64 sets) of each array's start: all different */
  int distinct = 1;
  for (int f = 0; f < nf; f++)
    for (int g = f + 1; g < nf; g++) {
      const uintptr_t a = ((uintptr_t)*fields[f] >> 6) & 63, b = ((uintptr_t)*fields[g] >> 6) & 63;
      if (a == b) {
        printf("arrays %d and %d start in the same cache set (%lu)\n", f, g, (unsigned long)a);
        distinct = 0;
      }
    }
  char what[64];
  snprintf(what, sizeof what, "%d arrays in %d different L1 sets", nf, nf);
  check(nf <= 64 && distinct, what);
  bl_sim_free(sim);
  return fails != 0;
}
