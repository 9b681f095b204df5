/* SPDX-License-Identifier: GPL-3.0-or-later */
/* contact_terms.h: a contact's forces, inlined into the pair kernel (pair_kernel.c) and the plate
 * kernel (contact.c). Each contact's normal force and tangential stiffness come from its pair's
 * law (law.h): the linear spring-dashpot inlined (law_linear.h), other laws through their type;
 * the tangential force is a Cundall-Strack spring with Coulomb slip for every law.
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

#ifndef BL_CONTACT_TERMS_H
#define BL_CONTACT_TERMS_H

#include "law_linear.h"

#include <math.h>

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

#endif
