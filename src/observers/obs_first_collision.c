/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_first_collision.c: P(z) = <delta(z - v . v*)>, v and v* a tagged particle's velocity at
 * the start and end of a collision, for collisions with its own species and with the partner
 * species, horizontal (x, y) and 3D; z in units of s1^2 = <v1x^2>. With it the exponential
 * tail exp(beta z) for z < 0 that molecular chaos and Gaussian velocities predict (docs/
 * first_collision.md), and the slope fitted to the measured tail (GSL least squares, ln P =
 * c + slope z over fit_lo < z < fit_hi: the derivation's power-law prefactor is |z|^0). The
 * vertical component of each collision's contact normal at its end, and both species'
 * vertical velocity spreads, are kept for predictions that do not assume in-plane normals. */
#include "collision_track.h"

#include <gsl/gsl_multifit.h>
#include <gsl/gsl_histogram.h>
#include <math.h>

enum { LL_H, LL_3, LH_H, LH_3, NK };
static const char *const kind_names[NK] = {"same_h", "same_3d", "other_h", "other_3d"};

typedef struct {
  bl_tracker track;
  bl_series z[NK];
  bl_series nz[2];       /* |n_z| of the contact normal at the end: same, other species */
  double t2[2], nt;      /* sums of <vx^2> (per component) of the tagged and partner species */
  double t2z[2];         /* sums of <vz^2> */
  double fit_lo, fit_hi; /* the fitted range of z / s1^2 */
  double *out;
  double beta[2], fit[2][2];
} first_collision;

static bl_status init(bl_observer *o, bl_sim *sim) {
  if (o->species < 0 || o->partner < 0 || o->partner == o->species)
    return bl_fail(sim, BL_EINVAL,
                   "observer 'first_collision' needs species= (tagged) and "
                   "partner= (the other species)");
  first_collision *f = calloc(1, sizeof *f);
  if (!f) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = f;
  f->fit_lo = bl_option(o, "fit_lo"), f->fit_hi = bl_option(o, "fit_hi");
  if (!(f->fit_lo < f->fit_hi))
    return bl_fail(sim, BL_EINVAL, "observer 'first_collision': fit_lo must be below fit_hi");
  return bl_tracker_init(&f->track, sim, o->species);
}

static void on_collision(void *ctx, bl_sim *sim, const bl_collision *c) {
  bl_observer *o = ctx;
  first_collision *f = o->state;
  int same = c->category == o->species, other = c->category == o->partner;
  if (!same && !other) return;
  double zh = c->v[0] * c->vs[0] + c->v[1] * c->vs[1], z3 = zh + c->v[2] * c->vs[2];
  bl_series_push(&f->z[same ? LL_H : LH_H], zh);
  bl_series_push(&f->z[same ? LL_3 : LH_3], z3);
  /* the normal from the centres at the collision's end (it turns little in t_n) */
  const bl_particles *p = &sim->p;
  size_t a = bl_slot(p, c->a), b = bl_slot(p, c->partner);
  double dx = bl_min_image(p->x[b] - p->x[a], sim->cfg.lx);
  double dy = bl_min_image(p->y[b] - p->y[a], sim->cfg.ly), dz = p->z[b] - p->z[a];
  double d = sqrt(dx * dx + dy * dy + dz * dz);
  if (d > 0) bl_series_push(&f->nz[same ? 0 : 1], fabs(dz) / d);
}

static void event(bl_observer *o, bl_sim *sim, const bl_event *ev) {
  first_collision *f = o->state;
  bl_tracker_event(&f->track, sim, ev, on_collision, o);
}

/* Temperatures for the prediction: <vx^2> of both species, sampled at the interval. */
static void sample(bl_observer *o, bl_sim *sim) {
  first_collision *f = o->state;
  int s[2] = {o->species, o->partner};
  for (int k = 0; k < 2; k++) {
    double a = 0, az = 0, n = 0;
    BL_FOR_IDS(&sim->p, q, i)
    if (bl_observed(sim, i, s[k]))
      a += 0.5 * (sim->p.vx[i] * sim->p.vx[i] + sim->p.vy[i] * sim->p.vy[i]),
          az += sim->p.vz[i] * sim->p.vz[i], n++;
    f->t2[k] += n ? a / n : 0;
    f->t2z[k] += n ? az / n : 0;
  }
  f->nt++;
}

/* The restitution of the pair's law (its own inverse question; speed-independent for the
 * linear and Hertz laws, asked at 1 m/s). */
static double restitution(const bl_sim *sim, int a, int b) {
  return bl_contact_restitution(sim, a, b, 1);
}

/* beta = 1 / (sqrt(A^2 + B^2) - A) in units of 1/s1^2 (docs/model.md). */
static double predicted_beta(double m1, double m2, double s1sq, double s2sq, double e) {
  double q = m2 / (m1 + m2), s1 = sqrt(s1sq), s2 = sqrt(s2sq);
  double A = s1sq * (1 - q * (1 + e)), B = s1 * s2 * q * (1 + e);
  return s1sq / (sqrt(A * A + B * B) - A);
}

/* Histogram of z / s1^2 over its range; density; slope of ln P over the negative tail. */
static void histogram(const bl_series *z, double unit, size_t nb, double fit_lo, double fit_hi,
                      double *x, double *p, double fit[2]) {
  double lo = 0, hi = 0;
  for (size_t k = 0; k < z->n; k++) lo = fmin(lo, z->v[k] / unit), hi = fmax(hi, z->v[k] / unit);
  gsl_histogram *h = gsl_histogram_alloc(nb);
  fit[0] = fit[1] = NAN;
  if (!h || !(hi > lo)) {
    for (size_t b = 0; b < nb; b++) x[b] = p[b] = 0;
    if (h) gsl_histogram_free(h);
    return;
  }
  gsl_histogram_set_ranges_uniform(h, lo, hi * (1 + 1e-12) + 1e-300);
  for (size_t k = 0; k < z->n; k++) gsl_histogram_increment(h, z->v[k] / unit);
  for (size_t b = 0; b < nb; b++) {
    double a = h->range[b], c = h->range[b + 1];
    x[b] = 0.5 * (a + c);
    p[b] = h->bin[b] / (z->n * (c - a));
  }
  /* the tail over the fitted range (below the peak at 0), bins with 20 counts or more: fit
   * ln P = c + beta z. The prefactor is |z|^0 (docs/first_collision.md): a free power law
   * would trade against beta over the few bins of the range */
  gsl_matrix *X = gsl_matrix_alloc(nb, 2), *cov = gsl_matrix_alloc(2, 2);
  gsl_vector *y = gsl_vector_alloc(nb), *w = gsl_vector_alloc(nb), *cf = gsl_vector_alloc(2);
  size_t m = 0;
  for (size_t b = 0; X && cov && y && w && cf && b < nb; b++) {
    if (!(x[b] > fit_lo && x[b] < fit_hi && h->bin[b] >= 20)) continue;
    gsl_matrix_set(X, m, 0, 1), gsl_matrix_set(X, m, 1, x[b]);
    gsl_vector_set(y, m, log(p[b])), gsl_vector_set(w, m, h->bin[b]);
    m++;
  }
  if (m > 3) {
    gsl_matrix_view Xv = gsl_matrix_submatrix(X, 0, 0, m, 2);
    gsl_vector_view yv = gsl_vector_subvector(y, 0, m), wv = gsl_vector_subvector(w, 0, m);
    gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(m, 2);
    double chi2;
    if (ws && gsl_multifit_wlinear(&Xv.matrix, &wv.vector, &yv.vector, cf, cov, &chi2, ws) == 0)
      fit[0] = gsl_vector_get(cf, 1), fit[1] = sqrt(gsl_matrix_get(cov, 1, 1) * chi2 / (m - 2));
    if (ws) gsl_multifit_linear_free(ws);
  }
  if (X) gsl_matrix_free(X);
  if (cov) gsl_matrix_free(cov);
  if (y) gsl_vector_free(y);
  if (w) gsl_vector_free(w);
  if (cf) gsl_vector_free(cf);
  gsl_histogram_free(h);
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  first_collision *f = o->state;
  int s1 = o->species, s2 = o->partner;
  double s1sq = f->nt ? f->t2[0] / f->nt : NAN, s2sq = f->nt ? f->t2[1] / f->nt : NAN;
  double m1 = sim->species[s1].mass, m2 = sim->species[s2].mass;
  f->beta[0] = predicted_beta(m1, m1, s1sq, s1sq, restitution(sim, s1, s1));
  f->beta[1] = predicted_beta(m1, m2, s1sq, s2sq, restitution(sim, s1, s2));
  size_t nb = (size_t)bl_option(o, "bins");
  free(f->out);
  f->out = malloc(2 * NK * nb * sizeof *f->out);
  if (!f->out) return;
  static const char *const xs[NK] = {"z_same_h", "z_same_3d", "z_other_h", "z_other_3d"};
  static const char *const ps[NK] = {"p_same_h", "p_same_3d", "p_other_h", "p_other_3d"};
  static const char *const fs[NK] = {"slope_same_h", "slope_same_3d", "slope_other_h",
                                     "slope_other_3d"};
  static const char *const es[NK] = {"slope_same_h_err", "slope_same_3d_err", "slope_other_h_err",
                                     "slope_other_3d_err"};
  for (int k = 0; k < NK; k++) {
    double fit[2];
    histogram(&f->z[k], s1sq, nb, f->fit_lo, f->fit_hi, f->out + 2 * k * nb,
              f->out + (2 * k + 1) * nb, fit);
    bl_result_group(r, "histograms");
    bl_result_array(r, xs[k], f->out + 2 * k * nb, nb);
    bl_result_array(r, ps[k], f->out + (2 * k + 1) * nb, nb);
    bl_result_scalar(r, fs[k], fit[0]), bl_result_scalar(r, es[k], fit[1]);
    bl_result_group(r, "events");
    bl_result_series(r, kind_names[k], &f->z[k]);
  }
  bl_result_scalar(r, "beta_same", f->beta[0]);
  bl_result_scalar(r, "beta_other", f->beta[1]);
  bl_result_scalar(r, "s1sq", s1sq), bl_result_scalar(r, "s2sq", s2sq);
  bl_result_scalar(r, "s1zsq", f->nt ? f->t2z[0] / f->nt : NAN);
  bl_result_scalar(r, "s2zsq", f->nt ? f->t2z[1] / f->nt : NAN);
  bl_result_scalar(r, "fit_lo", f->fit_lo), bl_result_scalar(r, "fit_hi", f->fit_hi);
  bl_result_group(r, "events");
  bl_result_series(r, "nz_same", &f->nz[0]);
  bl_result_series(r, "nz_other", &f->nz[1]);
  bl_result_attr(r, "z", "z = v . v* in units of s1^2 = <v1x^2> of the tagged species");
  bl_result_attr(r, "beta",
                 "predicted tail P ~ exp(beta z) for z < 0, same units; slope_* "
                 "are weighted least-squares fits of ln P = c + slope z over "
                 "fit_lo < z < fit_hi");
}

static void release(bl_observer *o) {
  first_collision *f = o->state;
  if (!f) return;
  bl_tracker_free(&f->track);
  for (int k = 0; k < NK; k++) bl_series_free(&f->z[k]);
  for (int k = 0; k < 2; k++) bl_series_free(&f->nz[k]);
  free(f->out);
}

static void state(bl_observer *o, bl_state_io *io) {
  first_collision *f = o->state;
  bl_io_tracker(io, "track", &f->track);
  bl_io_series_n(io, "z", f->z, NK);
  bl_io_doubles(io, "t2", f->t2, 2);
  bl_io_doubles(io, "nt", &f->nt, 1);
  bl_io_series_n(io, "nz", f->nz, 2);
  bl_io_doubles(io, "t2z", f->t2z, 2);
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the tagged species (required)"},
    {"partner", BL_OPT_SPECIES, -1, 0, 0, "the other species (required)"},
    {"bins", BL_OPT_INTEGER, 80, 4, 100000, "bins of P(z)"},
    {"fit_lo", BL_OPT_NUMBER, -4, -1e6, 0, "the fitted tail's lower end, z / s1^2"},
    {"fit_hi", BL_OPT_NUMBER, -0.5, -1e6, 0, "the fitted tail's upper end, z / s1^2"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_first_collision = {
    .options = options,
    .name = "first_collision",
    .doc = "P(z), z = v . v* at collisions of species= with itself and with partner=, "
           "horizontal and 3D, with the predicted exponential tail",
    .needs_events = 1,
    .default_interval = 1.3e-3,
    .init = init,
    .sample = sample,
    .event = event,
    .result = result,
    .free = release,
    .state = state,
};
