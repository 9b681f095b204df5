/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pair_kernel.c: the pair forces over the Verlet list: the candidate test, the kernel (batched
 * and vectorised for linear laws, pair by pair for the others) and the threads' shares. */
#include "contact_terms.h"
#include "observer_type.h"

#include <string.h>
#if BL_CHECKS
#include <stdio.h>
#include <stdlib.h>
#endif
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#if defined(__AVX2__)
static const uint32_t spread4[16] = {/* bit q of a 4-bit mask -> byte q */
                                     0x00000000, 0x00000001, 0x00000100, 0x00000101,
                                     0x00010000, 0x00010001, 0x00010100, 0x00010101,
                                     0x01000000, 0x01000001, 0x01000100, 0x01000101,
                                     0x01010000, 0x01010001, 0x01010100, 0x01010101};
#endif

/* The candidate test over the list entries [k0, k1) (a block: see BLOCK): the entries k where
 * the pair overlaps now or touched at the last evaluation, the only pairs the kernel below works
 * on (about one in five of the baseline's), written in order to out (k1 - k0 entries of room,
 * the flags in its last bytes meanwhile: bl_pair_compact) without a branch; returns their
 * number.
 * The kernel then runs over these alone: a test per list entry in its loop was a branch that
 * the CPU could not predict (one in four taken, at random). Three versions, chosen at build
 * time: with AVX2, four pairs at a time over the flat list from the packed positions (the
 * default, and that of the x86-64-v3 build valgrind counts); without (the sanitizers' build),
 * row by row from the particle arrays; with -DBILAYER_SIMD=ON, four pairs at a time with AVX2
 * gathers from the arrays (slower than the row loop on the machines measured, kept for
 * others). All three compute the kernel's
 * expression with its rounding (tests/unit/test_candidates.c), and the kernel repeats the test:
 * where the roundings could differ, the kernel's counts. */
#if BL_SIMD && defined(__AVX2__)
/* One pair's test, the vector loop's tail (own[k] is the pair's first particle). */
static inline unsigned char candidate(const bl_sim *sim, const double *shx, const double *shy,
                                      size_t k) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const uint32_t i = nl->own[k], j = nl->nbr[k];
  const double dx = p->x[j] + shx[nl->image[k]] - p->x[i];
  const double dy = p->y[j] + shy[nl->image[k]] - p->y[i], dz = p->z[j] - p->z[i];
  const double s = bl_radius(p, i) + bl_radius(p, j), r2 = dx * dx + dy * dy + dz * dz;
  return (unsigned char)((r2 >= s * s ? 0 : 1) | nl->touch[k]);
}

/* Four pairs at a time: their eight particles gathered, the test as above, the four flags
 * stored as bytes; the gathers take signed 32-bit indices (hence BL_NLIST_MAX). (gcc 12 does
 * not use gathers for the plain loop on this tuning and emulates them with scalar loads, which
 * costs more instructions than the scalar loop.) */
static size_t candidates(const bl_sim *sim, size_t k0, size_t k1, uint32_t *restrict out) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  size_t n = 0;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const double shx[9] = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx};
  const double shy[9] = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly};
  size_t k = k0;
  for (; k + 4 <= k1; k += 4) {
    const __m128i i = _mm_loadu_si128((const __m128i *)(nl->own + k));
    const __m128i j = _mm_loadu_si128((const __m128i *)(nl->nbr + k));
    uint32_t img, touch;
    memcpy(&img, nl->image + k, 4), memcpy(&touch, nl->touch + k, 4);
    const __m128i c = _mm_cvtepu8_epi32(_mm_cvtsi32_si128((int)img));
    const __m256d dx = _mm256_sub_pd(
        _mm256_add_pd(_mm256_i32gather_pd(p->x, j, 8), _mm256_i32gather_pd(shx, c, 8)),
        _mm256_i32gather_pd(p->x, i, 8));
    const __m256d dy = _mm256_sub_pd(
        _mm256_add_pd(_mm256_i32gather_pd(p->y, j, 8), _mm256_i32gather_pd(shy, c, 8)),
        _mm256_i32gather_pd(p->y, i, 8));
    const __m256d dz =
        _mm256_sub_pd(_mm256_i32gather_pd(p->z, j, 8), _mm256_i32gather_pd(p->z, i, 8));
    const __m256d s = _mm256_add_pd(
        _mm256_i64gather_pd(p->xyzr + 3, _mm256_slli_epi64(_mm256_cvtepu32_epi64(i), 2), 8),
        _mm256_i64gather_pd(p->xyzr + 3, _mm256_slli_epi64(_mm256_cvtepu32_epi64(j), 2), 8));
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(dz, dz));
    const int near = _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_mul_pd(s, s), _CMP_NGE_UQ));
    const uint32_t flags = spread4[near] | touch;
    for (int q = 0; q < 4; q++)
      out[n] = (uint32_t)(k + (size_t)q), n += ((flags >> (8 * q)) & 0xff) != 0;
  }
  for (; k < k1; k++) out[n] = (uint32_t)k, n += candidate(sim, shx, shy, k) != 0;
  return n;
}
#elif defined(__AVX2__)
/* Four pairs at a time over the flat list, from the packed positions (bl_particles.xyzr): a
 * vector load per particle where the row loop below loads four doubles, the image's shift
 * (sx, sy, 0, 0) added as one vector and i's (-x, -y, -z, r) as another, which gives (dx, dy, dz,
 * s) with the kernel's rounding (a + (-b) is a - b exactly, and 0 added to z[j] or r[j] changes
 * no square); the four rows transposed, the test four-wide: 46.6 instructions a particle-step
 * in the test against 85.9 with the row loop (callgrind; 243.5 -> 216.0 in all, the copies'
 * stores included). */
static size_t candidates(const bl_sim *sim, size_t k0, size_t k1, uint32_t *out) {
  const bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  __m256d shift[9];
  for (int c = 0; c < 9; c++) shift[c] = _mm256_setr_pd((c % 3 - 1) * lx, (c / 3 - 1) * ly, 0, 0);
  const double *restrict h = sim->p.xyzr;
  const uint32_t *restrict own = nl->own, *restrict nbr = nl->nbr;
  const unsigned char *restrict image = nl->image, *restrict touch = nl->touch;
  unsigned char *const flags = (unsigned char *)(out + (k1 - k0)) - (k1 - k0);
  const __m256d neg = _mm256_setr_pd(-0.0, -0.0, -0.0, 0.0);
  { /* (restrict only here: the compaction's stores to out cover the flags) */
    unsigned char *restrict flag = flags; /* entry k's at flag[k - k0] */
    size_t k = k0;
    for (; k + 4 <= k1; k += 4) {
      __m256d d[4];
      for (int q = 0; q < 4; q++) {
        const __m256d pi = _mm256_xor_pd(_mm256_load_pd(h + 4 * (size_t)own[k + q]), neg);
        const __m256d pj = _mm256_load_pd(h + 4 * (size_t)nbr[k + q]);
        d[q] = _mm256_add_pd(_mm256_add_pd(pj, shift[image[k + q]]), pi);
      }
      /* transpose: rows (dx, dy, dz, s) of four pairs -> dx, dy, dz, s of the four */
      const __m256d t0 = _mm256_unpacklo_pd(d[0], d[1]), t1 = _mm256_unpackhi_pd(d[0], d[1]);
      const __m256d t2 = _mm256_unpacklo_pd(d[2], d[3]), t3 = _mm256_unpackhi_pd(d[2], d[3]);
      const __m256d dx = _mm256_permute2f128_pd(t0, t2, 0x20),
                    dy = _mm256_permute2f128_pd(t1, t3, 0x20);
      const __m256d dz = _mm256_permute2f128_pd(t0, t2, 0x31),
                    sv = _mm256_permute2f128_pd(t1, t3, 0x31);
      const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                       _mm256_mul_pd(dz, dz));
      const int near = _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_mul_pd(sv, sv), _CMP_NGE_UQ));
      uint32_t t;
      memcpy(&t, touch + k, 4);
      t |= spread4[near];
      memcpy(flag + (k - k0), &t, 4);
    }
    for (; k < k1; k++) {
      const double *a = h + 4 * (size_t)own[k], *b = h + 4 * (size_t)nbr[k];
      const double *sh = (const double *)&shift[image[k]];
      const double dx = b[0] + sh[0] - a[0], dy = b[1] + sh[1] - a[1], dz = b[2] - a[2];
      const double s = a[3] + b[3], r2 = dx * dx + dy * dy + dz * dz;
      flag[k - k0] = (unsigned char)((r2 >= s * s ? 0 : 1) | touch[k]);
    }
  }
  return bl_compact_flags(out, flags, k0, k1 - k0);
}
#else
/* The flags first, in a loop without a carried dependency, into the upper bytes of out's own
 * storage (a quarter of it, read before the entries overwrite them), then the entries of the
 * flagged pairs: faster than one loop that tests and appends (1.43e7 against 1.02e7
 * particle-steps/s on the baseline, docs/benchmarks.md). The flags run owner by owner (the
 * list's CSR rows), so that particle i's position and radius stay in registers over its row,
 * and through restrict locals, which the byte stores could otherwise alias: 27 instructions an
 * entry in the loop instead of 43 (the expression is the kernel's: the same rounding). */
static size_t candidates(const bl_sim *sim, size_t k0, size_t k1, uint32_t *out) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const double shx[9] = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx};
  const double shy[9] = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly};
  const double *restrict x = p->x, *restrict y = p->y, *restrict z = p->z;
  const double *restrict rad = p->xyzr + 3; /* (particle i's at rad[4 i]) */
  const size_t *restrict first = nl->first;
  const uint32_t *restrict nbr = nl->nbr, *restrict own = nl->own;
  const unsigned char *restrict image = nl->image, *restrict touch = nl->touch;
  unsigned char *const flags = (unsigned char *)(out + (k1 - k0)) - (k1 - k0);
  { /* (restrict only here: the second loop's stores to out cover flags) */
    unsigned char *restrict flag = flags; /* entry k's at flag[k - k0] */
    for (size_t k = k0; k < k1;) {        /* row by row (the first and last may be cut) */
      const size_t i = own[k], end = first[i + 1] < k1 ? first[i + 1] : k1;
      const double xi = x[i], yi = y[i], zi = z[i], ri = rad[4 * i];
      for (; k < end; k++) {
        const uint32_t j = nbr[k];
        const double dx = x[j] + shx[image[k]] - xi;
        const double dy = y[j] + shy[image[k]] - yi, dz = z[j] - zi;
        const double s = ri + rad[4 * (size_t)j], r2 = dx * dx + dy * dy + dz * dz;
        flag[k - k0] = (unsigned char)((r2 >= s * s ? 0 : 1) | touch[k]);
      }
    }
  }
  return bl_compact_flags(out, flags, k0, k1 - k0);
}
#endif

size_t bl_pair_candidates(const bl_sim *sim, size_t k0, size_t k1, uint32_t *out) {
  return candidates(sim, k0, k1, out);
}

/* The arrays the pair kernel reads and writes, copied once per call. */
typedef struct {
  const double *x, *y, *z, *vx, *vy, *vz, *ex, *ey, *ez, *wx, *wy, *wz, *xyzr;
  const int *sp;
  const uint32_t *nbr, *own;
  const unsigned char *image;
  double *zx, *zy, *zz;
  unsigned char *touch;
  const bl_law *laws;
  int dim, events;
  int prefetch;           /* a large system: batch_gather prefetches the partners' lines */
  const double *force[6]; /* fx, fy, fz, tx, ty, tz: what pass 3 adds to (prefetched only) */
  double dt, shx[9], shy[9];
} pair_view;

static pair_view pair_view_of(bl_sim *sim) {
  const bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  return (pair_view){.x = p->x,
                     .y = p->y,
                     .z = p->z,
                     .vx = p->vx,
                     .vy = p->vy,
                     .vz = p->vz,
                     .ex = p->ex,
                     .ey = p->ey,
                     .ez = p->ez,
                     .wx = p->wx,
                     .wy = p->wy,
                     .wz = p->wz,
                     .xyzr = p->xyzr,
                     .sp = p->species,
                     .nbr = nl->nbr,
                     .own = nl->own,
                     .image = nl->image,
                     .zx = nl->zx,
                     .zy = nl->zy,
                     .zz = nl->zz,
                     .touch = nl->touch,
                     .laws = sim->laws,
                     .dim = sim->laws_dim,
                     .events = sim->want_events > 0,
                     .prefetch = p->n >= sim->prefetch_min,
                     .force = {p->fx, p->fy, p->fz, p->tx, p->ty, p->tz},
                     .dt = sim->cfg.dt,
                     .shx = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx},
                     .shy = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly}};
}

/* One candidate pair's contribution: the force f on i (-f on j), and the torques on i and j;
 * kind says which of them there are (a pair that does not touch has none, a frictionless
 * contact no torques). */
enum { TERM_NONE, TERM_FORCE, TERM_TORQUE };
typedef struct {
  vec3 f, ti, tj;
  int kind;
} pair_term;

/* Where a kernel adds its forces and torques: the particles' own arrays for the owners of its
 * share [i0, i1) and partners among them (`near`), a thread's partner sums for the partners
 * beyond (`far`; with one thread the share is every particle and far is not used). */
typedef struct {
  double *fx, *fy, *fz, *tx, *ty, *tz;
} force_arrays;
typedef struct {
  force_arrays near;
  bl_far *far;
  size_t i0, i1;
} pair_dest;

/* Adds a term to a partner beyond the share: into the thread's sums, the partner listed the
 * first time (the reduce reads the listed ones alone). */
static inline void far_add(pair_term o, size_t j, bl_far *far) {
  double *a = far->sums + 6 * j;
  if (!far->mark[j]) far->mark[j] = 1, far->list[far->count++] = (uint32_t)j;
  if (o.kind == TERM_TORQUE) a[3] += o.tj.x, a[4] += o.tj.y, a[5] += o.tj.z;
  a[0] -= o.f.x, a[1] -= o.f.y, a[2] -= o.f.z;
}

/* Adds a term to particle i's sums (fi, ti: kept in registers over i's row) and to j; `split`
 * is a constant, 0 where the share is every particle (one thread: no choice to make). */
static inline void term_add(pair_term o, size_t j, vec3 *fi, vec3 *ti, const pair_dest *d,
                            const int split) {
  if (o.kind == TERM_NONE) return;
  if (o.kind == TERM_TORQUE) *ti = add(*ti, o.ti);
  *fi = add(*fi, o.f);
  if (split && j - d->i0 >= d->i1 - d->i0) {
    far_add(o, j, d->far);
    return;
  }
  const force_arrays a = d->near;
  if (o.kind == TERM_TORQUE) a.tx[j] += o.tj.x, a.ty[j] += o.tj.y, a.tz[j] += o.tj.z;
  a.fx[j] -= o.f.x, a.fy[j] -= o.f.y, a.fz[j] -= o.f.z;
}

/* Adds owner i's sums to its forces (an owner is always in the share). */
static inline void owner_add(size_t i, vec3 fi, vec3 ti, const pair_dest *d) {
  const force_arrays a = d->near;
  a.fx[i] += fi.x, a.fy[i] += fi.y, a.fz[i] += fi.z;
  a.tx[i] += ti.x, a.ty[i] += ti.y, a.tz[i] += ti.z;
}

/* List entry k's contact between i (at xi0, radius ri, its laws law_row) and nbr[k], every case:
 * a contact going on, starting or ending, with the edge and kink corrections. Updates the
 * entry's spring and touch state and records the events. */
static inline __attribute__((always_inline)) pair_term pair_one(bl_sim *sim, const pair_view *v,
                                                                size_t k, size_t i, vec3 xi0,
                                                                double ri, const bl_law *law_row,
                                                                const int linear) {
  const double dt = v->dt;
  const size_t j = v->nbr[k];
  pair_term o = {.kind = TERM_NONE};
  /* the image shift was fixed at the list build: no minimum-image branches here */
  const double dx = v->x[j] + v->shx[v->image[k]] - xi0.x,
               dy = v->y[j] + v->shy[v->image[k]] - xi0.y, dz = v->z[j] - xi0.z;
  const double rj = v->xyzr[4 * j + 3], s = ri + rj, r2 = dx * dx + dy * dy + dz * dz;
  unsigned char *touch = v->touch;
  if (r2 >= s * s && !touch[k]) return o; /* (the candidate test's rounding differed) */
  const bl_law *law = law_row + v->sp[j];
  const double r = sqrt(r2);
  const vec3 nrm = scale(v3(dx, dy, dz), 1.0 / r); /* from i to j */
  const double vn = (v->ex[i] - v->ex[j]) * nrm.x + (v->ey[i] - v->ey[j]) * nrm.y +
                    (v->ez[i] - v->ez[j]) * nrm.z; /* the overlap rate xi' */
  const vec3 wi = v3(v->wx[i], v->wy[i], v->wz[i]), wj = v3(v->wx[j], v->wy[j], v->wz[j]);
  const vec3 vrel = v3(v->vx[i] - v->vx[j], v->vy[i] - v->vy[j], v->vz[i] - v->vz[j]);
  const int friction = law->mu > 0 && law->kt > 0;
  if (r2 >= s * s) { /* the contact just ended */
    const unsigned char state = touch[k];
    touch[k] = APART;
    if (v->events) bl_event_push(sim, 0, i, j);
    if (law->clamp || vn >= 0) { /* the clamped force ends at zero: no jump */
      v->zx[k] = v->zy[k] = v->zz[k] = 0;
      return o;
    }
    o.kind = TERM_FORCE;
    o.f = scale(nrm, -edge_force(law, vn, dt + (r - s) / vn, dt, linear));
    if (friction) {
      const vec3 slip = pair_slip(nrm, r, vrel, dot(vrel, nrm), wi, wj, ri, rj, dt);
      const vec3 ft = release_force(law, spring_rotate(v3(v->zx[k], v->zy[k], v->zz[k]), nrm),
                                    state, slip, s - r, dot(vrel, nrm), vn, dt, linear);
      const vec3 arm = cross(nrm, ft);
      const double ai = ri * r / s, aj = rj * r / s;
      o.kind = TERM_TORQUE, o.ti = scale(arm, ai), o.tj = v3(aj * arm.x, aj * arm.y, aj * arm.z);
      o.f = add(o.f, ft);
    }
    v->zx[k] = v->zy[k] = v->zz[k] = 0;
    return o;
  }
  const double xi = s - r;
  double kt;
  double fn = normal_force(law, xi, vn, &kt, linear); /* repulsive when > 0 */
  if (law->clamp && fn < 0) fn = 0;
  if (!touch[k]) {
    if (vn > 0) fn += edge_force(law, vn, xi / vn, dt, linear);
    if (v->events) bl_event_push(sim, 1, i, j);
  }
  o.kind = TERM_FORCE, o.f = scale(nrm, -fn); /* on i */
  if (!friction) {
    touch[k] = STICKING;
    return o;
  }
  /* lever arms that split the centre distance, so angular momentum is conserved */
  const double ai = ri * r / s, aj = rj * r / s;
  const double vh = dot(vrel, nrm); /* the half-step overlap rate */
  const vec3 vc = pair_slip(nrm, r, vrel, vh, wi, wj, ri, rj, dt);
  vec3 zeta = touch[k] ? spring_rotate(v3(v->zx[k], v->zy[k], v->zz[k]), nrm) : v3(0, 0, 0), corr;
  unsigned char state = touch[k];
  vec3 ft = tangential(law, &zeta, &state, vc, kt, fn, xi, vh, vn, dt, linear, &corr);
  v->zx[k] = zeta.x, v->zy[k] = zeta.y, v->zz[k] = zeta.z;
  touch[k] = state;
  ft = add(ft, corr);
  const vec3 arm = cross(nrm, ft);
  o.kind = TERM_TORQUE, o.ti = scale(arm, ai), o.tj = v3(aj * arm.x, aj * arm.y, aj * arm.z);
  o.f = add(o.f, ft);
  return o;
}

/* Both kernels run block by block of BLOCK list entries: the candidate test over a block, into
 * a buffer on the stack (16 kB), then the kernel over its candidates, so that what the test
 * loaded (the entries, the partners' positions) is still in the core's caches when the kernel
 * loads it again, and the candidates need no array the size of the list (4 bytes an entry,
 * 11 a particle of the baseline). An owner's sums go on from one block to the next: the same
 * sums, in the same order, as over the whole share at once. */
enum { BLOCK = 4096 };

/* The end of the block of entries that starts at kb, at most k1. */
static inline size_t block_end(size_t kb, size_t k1) { return k1 - kb < BLOCK ? k1 : kb + BLOCK; }

/* The sums of the owner whose candidates the kernel is at (i = SIZE_MAX: none yet), kept
 * across batches and blocks. */
typedef struct {
  size_t i;
  vec3 f, t;
} owner_sums;

/* Moves the sums on to owner `own` where it is a new one, the last owner's added to its
 * forces; returns whether it was new. */
static inline int owner_switch(owner_sums *s, size_t own, const pair_dest *d) {
  if (own == s->i) return 0;
  if (s->i != SIZE_MAX) owner_add(s->i, s->f, s->t, d);
  s->i = own, s->f = s->t = v3(0, 0, 0);
  return 1;
}
static inline void owner_flush(const owner_sums *s, const pair_dest *d) {
  if (s->i != SIZE_MAX) owner_add(s->i, s->f, s->t, d);
}

/* The pair kernel for any laws: the candidates in list order, grouped by owner, particle i's
 * forces gathered in registers. */
static inline __attribute__((always_inline)) void pair_range_any(bl_sim *sim, const pair_dest *d,
                                                                 const int split) {
  const size_t i0 = d->i0, i1 = d->i1;
  if (i0 >= i1) return;
  const pair_view v = pair_view_of(sim);
  uint32_t cand[BLOCK];
  owner_sums s = {.i = SIZE_MAX};
  vec3 xi0 = v3(0, 0, 0);
  const bl_law *law_row = NULL;
  for (size_t kb = sim->nl.first[i0], k1 = sim->nl.first[i1]; kb < k1; kb += BLOCK) {
    const size_t nc = candidates(sim, kb, block_end(kb, k1), cand);
    for (size_t e = 0; e < nc; e++) {
      const size_t k = cand[e], i = v.own[k];
      if (owner_switch(&s, i, d))
        xi0 = v3(v.x[i], v.y[i], v.z[i]), law_row = v.laws + v.sp[i] * v.dim;
      const pair_term o = pair_one(sim, &v, k, i, xi0, v.xyzr[4 * i + 3], law_row, 0);
      term_add(o, v.nbr[k], &s.f, &s.t, d, split);
    }
  }
  owner_flush(&s, d);
}

/* The linear kernel works on blocks of BATCH candidates in three passes:
 *  1. gather each pair's inputs into short arrays (the particles' in list order are scattered);
 *  2. the contacts that go on (touching before and now, with friction), the most of them, in a
 *     loop without branches that the compiler vectorises: four pairs an instruction with AVX2,
 *     so that the square roots and divisions of four pairs overlap;
 *  3. in list order, one loop: the others (starting, ending, the spring restarting or meeting
 *     the cap: the kinks) through pair_one, so that events keep their order, the springs of
 *     the first kind written back, and every pair's forces summed.
 * Every pass does a pair's operations in the scalar kernel's order, and the sums are made in
 * the same order: the results are pair_range_any's, bit for bit (without floating-point
 * contraction, which -std=c11 leaves off). */
enum { BATCH = 64 };

typedef struct { /* pass 1's output, pass 2's input */
  double dx[BATCH], dy[BATCH], dz[BATCH], r2[BATCH], ri[BATCH], rj[BATCH];
  double vx[BATCH], vy[BATCH], vz[BATCH], ex[BATCH], ey[BATCH], ez[BATCH];
  double wix[BATCH], wiy[BATCH], wiz[BATCH], wjx[BATCH], wjy[BATCH], wjz[BATCH];
  double zx[BATCH], zy[BATCH], zz[BATCH], kn[BATCH], gn[BATCH], kt[BATCH], mu[BATCH];
  /* the flags pass 2 reads, as doubles 0 or 1 (see batch_going_on): the law clamps F_n, the
   * spring was pulling, it was sticking */
  double clamp[BATCH], pulling[BATCH], sticking[BATCH];
  unsigned char going_on[BATCH];
} batch_in;

typedef struct { /* pass 2's output */
  double fx[BATCH], fy[BATCH], fz[BATCH], tix[BATCH], tiy[BATCH], tiz[BATCH];
  double tjx[BATCH], tjy[BATCH], tjz[BATCH], zx[BATCH], zy[BATCH], zz[BATCH];
  double state[BATCH], redo[BATCH]; /* (integers, as doubles) */
} batch_out;

/* Pass 1. The positions and radii come from the packed copies (bl_particles.xyzr, which the
 * candidate test has just read: a line a particle where x, y, z and the radius were four).
 * `prefetch` (a constant: the large systems' instance) asks, PREFETCH candidates ahead, for the
 * lines of the partner's velocity, estimate and spin, which come from DRAM once the state
 * exceeds the last-level cache: a partner's row of the cell grid lies thousands of particles
 * away in storage. Measured (docs/benchmarks.md, eleventh round): 1.05 - 1.11 times the rate
 * without at 3.4e5 particles and 1.14 at 1e6, 0.93 at 9.4e4 and 0.95 at 8.5e3, hence the
 * threshold (BL_PREFETCH_MIN particles). The twelfth round's profile at 1e6 found the stalls
 * left in the partner's species (the law's row) and the list entry's spring (zeta: a candidate is
 * one entry in five, too sparse for the hardware's prefetcher), and in pass 3 the partner's
 * force and torque sums: these are asked for too (the sums for writing). The first two took the
 * gather from 26.9 % to 22.8 % of the time; the rates, 1.02 - 1.04 times at 3.4e5 and 1e6
 * (docs/benchmarks.md), lie within this machine's noise. */
enum { PREFETCH = 8 };
static inline void prefetch_partner(const pair_view *v, size_t k) {
  const size_t j = v->nbr[k];
  const double *const lines[9] = {v->vx, v->vy, v->vz, v->ex, v->ey, v->ez, v->wx, v->wy, v->wz};
  for (int f = 0; f < 9; f++) __builtin_prefetch(lines[f] + j);
  __builtin_prefetch(v->sp + j);
  for (int f = 0; f < 6; f++) __builtin_prefetch(v->force[f] + j, 1);
  __builtin_prefetch(v->zx + k), __builtin_prefetch(v->zy + k), __builtin_prefetch(v->zz + k);
}
static inline __attribute__((always_inline)) void gather_batch(const pair_view *restrict v,
                                                               const uint32_t *restrict cand,
                                                               size_t m, batch_in *restrict b,
                                                               const int prefetch) {
  for (size_t q = 0; q < m; q++) {
    if (prefetch && q + PREFETCH < m) prefetch_partner(v, cand[q + PREFETCH]);
    const size_t k = cand[q], i = v->own[k], j = v->nbr[k];
    const double *restrict hi = v->xyzr + 4 * i, *restrict hj = v->xyzr + 4 * j;
    const double dx = hj[0] + v->shx[v->image[k]] - hi[0], dy = hj[1] + v->shy[v->image[k]] - hi[1],
                 dz = hj[2] - hi[2];
    const double s = hi[3] + hj[3], r2 = dx * dx + dy * dy + dz * dz;
    const bl_law *law = v->laws + v->sp[i] * v->dim + v->sp[j];
    b->dx[q] = dx, b->dy[q] = dy, b->dz[q] = dz, b->r2[q] = r2;
    b->ri[q] = hi[3], b->rj[q] = hj[3];
    b->vx[q] = v->vx[i] - v->vx[j], b->vy[q] = v->vy[i] - v->vy[j], b->vz[q] = v->vz[i] - v->vz[j];
    b->ex[q] = v->ex[i] - v->ex[j], b->ey[q] = v->ey[i] - v->ey[j], b->ez[q] = v->ez[i] - v->ez[j];
    b->wix[q] = v->wx[i], b->wiy[q] = v->wy[i], b->wiz[q] = v->wz[i];
    b->wjx[q] = v->wx[j], b->wjy[q] = v->wy[j], b->wjz[q] = v->wz[j];
    b->zx[q] = v->zx[k], b->zy[q] = v->zy[k], b->zz[q] = v->zz[k];
    b->kn[q] = law->kn, b->gn[q] = law->gamma_n, b->kt[q] = law->kt, b->mu[q] = law->mu;
    b->clamp[q] = law->clamp ? 1 : 0, b->pulling[q] = v->touch[k] & PULLING ? 1 : 0;
    b->sticking[q] = (v->touch[k] & SLIP_MASK) == STICKING ? 1 : 0;
    b->going_on[q] = v->touch[k] != APART && r2 < s * s && law->mu > 0 && law->kt > 0;
  }
}
static void batch_gather(const pair_view *restrict v, const uint32_t *restrict cand, size_t m,
                         batch_in *restrict b) {
  if (v->prefetch)
    gather_batch(v, cand, m, b, 1);
  else
    gather_batch(v, cand, m, b, 0);
}

/* Pass 2: pair_one's path for a contact that goes on, with the linear law, for every lane
 * (lanes that are not such contacts compute values nobody uses); a lane whose spring restarts
 * or meets the cap (a kink correction) is marked for pass 3. Every value in the loop is a
 * double, its flags too (0 or 1, and small integers for the states: exact): gcc 12 sizes the
 * vector loop by its narrowest type, and the bytes the flags were made it handle 32 pairs an
 * iteration, in eight registers a variable, most of them spilled to the stack (the loop: 43.5
 * instructions a particle-step then, 28.8 now; about 1.04 times the one-core rate). */
static void batch_going_on(const batch_in *restrict b, size_t m, double dt, batch_out *restrict o) {
#pragma omp simd
  for (size_t q = 0; q < m; q++) {
    const double r = sqrt(b->r2[q]), ri = b->ri[q], rj = b->rj[q], s = ri + rj;
    const vec3 nrm = scale(v3(b->dx[q], b->dy[q], b->dz[q]), 1.0 / r);
    const double vn = b->ex[q] * nrm.x + b->ey[q] * nrm.y + b->ez[q] * nrm.z;
    const double xi = s - r, kt = b->kt[q], mu = b->mu[q];
    double fn = b->kn[q] * xi + b->gn[q] * vn;
    const double kinks = 1 - b->clamp[q];
    fn = kinks == 0 && fn < 0 ? 0 : fn;
    const vec3 f = scale(nrm, -fn);
    const double ai = ri * r / s, aj = rj * r / s;
    const vec3 vrel = v3(b->vx[q], b->vy[q], b->vz[q]);
    const double vh = dot(vrel, nrm);
    const vec3 vc = pair_slip(nrm, r, vrel, vh, v3(b->wix[q], b->wiy[q], b->wiz[q]),
                              v3(b->wjx[q], b->wjy[q], b->wjz[q]), ri, rj, dt);
    /* spring_rotate() and tangential() for a spring that was there and does not restart, their
     * branches as selects */
    const vec3 z0 = v3(b->zx[q], b->zy[q], b->zz[q]);
    const double zz0 = dot(z0, z0);
    const vec3 zt = sub(z0, scale(nrm, dot(z0, nrm)));
    const double zt2 = dot(zt, zt);
    const vec3 zs = scale(zt, sqrt(zz0 / zt2));
    const vec3 zr = zz0 == 0 ? z0 : (zt2 > 0 ? zs : zt);
    const double pushing = fn > 0 ? 1 : 0;
    const double restart = 1 - b->pulling[q] != pushing ? kinks : 0;
    const vec3 zeta = add(zr, scale(vc, dt));
    const vec3 fk = scale(zeta, -kt);
    const double fmax = mu * fabs(fn), f2 = dot(fk, fk);
    const double capped = f2 > fmax * fmax ? 1 : 0;
    const vec3 fc = scale(fk, fmax / sqrt(f2)), zc = scale(fc, -1.0 / kt);
    vec3 ft = capped != 0 ? fc : fk;
    const vec3 zn = capped != 0 ? zc : zeta;
    o->state[q] = STICKING + capped * (SLIPPING - STICKING) + (1 - pushing) * PULLING;
    o->redo[q] = restart + kinks * b->sticking[q] * capped; /* 0 or more */
    ft = add(ft, v3(0, 0, 0));
    const vec3 arm = cross(nrm, ft), ftot = add(f, ft);
    o->zx[q] = zn.x, o->zy[q] = zn.y, o->zz[q] = zn.z;
    o->tix[q] = arm.x * ai, o->tiy[q] = arm.y * ai, o->tiz[q] = arm.z * ai;
    o->tjx[q] = aj * arm.x, o->tjy[q] = aj * arm.y, o->tjz[q] = aj * arm.z;
    o->fx[q] = ftot.x, o->fy[q] = ftot.y, o->fz[q] = ftot.z;
  }
}

/* pair_one for the linear kernel's pass 3, out of line: the contacts that start, end or meet
 * a kink (about one candidate in ten on the baseline) take a call, and the loop over the others
 * keeps its owner's sums in registers, where pair_one inlined had them spilled to the stack. */
static __attribute__((noinline)) pair_term pair_one_linear(bl_sim *sim, const pair_view *v,
                                                           size_t k, size_t own) {
  return pair_one(sim, v, k, own, v3(v->x[own], v->y[own], v->z[own]), v->xyzr[4 * own + 3],
                  v->laws + v->sp[own] * v->dim, 1);
}

static inline __attribute__((always_inline)) void pair_range_linear(bl_sim *sim, const pair_dest *d,
                                                                    const int split) {
  const size_t i0 = d->i0, i1 = d->i1;
  if (i0 >= i1) return;
  const pair_view v = pair_view_of(sim);
  batch_in in;
  batch_out out;
  owner_sums s = {.i = SIZE_MAX};
  uint32_t cand[BLOCK];
  for (size_t kb = sim->nl.first[i0], k1 = sim->nl.first[i1]; kb < k1; kb += BLOCK) {
    const size_t nc = candidates(sim, kb, block_end(kb, k1), cand);
    for (size_t e0 = 0; e0 < nc; e0 += BATCH) {
      const size_t m = nc - e0 < BATCH ? nc - e0 : BATCH;
      const uint32_t *c = cand + e0;
      batch_gather(&v, c, m, &in);
      batch_going_on(&in, m, v.dt, &out);
      for (size_t q = 0; q < m; q++) { /* pass 3 */
        const size_t k = c[q], own = v.own[k];
        pair_term o;
        if (in.going_on[q] && out.redo[q] == 0) {
          v.zx[k] = out.zx[q], v.zy[k] = out.zy[q], v.zz[k] = out.zz[q];
          v.touch[k] = (unsigned char)out.state[q];
          o = (pair_term){v3(out.fx[q], out.fy[q], out.fz[q]),
                          v3(out.tix[q], out.tiy[q], out.tiz[q]),
                          v3(out.tjx[q], out.tjy[q], out.tjz[q]), TERM_TORQUE};
        } else {
          o = pair_one_linear(sim, &v, k, own);
        }
        owner_switch(&s, own, d);
        term_add(o, v.nbr[k], &s.f, &s.t, d, split);
      }
    }
  }
  owner_flush(&s, d);
}

/* The kernel for this simulation's laws, chosen once per force evaluation (the batched one
 * and pair_range_any agree bit for bit: tests/unit/test_pair_batch.c). */
static void pair_linear_one(bl_sim *sim, const pair_dest *d) { pair_range_linear(sim, d, 0); }
static void pair_linear_split(bl_sim *sim, const pair_dest *d) { pair_range_linear(sim, d, 1); }
static void pair_any_one(bl_sim *sim, const pair_dest *d) { pair_range_any(sim, d, 0); }
static void pair_any_split(bl_sim *sim, const pair_dest *d) { pair_range_any(sim, d, 1); }
static void pair_kernel(bl_sim *sim, const pair_dest *d, int split) {
  if (sim->laws_linear && !sim->pair_by_pair)
    (split ? pair_linear_split : pair_linear_one)(sim, d);
  else
    (split ? pair_any_split : pair_any_one)(sim, d);
}

/* The first particle of thread t's share: the one where t/nt of the list entries are done. */
static size_t pair_share(const size_t *first, size_t n, int t, int nt) {
  if (t >= nt) return n;
  size_t target = first[n] / (size_t)nt * (size_t)t, lo = 0, hi = n;
  while (lo < hi) { /* the smallest i with first[i] >= target */
    size_t mid = lo + (hi - lo) / 2;
    if (first[mid] < target)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

#if BL_CHECKS
/* The sanitizers' build: thread t's partner sums exist for the team, and the last evaluation's
 * partners were all reduced (zero sums, clear marks); aborts where not. */
static void far_check(const bl_sim *sim, int t, int nt) {
  if (!sim->far || nt > sim->far_threads) {
    fprintf(stderr, "bl_pair_forces: %d threads, partner sums for %d\n", nt, sim->far_threads);
    abort();
  }
  const bl_far *far = &sim->far[t];
  for (size_t e = 0; e < far->count; e++) {
    const size_t j = far->list[e];
    int zero = !far->mark[j];
    for (int c = 0; c < 6; c++) zero &= far->sums[6 * j + c] == 0;
    if (!zero) {
      fprintf(stderr, "bl_pair_forces: partner %zu of thread %d was not reduced\n", j + 1, t);
      abort();
    }
  }
}
#endif

/* Thread t's share of the pair forces, inside the run's parallel region (or alone: t = 0,
 * nt = 1). Threads take equal shares of the list entries (the dense layer has more per
 * particle), a deterministic split: share t owns the pairs of the particles [i0, i1). Newton's
 * third law writes to partners j > i (a pair is owned by its mobile partner, of lower index
 * where both are mobile; a glued partner's force is never read), which may lie in a later
 * share: those a thread adds into its partner sums (bl_far), each partner listed once, the
 * others (and its owners' sums) straight into the forces, which no other thread writes until
 * the barrier. bl_pair_reduce then adds the listed sums, in thread order, zeroes and unlists
 * them; it must run for every thread after each threaded evaluation (sim.c's step, the unit
 * tests). With one thread the share is every particle and no partner sums are used. (Runs
 * that record contact events use one thread: events are recorded in order.) */
void bl_pair_forces(bl_sim *sim, int t, int nt) {
  bl_particles *p = &sim->p;
  const size_t n = p->n;
  const force_arrays own = {p->fx, p->fy, p->fz, p->tx, p->ty, p->tz};
#if BL_CHECKS
  const size_t stale = t == 0 ? bl_xyzr_stale(p) : n;
  if (stale < n) {
    fprintf(stderr, "bl_pair_forces: xyzr of particle %zu is stale at step %llu\n", stale + 1,
            (unsigned long long)sim->step);
    abort();
  }
#endif
  if (nt <= 1 || n == 0) { /* (no particles: no thread buffers either) */
    const pair_dest d = {own, NULL, 0, n};
    if (t == 0) pair_kernel(sim, &d, 0);
    return;
  }
  const size_t i0 = pair_share(sim->nl.first, n, t, nt),
               i1 = pair_share(sim->nl.first, n, t + 1, nt);
  /* every sum is zero and every mark clear (bl_threads_prepare, then bl_pair_reduce after each
   * evaluation, whose reads of this list all came before the step's first barrier): the list
   * starts anew; writes to glued partners land in sums nobody adds (glued particles follow the
   * plate whatever their forces) */
#if BL_CHECKS
  far_check(sim, t, nt);
#endif
  bl_far *far = &sim->far[t];
  far->count = 0;
  const pair_dest d = {own, far, i0, i1};
  pair_kernel(sim, &d, 1);
}

/* Adds the threads' partner sums to the forces, thread t those of its share of the particles
 * (the integrator's, bl_thread_range), in thread order (deterministic: a particle gets the same
 * sums in the same order whichever thread adds them), and zeroes and unlists what it has read,
 * for the next step: the thread whose particles they are does it, not the one that fills the
 * sums. A glued partner's sums are zeroed and not added. */
void bl_pair_reduce(bl_sim *sim, int t, int nt) {
  if (nt <= 1 || sim->p.n == 0) return;
  bl_particles *p = &sim->p;
  size_t lo, hi;
  bl_thread_range(sim, t, nt, &lo, &hi);
  const int parts = sim->rotation ? 6 : 3;
  double *const out[6] = {p->fx, p->fy, p->fz, p->tx, p->ty, p->tz};
  for (int q = 0; q < nt; q++) {
    bl_far *far = &sim->far[q];
    for (size_t e = 0, m = far->count; e < m; e++) {
      const size_t j = far->list[e];
      if (j - lo >= hi - lo) continue; /* another thread's */
      double *a = far->sums + 6 * j;
      if (!p->glued[j])
        for (int c = 0; c < parts; c++) out[c][j] += a[c];
      for (int c = 0; c < 6; c++) a[c] = 0;
      far->mark[j] = 0;
    }
  }
}
