/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law_hertz.c: the Hertz-Mindlin law from Young's modulus E, Poisson's ratio nu and the
 * restitution e_n, as LAMMPS `pair_style granular` writes it with `hertz/material E e nu
 * damping tsuji tangential mindlin NULL 0 mu` (the LAMMPS manual, pair_style granular):
 *   F_n = K xi^(3/2) + eta_n xi',   K = 4/3 E* sqrt(R*),   eta_n = alpha(e) sqrt(m* K) xi^(1/4),
 *   F_t = -k_t zeta capped at mu |F_n| (Cundall-Strack), k_t = 8 G* sqrt(R* xi) (Mindlin's
 *   no-slip stiffness; no tangential dashpot, as in the linear law),
 * with 1/E* = 2 (1 - nu^2) / E and 1/G* = 2 (2 - nu) / G, G = E / (2 (1 + nu)): both bodies of
 * the pair (the plate too) are of the given material. The damping is Tsuji, Tanaka & Ishida,
 * Powder Technol. 71 (1992) 239: alpha(e) is their polynomial fit, which LAMMPS uses, so the
 * restitution is independent of the speed and close to, not exactly, the e given; the law's
 * inverse questions answer with the restitution the force really gives (from the scaled
 * equation of motion, integrated once when the law is built). The force is continuous at both
 * edges (xi^(3/2) and xi^(1/4) xi' vanish there): no edge correction. */
#include "law.h"

#include <math.h>
#include <stdio.h>

enum { E_YOUNG, NU, E_N, MU, CLAMP };
enum { TAU, RESTITUTION, XMAX, KT0 }; /* aux: scaled duration, restitution, overlap; 8 G* sqrt R* */

/* Tsuji et al.'s alpha(e), as in LAMMPS's `damping tsuji`. */
static double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * pow(e, 3) + 27.467 * pow(e, 4) -
         18.022 * pow(e, 5) + 4.8218 * pow(e, 6);
}

/* The scaled collision x'' = -x^(3/2) - alpha x^(1/4) x' (x = xi / xi0, tau = t v / xi0 with
 * xi0 = (m* v^2 / K)^(2/5)) from x = 0, x' = 1: its duration, restitution and largest x. */
static double scaled_accel(double x, double u, double alpha, int clamp) {
  if (x <= 0) return 0;
  double s = sqrt(x), a = -x * s - alpha * sqrt(s) * u;
  return clamp && a > 0 ? 0 : a;
}
static void scaled_collision(double alpha, int clamp, double *tau, double *e, double *xmax) {
  const double h = 1e-4;
  double x = 0, u = 1, t = 0;
  *tau = 0, *e = 0, *xmax = 0;
  for (long k = 0; k < 2000000; k++) { /* RK4; tau = 3.218 when elastic */
    double k1x = u, k1u = scaled_accel(x, u, alpha, clamp);
    double k2x = u + 0.5 * h * k1u, k2u = scaled_accel(x + 0.5 * h * k1x, k2x, alpha, clamp);
    double k3x = u + 0.5 * h * k2u, k3u = scaled_accel(x + 0.5 * h * k2x, k3x, alpha, clamp);
    double k4x = u + h * k3u, k4u = scaled_accel(x + h * k3x, k4x, alpha, clamp);
    double nx = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    double nu = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (nx > *xmax) *xmax = nx;
    if (k > 0 && nx <= 0) { /* the contact ends within this step */
      double f = x / (x - nx);
      *tau = t + f * h, *e = -(u + f * (nu - u));
      return;
    }
    x = nx, u = nu, t += h;
  }
}

static int hertz_from_user(bl_law *law, const bl_law_option *o, int n, char *err, size_t len) {
  static const char *const required[] = {"E", "nu", "e"};
  for (int k = 0; k < 3; k++)
    if (!bl_law_option_has(o, n, required[k]))
      return snprintf(err, len, "contact: option '%s' is required for model 'hertz'", required[k]),
             0;
  law->field[E_YOUNG] = bl_law_option_get(o, n, "E", 0);
  law->field[NU] = bl_law_option_get(o, n, "nu", 0);
  law->field[E_N] = bl_law_option_get(o, n, "e", 0);
  law->field[MU] = bl_law_option_get(o, n, "mu", 0.5);
  law->field[CLAMP] = bl_law_option_get(o, n, "clamp", 0) != 0;
  return 1;
}

static int hertz_build(bl_law *law, char *err, size_t len) {
  const double *f = law->field, E = f[E_YOUNG], nu = f[NU], e = f[E_N];
  if (!(E > 0) || !isfinite(E))
    return snprintf(err, len, "contact: E must be positive (got %g)", E), 0;
  if (!(nu > -1 && nu <= 0.5))
    return snprintf(err, len, "contact: nu must be in (-1, 0.5] (got %g)", nu), 0;
  if (!(e > 0 && e <= 1)) return snprintf(err, len, "contact: e must be in (0, 1] (got %g)", e), 0;
  if (!(f[MU] >= 0) || !isfinite(f[MU]))
    return snprintf(err, len, "contact: mu must be >= 0 (got %g)", f[MU]), 0;
  double E_eff = E / (2 * (1 - nu * nu)), G_eff = E / (4 * (2 - nu) * (1 + nu));
  double alpha = e < 1 ? tsuji_alpha(e) : 0; /* the fit gives 3e-4 at e = 1 */
  law->kn = 4.0 / 3.0 * E_eff * sqrt(law->r_eff);
  law->gamma_n = alpha * sqrt(law->m_eff * law->kn);
  law->kt = 8 * G_eff * sqrt(law->r_eff); /* times sqrt(xi) in the force */
  law->mu = f[MU];
  law->clamp = f[CLAMP] != 0;
  law->linear = 0;
  law->aux[KT0] = law->kt;
  scaled_collision(alpha, law->clamp, &law->aux[TAU], &law->aux[RESTITUTION], &law->aux[XMAX]);
  return 1;
}

static double hertz_normal(const bl_law *law, double xi, double vn, double *kt) {
  const double s = sqrt(xi);
  *kt = law->kt * s;
  return law->kn * xi * s + law->gamma_n * sqrt(s) * vn;
}

/* 2/5 K xi^(5/2) and the tangential spring at its current stiffness. */
static double hertz_energy(const bl_law *law, double xi, double zeta2) {
  const double s = sqrt(xi);
  return 0.4 * law->kn * xi * xi * s + 0.5 * law->kt * s * zeta2;
}

/* t_c = tau (m* / K)^(2/5) v^(-1/5); undamped, 2.87 (m*^2 / (R* E*^2 v))^(1/5). */
static double hertz_duration(const bl_law *law, double v) {
  return v > 0 ? law->aux[TAU] * pow(law->m_eff / law->kn, 0.4) * pow(v, -0.2) : 0;
}

static double hertz_restitution(const bl_law *law, double v) {
  (void)v;
  return law->aux[RESTITUTION];
}

static double hertz_resolve(const bl_law *law, double vmax) { return hertz_duration(law, vmax); }

static double hertz_overlap(const bl_law *law, double force) {
  return force > 0 ? pow(force / law->kn, 2.0 / 3.0) : 0;
}

static const char *const hertz_options[] = {"E", "nu", "e", "mu", "clamp", NULL};

const bl_law_type bl_law_hertz = {
    .name = "hertz",
    .options = hertz_options,
    .fields = hertz_options,
    .from_user = hertz_from_user,
    .build = hertz_build,
    .normal = hertz_normal,
    .edge = NULL,
    .energy = hertz_energy,
    .duration = hertz_duration,
    .restitution = hertz_restitution,
    .resolve = hertz_resolve,
    .overlap = hertz_overlap,
};
