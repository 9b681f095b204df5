/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_velocity.c: velocity statistics of one species: histograms of the horizontal components
 * (vx, vy pooled) and of vz in units of their rms v0 with the unit Gaussian, the flatness
 * F = <v^4>/<v^2>^2 per component with block-averaged errors, and the granular temperature
 * T_g = (1/2) M <vx^2 + vy^2> as a time series. With frame > 0 the velocities are the
 * displacements over a camera frame interval, as the experiment measures them. */
#include "observer.h"

#include <gsl/gsl_histogram.h>
#include <gsl/gsl_rstat.h>
#include <math.h>
#include <string.h>

enum { S_T, S_TEMP, S_M2H, S_M4H, S_M2X, S_M4X, S_M2Y, S_M4Y, S_M2Z, S_M4Z, NS };
static const char *const series_names[NS] = {"time", "temperature", "m2_h", "m4_h", "m2_x",
                                             "m4_x", "m2_y",        "m4_y", "m2_z", "m4_z"};

typedef struct {
  bl_series s[NS];
  gsl_histogram *hh, *hz; /* raw velocities, m/s */
  double under_h, over_h, under_z, over_z, count_h, count_z;
  gsl_rstat_workspace *rstat; /* central moments of the pooled horizontal values */
  double *prev;               /* frame mode: positions at the start of the frame */
  size_t prev_cap;            /* doubles allocated in prev (3 per particle) */
  size_t frame_count;         /* observed particles stored in prev at the frame's start */
  int in_frame;
  double frame_start;
  double frame; /* the camera frame (the "frame" option), s; 0: none */
  size_t bins;  /* the "bins" option */
  double *out;  /* result arrays */
} velocity;

static bl_status init(bl_observer *o, bl_sim *sim) {
  if (o->species < 0) return bl_fail(sim, BL_EINVAL, "observer 'velocity' needs species=");
  if (bl_option(o, "frame") >= o->opts.interval)
    return bl_fail(sim, BL_EINVAL, "observer 'velocity': frame must be in [0, interval)");
  velocity *v = calloc(1, sizeof *v);
  if (!v || !(v->rstat = gsl_rstat_alloc())) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = v;
  v->frame = bl_option(o, "frame"), v->bins = (size_t)bl_option(o, "bins");
  return BL_OK;
}

static void hist_add(gsl_histogram *h, double x, double *under, double *over) {
  if (x < h->range[0])
    *under += 1;
  else if (x >= h->range[h->n])
    *over += 1; /* gsl drops these silently: count them */
  else
    gsl_histogram_increment(h, x);
}

/* The histograms' range: given, or 8 times the largest component rms of the first sample. */
static int make_histograms(bl_observer *o, velocity *v, double rms_h, double rms_z) {
  double range = bl_option(o, "range");
  double wh = range > 0 ? range : 8 * rms_h;
  double wz = range > 0 ? range : 8 * rms_z;
  if (!(wh > 0) || !(wz > 0)) return 0;
  v->hh = gsl_histogram_alloc(v->bins);
  v->hz = gsl_histogram_alloc(v->bins);
  if (!v->hh || !v->hz) return 0;
  gsl_histogram_set_ranges_uniform(v->hh, -wh, wh);
  gsl_histogram_set_ranges_uniform(v->hz, -wz, wz);
  return 1;
}

/* The velocity of particle i: instantaneous, or the displacement over the frame. */
static void velocity_of(const bl_sim *sim, const velocity *v, size_t k, size_t i, double fr,
                        double out[3]) {
  const bl_particles *p = &sim->p;
  if (fr == 0) {
    out[0] = p->vx[i], out[1] = p->vy[i], out[2] = p->vz[i];
    return;
  }
  out[0] = bl_min_image(p->x[i] - v->prev[3 * k], sim->cfg.lx) / fr;
  out[1] = bl_min_image(p->y[i] - v->prev[3 * k + 1], sim->cfg.ly) / fr;
  out[2] = (p->z[i] - v->prev[3 * k + 2]) / fr;
}

/* prev holding 3 doubles for every particle, the new ones zeroed (the checkpoint saves them
 * all): particles added after the first frame grow it. 0 when out of memory. */
static int prev_fit(velocity *v, size_t n) {
  if (v->prev && v->prev_cap >= 3 * n) return 1;
  size_t cap = n ? 3 * n : 1, had = v->prev ? v->prev_cap : 0;
  double *p = realloc(v->prev, cap * sizeof *p);
  if (!p) return 0;
  memset(p + had, 0, (cap - had) * sizeof *p);
  v->prev = p, v->prev_cap = cap;
  return 1;
}

static size_t observed_count(const bl_observer *o, const bl_sim *sim) {
  size_t n = 0;
  for (size_t i = 0; i < sim->p.n; i++) n += bl_observed(sim, i, o->species);
  return n;
}

/* Frame mode: the first call of a pair stores positions and asks to be called back. */
static int frame_begin(bl_observer *o, bl_sim *sim, velocity *v) {
  if (v->frame == 0 || v->in_frame) return 0;
  if (!prev_fit(v, sim->p.n)) return 1;
  size_t k = 0;
  BL_FOR_IDS(&sim->p, q, i) /* (in id order: a sort may come within the frame) */
  if (bl_observed(sim, i, o->species))
    v->prev[k++] = sim->p.x[i], v->prev[k++] = sim->p.y[i], v->prev[k++] = sim->p.z[i];
  v->frame_count = k / 3;
  v->in_frame = 1;
  v->frame_start = sim->time;
  o->next = sim->time + v->frame;
  return 1;
}

static void sample(bl_observer *o, bl_sim *sim) {
  velocity *v = o->state;
  if (frame_begin(o, sim, v)) return;
  double fr = v->in_frame ? sim->time - v->frame_start : 0;
  if (v->in_frame) {
    o->next = v->frame_start + o->opts.interval, v->in_frame = 0;
    /* particles of the species added or removed within the frame: no displacement for them */
    if (observed_count(o, sim) != v->frame_count) return;
  }
  double m2[3] = {0, 0, 0}, m4[3] = {0, 0, 0}, n = 0;
  size_t k = 0;
  BL_FOR_IDS(&sim->p, q, i) {
    if (!bl_observed(sim, i, o->species)) continue;
    double u[3];
    velocity_of(sim, v, k++, i, fr, u);
    for (int c = 0; c < 3; c++) m2[c] += u[c] * u[c], m4[c] += u[c] * u[c] * u[c] * u[c];
    n++;
  }
  if (n == 0) return;
  for (int c = 0; c < 3; c++) m2[c] /= n, m4[c] /= n;
  if (!v->hh && !make_histograms(o, v, sqrt(fmax(m2[0], m2[1])), sqrt(m2[2]))) return;
  k = 0;
  BL_FOR_IDS(&sim->p, q, i) {
    if (!bl_observed(sim, i, o->species)) continue;
    double u[3];
    velocity_of(sim, v, k++, i, fr, u);
    hist_add(v->hh, u[0], &v->under_h, &v->over_h);
    hist_add(v->hh, u[1], &v->under_h, &v->over_h);
    hist_add(v->hz, u[2], &v->under_z, &v->over_z);
    gsl_rstat_add(u[0], v->rstat), gsl_rstat_add(u[1], v->rstat);
  }
  v->count_h += 2 * n, v->count_z += n;
  double mass = sim->species[o->species].mass;
  double row[NS] = {sim->time,
                    0.5 * mass * (m2[0] + m2[1]),
                    0.5 * (m2[0] + m2[1]),
                    0.5 * (m4[0] + m4[1]),
                    m2[0],
                    m4[0],
                    m2[1],
                    m4[1],
                    m2[2],
                    m4[2]};
  for (int c = 0; c < NS; c++) bl_series_push(&v->s[c], row[c]);
}

/* Bin centres in units of v0 and the density normalised over all values (in and out). */
static void histogram_out(const gsl_histogram *h, double v0, double count, double *x, double *p,
                          double *g) {
  for (size_t b = 0; b < h->n; b++) {
    double lo = h->range[b], hi = h->range[b + 1], c = 0.5 * (lo + hi) / v0;
    x[b] = c;
    p[b] = count > 0 ? h->bin[b] / (count * (hi - lo) / v0) : 0;
    g[b] = exp(-0.5 * c * c) / sqrt(2 * M_PI);
  }
}

static double mean(const bl_series *s) {
  double a = 0;
  for (size_t k = 0; k < s->n; k++) a += s->v[k];
  return s->n ? a / s->n : NAN;
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  velocity *v = o->state;
  for (int c = 0; c < NS; c++) bl_result_series(r, series_names[c], &v->s[c]);
  double f, e;
  bl_flatness(&v->s[S_M2H], &v->s[S_M4H], &f, &e);
  bl_result_scalar(r, "F_h", f), bl_result_scalar(r, "F_h_err", e);
  bl_flatness(&v->s[S_M2X], &v->s[S_M4X], &f, &e);
  bl_result_scalar(r, "F_x", f), bl_result_scalar(r, "F_x_err", e);
  bl_flatness(&v->s[S_M2Y], &v->s[S_M4Y], &f, &e);
  bl_result_scalar(r, "F_y", f), bl_result_scalar(r, "F_y_err", e);
  bl_flatness(&v->s[S_M2Z], &v->s[S_M4Z], &f, &e);
  bl_result_scalar(r, "F_z", f), bl_result_scalar(r, "F_z_err", e);
  double tm, te;
  bl_block_mean(&v->s[S_TEMP], &tm, &te);
  bl_result_scalar(r, "temperature_mean", tm), bl_result_scalar(r, "temperature_err", te);
  double v0 = sqrt(mean(&v->s[S_M2H])), v0z = sqrt(mean(&v->s[S_M2Z]));
  bl_result_scalar(r, "v0", v0), bl_result_scalar(r, "v0_z", v0z);
  bl_result_scalar(r, "samples", (double)v->s[S_T].n);
  bl_result_scalar(r, "values_h", v->count_h);
  bl_result_scalar(r, "underflow_h", v->under_h), bl_result_scalar(r, "overflow_h", v->over_h);
  bl_result_scalar(r, "underflow_z", v->under_z), bl_result_scalar(r, "overflow_z", v->over_z);
  bl_result_scalar(r, "excess_kurtosis_h_gsl", gsl_rstat_kurtosis(v->rstat));
  bl_result_scalar(r, "frame", v->frame);
  bl_result_attr(r, "flatness",
                 "F = <v^4>/<v^2>^2 about zero; Gaussian F = 3 (excess kurtosis "
                 "F - 3, as gsl_rstat_kurtosis returns, about the mean)");
  bl_result_attr(r, "histograms",
                 "x in units of v0 = sqrt(<v^2>) of the component; density "
                 "normalised over every value, out-of-range ones included");
  if (!v->hh) return;
  size_t nb = v->hh->n;
  free(v->out);
  v->out = malloc(6 * nb * sizeof *v->out);
  if (!v->out) return;
  histogram_out(v->hh, v0, v->count_h, v->out, v->out + nb, v->out + 2 * nb);
  histogram_out(v->hz, v0z, v->count_z, v->out + 3 * nb, v->out + 4 * nb, v->out + 5 * nb);
  bl_result_group(r, "histograms");
  bl_result_array(r, "x_h", v->out, nb), bl_result_array(r, "p_h", v->out + nb, nb);
  bl_result_array(r, "gauss_h", v->out + 2 * nb, nb);
  bl_result_array(r, "x_z", v->out + 3 * nb, nb), bl_result_array(r, "p_z", v->out + 4 * nb, nb);
  bl_result_array(r, "gauss_z", v->out + 5 * nb, nb);
}

static void release(bl_observer *o) {
  velocity *v = o->state;
  if (!v) return;
  for (int c = 0; c < NS; c++) bl_series_free(&v->s[c]);
  if (v->hh) gsl_histogram_free(v->hh);
  if (v->hz) gsl_histogram_free(v->hz);
  if (v->rstat) gsl_rstat_free(v->rstat);
  free(v->prev);
  free(v->out);
}

static void state(bl_observer *o, bl_state_io *io) {
  velocity *v = o->state;
  bl_io_series_n(io, "series", v->s, NS);
  bl_io_histogram(io, "hh", &v->hh, v->bins);
  bl_io_histogram(io, "hz", &v->hz, v->bins);
  double counts[6] = {v->under_h, v->over_h, v->under_z, v->over_z, v->count_h, v->count_z};
  bl_io_doubles(io, "counts", counts, 6);
  if (bl_io_loading(io)) {
    v->under_h = counts[0], v->over_h = counts[1], v->under_z = counts[2];
    v->over_z = counts[3], v->count_h = counts[4], v->count_z = counts[5];
  }
  bl_io_rstat(io, "rstat", v->rstat);
  if (!bl_io_loading(io) && v->prev && !prev_fit(v, o->sim->p.n)) { /* out of memory: no frame */
    free(v->prev);
    v->prev = NULL, v->prev_cap = 0, v->in_frame = 0;
  }
  bl_io_buffer(io, "prev", (void **)&v->prev, 3 * o->sim->p.n * sizeof *v->prev);
  double frame[2] = {v->in_frame, v->frame_start};
  bl_io_doubles(io, "frame", frame, 2);
  if (bl_io_loading(io)) {
    v->in_frame = (int)frame[0], v->frame_start = frame[1];
    v->prev_cap = v->prev ? 3 * o->sim->p.n : 0;
    /* the particles are those of the save: a frame that was running then had these */
    v->frame_count = observed_count(o, o->sim);
  }
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the species (required)"},
    {"bins", BL_OPT_INTEGER, 120, 2, 100000, "histogram bins"},
    {"range", BL_OPT_NUMBER, 0, 0, 1e6,
     "histogram half-width, m/s (0: 8 x the first sample's rms)"},
    {"frame", BL_OPT_NUMBER, 0, 0, 1e6,
     "camera frame, s: velocities as displacements over it (0: none)"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_velocity = {
    .options = options,
    .name = "velocity",
    .doc = "velocity histograms in units of v0 with the Gaussian, flatness F per component "
           "with block errors, granular temperature series (species=, frame= for a camera)",
    .default_interval = 1.3e-3,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
