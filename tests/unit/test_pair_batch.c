/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_pair_batch.c: the batched, vectorised pair kernel for linear laws (pair_kernel.c) gives
 * the pair-by-pair kernel's results bit for bit: a vibrated bilayer with friction, at one and
 * two threads, unclamped and clamped, run both ways and every particle's position, velocity and
 * spin compared, and so is every contact's spring. */
#include "sim_internal.h"

#include <stdio.h>
#include <string.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

/* A 12 x 12 heavy lattice near close packing under 60 light spheres on a plate at Gamma = 0.8,
 * 50 Hz: many contacts that go on, sticking and slipping, and collisions. */
static bl_sim *bilayer(int pair_by_pair, int threads, int clamp) {
  bl_config cfg = {.dt = 1e-5, .gravity = 9.81, .seed = 7};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) return fprintf(stderr, "%s\n", err), NULL;
  int heavy, light;
  if (bl_species_add(sim, "heavy", 9.25e-5, 1.5e-3, &heavy) != BL_OK ||
      bl_species_add(sim, "light", 2.29e-5, 1.5e-3, &light) != BL_OK)
    return NULL;
  const int s[3] = {heavy, light, BL_PLATE};
  for (int a = 0; a < 2; a++)
    for (int b = a; b < 3; b++)
      if (bl_contact_from_restitution(sim, s[a], s[b], 0.5, 2e-4, 0.5, 2.0 / 7, clamp) != BL_OK)
        return NULL;
  if (bl_sim_lattice(sim, heavy, 12, 12, 0.9) != BL_OK || bl_sim_scatter(sim, light, 60) != BL_OK ||
      bl_plate_gamma(sim, 0.8, 50, 0) != BL_OK || bl_sim_set_threads(sim, threads) != BL_OK ||
      bl_sim_set_thread_min(sim, 0) != BL_OK)
    return NULL;
  sim->pair_by_pair = pair_by_pair;
  return sim;
}

static int same(const double *a, const double *b, size_t n) { return !memcmp(a, b, n * sizeof *a); }

static void compare(int threads, int clamp) {
  bl_sim *batched = bilayer(0, threads, clamp), *single = bilayer(1, threads, clamp);
  char what[128];
  if (!batched || !single) {
    check(0, "set up the bilayer");
    return;
  }
  int ok = bl_sim_run(batched, 20000, NULL) == BL_OK && bl_sim_run(single, 20000, NULL) == BL_OK;
  if (!ok) printf("run: %s%s\n", batched->err, single->err);
  const bl_particles *p = &batched->p, *q = &single->p;
  const bl_nlist *l = &batched->nl, *m = &single->nl;
  size_t touching = 0;
  for (size_t k = 0; ok && k < l->npairs; k++) touching += l->touch[k] != 0;
  ok = ok && p->n == q->n && same(p->x, q->x, p->n) && same(p->z, q->z, p->n) &&
       same(p->vx, q->vx, p->n) && same(p->vz, q->vz, p->n) && same(p->wx, q->wx, p->n) &&
       same(p->wy, q->wy, p->n) && same(p->wz, q->wz, p->n);
  ok = ok && l->npairs == m->npairs && same(l->zx, m->zx, l->npairs) &&
       same(l->zy, m->zy, l->npairs) && !memcmp(l->touch, m->touch, l->npairs);
  snprintf(what, sizeof what, "%d thread(s), %s: 20000 steps alike bit for bit (%zu particles)",
           threads, clamp ? "clamped" : "unclamped", p->n);
  check(ok, what);
  snprintf(what, sizeof what, "the test has contacts to compare (%zu touching at the end)",
           touching);
  check(touching > 100, what);
  bl_sim_free(batched), bl_sim_free(single);
}

int main(void) {
  compare(1, 0);
  compare(2, 0);
  compare(1, 1);
  return fails != 0;
}
