/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_list_team.c: the neighbour list built by a team of threads (each thread its particles'
 * rows, cells.c: bl_nlist_build_rows and _finish) is the one-thread list entry for entry: the
 * same rows, partners, owners, images, springs carried over and touch states, at 2 to 5
 * threads, with glued particles scattered among the mobile ones and with the springs of a run;
 * and a threaded run rebuilds its list as often as the one-thread run and ends with the same
 * list. */
#include "test_bilayer.h"

#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

/* A copy of the list's arrays that a build writes. */
typedef struct {
  size_t n, np, *first;
  uint32_t *nbr, *own;
  unsigned char *image, *touch;
  double *z;
} list_copy;

static list_copy copy_of(const bl_sim *sim) {
  const bl_nlist *nl = &sim->nl;
  list_copy c = {sim->p.n, nl->npairs, NULL, NULL, NULL, NULL, NULL, NULL};
  c.first = malloc((c.n + 1) * sizeof *c.first);
  c.nbr = malloc(c.np * sizeof *c.nbr + 1), c.own = malloc(c.np * sizeof *c.own + 1);
  c.image = malloc(c.np + 1), c.touch = malloc(c.np + 1), c.z = malloc(3 * c.np * sizeof *c.z + 1);
  memcpy(c.first, nl->first, (c.n + 1) * sizeof *c.first);
  memcpy(c.nbr, nl->nbr, c.np * sizeof *c.nbr), memcpy(c.own, nl->own, c.np * sizeof *c.own);
  memcpy(c.image, nl->image, c.np), memcpy(c.touch, nl->touch, c.np);
  memcpy(c.z, nl->zx, c.np * sizeof *c.z), memcpy(c.z + c.np, nl->zy, c.np * sizeof *c.z);
  memcpy(c.z + 2 * c.np, nl->zz, c.np * sizeof *c.z);
  return c;
}

static void copy_free(list_copy *c) {
  free(c->first), free(c->nbr), free(c->own), free(c->image), free(c->touch), free(c->z);
}

static int same(const list_copy *a, const list_copy *b) {
  return a->n == b->n && a->np == b->np &&
         !memcmp(a->first, b->first, (a->n + 1) * sizeof *a->first) &&
         !memcmp(a->nbr, b->nbr, a->np * sizeof *a->nbr) &&
         !memcmp(a->own, b->own, a->np * sizeof *a->own) && !memcmp(a->image, b->image, a->np) &&
         !memcmp(a->touch, b->touch, a->np) && !memcmp(a->z, b->z, 3 * a->np * sizeof *a->z);
}

/* Puts a copied list back (the springs a build carries over come from it). */
static void restore(bl_sim *sim, const list_copy *c) {
  bl_nlist *nl = &sim->nl;
  memcpy(nl->first, c->first, (c->n + 1) * sizeof *c->first);
  nl->npairs = c->np;
  memcpy(nl->nbr, c->nbr, c->np * sizeof *c->nbr), memcpy(nl->own, c->own, c->np * 4);
  memcpy(nl->image, c->image, c->np), memcpy(nl->touch, c->touch, c->np);
  memcpy(nl->zx, c->z, c->np * sizeof *c->z), memcpy(nl->zy, c->z + c->np, c->np * 8);
  memcpy(nl->zz, c->z + 2 * c->np, c->np * sizeof *c->z);
}

/* The team build as a run's step does it (sim.c: step_serial, step_rebuild); with `fail`, the
 * last thread's part is marked out of memory before the join, as if it had run out. */
static bl_status team_build(bl_sim *sim, int nt, int fail) {
  bl_status st = BL_OK;
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num(), team = omp_get_num_threads(); /* (as sim_step) */
#pragma omp master
    st = bl_nlist_build_begin(sim, team);
#pragma omp barrier
    if (st == BL_OK) bl_nlist_build_rows(sim, t, team);
#pragma omp barrier
#pragma omp master
    {
      if (st == BL_OK && fail) sim->nl.parts[team - 1].failed = 1;
      if (st == BL_OK) st = bl_nlist_build_join(sim, team);
    }
#pragma omp barrier
    if (st == BL_OK) bl_nlist_build_finish(sim, t, team);
  }
  return st;
}

/* Builds on one thread and on nt, from the same list (the springs carried over come from it):
 * the two lists must be the same. */
static void compare(bl_sim *sim, const char *state) {
  list_copy old = copy_of(sim);
  const int counts[] = {2, 3, 4, 5};
  bl_nlist_build(sim);
  list_copy one = copy_of(sim);
  int touching = 0;
  for (size_t k = 0; k < one.np; k++) touching += one.touch[k] != 0;
  for (size_t s = 0; s < sizeof counts / sizeof *counts; s++) {
    restore(sim, &old);
    const bl_status st = team_build(sim, counts[s], 0);
    list_copy team = copy_of(sim);
    char what[160];
    snprintf(what, sizeof what, "%s, %d threads: the list of one thread (%zu pairs, %d touching)",
             state, counts[s], one.np, touching);
    check(st == BL_OK && one.np > 0 && touching > 0 && same(&one, &team), what);
    copy_free(&team);
  }
  copy_free(&old), copy_free(&one);
}

/* A shared build that fails in join (a thread's part out of memory, set by hand): the list is
 * left empty, consistent and invalid, with the springs kept, and the next build carries them
 * over: the list of a build that had not failed. */
static void failed_build(bl_sim *sim) {
  bl_nlist *nl = &sim->nl;
  list_copy old = copy_of(sim);
  bl_nlist_build(sim);
  list_copy want = copy_of(sim);
  restore(sim, &old);
  const bl_status st = team_build(sim, 2, 1);
  int flat = 1;
  for (size_t i = 0; i <= sim->p.n; i++) flat &= nl->first[i] == 0;
  check(st == BL_ENOMEM && !nl->valid && nl->npairs == 0 && flat && nl->hist_pending,
        "a shared build failed: an empty, consistent, invalid list, the springs kept");
  const bl_status again = bl_nlist_build(sim);
  list_copy got = copy_of(sim);
  check(again == BL_OK && nl->valid && !nl->hist_pending && same(&want, &got),
        "the next build: the list of a build that had not failed, springs carried over");
  copy_free(&old), copy_free(&want), copy_free(&got);
}

int main(void) {
  bl_sim *sim = test_bilayer(100, 0, 0);
  if (!sim || bl_sim_run(sim, 20000, NULL) != BL_OK || bl_particles_runs(&sim->p) != BL_OK)
    return fprintf(stderr, "set-up failed\n"), 1;
  /* the comparisons below put a copied list back before each build: no sort may move the
   * particles under it (a sort happens in the build's serial beginning, the same code at any
   * thread count; the whole runs at the end sort) */
  bl_sim_set_sort_every(sim, 0);
  compare(sim, "all mobile, after a run");
  for (size_t i = 0; i < 144; i += 5) bl_particle_glue(sim, i, 1); /* scattered glued ones */
  if (bl_sim_prepare(sim) != BL_OK || bl_sim_run(sim, 2000, NULL) != BL_OK)
    return fprintf(stderr, "%s\n", sim->err), 1;
  compare(sim, "every fifth heavy glued");
  failed_build(sim);
  bl_sim_free(sim);

  /* whole runs: the same rebuilds and the same final list at 1 and 3 threads */
  bl_sim *one = test_bilayer(100, 0, 0), *three = test_bilayer(100, 0, 0);
  const int ok = one && three && bl_sim_set_threads(three, 3) == BL_OK &&
                 bl_sim_run(one, 8000, NULL) == BL_OK && bl_sim_run(three, 8000, NULL) == BL_OK;
  if (ok) {
    list_copy a = copy_of(one), b = copy_of(three);
    /* (the springs differ in their last bits: threads sum forces in another order) */
    const int rows = a.np == b.np && !memcmp(a.first, b.first, (a.n + 1) * sizeof *a.first) &&
                     !memcmp(a.nbr, b.nbr, a.np * sizeof *a.nbr) &&
                     !memcmp(a.own, b.own, a.np * sizeof *a.own);
    char what[160];
    snprintf(what, sizeof what,
             "8000 steps at 1 and 3 threads: %llu and %llu rebuilds, the same rows",
             (unsigned long long)one->stats.rebuilds, (unsigned long long)three->stats.rebuilds);
    check(rows && one->stats.rebuilds == three->stats.rebuilds && one->stats.rebuilds > 5, what);
    copy_free(&a), copy_free(&b);
  } else {
    check(0, "runs at 1 and 3 threads");
  }
  bl_sim_free(one), bl_sim_free(three);
  return fails != 0;
}
