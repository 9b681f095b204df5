/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_correlation.c: spatial velocity correlations of one species in the xy plane:
 * C_par(r) and C_perp(r) = sum_{i != j} v_i v_j / N_r with the components along and across
 * the pair separation, in units of <vx^2>, and C(r) = sum v_i . v_j / N_r in units of <v^2> =
 * <vx^2 + vy^2> (an experiment's usual normalisation), each with the standard error of its
 * bin's mean. With frame > 0 the velocities are displacements over a camera frame, as a
 * particle-tracking experiment measures them, and r is the separation at mid-frame. */
#include "observer.h"

#include <math.h>

typedef struct {
  size_t nb;
  double rmax;                             /* m */
  double *n, *spar, *sperp, *qpar, *qperp; /* per bin: pairs, sums, sums of squares */
  double *qdot;                            /* per bin: sums of (v_i . v_j)^2 */
  double v2, nv;                           /* for the unit <vx^2> */
  double frame;                            /* the camera frame, s; 0: none */
  double *prev;                            /* frame mode: x, y at the frame's start */
  double *vel;                             /* this sample's x, y, vx, vy per observed particle */
  int in_frame;
  double frame_start;
  double *out;
} correlation;

static bl_status init(bl_observer *o, bl_sim *sim) {
  if (o->species < 0) return bl_fail(sim, BL_EINVAL, "observer 'correlation' needs species=");
  double rmax =
      bl_option(o, "rmax") > 0 ? bl_option(o, "rmax") : 20 * sim->species[o->species].radius;
  double lmin = fmin(sim->cfg.lx, sim->cfg.ly);
  if (rmax > 0.5 * lmin)
    return bl_fail(sim, BL_EINVAL, "correlation: rmax must be in (0, half the box = %g m]",
                   0.5 * lmin);
  if (bl_option(o, "frame") >= o->opts.interval)
    return bl_fail(sim, BL_EINVAL, "observer 'correlation': frame must be in [0, interval)");
  correlation *c = calloc(1, sizeof *c);
  if (!c) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = c;
  c->rmax = rmax;
  c->nb = (size_t)bl_option(o, "bins");
  c->frame = bl_option(o, "frame");
  c->n = calloc(6 * c->nb, sizeof *c->n);
  if (!c->n) return bl_fail(sim, BL_ENOMEM, "out of memory");
  c->spar = c->n + c->nb, c->sperp = c->n + 2 * c->nb;
  c->qpar = c->n + 3 * c->nb, c->qperp = c->n + 4 * c->nb, c->qdot = c->n + 5 * c->nb;
  return BL_OK;
}

/* Frame mode: the first call of a pair stores positions and asks to be called back after the
 * frame (as the velocity observer does). Returns 1 when this call only started a frame. */
static int frame_begin(bl_observer *o, bl_sim *sim, correlation *c) {
  if (c->frame == 0 || c->in_frame) return 0;
  if (!c->prev) c->prev = calloc(2 * sim->p.n, sizeof *c->prev); /* defined: checkpointed */
  if (!c->prev) return 1;
  size_t k = 0;
  BL_FOR_IDS(&sim->p, q, i) /* (in id order: a sort may come within the frame) */
  if (bl_observed(sim, i, o->species)) c->prev[k++] = sim->p.x[i], c->prev[k++] = sim->p.y[i];
  c->in_frame = 1;
  c->frame_start = sim->time;
  o->next = sim->time + c->frame;
  return 1;
}

/* Positions and velocities of the observed particles for this sample: instantaneous, or the
 * mid-frame positions and the displacements over the frame. Returns their number. */
static size_t gather(bl_observer *o, bl_sim *sim, correlation *c) {
  const bl_particles *p = &sim->p;
  double fr = c->in_frame ? sim->time - c->frame_start : 0;
  if (c->in_frame) o->next = c->frame_start + o->opts.interval, c->in_frame = 0;
  size_t k = 0;
  BL_FOR_IDS(p, q, i) {
    if (!bl_observed(sim, i, o->species)) continue;
    double *u = c->vel + 4 * k;
    if (fr > 0) {
      double dx = bl_min_image(p->x[i] - c->prev[2 * k], sim->cfg.lx);
      double dy = bl_min_image(p->y[i] - c->prev[2 * k + 1], sim->cfg.ly);
      u[0] = p->x[i] - 0.5 * dx, u[1] = p->y[i] - 0.5 * dy, u[2] = dx / fr, u[3] = dy / fr;
    } else {
      u[0] = p->x[i], u[1] = p->y[i], u[2] = p->vx[i], u[3] = p->vy[i];
    }
    k++;
  }
  return k;
}

/* All pairs of the species: O(N^2) per sample, meant for the few hundred light particles. */
static void sample(bl_observer *o, bl_sim *sim) {
  correlation *c = o->state;
  if (frame_begin(o, sim, c)) return;
  if (!c->vel) c->vel = malloc(4 * sim->p.n * sizeof *c->vel);
  if (!c->vel) return;
  size_t m = gather(o, sim, c);
  double lx = sim->cfg.lx, ly = sim->cfg.ly, rmax = c->rmax, w = rmax / c->nb;
  for (size_t i = 0; i < m; i++) {
    const double *a = c->vel + 4 * i;
    c->v2 += 0.5 * (a[2] * a[2] + a[3] * a[3]), c->nv++;
    for (size_t j = i + 1; j < m; j++) {
      const double *b = c->vel + 4 * j;
      double dx = bl_min_image(b[0] - a[0], lx), dy = bl_min_image(b[1] - a[1], ly);
      double r = sqrt(dx * dx + dy * dy);
      if (r >= rmax || r == 0) continue;
      double ex = dx / r, ey = dy / r;
      double pi = a[2] * ex + a[3] * ey, pj = b[2] * ex + b[3] * ey;
      double qi = -a[2] * ey + a[3] * ex, qj = -b[2] * ey + b[3] * ex;
      double d = pi * pj + qi * qj; /* v_i . v_j */
      size_t k = (size_t)(r / w);
      if (k >= c->nb) k = c->nb - 1;
      c->n[k]++, c->spar[k] += pi * pj, c->sperp[k] += qi * qj;
      c->qpar[k] += pi * pj * pi * pj, c->qperp[k] += qi * qj * qi * qj, c->qdot[k] += d * d;
    }
  }
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  correlation *c = o->state;
  size_t nb = c->nb;
  free(c->out);
  c->out = malloc(8 * nb * sizeof *c->out);
  if (!c->out) return;
  double unit = c->nv ? c->v2 / c->nv : NAN, w = c->rmax / nb;
  double *rr = c->out, *cp = rr + nb, *cq = cp + nb, *ep = cq + nb, *eq = ep + nb, *np = eq + nb;
  double *cd = np + nb, *ed = cd + nb;
  for (size_t b = 0; b < nb; b++) {
    double n = c->n[b];
    rr[b] = (b + 0.5) * w;
    np[b] = n;
    cp[b] = n ? c->spar[b] / n / unit : NAN;
    cq[b] = n ? c->sperp[b] / n / unit : NAN;
    /* error of a mean of n products (independent pairs assumed: a lower bound otherwise) */
    ep[b] = n > 1 ? sqrt(fmax(c->qpar[b] / n - pow(c->spar[b] / n, 2), 0) / n) / unit : NAN;
    eq[b] = n > 1 ? sqrt(fmax(c->qperp[b] / n - pow(c->sperp[b] / n, 2), 0) / n) / unit : NAN;
    /* <v^2> = 2 <vx^2> */
    double sd = c->spar[b] + c->sperp[b];
    cd[b] = n ? sd / n / (2 * unit) : NAN;
    ed[b] = n > 1 ? sqrt(fmax(c->qdot[b] / n - pow(sd / n, 2), 0) / n) / (2 * unit) : NAN;
  }
  bl_result_array(r, "r", rr, nb);
  bl_result_array(r, "C_par", cp, nb), bl_result_array(r, "C_perp", cq, nb);
  bl_result_array(r, "C_par_err", ep, nb), bl_result_array(r, "C_perp_err", eq, nb);
  bl_result_array(r, "C", cd, nb), bl_result_array(r, "C_err", ed, nb);
  bl_result_array(r, "pairs", np, nb);
  bl_result_scalar(r, "v2", unit);
  bl_result_scalar(r, "frame", c->frame);
  bl_result_attr(r, "C",
                 "sum v_i v_j / N_r over pairs at distance r in the xy plane, along "
                 "(par) and across (perp) the separation, in units of <vx^2>; C: sum "
                 "v_i . v_j / N_r in units of <v^2> = <vx^2 + vy^2>; with frame > 0 the "
                 "velocities are displacements over the frame");
}

static void release(bl_observer *o) {
  correlation *c = o->state;
  if (!c) return;
  free(c->n);
  free(c->prev);
  free(c->vel);
  free(c->out);
}

static void state(bl_observer *o, bl_state_io *io) {
  correlation *c = o->state;
  bl_io_doubles(io, "n", c->n, c->nb);
  bl_io_doubles(io, "spar", c->spar, c->nb);
  bl_io_doubles(io, "sperp", c->sperp, c->nb);
  bl_io_doubles(io, "qpar", c->qpar, c->nb);
  bl_io_doubles(io, "qperp", c->qperp, c->nb);
  bl_io_doubles(io, "v2", &c->v2, 1);
  bl_io_doubles(io, "nv", &c->nv, 1);
  bl_io_doubles(io, "qdot", c->qdot, c->nb);
  bl_io_buffer(io, "prev", (void **)&c->prev, 2 * o->sim->p.n * sizeof *c->prev);
  double frame[2] = {c->in_frame, c->frame_start};
  bl_io_doubles(io, "frame", frame, 2);
  if (bl_io_loading(io)) c->in_frame = (int)frame[0], c->frame_start = frame[1];
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the species (required)"},
    {"rmax", BL_OPT_NUMBER, 0, 0, 1e3, "largest separation, m (0: 20 radii)"},
    {"bins", BL_OPT_INTEGER, 40, 1, 100000, "bins in r"},
    {"frame", BL_OPT_NUMBER, 0, 0, 1e6,
     "camera frame, s: velocities as displacements over it (0: none)"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_correlation = {
    .options = options,
    .name = "correlation",
    .doc = "C_par(r), C_perp(r) of species= in the xy plane, in units of <vx^2>, and C(r) "
           "in units of <v^2> (frame= for a camera's displacements)",
    .default_interval = 0.01,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
