/* SPDX-License-Identifier: GPL-3.0-or-later */
/* integrate.c: velocity Verlet over the mobile particles (translation, and rotation when some
 * contact has friction); glued particles ride the plate instead of being integrated. The loops
 * run over contiguous runs of mobile particles, without branches, so that they vectorise. */
#include "sim_internal.h"

#include <math.h>
#include <string.h>

/* The species of the particles [a, b) (a < b), as the loops below read their masses and
 * inertias: ONE, all of species lo; TWO, each of species lo = 0 or hi = 1 (a simulation of two
 * species, a bilayer's layers mixed in a range since the storage follows space): a vector
 * select between two values; MANY: a lookup a particle, which the compiler makes with scalar
 * loads (about 4 instructions a particle each). */
enum { MANY, ONE, TWO };
typedef struct {
  int kind, lo, hi;
} range_species;
static range_species species_of(const bl_sim *sim, size_t a, size_t b) {
  const int *restrict sp = sim->p.species;
  int differ = 0;
#pragma omp simd reduction(| : differ)
  for (size_t i = a; i < b; i++) differ |= sp[i] ^ sp[a];
  if (!differ) return (range_species){ONE, sp[a], sp[a]};
  return sim->nspecies == 2 ? (range_species){TWO, 0, 1} : (range_species){MANY, 0, 0};
}

/* Particle i's value of a field of bl_species in a range of kind `kind` (a constant where the
 * loops are instantiated), v_lo and v_hi that field of the range's species lo and hi (read
 * before the loop): the same value whichever way it is read. */
#define BY_SPECIES(field, kind, r, v_lo, v_hi, i)                                                  \
  ((kind) == ONE   ? (v_lo)                                                                        \
   : (kind) == TWO ? (sp[i] == (r).hi ? (v_hi) : (v_lo))                                           \
                   : species[sp[i]].field)

/* One pass per mobile particle: kick by half a step with a(t), drift by a step, form the
 * dashpot's estimate e = v(t) + a(t) dt of v(t + dt), and reset the force to gravity (a(t) is
 * not needed after this); the spins get their half kick and their torques are reset. Returns
 * the largest squared displacement since the last list build; non-finite values are caught by
 * bl_state_finite, not here (a vector max may drop a NaN). (kind: a constant, r.kind, r =
 * species_of(a, b).) */
static inline __attribute__((always_inline)) double
first_half_loops(bl_sim *sim, size_t a, size_t b, const int kind, const range_species r) {
  bl_particles *p = &sim->p;
  const double dt = sim->cfg.dt, h = 0.5 * dt, g = sim->cfg.gravity;
  double *restrict x = p->x, *restrict y = p->y, *restrict z = p->z;
  double *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
  double *restrict ex = p->ex, *restrict ey = p->ey, *restrict ez = p->ez;
  double *restrict fx = p->fx, *restrict fy = p->fy, *restrict fz = p->fz;
  const double *restrict x0 = p->x0, *restrict y0 = p->y0, *restrict z0 = p->z0;
  const bl_species *restrict species = sim->species; /* (masses, inverse masses by species) */
  const int *restrict sp = p->species;
  const double im_lo = species[r.lo].inv_mass, im_hi = species[r.hi].inv_mass;
  const double m_lo = species[r.lo].mass, m_hi = species[r.hi].mass;
  double worst = 0;
#pragma omp simd reduction(max : worst)
  for (size_t i = a; i < b; i++) {
    const double im = h * BY_SPECIES(inv_mass, kind, r, im_lo, im_hi, i);
    const double ax = im * fx[i], ay = im * fy[i], az = im * fz[i];
    vx[i] += ax, vy[i] += ay, vz[i] += az;
    x[i] += dt * vx[i], y[i] += dt * vy[i], z[i] += dt * vz[i];
    ex[i] = vx[i] + ax, ey[i] = vy[i] + ay, ez[i] = vz[i] + az;
    fx[i] = 0, fy[i] = 0, fz[i] = -g * BY_SPECIES(mass, kind, r, m_lo, m_hi, i);
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    worst = d2 > worst ? d2 : worst;
  }
  if (!sim->rotation) return worst;
  double *restrict wx = p->wx, *restrict wy = p->wy, *restrict wz = p->wz;
  double *restrict tx = p->tx, *restrict ty = p->ty, *restrict tz = p->tz;
  const double ii_lo = species[r.lo].inv_inertia, ii_hi = species[r.hi].inv_inertia;
#pragma omp simd
  for (size_t i = a; i < b; i++) {
    const double ii = h * BY_SPECIES(inv_inertia, kind, r, ii_lo, ii_hi, i);
    wx[i] += ii * tx[i], wy[i] += ii * ty[i], wz[i] += ii * tz[i];
    tx[i] = 0, ty[i] = 0, tz[i] = 0;
  }
  return worst;
}

/* The first half over [a, b) (a < b; r: species_of(a, b), which the caller has), and the new
 * positions copied for the candidate test (in the end's chunks they are still in L1: a few
 * instructions a particle). */
static double first_half_synced(bl_sim *sim, size_t a, size_t b, range_species r) {
  const double worst = r.kind == ONE   ? first_half_loops(sim, a, b, ONE, r)
                       : r.kind == TWO ? first_half_loops(sim, a, b, TWO, r)
                                       : first_half_loops(sim, a, b, MANY, r);
  bl_xyzr_sync(&sim->p, a, b);
  return worst;
}

/* The half kicks over [a, b): v += (h / m) f, and w += (h / I) t where there is rotation (the
 * inverse mass and inertia by species: a table of a few entries in L1, 16 B a particle less
 * than two arrays). */
static inline __attribute__((always_inline)) void
second_half_loops(bl_sim *sim, size_t a, size_t b, const int kind, const range_species r) {
  bl_particles *p = &sim->p;
  const double h = 0.5 * sim->cfg.dt;
  double *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
  const double *restrict fx = p->fx, *restrict fy = p->fy, *restrict fz = p->fz;
  const bl_species *restrict species = sim->species;
  const int *restrict sp = p->species;
  const double im_lo = species[r.lo].inv_mass, im_hi = species[r.hi].inv_mass;
#pragma omp simd
  for (size_t i = a; i < b; i++) {
    const double k = h * BY_SPECIES(inv_mass, kind, r, im_lo, im_hi, i);
    vx[i] += k * fx[i], vy[i] += k * fy[i], vz[i] += k * fz[i];
  }
  if (!sim->rotation) return;
  double *restrict wx = p->wx, *restrict wy = p->wy, *restrict wz = p->wz;
  const double *restrict tx = p->tx, *restrict ty = p->ty, *restrict tz = p->tz;
  const double ii_lo = species[r.lo].inv_inertia, ii_hi = species[r.hi].inv_inertia;
#pragma omp simd
  for (size_t i = a; i < b; i++) {
    const double k = h * BY_SPECIES(inv_inertia, kind, r, ii_lo, ii_hi, i);
    wx[i] += k * tx[i], wy[i] += k * ty[i], wz[i] += k * tz[i];
  }
}

/* (a < b; r: species_of(a, b)) */
static void second_half_range(bl_sim *sim, size_t a, size_t b, range_species r) {
  r.kind == ONE   ? second_half_loops(sim, a, b, ONE, r)
  : r.kind == TWO ? second_half_loops(sim, a, b, TWO, r)
                  : second_half_loops(sim, a, b, MANY, r);
}

/* The first half over the mobile runs within thread t's particles; returns the largest
 * displacement. (Most steps of a run have it done by the last one's end: bl_integrate_step_end.) */
double bl_integrate_first_half(bl_sim *sim, int t, int nt) {
  const bl_particles *p = &sim->p;
  size_t tlo, thi;
  bl_thread_range(sim, t, nt, &tlo, &thi);
  double worst = 0;
  for (size_t r = 0; r < p->nmobile_runs; r++) {
    size_t lo, hi;
    bl_run_clip(p, r, tlo, thi, &lo, &hi);
    const double w = lo < hi ? first_half_synced(sim, lo, hi, species_of(sim, lo, hi)) : 0;
    worst = w > worst ? w : worst;
  }
  return worst;
}

/* The end of a step over thread t's mobile particles: the plate's forces, the second half kick
 * and, when `next` is set, the next step's first half (returning its largest displacement), in
 * chunks of particles that stay in L1 from one part to the next: one pass over memory where
 * there were three (a large system streams its state from DRAM once a step instead of three
 * times). Each particle goes through the same operations in the same order as in separate
 * passes, so the bits are the same. */
#define BL_STEP_CHUNK 128 /* particles: some 25 arrays of 1 kB, within a 32 kB L1 */
double bl_integrate_step_end(bl_sim *sim, int t, int nt, double zp, double vp, int next) {
  const bl_particles *p = &sim->p;
  size_t tlo, thi;
  bl_thread_range(sim, t, nt, &tlo, &thi);
  double worst = 0;
  for (size_t r = 0; r < p->nmobile_runs; r++) {
    size_t lo, hi;
    bl_run_clip(p, r, tlo, thi, &lo, &hi);
    for (size_t a = lo; a < hi; a += BL_STEP_CHUNK) {
      const size_t b = hi - a < BL_STEP_CHUNK ? hi : a + BL_STEP_CHUNK;
      const range_species rs = species_of(sim, a, b); /* (once for both halves) */
      bl_plate_forces_range(sim, a, b, zp, vp);
      second_half_range(sim, a, b, rs);
      if (!next) continue;
      const double w = first_half_synced(sim, a, b, rs);
      worst = w > worst ? w : worst;
    }
  }
  return worst;
}

/* Forces and torques back to gravity alone, for a force evaluation outside the step. */
void bl_forces_reset(bl_sim *sim) {
  bl_particles *p = &sim->p;
  size_t bytes = p->n * sizeof(double);
  memset(p->fx, 0, bytes), memset(p->fy, 0, bytes);
  memset(p->tx, 0, bytes), memset(p->ty, 0, bytes), memset(p->tz, 0, bytes);
  for (size_t i = 0; i < p->n; i++)
    p->fz[i] = p->glued[i] ? 0 : -sim->cfg.gravity * sim->species[p->species[i]].mass;
}

/* Glued particles sit at a fixed height above the plate and move with it: only z, vz and the
 * dashpot's ez change (bl_particle_glue zeroes the rest once). Their force accumulators are
 * never read, so they are not cleared either: glued particles cost three stores a step. */
void bl_glued_follow_plate(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double zp = sim->plate.z, vp = sim->plate.vz;
  BL_FOR_RUNS(p->glued_runs, p->nglued_runs, i) {
    p->z[i] = p->xyzr[4 * i + 2] = zp + p->glue_dz[i];
    p->vz[i] = vp, p->ez[i] = vp;
  }
}

int bl_state_finite(const bl_sim *sim) {
  const bl_particles *p = &sim->p;
  double sum = 0;
  for (size_t i = 0; i < p->n; i++)
    sum += p->x[i] + p->y[i] + p->z[i] + p->vx[i] + p->vy[i] + p->vz[i];
  return isfinite(sum); /* a NaN or an infinity anywhere makes the sum non-finite */
}
