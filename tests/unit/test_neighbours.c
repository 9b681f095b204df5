/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_neighbours.c: the Verlet list equals a brute-force O(N^2) search on random periodic
 * configurations, including contacts across the corners of the box. */
#include "bilayer.h"

#include <gsl/gsl_rng.h>
#include <stdio.h>
#include <stdlib.h>

static int fails;

static bl_sim *make(double lx, double ly) {
  bl_config cfg = {.lx = lx, .ly = ly, .dt = 1e-6, .gravity = 0, .seed = 7, .skin = 2e-4};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) fprintf(stderr, "%s\n", err), exit(1);
  int a, b;
  bl_species_add(sim, "a", 1e-4, 1.5e-3, &a);
  bl_species_add(sim, "b", 3e-5, 1.0e-3, &b);
  return sim;
}

static void compare(bl_sim *sim, const char *what) {
  size_t cap = 1 << 20;
  size_t *p1 = malloc(2 * cap * sizeof *p1), *p2 = malloc(2 * cap * sizeof *p2);
  double margins[] = {0, 1e-4, 2e-4};
  for (int m = 0; m < 3; m++) {
    size_t n1 = bl_sim_pairs_list(sim, margins[m], p1, cap);
    size_t n2 = bl_sim_pairs_brute(sim, margins[m], p2, cap);
    int same = n1 == n2;
    for (size_t k = 0; same && k < 2 * n1; k++) same = p1[k] == p2[k];
    printf("%-40s margin %.0e: list %zu pairs, brute force %zu: %s\n", what, margins[m], n1, n2,
           same ? "equal" : "DIFFERENT");
    fails += !same;
  }
  free(p1), free(p2);
}

/* Random particles, overlaps allowed, in a slab of height h, glued ones mixed in. */
static void random_config(unsigned long seed, int n, double h, int glue) {
  bl_sim *sim = make(0.02, 0.017);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  for (int k = 0; k < n; k++) {
    double r[3] = {gsl_rng_uniform(rng) * 0.02, gsl_rng_uniform(rng) * 0.017,
                   2e-3 + gsl_rng_uniform(rng) * h};
    double v[3] = {0, 0, 0};
    size_t idx;
    /* add far above, then move into place: overlaps are wanted, the search must not care */
    double far[3] = {0.01, 0.01, 0.01 * (k + 1)};
    if (bl_particle_add(sim, k % 3 == 0, far, v, &idx) != BL_OK) exit(1);
    bl_particle_set_position(sim, idx, r);
    if (glue && k % 4 == 0) bl_particle_glue(sim, idx, 1);
  }
  char what[64];
  snprintf(what, sizeof what, "random seed %lu, %zu particles%s", seed, bl_particle_count(sim),
           glue ? ", some glued" : "");
  compare(sim, what);
  gsl_rng_free(rng);
  bl_sim_free(sim);
}

/* Four particles at the four corners of the box, 1 mm from the edges, touch each other only
 * across the edges and the corners: 4 edge pairs and 2 diagonal pairs. */
static void corners(void) {
  double lx = 0.02, ly = 0.017, e = 1.0e-3, v[3] = {0, 0, 0};
  bl_sim *sim = make(lx, ly);
  double pos[4][3] = {{e, e, 2e-3}, {lx - e, e, 2e-3}, {e, ly - e, 2e-3}, {lx - e, ly - e, 2e-3}};
  for (int k = 0; k < 4; k++) {
    double far[3] = {0.01, 0.01, 0.01 * (k + 1)};
    size_t idx;
    bl_particle_add(sim, 0, far, v, &idx);
    bl_particle_set_position(sim, idx, pos[k]);
  }
  size_t pairs[64];
  size_t n = bl_sim_pairs_list(sim, 0, pairs, 32);
  printf("corners: %zu contacts across the box edges and corners (expected 6)\n", n);
  fails += n != 6;
  compare(sim, "corners");
  bl_sim_free(sim);
}

int main(void) {
  corners();
  for (unsigned long seed = 1; seed <= 5; seed++) random_config(seed, 150, 6e-3, 0);
  for (unsigned long seed = 6; seed <= 8; seed++) random_config(seed, 150, 3e-3, 1);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails != 0;
}
