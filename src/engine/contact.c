/* SPDX-License-Identifier: GPL-3.0-or-later */
/* contact.c: forces and torques: the pair kernel over the Verlet list and the plate kernel.
 * Each contact's normal force and tangential stiffness come from its pair's law (law.h): the
 * linear spring-dashpot inlined (law_linear.h), other laws through their type; the tangential
 * force is a Cundall-Strack spring with Coulomb slip for every law.
 *
 * Two velocities meet here, on purpose:
 *  - the dashpot uses the second-order estimate e = v(t) + a(t) dt of v(t + dt), so that the
 *    restitution converges at second order in dt (the half-step velocity gives first order);
 *  - the tangential spring grows by the half-step velocities times dt, which is exactly the
 *    relative displacement of the contact point that the Verlet drift just made.
 *
 * The unclamped dashpot jumps from 0 to gamma xi' when a contact starts and back when it ends,
 * in the middle of a step, and the spring has a kink there. Verlet's force samples then cover
 * the contact from up to half a step too early or late: an O(dt) error in the impulse whose
 * sign depends on the phase of the step, and a systematic energy gain at e_n = 1.
 * edge_force() adds the missing (or removes the extra) part of that impulse, locating the
 * crossing from the overlap and the normal speed (a law whose force is continuous at the
 * edges, like Hertz's, has none). */
#include "law_linear.h"
#include "observer_type.h"

#include <math.h>
#include <string.h>
#if BL_SIMD && defined(__AVX2__)
#include <immintrin.h>
#endif

typedef struct {
  double x, y, z;
} vec3;

static inline vec3 v3(double x, double y, double z) { return (vec3){x, y, z}; }
static inline double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 cross(vec3 a, vec3 b) {
  return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline vec3 scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }

/* Keeps the spring in the current tangent plane (the contact turns), preserving its length. */
static inline vec3 spring_rotate(vec3 zeta, vec3 n) {
  double before = dot(zeta, zeta);
  if (before == 0) return zeta;
  vec3 t = sub(zeta, scale(n, dot(zeta, n)));
  double after = dot(t, t);
  return after > 0 ? scale(t, sqrt(before / after)) : t;
}

/* Adds the tangential displacement du, then caps |F_t| = k_t |zeta| at mu |F_n| by truncating
 * the spring (Coulomb slip). Returns F_t; *capped says whether it was truncated. */
static inline vec3 spring_force(vec3 *zeta, vec3 du, double kt, double mu, double fn, int *capped) {
  *zeta = add(*zeta, du);
  vec3 ft = scale(*zeta, -kt);
  double fmax = mu * fabs(fn), f2 = dot(ft, ft);
  *capped = f2 > fmax * fmax;
  if (*capped) {
    ft = scale(ft, fmax / sqrt(f2));
    *zeta = scale(ft, -1.0 / kt);
  }
  return ft;
}

/* The law's normal force at overlap xi and rate vn (unclamped) and its tangential stiffness:
 * the linear law inline, the others through their type. `linear` is a constant where every law
 * of the simulation is linear (pair_range_linear): that kernel has no call in it. */
static inline double normal_force(const bl_law *law, double xi, double vn, double *kt, int linear) {
  if (linear || law->linear) return *kt = law->kt, bl_linear_normal(law, xi, vn);
  return law->type->normal(law, xi, vn, kt);
}

/* The edge impulse as a force (law_linear.h); zero for a law without one. */
static inline double edge_force(const bl_law *law, double vn, double inside, double dt,
                                int linear) {
  if (linear || law->linear) return bl_linear_edge(law, vn, inside, dt);
  return law->type->edge ? law->type->edge(law, vn, inside, dt) : 0;
}

/* How long a contact that was not touching at the last sample has been touching: xi / xi'
 * for one that is closing (the crossing located as edge_force does), one step otherwise. The
 * new spring starts as the relative displacement over that time, not over the whole step. */
static inline double start_time(double xi, double vn, double dt) {
  return vn > 0 && xi < vn * dt ? xi / vn : dt;
}

/* A contact's touch flag: 0 apart; while touching, whether its spring was within the cap
 * (sticking) or on it (slipping) at the last sample, which the cap's kinks below need, and
 * (PULLING) whether the unclamped F_n was <= 0 there: the cap's zero is where that changes.
 * (F_n rebuilt at the last sample differs from the one used then by O(dt^2): deciding from it
 * would restart the spring twice where F_n is near zero at a sample.) */
enum { APART = 0, STICKING = 1, SLIPPING = 2, SLIP_MASK = 3, PULLING = 4 };

/* Verlet's force samples integrate a force with a kink (its rate jumping by db at a time
 * sigma before a sample) with an impulse error db (sigma - dt/2)^2 / 2, whatever the window
 * the kink falls in (the normal edge's k |xi'| dt u^2 / 2 is one): O(dt^2), but with a large
 * constant where the rate jumps a lot, as when mu |F_n| closes on a sticking spring with a
 * large mu. Returns the force that adds it at this sample. */
static inline vec3 kink(vec3 db, double sigma, double dt) {
  const double u = sigma / dt - 0.5;
  return scale(db, 0.5 * dt * u * u);
}

static inline vec3 unit(vec3 a) {
  const double l = sqrt(dot(a, a));
  return l > 0 ? scale(a, 1.0 / l) : a;
}

/* The rate of the force -k_t zeta while slipping: on the cap (of rate cdot) along zeta's
 * direction zh, turning with the slip's part across zh. */
static inline vec3 slip_rate(vec3 zh, double cdot, vec3 vc, double kt) {
  return sub(scale(zh, -cdot), scale(sub(vc, scale(zh, dot(vc, zh))), kt));
}

/* The tangential force at a sample: the Cundall-Strack spring zeta (the last sample's, in this
 * tangent plane; zero for a new contact) grown by the slip vc over the step and capped at
 * mu |F_n|, and in *corr the impulse its kinks within the step miss (a force for this step).
 * For the linear law, with F_n at the last sample rebuilt (bl_linear_previous):
 *  - a new spring starts from the crossing (start_time), a kink;
 *  - where the unclamped F_n changes sign within the step the cap touches zero: the spring is
 *    truncated to nothing at that instant (located by linear interpolation) and starts again,
 *    a kink; a spring that was sticking met the closing cap a little before, another;
 *  - a spring that was sticking and is now on the cap met it within the step, a kink (leaving
 *    the cap is smooth: the spring's rate equals the cap's there).
 * Other laws (and clamped ones) keep the spring and the cap alone, their kinks left O(dt^2).
 * Returns F_t; *state becomes STICKING or SLIPPING, and PULLING where F_n <= 0. */
static inline __attribute__((always_inline)) vec3
tangential(const bl_law *law, vec3 *zeta, unsigned char *state, vec3 vc, double kt, double fn,
           double xi, double vh, double vn, double dt, int linear, vec3 *corr) {
  const int kinks = (linear || law->linear) && !law->clamp;
  const double before = kinks ? bl_linear_previous(law, xi, vh, vn, dt) : 0;
  const vec3 zp = *zeta;
  double tau = dt;
  int restart = 0;
  if (*state == APART) {
    tau = start_time(xi, vn, dt);
  } else if (kinks && !(*state & PULLING) != (fn > 0)) {
    const double f = fn != before ? fn / (fn - before) : 0;
    tau = dt * (f < 0 ? 0 : (f > 1 ? 1 : f)), restart = 1, *zeta = v3(0, 0, 0);
  }
  const vec3 trial = add(*zeta, scale(vc, tau));
  int capped;
  const vec3 ft = spring_force(zeta, scale(vc, tau), kt, law->mu, fn, &capped);
  const unsigned char was = *state & SLIP_MASK;
  *state = (capped ? SLIPPING : STICKING) | (fn > 0 ? 0 : PULLING);
  *corr = v3(0, 0, 0);
  if (!kinks || !(was == APART || restart || (was == STICKING && capped))) return ft;
  const double fdot = (fn - before) / dt, mu = law->mu;
  const double cdot = mu * (fn >= 0 ? fdot : -fdot); /* the cap's rate now */
  const vec3 rate = capped ? slip_rate(unit(*zeta), cdot, vc, kt) : scale(vc, -kt);
  if (was == APART) {
    *corr = kink(rate, tau, dt);
  } else if (restart) {
    /* up to the cap's zero the spring was on the closing cap (rate cb < 0), unless the slip
     * took it through zero first (then it was within the cap, at the spring's rate) */
    const double cb = mu * (before >= 0 ? fdot : -fdot);
    const vec3 z0 = add(zp, scale(vc, dt - tau));
    const int through = dot(z0, zp) <= 0;
    const vec3 rb = through ? scale(vc, -kt) : slip_rate(unit(z0), cb, vc, kt);
    *corr = kink(sub(rate, rb), tau, dt);
    const double gp = kt * sqrt(dot(zp, zp)) - mu * fabs(before), g0 = kt * sqrt(dot(z0, z0));
    if (was == STICKING && !through && gp < 0 && g0 > 0) { /* it met the cap sigma ago */
      const double sigma = tau + (dt - tau) * g0 / (g0 - gp);
      const vec3 zh = unit(add(zp, scale(vc, dt - sigma)));
      *corr = add(*corr, kink(scale(zh, kt * dot(vc, zh) - cb), sigma, dt));
    }
  } else if (was == STICKING && capped) {
    const double gp = kt * sqrt(dot(zp, zp)) - mu * fabs(before);
    const double gk = kt * sqrt(dot(trial, trial)) - mu * fabs(fn);
    const double sigma = gp < 0 ? dt * gk / (gk - gp) : dt;
    const vec3 zh = unit(add(zp, scale(vc, dt - sigma)));
    *corr = kink(scale(zh, kt * dot(vc, zh) - cdot), sigma, dt);
  }
  return ft;
}

/* The slip velocity of a pair's contact point over the step that the drift just made: with the
 * half-step velocities (v_rel = v_i - v_j, its normal part vh, and the spins), taken on the
 * mid-step line of centres d + v_rel dt / 2 (d from i to j at the sample, of length r), where
 * the drift's displacement is tangential to second order. The end-of-step normal would let the
 * normal rate leak into the spring (xi' times the normal's turn in half a step, every step: an
 * O(dt) spring over a contact). The mid-step normal n + v_rel,t dt / (2 r) and lever arms
 * (r + vh dt / 2) R / (R_i + R_j) are first order in dt, which is enough: their error gives
 * the step's displacement an O(dt^3) error. Returned in the tangent plane of nrm. */
static inline vec3 pair_slip(vec3 nrm, double r, vec3 vrel, double vh, vec3 wi, vec3 wj, double ri,
                             double rj, double dt) {
  const double h = 0.5 * dt, rm = (r + vh * h) / (ri + rj);
  const vec3 nm = add(nrm, scale(sub(vrel, scale(nrm, vh)), h / r));
  const vec3 w = add(scale(wi, ri * rm), scale(wj, rj * rm));
  vec3 vc = add(vrel, cross(w, nm));
  vc = sub(vc, scale(nm, dot(vc, nm)));
  return sub(vc, scale(nrm, dot(vc, nrm)));
}

/* The tangential force's drop to zero at separation, in the middle of a step, is a jump (the
 * cap mu |F_n| is mu gamma |xi'| there, not zero, for a damped law), or a steep fall where a
 * sticking spring meets the cap closing on it in the last partial step (e_n = 1, large mu):
 * the last in-contact sample's window of one step covers it up to half a step too early or
 * late, an O(dt) impulse error whose sign depends on the phase. As edge_force does for the
 * normal force, this adds the missing (or removes the extra) impulse, with F_t from the last
 * sample to the crossing (`inside` later) as a polyline through its events: where the spring
 * meets the cap, where the unclamped F_n changes sign (the cap's zero, the spring restarting),
 * and F_t at the crossing, the spring capped at mu |F_n(xi = 0, xi')|. For the linear law;
 * Hertz-Mindlin's k_t vanishes at the crossing (no jump), and a clamped F_n ends at zero.
 * xi < 0 is the overlap now, vh and vn the half-step and estimated overlap rates, zeta and
 * state the last sample's; returns the force on the first body, for this step. */
static inline vec3 release_force(const bl_law *law, vec3 zeta, unsigned char state, vec3 slip,
                                 double xi, double vh, double vn, double dt, int linear) {
  if (law->clamp || !(linear || law->linear) || !(vn < 0)) return v3(0, 0, 0);
  const double kt = law->kt, mu = law->mu;
  double inside = dt - xi / vn;
  inside = inside < 0 ? 0 : (inside > dt ? dt : inside);
  const double fe = bl_linear_normal(law, 0, vn), before = bl_linear_previous(law, xi, vh, vn, dt);
  const vec3 fk = scale(zeta, -kt);
  /* the window's first half, with F_t's rate at the last sample: the spring's, or the cap's
   * (F_n's rate from the last sample to the law's linear extension now) */
  const double fdot = (bl_linear_normal(law, xi, vn) - before) / dt;
  const double ck = mu * (before >= 0 ? fdot : -fdot);
  const vec3 bk =
      (state & SLIP_MASK) == SLIPPING ? slip_rate(unit(zeta), ck, slip, kt) : scale(slip, -kt);
  vec3 impulse = sub(scale(fk, 0.5 * dt), scale(bk, dt * dt / 8));
  /* then F_t as a polyline from the last sample to the crossing through its events */
  const int restart = fe != 0 && !(state & PULLING) != (fe > 0);
  const double f0 = before != fe ? before / (before - fe) : 1;
  const double t0 = restart ? inside * (f0 < 0 ? 0 : (f0 > 1 ? 1 : f0)) : inside; /* cap's zero */
  double at = 0;
  vec3 f = fk;
  if ((state & SLIP_MASK) == STICKING) { /* the spring may meet the closing cap before t0 */
    const vec3 z0 = add(zeta, scale(slip, t0));
    const double g = kt * sqrt(dot(zeta, zeta)) - mu * fabs(before);
    const double g0 = kt * sqrt(dot(z0, z0)) - (restart ? 0 : mu * fabs(fe));
    if (g < 0 && g0 > 0) {
      const double t1 = t0 * -g / (g0 - g);
      const vec3 f1 = scale(add(zeta, scale(slip, t1)), -kt);
      impulse = add(impulse, scale(add(f, f1), 0.5 * t1));
      at = t1, f = f1;
    }
  }
  if (restart) {
    impulse = add(impulse, scale(f, 0.5 * (t0 - at)));
    at = t0, f = v3(0, 0, 0), zeta = v3(0, 0, 0);
  }
  int capped;
  const vec3 fe_t =
      spring_force(&zeta, scale(slip, inside - at), kt, mu, fe, &capped); /* F_t(t_e) */
  impulse = add(impulse, scale(add(f, fe_t), 0.5 * (inside - at)));
  return scale(sub(impulse, scale(fk, dt)), 1.0 / dt);
}

/* One pair's test, the scalar path and the tail of the vector one. */
static inline unsigned char candidate(const bl_sim *sim, const double *shx, const double *shy,
                                      size_t k) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const uint32_t i = nl->own[k], j = nl->nbr[k];
  const double dx = p->x[j] + shx[nl->image[k]] - p->x[i];
  const double dy = p->y[j] + shy[nl->image[k]] - p->y[i], dz = p->z[j] - p->z[i];
  const double s = p->radius[i] + p->radius[j], r2 = dx * dx + dy * dy + dz * dz;
  return (unsigned char)((r2 >= s * s ? 0 : 1) | nl->touch[k]);
}

/* The candidate test over the list entries [k0, k1): the entries k where the pair overlaps now
 * or touched at the last evaluation, the only pairs the kernel below works on (about one in four
 * of the baseline's), written in order to cand[k0...] without a branch; returns their number.
 * The kernel then runs over these alone: a test per list entry in its loop was a branch that
 * the CPU could not predict (one in four taken, at random). The test runs over the flat list
 * (own[k] is the pair's first particle): the scalar loop by default, AVX2 gathers four pairs at
 * a time with -DBILAYER_SIMD=ON (slower on the machines measured, kept for others). The kernel
 * repeats the test with the same expression, so where the two roundings could differ the
 * kernel's is the one that counts. */
#if BL_SIMD && defined(__AVX2__)
/* Four pairs at a time: their eight particles gathered, the test as above, the four flags
 * stored as bytes; the gathers take signed 32-bit indices (hence BL_NLIST_MAX). (gcc 12 does
 * not use gathers for the plain loop on this tuning and emulates them with scalar loads, which
 * costs more instructions than the scalar loop.) */
static size_t candidates(bl_sim *sim, size_t i0, size_t i1) {
  const bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const size_t k0 = nl->first[i0], k1 = nl->first[i1];
  uint32_t *restrict out = nl->cand + k0;
  size_t n = 0;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const double shx[9] = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx};
  const double shy[9] = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly};
  static const uint32_t spread[16] = {/* bit q of the mask -> byte q */
                                      0x00000000, 0x00000001, 0x00000100, 0x00000101,
                                      0x00010000, 0x00010001, 0x00010100, 0x00010101,
                                      0x01000000, 0x01000001, 0x01000100, 0x01000101,
                                      0x01010000, 0x01010001, 0x01010100, 0x01010101};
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
    const __m256d s =
        _mm256_add_pd(_mm256_i32gather_pd(p->radius, i, 8), _mm256_i32gather_pd(p->radius, j, 8));
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(dz, dz));
    const int near = _mm256_movemask_pd(_mm256_cmp_pd(r2, _mm256_mul_pd(s, s), _CMP_NGE_UQ));
    const uint32_t flags = spread[near] | touch;
    for (int q = 0; q < 4; q++)
      out[n] = (uint32_t)(k + (size_t)q), n += ((flags >> (8 * q)) & 0xff) != 0;
  }
  for (; k < k1; k++) out[n] = (uint32_t)k, n += candidate(sim, shx, shy, k) != 0;
  return n;
}
#else
/* The flags first, in a loop without a carried dependency, into the upper bytes of cand's own
 * storage (a quarter of it, read before the entries overwrite them), then the entries of the
 * flagged pairs: faster than one loop that tests and appends (1.43e7 against 1.02e7
 * particle-steps/s on the baseline, docs/benchmarks.md). The flags run owner by owner (the
 * list's CSR rows), so that particle i's position and radius stay in registers over its row,
 * and through restrict locals, which the byte stores could otherwise alias: 28 instructions an
 * entry instead of 51. (The test is the expression of candidate() above: the same rounding.) */
static size_t candidates(bl_sim *sim, size_t i0, size_t i1) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const double shx[9] = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx};
  const double shy[9] = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly};
  const double *restrict x = p->x, *restrict y = p->y, *restrict z = p->z;
  const double *restrict rad = p->radius;
  const size_t *restrict first = nl->first;
  const uint32_t *restrict nbr = nl->nbr;
  const unsigned char *restrict image = nl->image, *restrict touch = nl->touch;
  const size_t k0 = first[i0], k1 = first[i1];
  uint32_t *out = nl->cand + k0;
  unsigned char *restrict flag = (unsigned char *)(out + (k1 - k0)) - k0 - (k1 - k0);
  for (size_t i = i0; i < i1; i++) {
    const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i];
    for (size_t k = first[i], end = first[i + 1]; k < end; k++) {
      const uint32_t j = nbr[k];
      const double dx = x[j] + shx[image[k]] - xi;
      const double dy = y[j] + shy[image[k]] - yi, dz = z[j] - zi;
      const double s = ri + rad[j], r2 = dx * dx + dy * dy + dz * dz;
      flag[k] = (unsigned char)((r2 >= s * s ? 0 : 1) | touch[k]);
    }
  }
  flag += k0;
  size_t n = 0;
  for (size_t k = k0; k < k1; k++) {
    const unsigned char f = flag[k - k0]; /* (read before out[n], n <= k - k0, may cover it) */
    out[n] = (uint32_t)k, n += f != 0;
  }
  return n;
}
#endif

/* The pair kernel: the one long function, kept whole so that the compiler keeps particle i in
 * registers. Array pointers are copied to restrict locals: the byte-sized touch flags could
 * otherwise alias everything and force reloads. It is made twice (below): with linear = 1 for
 * simulations whose laws are all linear, and with linear = 0 for the others. */
static inline __attribute__((always_inline)) void
pair_range(bl_sim *sim, size_t i0, size_t i1, double *restrict fx, double *restrict fy,
           double *restrict fz, double *restrict tx, double *restrict ty, double *restrict tz,
           const int linear) {
  bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double dt = sim->cfg.dt;
  const int dim = sim->laws_dim;
  const bl_law *const laws = sim->laws;
  const double *restrict x = p->x, *restrict y = p->y, *restrict z = p->z;
  const double *restrict vx = p->vx, *restrict vy = p->vy, *restrict vz = p->vz;
  const double *restrict ex = p->ex, *restrict ey = p->ey, *restrict ez = p->ez;
  const double *restrict wx = p->wx, *restrict wy = p->wy, *restrict wz = p->wz;
  const double *restrict rad = p->radius;
  const int *restrict sp = p->species;
  const size_t *restrict first = nl->first;
  const uint32_t *restrict nbr = nl->nbr;
  const unsigned char *restrict image = nl->image;
  const uint32_t *restrict own = nl->own;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const double shx[9] = {-lx, 0, lx, -lx, 0, lx, -lx, 0, lx};
  const double shy[9] = {-ly, -ly, -ly, 0, 0, 0, ly, ly, ly};
  double *restrict zx = nl->zx, *restrict zy = nl->zy, *restrict zz = nl->zz;
  unsigned char *restrict touch = nl->touch;
  const int events = sim->want_events > 0;
  if (i0 >= i1) return;
  const size_t nc = candidates(sim, i0, i1);
  const uint32_t *restrict cand = nl->cand + first[i0];
  /* the candidates in list order, grouped by owner: particle i's forces gather in registers */
  for (size_t e = 0; e < nc;) {
    const size_t i = own[cand[e]];
    const double xi0 = x[i], yi0 = y[i], zi0 = z[i], ri = rad[i];
    const bl_law *const law_row = laws + sp[i] * dim;
    vec3 fi = v3(0, 0, 0), ti = v3(0, 0, 0);
    for (; e < nc && own[cand[e]] == i; e++) {
      const size_t k = cand[e];
      const size_t j = nbr[k];
      /* the image shift was fixed at the list build: no minimum-image branches here */
      const double dx = x[j] + shx[image[k]] - xi0, dy = y[j] + shy[image[k]] - yi0,
                   dz = z[j] - zi0;
      const double s = ri + rad[j], r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= s * s && !touch[k]) continue; /* (the candidate test's rounding differed) */
      const bl_law *law = law_row + sp[j];
      const double r = sqrt(r2);
      const vec3 nrm = scale(v3(dx, dy, dz), 1.0 / r); /* from i to j */
      const double vn = (ex[i] - ex[j]) * nrm.x + (ey[i] - ey[j]) * nrm.y +
                        (ez[i] - ez[j]) * nrm.z; /* the overlap rate xi' */
      if (r2 >= s * s) {                         /* the contact just ended */
        const unsigned char state = touch[k];
        touch[k] = APART;
        if (events) bl_event_push(sim, 0, i, j);
        if (law->clamp || vn >= 0) { /* the clamped force ends at zero: no jump */
          zx[k] = zy[k] = zz[k] = 0;
          continue;
        }
        vec3 f = scale(nrm, -edge_force(law, vn, dt + (r - s) / vn, dt, linear));
        if (law->mu > 0 && law->kt > 0) {
          const vec3 vrel = v3(vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]);
          const vec3 slip = pair_slip(nrm, r, vrel, dot(vrel, nrm), v3(wx[i], wy[i], wz[i]),
                                      v3(wx[j], wy[j], wz[j]), ri, rad[j], dt);
          const vec3 ft = release_force(law, spring_rotate(v3(zx[k], zy[k], zz[k]), nrm), state,
                                        slip, s - r, dot(vrel, nrm), vn, dt, linear);
          const vec3 arm = cross(nrm, ft);
          const double ai = ri * r / s, aj = rad[j] * r / s;
          ti = add(ti, scale(arm, ai));
          tx[j] += aj * arm.x, ty[j] += aj * arm.y, tz[j] += aj * arm.z;
          f = add(f, ft);
        }
        zx[k] = zy[k] = zz[k] = 0;
        fi = add(fi, f);
        fx[j] -= f.x, fy[j] -= f.y, fz[j] -= f.z;
        continue;
      }
      const double xi = s - r;
      double kt;
      double fn = normal_force(law, xi, vn, &kt, linear); /* repulsive when > 0 */
      if (law->clamp && fn < 0) fn = 0;
      if (!touch[k]) {
        if (vn > 0) fn += edge_force(law, vn, xi / vn, dt, linear);
        if (events) bl_event_push(sim, 1, i, j);
      }
      vec3 f = scale(nrm, -fn); /* on i */
      if (law->mu > 0 && law->kt > 0) {
        /* lever arms that split the centre distance, so angular momentum is conserved */
        const double ai = ri * r / s, aj = rad[j] * r / s;
        const vec3 vrel = v3(vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]);
        const double vh = dot(vrel, nrm); /* the half-step overlap rate */
        const vec3 vc = pair_slip(nrm, r, vrel, vh, v3(wx[i], wy[i], wz[i]),
                                  v3(wx[j], wy[j], wz[j]), ri, rad[j], dt);
        vec3 zeta = touch[k] ? spring_rotate(v3(zx[k], zy[k], zz[k]), nrm) : v3(0, 0, 0), corr;
        unsigned char state = touch[k];
        vec3 ft = tangential(law, &zeta, &state, vc, kt, fn, xi, vh, vn, dt, linear, &corr);
        zx[k] = zeta.x, zy[k] = zeta.y, zz[k] = zeta.z;
        touch[k] = state;
        ft = add(ft, corr);
        const vec3 arm = cross(nrm, ft);
        ti = add(ti, scale(arm, ai));
        tx[j] += aj * arm.x, ty[j] += aj * arm.y, tz[j] += aj * arm.z;
        f = add(f, ft);
      } else {
        touch[k] = STICKING;
      }
      fi = add(fi, f);
      fx[j] -= f.x, fy[j] -= f.y, fz[j] -= f.z;
    }
    fx[i] += fi.x, fy[i] += fi.y, fz[i] += fi.z;
    tx[i] += ti.x, ty[i] += ti.y, tz[i] += ti.z;
  }
}

static void pair_range_linear(bl_sim *sim, size_t i0, size_t i1, double *fx, double *fy, double *fz,
                              double *tx, double *ty, double *tz) {
  pair_range(sim, i0, i1, fx, fy, fz, tx, ty, tz, 1);
}
static void pair_range_any(bl_sim *sim, size_t i0, size_t i1, double *fx, double *fy, double *fz,
                           double *tx, double *ty, double *tz) {
  pair_range(sim, i0, i1, fx, fy, fz, tx, ty, tz, 0);
}
/* The kernel for this simulation's laws, chosen once per force evaluation. */
static void pair_kernel(bl_sim *sim, size_t i0, size_t i1, double *fx, double *fy, double *fz,
                        double *tx, double *ty, double *tz) {
  (sim->laws_linear ? pair_range_linear : pair_range_any)(sim, i0, i1, fx, fy, fz, tx, ty, tz);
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

/* Thread t's share of the pair forces, inside the run's parallel region (or alone: t = 0,
 * nt = 1). Threads take equal shares of the list entries (the dense layer has more per
 * particle), a deterministic split. Newton's third law writes to j, so with several threads
 * each accumulates into its own buffers, which bl_pair_reduce then sums in thread order. With
 * one thread the same kernel works on the particle arrays directly. (Runs that record contact
 * events use one thread: events are recorded in order.) */
void bl_pair_forces(bl_sim *sim, int t, int nt) {
  bl_particles *p = &sim->p;
  const size_t n = p->n;
  if (nt <= 1 || n == 0) { /* (no particles: no thread buffers either) */
    if (t == 0) pair_kernel(sim, 0, n, p->fx, p->fy, p->fz, p->tx, p->ty, p->tz);
    return;
  }
  double *b = sim->tbuf + (size_t)t * 6 * n;
  /* only mobile particles' entries are zeroed and summed; writes to glued partners land in
   * entries nobody reads (glued particles follow the plate whatever their forces) */
  for (int c = 0; c < (sim->rotation ? 6 : 3); c++)
    for (size_t r = 0; r < p->nmobile_runs; r++)
      memset(b + (size_t)c * n + p->mobile_runs[2 * r], 0,
             (p->mobile_runs[2 * r + 1] - p->mobile_runs[2 * r]) * sizeof *b);
  const size_t i0 = pair_share(sim->nl.first, n, t, nt),
               i1 = pair_share(sim->nl.first, n, t + 1, nt);
  pair_kernel(sim, i0, i1, b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n);
}

/* Adds the threads' buffers to the forces, thread t summing its share of the particles. */
void bl_pair_reduce(bl_sim *sim, int t, int nt) {
  if (nt <= 1 || sim->p.n == 0) return;
  bl_particles *p = &sim->p;
  const size_t n = p->n;
  size_t lo, hi;
  bl_thread_range(sim, t, nt, &lo, &hi);
  double *const out[6] = {p->fx, p->fy, p->fz, p->tx, p->ty, p->tz};
  for (int c = 0; c < (sim->rotation ? 6 : 3); c++)
    for (int q = 0; q < nt; q++) { /* summed in thread order: deterministic */
      const double *restrict src = sim->tbuf + ((size_t)q * 6 + c) * n;
      double *restrict dst = out[c];
      for (size_t r = 0; r < p->nmobile_runs; r++) { /* the mobile particles of [lo, hi) */
        size_t a, b;
        bl_run_clip(p, r, lo, hi, &a, &b);
#pragma omp simd
        for (size_t i = a; i < b; i++) dst[i] += src[i];
      }
    }
}

/* The plate is the plane z = z_p moving at v_p; its normal (from a particle) is -z. Its forces
 * on the mobile particles of [a, b), which the caller takes from the mobile runs. (The plate's
 * height and speed come as arguments: in a threaded run the master may already move the plate
 * to the next step while another thread is still here.) */
void bl_plate_forces_range(bl_sim *sim, size_t a, size_t b, double zp, double vp) {
  bl_particles *p = &sim->p;
  const double dt = sim->cfg.dt;
  const int dim = sim->laws_dim, plate = dim - 1;
  for (size_t i = a; i < b; i++) {
    const double h = p->z[i] - zp, xi = p->radius[i] - h;
    if (xi <= 0) {
      if (!p->plate_touch[i]) continue;
      const unsigned char state = p->plate_touch[i];
      p->plate_touch[i] = APART;
      if (sim->want_events) bl_event_push(sim, 0, i, BL_NONE);
      const bl_law *law = &sim->laws[p->species[i] * dim + plate];
      const double vn = vp - p->ez[i]; /* < 0: leaving the plate */
      if (!law->clamp && vn < 0) {
        p->fz[i] += edge_force(law, vn, dt - xi / vn, dt, 0);
        if (law->mu > 0 && law->kt > 0) {
          const double hm = h + 0.5 * dt * (vp - p->vz[i]); /* the height at mid-step */
          const vec3 slip = v3(p->vx[i] - hm * p->wy[i], p->vy[i] + hm * p->wx[i], 0);
          const vec3 ft = release_force(law, v3(p->px[i], p->py[i], 0), state, slip, xi,
                                        vp - p->vz[i], vn, dt, 0);
          p->fx[i] += ft.x, p->fy[i] += ft.y;
          p->tx[i] += h * ft.y, p->ty[i] -= h * ft.x;
        }
      }
      p->px[i] = p->py[i] = 0;
      continue;
    }
    const bl_law *law = &sim->laws[p->species[i] * dim + plate];
    const double vn = vp - p->ez[i];
    double kt;
    double fn = normal_force(law, xi, vn, &kt, 0);
    if (law->clamp && fn < 0) fn = 0;
    if (!p->plate_touch[i]) {
      if (vn > 0) fn += edge_force(law, vn, xi / vn, dt, 0);
      if (sim->want_events) bl_event_push(sim, 1, i, BL_NONE);
    }
    p->fz[i] += fn;
    if (law->mu > 0 && law->kt > 0) {
      /* contact point velocity: v + w x (h n), n = -z, at the mid-step height */
      const double hm = h + 0.5 * dt * (vp - p->vz[i]);
      const vec3 vc = v3(p->vx[i] - hm * p->wy[i], p->vy[i] + hm * p->wx[i], 0);
      vec3 zeta = p->plate_touch[i] ? v3(p->px[i], p->py[i], 0) : v3(0, 0, 0), corr;
      unsigned char state = p->plate_touch[i];
      vec3 ft = tangential(law, &zeta, &state, vc, kt, fn, xi, vp - p->vz[i], vn, dt, 0, &corr);
      ft = add(ft, corr);
      p->px[i] = zeta.x, p->py[i] = zeta.y;
      p->plate_touch[i] = state;
      p->fx[i] += ft.x, p->fy[i] += ft.y;
      p->tx[i] += h * ft.y, p->ty[i] -= h * ft.x;
    } else {
      p->plate_touch[i] = STICKING;
    }
  }
}

/* Adds the contact forces to the accumulators, which hold gravity already (one thread). */
void bl_forces(bl_sim *sim) {
  bl_pair_forces(sim, 0, 1);
  const bl_particles *p = &sim->p;
  for (size_t r = 0; r < p->nmobile_runs; r++)
    bl_plate_forces_range(sim, p->mobile_runs[2 * r], p->mobile_runs[2 * r + 1], sim->plate.z,
                          sim->plate.vz);
}

/* Elastic energy of the contacts now: normal springs and tangential springs (the laws'). */
double bl_contact_elastic_energy(bl_sim *sim, int species) {
  bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const int dim = sim->laws_dim;
  double e = 0;
  for (size_t i = 0; i < p->n && nl->valid; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) {
      size_t j = nl->nbr[k];
      if (species >= 0 && p->species[i] != species && p->species[j] != species) continue;
      double dx = p->x[j] - p->x[i], dy = p->y[j] - p->y[i], dz = p->z[j] - p->z[i];
      dx = bl_min_image(dx, lx), dy = bl_min_image(dy, ly);
      double s = p->radius[i] + p->radius[j], r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= s) continue;
      const bl_law *law = &sim->laws[p->species[i] * dim + p->species[j]];
      double z2 = nl->zx[k] * nl->zx[k] + nl->zy[k] * nl->zy[k] + nl->zz[k] * nl->zz[k];
      e += law->type->energy(law, s - r, z2);
    }
  for (size_t i = 0; i < p->n; i++) {
    double xi = p->radius[i] - (p->z[i] - sim->plate.z);
    if (xi <= 0 || p->glued[i] || (species >= 0 && p->species[i] != species)) continue;
    const bl_law *law = &sim->laws[p->species[i] * dim + dim - 1];
    e += law->type->energy(law, xi, p->px[i] * p->px[i] + p->py[i] * p->py[i]);
  }
  return e;
}
