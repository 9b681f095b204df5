/* SPDX-License-Identifier: GPL-3.0-or-later */
/* particles.c: the particle arrays (structure of arrays) and per-particle access. */
#include "sim_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int grow(void **ptr, size_t cap, size_t size, size_t old) {
  void *q = realloc(*ptr, cap * size);
  if (!q) return 0;
  memset((char *)q + old * size, 0, (cap - old) * size);
  *ptr = q;
  return 1;
}

/* The double arrays live in one block, each BL_FIELD_STAGGER bytes further from a page
 * boundary than the one before. Allocated apart, large arrays are each mmap'd on their own
 * pages, all at the same offset within a page: the x[i], y[i], ... of one particle then fall in
 * the same cache set, and a loop over 16 of them (the integrator's first half) evicts its own
 * lines from an 8-way L1 on every particle (it ran 7 times slower per array than the second
 * half at 3e5 particles, docs/benchmarks.md). */
#define BL_FIELD_STAGGER 192 /* three cache lines: 25 fields spread over 4800 bytes of offset */
#define ONE(f) +1
enum { BL_NFIELDS = 0 BL_DOUBLE_FIELDS(ONE) };
#undef ONE

static size_t field_stride(size_t cap) {
  const size_t bytes = (cap * sizeof(double) + 4095) / 4096 * 4096; /* page multiples... */
  return bytes + BL_FIELD_STAGGER;                                  /* ...then staggered */
}

/* The block: the double fields, then xyzr (4 doubles a particle, 32-byte aligned), one calloc:
 * a large block comes as fresh zero pages that nothing touches until used, so the peak while the
 * old block is copied stays near the particles in use; and one allocation, freed as one (an
 * xyzr allocated apart, below malloc's mmap threshold once a large block had been freed, stayed
 * in the heap after each growth: 10 B a particle more at 1e6 particles). */
static int grow_doubles(bl_particles *p, size_t cap) {
  const size_t stride = field_stride(cap), fields = BL_NFIELDS * stride;
  const size_t bytes = fields + 32 + cap * 4 * sizeof(double);
  char *block = calloc(1, bytes);
  if (!block) return 0;
  bl_advise_huge(block, bytes);
  size_t f = 0;
#define MOVE(name)                                                                                 \
  {                                                                                                \
    double *to = (double *)(block + f++ * stride);                                                 \
    if (p->cap) memcpy(to, p->name, p->cap * sizeof(double));                                      \
    p->name = to;                                                                                  \
  }
  BL_DOUBLE_FIELDS(MOVE)
#undef MOVE
  double *xyzr = (double *)(block + fields + (32 - (uintptr_t)(block + fields) % 32) % 32);
  if (p->cap) memcpy(xyzr, p->xyzr, p->cap * 4 * sizeof(double));
  p->xyzr = xyzr;
  free(p->doubles);
  p->doubles = block;
  return 1;
}

static uint64_t bits_of(double d) {
  uint64_t u;
  memcpy(&u, &d, sizeof u);
  return u;
}

size_t bl_xyzr_stale(const bl_particles *p) {
  for (size_t i = 0; i < p->n; i++) { /* (bit by bit, a NaN equal to its copy; no memcmp call) */
    const double *h = p->xyzr + 4 * i;
    if ((bits_of(h[0]) ^ bits_of(p->x[i])) | (bits_of(h[1]) ^ bits_of(p->y[i])) |
        (bits_of(h[2]) ^ bits_of(p->z[i])))
      return i;
  }
  return p->n;
}

bl_status bl_particles_reserve(bl_particles *p, size_t cap) {
  if (cap <= p->cap) return BL_OK;
  int ok = grow_doubles(p, cap);
  ok = ok && grow((void **)&p->species, cap, sizeof(int), p->cap);
  ok = ok && grow((void **)&p->glued, cap, 1, p->cap);
  ok = ok && grow((void **)&p->plate_touch, cap, 1, p->cap);
  ok = ok && grow((void **)&p->id, cap, sizeof *p->id, p->cap);
  ok = ok && grow((void **)&p->slot, cap, sizeof *p->slot, p->cap);
  if (!ok) return BL_ENOMEM;
  p->cap = cap;
  return BL_OK;
}

void bl_particles_free(bl_particles *p) {
  free(p->doubles); /* (xyzr with it) */
  free(p->species);
  free(p->glued);
  free(p->plate_touch);
  free(p->id), free(p->slot);
  free(p->mobile_runs);
  free(p->glued_runs);
  memset(p, 0, sizeof *p);
}

size_t bl_particle_count(const bl_sim *sim) { return sim->p.n; }

static int finite3(const double a[3]) { return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]); }

bl_status bl_particle_check_free(bl_sim *sim, const double r[3], double radius) {
  const bl_particles *p = &sim->p;
  double lx = sim->cfg.lx, ly = sim->cfg.ly;
  for (size_t j = 0; j < p->n; j++) {
    double dx = r[0] - p->x[j], dy = r[1] - p->y[j], dz = r[2] - p->z[j];
    if (lx > 0) dx = bl_min_image(dx, lx);
    if (ly > 0) dy = bl_min_image(dy, ly);
    double s = radius + bl_radius(p, j);
    if (dx * dx + dy * dy + dz * dz < s * s * (1 - 1e-9))
      return bl_fail(sim, BL_EOVERLAP,
                     "a particle at (%g, %g, %g) would overlap particle %zu at (%g, %g, %g)", r[0],
                     r[1], r[2], bl_id(p, j) + 1, p->x[j], p->y[j], p->z[j]);
  }
  return BL_OK;
}

bl_status bl_particle_append(bl_sim *sim, int species, const double r[3], const double v[3],
                             size_t *index) {
  const bl_species *s = &sim->species[species];
  bl_particles *p = &sim->p;
  if (p->n == p->cap && bl_particles_reserve(p, p->cap ? 2 * p->cap : 256) != BL_OK)
    return bl_fail(sim, BL_ENOMEM, "out of memory");
  size_t i = p->n++; /* (a new particle's slot is its id: appends never move another) */
  p->id[i] = p->slot[i] = (uint32_t)i;
  p->x[i] = r[0], p->y[i] = r[1], p->z[i] = r[2];
  p->vx[i] = v[0], p->vy[i] = v[1], p->vz[i] = v[2];
  p->wx[i] = p->wy[i] = p->wz[i] = 0;
  p->fx[i] = p->fy[i] = p->fz[i] = p->tx[i] = p->ty[i] = p->tz[i] = 0;
  p->xyzr[4 * i + 3] = s->radius; /* (the radius lives in xyzr) */
  p->species[i] = species;
  p->glued[i] = 0;
  p->px[i] = p->py[i] = 0;
  p->plate_touch[i] = 0;
  if (index) *index = i;
  p->runs_valid = 0;
  sim->nl.valid = 0;
  sim->forces_valid = 0;
  return BL_OK;
}

bl_status bl_particle_add(bl_sim *sim, int species, const double r[3], const double v[3],
                          size_t *index) {
  if (species < 0 || species >= sim->nspecies)
    return bl_fail(sim, BL_EINVAL, "add: unknown species");
  if (!finite3(r) || !finite3(v))
    return bl_fail(sim, BL_EINVAL, "add: position and velocity must be finite numbers");
  const bl_species *s = &sim->species[species];
  if (r[2] < bl_plate_height(sim) + 0.8 * s->radius)
    return bl_fail(sim, BL_EINVAL,
                   "add: a '%s' particle at z = %g m would overlap the plate by more than 20%% "
                   "of its radius",
                   s->name, r[2]);
  bl_status st = bl_particle_check_free(sim, r, s->radius);
  if (st != BL_OK) return st;
  return bl_particle_append(sim, species, r, v, index);
}

void bl_particle_get(const bl_sim *sim, size_t q, double r[3], double v[3], double w[3]) {
  const bl_particles *p = &sim->p;
  const size_t i = bl_slot(p, q);
  if (r) r[0] = p->x[i], r[1] = p->y[i], r[2] = p->z[i];
  if (v) v[0] = p->vx[i], v[1] = p->vy[i], v[2] = p->vz[i];
  if (w) w[0] = p->wx[i], w[1] = p->wy[i], w[2] = p->wz[i];
}

/* Sets particle id q's x[i], y[i], z[i] (i its slot). */
static bl_status set3(bl_sim *sim, size_t q, const double a[3], double *x, double *y, double *z,
                      const char *what) {
  if (q >= sim->p.n) return bl_fail(sim, BL_EINVAL, "no particle %zu", q + 1);
  if (!finite3(a)) return bl_fail(sim, BL_EINVAL, "%s must be finite numbers", what);
  const size_t i = bl_slot(&sim->p, q);
  x[i] = a[0], y[i] = a[1], z[i] = a[2];
  sim->forces_valid = 0;
  return BL_OK;
}

bl_status bl_particle_set_position(bl_sim *sim, size_t q, const double r[3]) {
  bl_particles *p = &sim->p;
  bl_status st = set3(sim, q, r, p->x, p->y, p->z, "position");
  if (st == BL_OK) {
    const size_t i = bl_slot(p, q);
    sim->nl.valid = 0;
    if (p->glued[i]) p->glue_dz[i] = p->z[i] - bl_plate_height(sim);
  }
  return st;
}

bl_status bl_particle_set_velocity(bl_sim *sim, size_t q, const double v[3]) {
  bl_particles *p = &sim->p;
  if (q < p->n && p->glued[bl_slot(p, q)])
    return bl_fail(sim, BL_EINVAL, "particle %zu is glued: its velocity is the plate's", q + 1);
  return set3(sim, q, v, p->vx, p->vy, p->vz, "velocity");
}

bl_status bl_particle_set_spin(bl_sim *sim, size_t q, const double w[3]) {
  bl_particles *p = &sim->p;
  if (q < p->n && p->glued[bl_slot(p, q)])
    return bl_fail(sim, BL_EINVAL, "particle %zu is glued: it does not spin", q + 1);
  return set3(sim, q, w, p->wx, p->wy, p->wz, "spin");
}

int bl_particle_species(const bl_sim *sim, size_t q) { return sim->p.species[bl_slot(&sim->p, q)]; }
int bl_particle_glued(const bl_sim *sim, size_t q) { return sim->p.glued[bl_slot(&sim->p, q)]; }

bl_status bl_particle_glue(bl_sim *sim, size_t q, int glued) {
  bl_particles *p = &sim->p;
  if (q >= p->n) return bl_fail(sim, BL_EINVAL, "no particle %zu", q + 1);
  const size_t i = bl_slot(p, q);
  glued = glued != 0;
  if (p->glued[i] == glued) return BL_OK;
  p->glued[i] = (unsigned char)glued;
  p->runs_valid = 0;
  if (glued) {
    p->glue_dz[i] = p->z[i] - bl_plate_height(sim);
    p->wx[i] = p->wy[i] = p->wz[i] = 0;
    p->vx[i] = p->vy[i] = p->ex[i] = p->ey[i] = 0; /* constant while glued */
    p->vz[i] = p->ez[i] = bl_plate_velocity(sim);
    p->plate_touch[i] = 0;
    p->px[i] = p->py[i] = 0;
  }
  sim->nl.valid = 0;
  sim->forces_valid = 0;
  return BL_OK;
}

/* Splits [0, n) into maximal runs of equal glue state. */
bl_status bl_particles_runs(bl_particles *p) {
  if (p->runs_valid) return BL_OK;
  size_t need = 2 * (p->n / 2 + 2); /* alternating states give at most n/2 + 1 runs of each */
  if (need > p->runs_cap) {
    size_t *m = realloc(p->mobile_runs, need * sizeof *m);
    if (m) p->mobile_runs = m;
    size_t *g = realloc(p->glued_runs, need * sizeof *g);
    if (g) p->glued_runs = g;
    if (!m || !g) return BL_ENOMEM;
    p->runs_cap = need;
  }
  p->nmobile_runs = p->nglued_runs = 0;
  for (size_t i = 0; i < p->n;) {
    size_t j = i;
    while (j < p->n && p->glued[j] == p->glued[i]) j++;
    size_t *runs = p->glued[i] ? p->glued_runs : p->mobile_runs;
    size_t *count = p->glued[i] ? &p->nglued_runs : &p->nmobile_runs;
    runs[2 * *count] = i, runs[2 * *count + 1] = j;
    ++*count;
    i = j;
  }
  p->runs_valid = 1;
  return BL_OK;
}
