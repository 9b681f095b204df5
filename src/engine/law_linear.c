/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law_linear.c: the linear spring-dashpot law with a Cundall-Strack tangential spring (the
 * paper's; docs/model.md): parameters from (e_n, t_n) or raw (k_n, gamma_n, k_t), and its
 * inverse questions. Its force is inlined into the kernels from law_linear.h. */
#include "law_linear.h"

#include <stdio.h>

enum { KN, GAMMA, KT, MU, CLAMP };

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
  return 1;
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
  double m = law->m_eff, g = law->gamma_n / (2 * m);
  double w2 = law->kn / m - g * g;
  return w2 > 0 ? M_PI / sqrt(w2) : 0;
}

static double linear_restitution(const bl_law *law, double v) {
  (void)v;
  double m = law->m_eff, g = law->gamma_n / (2 * m), w2 = law->kn / m - g * g;
  return w2 > 0 ? exp(-M_PI * g / sqrt(w2)) : 0;
}

/* The duration, or half the undamped period of an overdamped law. */
static double linear_resolve(const bl_law *law, double vmax) {
  double period = 2 * M_PI * sqrt(law->m_eff / law->kn);
  double tn = linear_duration(law, vmax);
  return tn > 0 ? tn : period / 2;
}

static double linear_overlap(const bl_law *law, double force) { return force / law->kn; }

static const char *const linear_options[] = {"e",     "tn", "mu",    "kt_kn", "kn",
                                             "gamma", "kt", "clamp", NULL};
static const char *const linear_fields[] = {"kn", "gamma", "kt", "mu", "clamp", NULL};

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
