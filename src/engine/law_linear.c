/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law_linear.c: the linear spring-dashpot law with a Cundall-Strack tangential spring (the
 * paper's; docs/model.md): parameters from (e_n, t_n) or raw (k_n, gamma_n, k_t), and its
 * inverse questions. Its force is inlined into the kernels from law_linear.h. */
#include "law_linear.h"

#include <complex.h>
#include <stdio.h>

enum { KN, GAMMA, KT, MU, CLAMP, MATCH };

static int fail(char *err, size_t len, const char *msg) { return snprintf(err, len, "%s", msg), 0; }

static int linear_from_user(bl_law *law, const bl_law_option *o, int n, char *err, size_t len) {
  double *f = law->field;
  if (bl_law_option_has(o, n, "kn")) {
    if (bl_law_option_has(o, n, "e") || bl_law_option_has(o, n, "tn"))
      return fail(err, len, "contact: give either (e, tn) or (kn, gamma), not both");
    f[KN] = bl_law_option_get(o, n, "kn", 0);
    f[GAMMA] = bl_law_option_get(o, n, "gamma", 0);
    f[KT] = bl_law_option_has(o, n, "kt") ? bl_law_option_get(o, n, "kt", 0)
                                          : bl_law_option_get(o, n, "kt_kn", 2.0 / 7) * f[KN];
  } else {
    if (!bl_law_option_has(o, n, "e")) return fail(err, len, "contact: option 'e' is required");
    if (!bl_law_option_has(o, n, "tn")) return fail(err, len, "contact: option 'tn' is required");
    double e_n = bl_law_option_get(o, n, "e", 0), t_n = bl_law_option_get(o, n, "tn", 0);
    double kt_kn = bl_law_option_get(o, n, "kt_kn", 2.0 / 7);
    if (!(e_n > 0 && e_n <= 1))
      return snprintf(err, len, "contact: e must be in (0, 1] (got %g)", e_n), 0;
    if (!(t_n > 0) || !isfinite(t_n))
      return snprintf(err, len, "contact: tn must be positive (got %g)", t_n), 0;
    if (!(kt_kn >= 0) || !isfinite(kt_kn))
      return snprintf(err, len, "contact: kt_kn must be >= 0 (got %g)", kt_kn), 0;
    double m = law->m_eff, le = log(e_n); /* PHYSICS.md 2 */
    f[KN] = m * (M_PI * M_PI + le * le) / (t_n * t_n);
    f[GAMMA] = -2.0 * m * le / t_n;
    f[KT] = kt_kn * f[KN];
  }
  f[MU] = bl_law_option_get(o, n, "mu", 0.5);
  f[CLAMP] = bl_law_option_get(o, n, "clamp", 0) != 0;
  f[MATCH] = bl_law_option_get(o, n, "match_dt", 1) != 0;
  return 1;
}

/* The kernel's normal oscillator over one step h (per unit mass, K = k_n / m, G = gamma / m):
 * velocity Verlet with the dashpot's estimate e = v + a h (contact_terms.h), a linear map of
 * (xi, xi', a). Its characteristic polynomial z^3 - c[0] z^2 + c[1] z - c[2] has a complex
 * pair of roots that sets the integrated contact: duration pi h / arg z and restitution
 * |z|^(pi / arg z) (the third root, about -G h / 2, is the estimate's own transient). */
static void verlet_poly(double K, double G, double h, double c[3]) {
  double m[3][3];
  for (int col = 0; col < 3; col++) {
    const double x = col == 0, v = col == 1, a = col == 2;
    const double vh = v + 0.5 * h * a, x1 = x + h * vh, e = vh + 0.5 * h * a;
    const double a1 = -K * x1 - G * e;
    m[0][col] = x1, m[1][col] = vh + 0.5 * h * a1, m[2][col] = a1;
  }
  c[0] = m[0][0] + m[1][1] + m[2][2];
  c[1] = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] - m[0][2] * m[2][0] +
         m[1][1] * m[2][2] - m[1][2] * m[2][1];
  c[2] = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/* The restitution of the integrated contact: its complex root, by Newton from z (the exact
 * oscillator's exp((-G / 2 + i w_d) h), O(h^3) away); 0 if that fails. */
static double verlet_restitution(double K, double G, double h, double complex z) {
  double c[3];
  verlet_poly(K, G, h, c);
  for (int it = 0; it < 50; it++) {
    const double complex p = ((z - c[0]) * z + c[1]) * z - c[2];
    const double complex dp = (3 * z - 2 * c[0]) * z + c[1];
    if (dp == 0) return 0;
    const double complex step = p / dp;
    z -= step;
    if (cabs(step) < 1e-15) break;
  }
  const double arg = carg(z);
  return arg > 0 ? pow(cabs(z), M_PI / arg) : 0;
}

/* The dashpot G whose integrated contact at step h restitutes exactly as the stated law's
 * oscillator (e = exp(-pi G0 / (2 w_d))), the spring K0 kept (so are the static overlap and
 * the elastic energy): the restitution is then the stated one at any step, not up to O(h^2)
 * (docs/accuracy.md). A secant from G0, which is O(h^2) away; 0 where it does not converge
 * (the stated coefficients are kept), as for an undamped or overdamped law. */
static int match_dt(double K0, double G0, double h, double *G) {
  const double w2 = K0 - 0.25 * G0 * G0;
  if (!(w2 > 0) || !(h > 0) || !(G0 > 0)) return 0;
  const double complex z = cexp((-0.5 * G0 + I * sqrt(w2)) * h);
  const double target = -M_PI * 0.5 * G0 / sqrt(w2); /* log e */
  double g0 = G0, g1 = G0 * (1 - 1e-3);
  double f0 = log(verlet_restitution(K0, g0, h, z)) - target;
  double f1 = log(verlet_restitution(K0, g1, h, z)) - target;
  for (int it = 0; it < 50 && isfinite(f1) && f1 != f0; it++) {
    const double g2 = g1 - f1 * (g1 - g0) / (f1 - f0);
    g0 = g1, f0 = f1, g1 = g2;
    f1 = log(verlet_restitution(K0, g1, h, z)) - target;
    if (fabs(f1) < 1e-14 || fabs(g1 - g0) <= 1e-13 * g1) {
      *G = g1;
      return isfinite(g1) && g1 > 0;
    }
  }
  return 0;
}

static int linear_build(bl_law *law, char *err, size_t len) {
  const double *f = law->field;
  if (!(f[KN] > 0) || !isfinite(f[KN]))
    return snprintf(err, len, "contact: kn must be positive (got %g)", f[KN]), 0;
  if (!(f[GAMMA] >= 0) || !isfinite(f[GAMMA]))
    return snprintf(err, len, "contact: gamma must be >= 0 (got %g)", f[GAMMA]), 0;
  if (!(f[KT] >= 0) || !isfinite(f[KT]))
    return snprintf(err, len, "contact: kt must be >= 0 (got %g)", f[KT]), 0;
  if (!(f[MU] >= 0) || !isfinite(f[MU]))
    return snprintf(err, len, "contact: mu must be >= 0 (got %g)", f[MU]), 0;
  law->kn = f[KN], law->gamma_n = f[GAMMA], law->kt = f[KT], law->mu = f[MU];
  double G, m = law->m_eff;
  if (f[MATCH] != 0 && m > 0 && match_dt(f[KN] / m, f[GAMMA] / m, law->dt, &G))
    law->gamma_n = G * m; /* the kernel's; the stated one stays in field */
  law->clamp = f[CLAMP] != 0;
  law->linear = 1;
  return 1;
}

static double linear_energy(const bl_law *law, double xi, double zeta2) {
  return 0.5 * law->kn * xi * xi + 0.5 * law->kt * zeta2;
}

/* The damped oscillator's half period (unclamped; independent of the speed). */
static double linear_duration(const bl_law *law, double v) {
  (void)v;
  double m = law->m_eff, g = law->field[GAMMA] / (2 * m);
  double w2 = law->field[KN] / m - g * g;
  return w2 > 0 ? M_PI / sqrt(w2) : 0;
}

static double linear_restitution(const bl_law *law, double v) {
  (void)v;
  double m = law->m_eff, g = law->field[GAMMA] / (2 * m), w2 = law->field[KN] / m - g * g;
  return w2 > 0 ? exp(-M_PI * g / sqrt(w2)) : 0;
}

/* The duration, or half the undamped period of an overdamped law. */
static double linear_resolve(const bl_law *law, double vmax) {
  double period = 2 * M_PI * sqrt(law->m_eff / law->field[KN]);
  double tn = linear_duration(law, vmax);
  return tn > 0 ? tn : period / 2;
}

static double linear_overlap(const bl_law *law, double force) { return force / law->kn; }

static const char *const linear_options[] = {"e",     "tn", "mu",    "kt_kn",    "kn",
                                             "gamma", "kt", "clamp", "match_dt", NULL};
static const char *const linear_fields[] = {"kn", "gamma", "kt", "mu", "clamp", "match_dt", NULL};

const bl_law_type bl_law_linear = {
    .name = "linear",
    .options = linear_options,
    .fields = linear_fields,
    .from_user = linear_from_user,
    .build = linear_build,
    .normal = NULL, /* inlined: bl_linear_normal, bl_linear_edge */
    .energy = linear_energy,
    .duration = linear_duration,
    .restitution = linear_restitution,
    .resolve = linear_resolve,
    .overlap = linear_overlap,
};
