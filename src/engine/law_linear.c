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
 * velocity Verlet with the dashpot's estimate e = v + a h (contact.c), a linear map of
 * (xi, xi', a) whose characteristic polynomial is evaluated here at z. Its complex pair of
 * roots sets the integrated contact: duration pi h / arg z, restitution |z|^(pi / arg z) (the
 * third root, about -G h / 2, is the estimate's own transient). */
static double complex verlet_charpoly(double K, double G, double h, double complex z) {
  double m[3][3];
  for (int c = 0; c < 3; c++) {
    const double x = c == 0, v = c == 1, a = c == 2;
    const double vh = v + 0.5 * h * a, x1 = x + h * vh, e = vh + 0.5 * h * a;
    const double a1 = -K * x1 - G * e;
    m[0][c] = x1, m[1][c] = vh + 0.5 * h * a1, m[2][c] = a1;
  }
  const double tr = m[0][0] + m[1][1] + m[2][2];
  const double minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] -
                        m[0][2] * m[2][0] + m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return ((z - tr) * z + minors) * z - det;
}

/* The (K, G) whose integrated contact at step h has the exact oscillator's complex pair
 * exp((-G0 / 2 +- i w_d) h): its restitution and duration are then the stated ones at any
 * step, not up to O(h^2) (docs/accuracy.md). Newton from (K0, G0), which is O(h^2) away.
 * Returns 0 where it does not converge (the stated coefficients are kept). */
static int match_dt(double K0, double G0, double h, double *K, double *G) {
  const double w2 = K0 - 0.25 * G0 * G0;
  if (!(w2 > 0) || !(h > 0)) return 0;
  if (G0 == 0) { /* undamped: Verlet's pair is on the unit circle, at cos(arg z) = 1 - K h^2 / 2 */
    *K = 2 * (1 - cos(sqrt(K0) * h)) / (h * h), *G = 0;
    return *K > 0;
  }
  const double complex z = cexp((-0.5 * G0 + I * sqrt(w2)) * h);
  double k = K0, g = G0;
  const double dk = 1e-7 * K0, dg = 1e-7 * sqrt(K0);
  for (int it = 0; it < 30; it++) {
    const double complex r = verlet_charpoly(k, g, h, z);
    if (cabs(r) < 1e-15) {
      *K = k, *G = g;
      return isfinite(k) && isfinite(g) && k > 0 && g >= 0;
    }
    const double complex rk = (verlet_charpoly(k + dk, g, h, z) - r) / dk;
    const double complex rg = (verlet_charpoly(k, g + dg, h, z) - r) / dg;
    const double a = creal(rk), b = creal(rg), c = cimag(rk), d = cimag(rg);
    const double det = a * d - b * c;
    if (!(det != 0)) return 0;
    k -= (d * creal(r) - b * cimag(r)) / det;
    g -= (a * cimag(r) - c * creal(r)) / det;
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
  double K, G, m = law->m_eff;
  if (f[MATCH] != 0 && m > 0 && match_dt(f[KN] / m, f[GAMMA] / m, law->dt, &K, &G))
    law->kn = K * m, law->gamma_n = G * m; /* the kernel's; the stated ones stay in field */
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
