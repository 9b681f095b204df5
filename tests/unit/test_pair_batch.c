/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_pair_batch.c: the batched, vectorised pair kernel for linear laws (pair_kernel.c) gives
 * the pair-by-pair kernel's results bit for bit: a settling vibrated bilayer with friction, run
 * both ways (sim->pair_by_pair), at 1, 2 and 3 threads, clamped, with frictionless and
 * spring-less pairs among the laws, with the heavy layer glued, and glued and unglued between
 * runs; every particle's position, velocity, spin, force and torque and every pair's spring and
 * touch state compared. */
#include "test_bilayer.h"

#include <string.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

typedef struct {
  int threads, clamp;
  int glue;     /* 1: the heavy layer glued; 2: glued, then unglued, between runs */
  int mixed;    /* heavy-light frictionless, light-light without a tangential spring */
  int prefetch; /* the large systems' gather (prefetching), which this small one would not use */
} scene;

static bl_sim *bilayer(int pair_by_pair, scene sc) {
  bl_sim *sim = test_bilayer(60, sc.clamp, sc.mixed);
  if (!sim || bl_sim_set_threads(sim, sc.threads) != BL_OK) return bl_sim_free(sim), NULL;
  sim->pair_by_pair = pair_by_pair;
  if (sc.prefetch) sim->prefetch_min = 0;
  return sim;
}

static int run(bl_sim *sim, scene sc, uint64_t steps) {
  const int heavy = 0;
  if (sc.glue == 1 && bl_species_glue(sim, heavy, 1) != BL_OK) return 0;
  if (bl_sim_run(sim, steps, NULL) != BL_OK) return printf("run: %s\n", sim->err), 0;
  if (sc.glue != 2) return 1;
  return bl_species_glue(sim, heavy, 1) == BL_OK && bl_sim_run(sim, steps, NULL) == BL_OK &&
         bl_species_glue(sim, heavy, 0) == BL_OK && bl_sim_run(sim, steps, NULL) == BL_OK;
}

static int same(const double *a, const double *b, size_t n) { return !memcmp(a, b, n * sizeof *a); }

static int alike(const bl_sim *a, const bl_sim *b) {
  const bl_particles *p = &a->p, *q = &b->p;
  const bl_nlist *l = &a->nl, *m = &b->nl;
  const size_t n = p->n;
  if (n != q->n || l->npairs != m->npairs) return 0;
  int ok = same(p->x, q->x, n) && same(p->y, q->y, n) && same(p->z, q->z, n) &&
           same(p->vx, q->vx, n) && same(p->vy, q->vy, n) && same(p->vz, q->vz, n) &&
           same(p->wx, q->wx, n) && same(p->wy, q->wy, n) && same(p->wz, q->wz, n);
  for (size_t i = 0; ok && i < n; i++) /* (a glued particle's forces are not read) */
    ok = p->glued[i] || (p->fx[i] == q->fx[i] && p->fy[i] == q->fy[i] && p->fz[i] == q->fz[i] &&
                         p->tx[i] == q->tx[i] && p->ty[i] == q->ty[i] && p->tz[i] == q->tz[i]);
  return ok && same(l->zx, m->zx, l->npairs) && same(l->zy, m->zy, l->npairs) &&
         same(l->zz, m->zz, l->npairs) && !memcmp(l->touch, m->touch, l->npairs);
}

static void compare(scene sc) {
  bl_sim *batched = bilayer(0, sc), *single = bilayer(1, sc);
  char what[160];
  snprintf(what, sizeof what, "%d thread(s)%s%s%s%s: alike bit for bit", sc.threads,
           sc.clamp ? ", clamped" : "",
           sc.glue == 1 ? ", heavy glued"
           : sc.glue    ? ", re-glued"
                        : "",
           sc.mixed ? ", frictionless and spring-less pairs" : "",
           sc.prefetch ? ", prefetching" : "");
  const int ok = batched && single && run(batched, sc, 20000) && run(single, sc, 20000);
  check(ok && alike(batched, single), what);
  size_t touching = 0;
  for (size_t k = 0; ok && k < batched->nl.npairs; k++) touching += batched->nl.touch[k] != 0;
  snprintf(what, sizeof what, "  with contacts to compare (%zu touching at the end)", touching);
  check(touching > 30, what);
  bl_sim_free(batched), bl_sim_free(single);
}

int main(void) {
  /* the README's threshold: systems from 131072 particles on prefetch (docs/benchmarks.md) */
  bl_sim *fresh = test_bilayer(10, 0, 0);
  check(fresh && fresh->prefetch_min == 131072, "prefetching from 131072 particles by default");
  bl_sim_free(fresh);
  compare((scene){1, 0, 0, 0, 0});
  compare((scene){2, 0, 0, 0, 0});
  compare((scene){3, 0, 0, 0, 0});
  compare((scene){1, 1, 0, 0, 0});
  compare((scene){1, 0, 0, 1, 0});
  compare((scene){3, 0, 1, 0, 0});
  compare((scene){2, 1, 2, 1, 0});
  compare((scene){1, 0, 0, 0, 1});
  compare((scene){2, 0, 1, 1, 1});
  return fails != 0;
}
