/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_candidates.c: the candidate test (bl_pair_candidates, pair_kernel.c: four pairs at a
 * time from the packed positions with AVX2, row by row from the arrays without) keeps exactly
 * the list entries whose pair overlaps or touched, in order, over the whole list and over
 * ranges that start and end anywhere (within rows too); and the packed positions it reads (xyzr) equal the particle arrays
 * after runs on one and two threads with list rebuilds, with glued particles riding the plate,
 * and after a particle is moved by hand. The staleness check itself is checked too. */
#include "contact_terms.h"
#include "test_bilayer.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

/* The entries of [k0, k1) that the kernel would look at, by the kernel's expression. */
static size_t reference(const bl_sim *sim, size_t k0, size_t k1, uint32_t *want) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  size_t n = 0;
  for (size_t k = k0; k < k1; k++) {
    double ox, oy;
    bl_nlist_shift(sim, k, &ox, &oy);
    const size_t i = nl->own[k], j = nl->nbr[k];
    const double dx = p->x[j] + ox - p->x[i], dy = p->y[j] + oy - p->y[i], dz = p->z[j] - p->z[i];
    const double s = bl_radius(p, i) + bl_radius(p, j), r2 = dx * dx + dy * dy + dz * dz;
    if (!(r2 >= s * s) || nl->touch[k]) want[n++] = (uint32_t)k;
  }
  return n;
}

/* The candidate test against the reference over the whole list and 60 ranges; returns the
 * number of candidates over the whole list. */
static size_t candidates_agree(bl_sim *sim, const char *what) {
  const size_t np = sim->nl.npairs;
  uint32_t *want = malloc((np + 1) * sizeof *want), *got = malloc((np + 1) * sizeof *got);
  int ok = want && got && np > 100;
  size_t whole = 0;
  unsigned seed = 99;
  for (int r = 0; ok && r <= 60; r++) {
    size_t k0 = 0, k1 = np;
    if (r > 0) { /* a range that starts and ends anywhere, in a row or at its ends */
      seed = seed * 1103515245u + 12345u, k0 = (seed >> 8) % np;
      seed = seed * 1103515245u + 12345u, k1 = k0 + 1 + (seed >> 8) % (r < 30 ? 13 : np - k0);
      k1 = k1 < np ? k1 : np;
    }
    const size_t nwant = reference(sim, k0, k1, want);
    const size_t ngot = bl_pair_candidates(sim, k0, k1, got);
    ok = ngot == nwant && !memcmp(got, want, ngot * sizeof *want);
    if (r == 0) whole = ngot;
  }
  free(want), free(got);
  char line[160];
  snprintf(line, sizeof line, "%s: the candidate test keeps the pairs that overlap or touched",
           what);
  check(ok && whole > 0, line);
  return whole;
}

static void synced(const bl_sim *sim, const char *what) {
  char line[160];
  snprintf(line, sizeof line, "%s: the packed positions equal the particle arrays", what);
  check(bl_xyzr_stale(&sim->p) == sim->p.n, line);
}

int main(void) {
  bl_sim *sim = test_bilayer(60, 0, 0);
  if (!sim) return 1;
  bl_particles *p = &sim->p;
  bl_stats st;
  check(bl_sim_run(sim, 4000, NULL) == BL_OK, "4000 steps on one thread (the layers land)");
  bl_sim_stats(sim, &st);
  check(st.rebuilds > 1, "the list was rebuilt during them");
  synced(sim, "one thread");
  const size_t c1 = candidates_agree(sim, "one thread");
  /* touch flags set at random on entries that do not overlap: kept as well */
  unsigned char *saved = malloc(sim->nl.npairs + 1);
  memcpy(saved, sim->nl.touch, sim->nl.npairs);
  for (size_t k = 0; k < sim->nl.npairs; k += 7) sim->nl.touch[k] |= STICKING;
  check(candidates_agree(sim, "touch flags set by hand") > c1, "more candidates with them");
  memcpy(sim->nl.touch, saved, sim->nl.npairs);
  free(saved);

  check(bl_sim_set_threads(sim, 2) == BL_OK && bl_sim_run(sim, 300, NULL) == BL_OK,
        "300 steps on two threads");
  synced(sim, "two threads");
  candidates_agree(sim, "two threads");

  for (size_t i = 0; i < 144; i += 3) bl_particle_glue(sim, i, 1); /* a third of the heavy ones */
  check(bl_sim_run(sim, 300, NULL) == BL_OK, "300 steps with glued particles");
  synced(sim, "glued particles on the moving plate");
  candidates_agree(sim, "glued particles");

  const double r[3] = {p->x[150] + 1e-4, p->y[150], p->z[150] + 2e-3};
  check(bl_particle_set_position(sim, 150, r) == BL_OK && bl_sim_prepare(sim) == BL_OK,
        "a light particle moved by hand, forces made anew");
  synced(sim, "moved by hand");
  candidates_agree(sim, "moved by hand");

  p->xyzr[4 * 77 + 1] += 1e-9; /* the check finds a stale copy */
  check(bl_xyzr_stale(p) == 77, "a stale copy is found (particle 78)");
  bl_sim_free(sim);
  return fails ? 1 : 0;
}
