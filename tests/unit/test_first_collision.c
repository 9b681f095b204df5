/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_first_collision.c: the exponential tail of P(z), z = v . v*, checked by Monte Carlo
 * against beta = 1 / (sqrt(A^2 + B^2) - A) (docs/first_collision.md). Pre-collision velocities
 * are Gaussian (GSL), the collision kernel is the hard-sphere one, (g . n) Theta(g . n), and
 * the collision smooth with restitution e. The tail ln P = c + beta z is fitted by GSL weighted
 * least squares over -4 < z < -0.5 (the observer's default range), and, to check the
 * derivation's power law |z|^k with k = 0 (the kernel's factor cancels the Jacobian), a fit of
 * ln P = c + beta z + k ln|z| over the whole tail must give k = 0 within its error. */
#include <gsl/gsl_histogram.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>

static double predicted(double m1, double m2, double t1, double t2, double e) {
  double q = m2 / (m1 + m2), s1 = sqrt(t1 / m1), s2 = sqrt(t2 / m2);
  double A = s1 * s1 * (1 - q * (1 + e)), B = s1 * s2 * q * (1 + e);
  return s1 * s1 / (sqrt(A * A + B * B) - A); /* in units of 1 / s1^2 */
}

/* Weighted least squares of ln P over the bins of h with lo < z < hi: np = 2 fits c + beta z,
 * np = 3 adds k ln|z|. Returns the coefficient `which` (1: beta, 2: k) and its error. */
static double fit(const gsl_histogram *h, double lo_z, double hi_z, size_t np, size_t which,
                  double *err) {
  size_t nb = h->n, m = 0;
  gsl_matrix *X = gsl_matrix_alloc(nb, np), *cov = gsl_matrix_alloc(np, np);
  gsl_vector *y = gsl_vector_alloc(nb), *w = gsl_vector_alloc(nb), *c = gsl_vector_alloc(np);
  for (size_t b = 0; b < nb; b++) {
    double lo, hi;
    gsl_histogram_get_range(h, b, &lo, &hi);
    double x = 0.5 * (lo + hi), v = gsl_histogram_get(h, b);
    if (v <= 0 || !(x > lo_z && x < hi_z)) continue;
    gsl_matrix_set(X, m, 0, 1), gsl_matrix_set(X, m, 1, x);
    if (np == 3) gsl_matrix_set(X, m, 2, log(-x));
    gsl_vector_set(y, m, log(v)), gsl_vector_set(w, m, v); /* Poisson-like weights */
    m++;
  }
  gsl_matrix_view Xv = gsl_matrix_submatrix(X, 0, 0, m, np);
  gsl_vector_view yv = gsl_vector_subvector(y, 0, m), wv = gsl_vector_subvector(w, 0, m);
  gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(m, np);
  double chi2;
  gsl_multifit_wlinear(&Xv.matrix, &wv.vector, &yv.vector, c, cov, &chi2, ws);
  double v = gsl_vector_get(c, which);
  *err = sqrt(gsl_matrix_get(cov, which, which) * chi2 / (m - np));
  gsl_multifit_linear_free(ws);
  gsl_matrix_free(X), gsl_matrix_free(cov);
  gsl_vector_free(y), gsl_vector_free(w), gsl_vector_free(c);
  return v;
}

/* Samples z / s1^2 over the kernel into a histogram of [zmin, 0]. */
static gsl_histogram *sampled(gsl_rng *rng, double m1, double m2, double t1, double t2, double e,
                              double zmin) {
  double s1 = sqrt(t1 / m1), s2 = sqrt(t2 / m2), q = m2 / (m1 + m2);
  gsl_histogram *h = gsl_histogram_alloc(60);
  gsl_histogram_set_ranges_uniform(h, zmin, 0);
  for (long k = 0; k < 20000000; k++) {
    double v1[3], v2[3], n[3];
    for (int c = 0; c < 3; c++)
      v1[c] = s1 * gsl_ran_ugaussian(rng), v2[c] = s2 * gsl_ran_ugaussian(rng);
    gsl_ran_dir_3d(rng, &n[0], &n[1], &n[2]);
    double gn = (v1[0] - v2[0]) * n[0] + (v1[1] - v2[1]) * n[1] + (v1[2] - v2[2]) * n[2];
    if (gn <= 0) continue;
    double z = 0;
    for (int c = 0; c < 3; c++) z += v1[c] * (v1[c] - q * (1 + e) * gn * n[c]);
    gsl_histogram_accumulate(h, z / (s1 * s1), gn); /* the kernel's weight */
  }
  return h;
}

int main(void) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 2024);
  int fails = 0;
  /* equal masses and temperatures at e = 0.7 and 0.5 (docs/model.md: 1.402 and 1.850), and a
   * light particle hitting a heavy, colder one (the lh case of the baseline) */
  struct {
    double m1, m2, t1, t2, e, zmin;
    const char *what;
  } cases[] = {
      {1, 1, 1, 1, 0.7, -8, "equal masses, e = 0.7"},
      {1, 1, 1, 1, 0.5, -6, "equal masses, e = 0.5"},
      {0.2476, 1, 1, 0.13, 0.7, -8, "light on heavy (M/m = 0.2476, T_h/T_l = 0.13), e = 0.7"},
  };
  for (int k = 0; k < 3; k++) {
    double err, kerr;
    double want = predicted(cases[k].m1, cases[k].m2, cases[k].t1, cases[k].t2, cases[k].e);
    gsl_histogram *h =
        sampled(rng, cases[k].m1, cases[k].m2, cases[k].t1, cases[k].t2, cases[k].e, cases[k].zmin);
    double got = fit(h, -4, -0.5, 2, 1, &err);
    int ok = fabs(got - want) < 3 * err + 0.01 * want; /* its fit error, and 1 % of bias */
    printf("%s: beta fitted with k = 0 over -4 < z < -0.5: %.4f +- %.4f, predicted %.4f "
           "(%.1f %%): %s\n",
           cases[k].what, got, err, want, 100 * (got - want) / want, ok ? "ok" : "FAIL");
    fails += !ok;
    double kk = fit(h, cases[k].zmin, -0.5, 3, 2, &kerr);
    int ok2 = fabs(kk) < 3 * kerr + 0.05;
    printf("%s: k fitted over %.0f < z < -0.5: %.3f +- %.3f (derivation: 0): %s\n", cases[k].what,
           cases[k].zmin, kk, kerr, ok2 ? "ok" : "FAIL");
    fails += !ok2;
    gsl_histogram_free(h);
  }
  gsl_rng_free(rng);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails != 0;
}
