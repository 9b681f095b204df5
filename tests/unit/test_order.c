/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_order.c: the storage order that follows space (order.c). A list build where a sort is
 * due stores the particles anew in the cells' order: the glued ones first, then the mobile
 * ones, each group by cell (rows of cells along y, so a thread's share is a slab); id and slot
 * stay inverse permutations; every particle keeps, by its index, its position, velocity, spin,
 * force, torque, species, glue state and plate spring to the bit; the springs of the touching
 * pairs are carried over to the same pairs; and the forces evaluated on the sorted storage are
 * those of the unsorted one to round-off (only the order of the sums differs). */
#include "test_bilayer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LIGHT 400 /* light spheres: three layers, many contacts that go on */

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

/* What a particle carries, by index. */
typedef struct {
  double r[3], v[3], w[3], f[3], t[3], e[3], plate[2], glue_dz, radius;
  int species, glued, plate_touch;
} particle;

static particle *snapshot(bl_sim *sim) {
  const bl_particles *p = &sim->p;
  particle *a = calloc(p->n + 1, sizeof *a);
  for (size_t q = 0; a && q < p->n; q++) {
    const size_t i = bl_slot(p, q);
    bl_particle_get(sim, q, a[q].r, a[q].v, a[q].w);
    const double f[3] = {p->fx[i], p->fy[i], p->fz[i]}, t[3] = {p->tx[i], p->ty[i], p->tz[i]};
    const double e[3] = {p->ex[i], p->ey[i], p->ez[i]};
    memcpy(a[q].f, f, sizeof f), memcpy(a[q].t, t, sizeof t), memcpy(a[q].e, e, sizeof e);
    a[q].glue_dz = p->glue_dz[i], a[q].radius = bl_radius(p, i);
    a[q].plate[0] = p->px[i], a[q].plate[1] = p->py[i], a[q].plate_touch = p->plate_touch[i];
    a[q].species = bl_particle_species(sim, q), a[q].glued = bl_particle_glued(sim, q);
  }
  return a;
}

/* The touching pairs' springs, by the pair's indices (lower first), in a table of n x n. */
static double *springs(const bl_sim *sim) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const size_t n = p->n;
  double *z = calloc(3 * n * n, sizeof *z);
  for (size_t k = 0; z && k < nl->npairs; k++) {
    if (!nl->touch[k]) continue;
    size_t a = bl_id(p, nl->own[k]), b = bl_id(p, nl->nbr[k]);
    const double sgn = a < b ? 1 : -1; /* (j's displacement relative to i: the other way, -) */
    if (a > b) a ^= b, b ^= a, a ^= b;
    const double v[3] = {sgn * nl->zx[k], sgn * nl->zy[k], sgn * nl->zz[k]};
    memcpy(z + 3 * (a * n + b), v, sizeof v);
  }
  return z;
}

/* Whether the storage is in the cells' order, glued first; and id, slot inverse. */
static int in_cell_order(const bl_sim *sim) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  int ok = 1, last_glued = 1, last_cell = -1;
  for (size_t s = 0; s < p->n; s++) {
    const int cy = (int)(p->y[s] / nl->cw_y), cx = (int)(p->x[s] / nl->cw_x);
    const int cell =
        (cy < nl->ncy ? cy : nl->ncy - 1) * nl->ncx + (cx < nl->ncx ? cx : nl->ncx - 1);
    if (p->glued[s] != last_glued) ok &= p->glued[s] < last_glued, last_cell = -1;
    ok &= cell >= last_cell && p->slot[p->id[s]] == s;
    last_glued = p->glued[s], last_cell = cell;
  }
  return ok;
}

/* A new test bilayer holding sim's state by index (positions, velocities, spins, glue), its
 * storage in creation order, with sorting every build or never. */
static bl_sim *state_copy(bl_sim *sim, int sort) {
  bl_sim *c = test_bilayer(LIGHT, 0, 0);
  int ok = c && bl_particle_count(c) == bl_particle_count(sim) &&
           bl_sim_set_sort_every(c, sort) == BL_OK;
  for (size_t q = 0; ok && q < bl_particle_count(sim); q++) {
    particle a;
    bl_particle_get(sim, q, a.r, a.v, a.w);
    ok = bl_particle_set_position(c, q, a.r) == BL_OK &&
         bl_particle_glue(c, q, bl_particle_glued(sim, q)) == BL_OK;
    ok = ok && (bl_particle_glued(c, q) || (bl_particle_set_velocity(c, q, a.v) == BL_OK &&
                                            bl_particle_set_spin(c, q, a.w) == BL_OK));
  }
  if (!ok) bl_sim_free(c), c = NULL;
  return c;
}

/* Two species of different radii, sorted at every build: each particle's radius (which lives
 * in the packed positions only) is its species' after the sorts. */
static int radii_follow(void) {
  bl_config cfg = {.dt = 1e-5, .gravity = 9.81, .seed = 3};
  bl_sim *sim;
  char err[256];
  int s[3] = {0, 0, BL_PLATE}, ok = bl_sim_new(&cfg, &sim, err, sizeof err) == BL_OK;
  const double radius[2] = {1.5e-3, 0.9e-3};
  ok = ok && bl_species_add(sim, "big", 9.25e-5, radius[0], &s[0]) == BL_OK &&
       bl_species_add(sim, "small", 2e-5, radius[1], &s[1]) == BL_OK;
  for (int a = 0; ok && a < 2; a++)
    for (int b = a; ok && b < 3; b++)
      ok = bl_contact_from_restitution(sim, s[a], s[b], 0.5, 2e-4, 0.5, 2.0 / 7, 0) == BL_OK;
  ok = ok && bl_sim_lattice(sim, s[0], 12, 12, 0.9) == BL_OK &&
       bl_sim_scatter(sim, s[1], 300) == BL_OK && bl_plate_gamma(sim, 0.8, 50, 0) == BL_OK &&
       bl_sim_set_sort_every(sim, 1) == BL_OK && bl_sim_run(sim, 2000, NULL) == BL_OK;
  size_t wrong = 0, moved = 0;
  for (size_t q = 0; ok && q < bl_particle_count(sim); q++)
    wrong += bl_radius(&sim->p, bl_slot(&sim->p, q)) != radius[bl_particle_species(sim, q)],
        moved += bl_slot(&sim->p, q) != q;
  char what[160];
  snprintf(what, sizeof what,
           "two radii, %llu sorts: %zu particles elsewhere than their index, each with its "
           "species' radius",
           ok ? (unsigned long long)sim->stats.sorts : 0ULL, moved);
  check(ok && sim->stats.sorts > 5 && moved > 100 && wrong == 0, what);
  bl_sim_free(sim);
  return 0;
}

int main(void) {
  bl_sim *sim = test_bilayer(LIGHT, 0, 0), *plain = test_bilayer(LIGHT, 0, 0);
  if (!sim || !plain) return 1;
  for (size_t q = 0; q < 144; q += 7) bl_particle_glue(sim, q, 1), bl_particle_glue(plain, q, 1);
  bl_sim_set_sort_every(plain, 0);
  check(bl_sim_sort_every(sim) == BL_SORT_EVERY && BL_SORT_EVERY > 0, "sorting is the default");
  if (bl_sim_run(sim, 3000, NULL) != BL_OK || bl_sim_run(plain, 3000, NULL) != BL_OK)
    return fprintf(stderr, "%s %s\n", sim->err, plain->err), 1;
  size_t moved = 0;
  for (size_t s = 0; s < sim->p.n; s++) moved += sim->p.id[s] != s;
  char what[200];
  snprintf(what, sizeof what,
           "3000 steps: %llu sorts (%llu rebuilds), %zu of %zu particles elsewhere than their "
           "index; the unsorted run: %llu sorts",
           (unsigned long long)sim->stats.sorts, (unsigned long long)sim->stats.rebuilds, moved,
           sim->p.n, (unsigned long long)plain->stats.sorts);
  check(sim->stats.sorts >= 2 && moved > sim->p.n / 2 && plain->stats.sorts == 0, what);

  /* one more build that sorts, after one that does not (it wraps the positions into the box,
   * which every build does): everything by index unchanged, to the bit */
  bl_sim_set_sort_every(sim, 0);
  bl_nlist_build(sim);
  particle *before = snapshot(sim);
  double *zb = springs(sim);
  uint32_t *ids = malloc(sim->p.n * sizeof *ids);
  if (ids) memcpy(ids, sim->p.id, sim->p.n * sizeof *ids);
  const uint64_t sorts = sim->stats.sorts;
  bl_sim_set_sort_every(sim, 1);
  const int built = bl_nlist_build(sim) == BL_OK;
  particle *after = snapshot(sim);
  double *za = springs(sim);
  const size_t n = sim->p.n;
  size_t changed = 0, noted = 0; /* (x0, y0, z0 are the sort's scratch, noted anew after it) */
  for (size_t k = 0; ids && k < n; k++)
    changed += ids[k] != sim->p.id[k], noted += sim->p.x0[k] == sim->p.x[k] &&
                                                sim->p.y0[k] == sim->p.y[k] &&
                                                sim->p.z0[k] == sim->p.z[k];
  snprintf(what, sizeof what,
           "a build with a sort due: %zu particles moved to another slot; glued first, then "
           "mobile, each by cell; id and slot inverse; the positions of the build noted (%zu), "
           "the packed copies in step",
           changed, noted);
  check(built && sim->stats.sorts == sorts + 1 && changed > 0 && noted == n && in_cell_order(sim) &&
            bl_xyzr_stale(&sim->p) == n,
        what);
  check(before && after && !memcmp(before, after, n * sizeof *before),
        "every particle by index: position, velocity, spin, force, torque, dashpot estimate, "
        "plate spring and state, species, glue and its height the same bits");
  int touching = 0;
  for (size_t k = 0; k < sim->nl.npairs; k++) touching += sim->nl.touch[k] != 0;
  snprintf(what, sizeof what, "the %d touching pairs' springs carried over to the same pairs",
           touching);
  check(zb && za && touching > 20 && !memcmp(zb, za, 3 * n * n * sizeof *za), what);
  free(before), free(after), free(zb), free(za), free(ids);

  /* the forces on the sorted storage: those of the same state stored unsorted, to round-off
   * (two copies of sim's state by index, springs from zero; the second sorts at its first
   * build) */
  bl_sim *copy[2] = {state_copy(sim, 0), state_copy(sim, 1)};
  double worst = 0, scale = 0;
  int ready = copy[0] && copy[1] && bl_sim_prepare(copy[0]) == BL_OK &&
              bl_sim_prepare(copy[1]) == BL_OK && copy[0]->stats.sorts == 0 &&
              copy[1]->stats.sorts == 1;
  for (size_t q = 0; ready && q < n; q++) {
    double f[3], g[3], t[3], u[3];
    bl_particle_force(copy[1], q, f, t), bl_particle_force(copy[0], q, g, u);
    if (bl_particle_glued(sim, q)) continue;
    for (int c = 0; c < 3; c++)
      worst = fmax(worst, fmax(fabs(f[c] - g[c]), fabs(t[c] - u[c]))),
      scale = fmax(scale, fabs(g[c]));
  }
  snprintf(what, sizeof what,
           "forces and torques on the sorted storage against the same state unsorted: %.2e of "
           "%.2e N",
           worst, scale);
  check(ready && scale > 0 && worst <= 1e-12 * scale, what);
  bl_sim_free(copy[0]), bl_sim_free(copy[1]);
  bl_sim_free(sim), bl_sim_free(plain);
  radii_follow();
  return fails != 0;
}
