/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_correlation.c: spatial velocity correlations of one species in the xy plane:
 * C_par(r) and C_perp(r) = sum_{i != j} v_i v_j / N_r with the components along and across
 * the pair separation, in units of <vx^2>, with the standard error of each bin's mean. */
#include "observer.h"

#include <math.h>

typedef struct {
  size_t nb;
  double rmax;                             /* m */
  double *n, *spar, *sperp, *qpar, *qperp; /* per bin: pairs, sums, sums of squares */
  double v2, nv;                           /* for the unit <vx^2> */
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
  correlation *c = calloc(1, sizeof *c);
  if (!c) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = c;
  c->rmax = rmax;
  c->nb = (size_t)bl_option(o, "bins");
  c->n = calloc(5 * c->nb, sizeof *c->n);
  if (!c->n) return bl_fail(sim, BL_ENOMEM, "out of memory");
  c->spar = c->n + c->nb, c->sperp = c->n + 2 * c->nb;
  c->qpar = c->n + 3 * c->nb, c->qperp = c->n + 4 * c->nb;
  return BL_OK;
}

/* All pairs of the species: O(N^2) per sample, meant for the few hundred light particles. */
static void sample(bl_observer *o, bl_sim *sim) {
  correlation *c = o->state;
  const bl_particles *p = &sim->p;
  double lx = sim->cfg.lx, ly = sim->cfg.ly, rmax = c->rmax, w = rmax / c->nb;
  for (size_t i = 0; i < p->n; i++) {
    if (!bl_observed(sim, i, o->species)) continue;
    c->v2 += 0.5 * (p->vx[i] * p->vx[i] + p->vy[i] * p->vy[i]), c->nv++;
    for (size_t j = i + 1; j < p->n; j++) {
      if (!bl_observed(sim, j, o->species)) continue;
      double dx = p->x[j] - p->x[i], dy = p->y[j] - p->y[i];
      dx = bl_min_image(dx, lx), dy = bl_min_image(dy, ly);
      double r = sqrt(dx * dx + dy * dy);
      if (r >= rmax || r == 0) continue;
      double ex = dx / r, ey = dy / r;
      double pi = p->vx[i] * ex + p->vy[i] * ey, pj = p->vx[j] * ex + p->vy[j] * ey;
      double qi = -p->vx[i] * ey + p->vy[i] * ex, qj = -p->vx[j] * ey + p->vy[j] * ex;
      size_t b = (size_t)(r / w);
      if (b >= c->nb) b = c->nb - 1;
      c->n[b]++, c->spar[b] += pi * pj, c->sperp[b] += qi * qj;
      c->qpar[b] += pi * pj * pi * pj, c->qperp[b] += qi * qj * qi * qj;
    }
  }
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  (void)sim;
  correlation *c = o->state;
  size_t nb = c->nb;
  free(c->out);
  c->out = malloc(6 * nb * sizeof *c->out);
  if (!c->out) return;
  double unit = c->nv ? c->v2 / c->nv : NAN, w = c->rmax / nb;
  double *rr = c->out, *cp = rr + nb, *cq = cp + nb, *ep = cq + nb, *eq = ep + nb, *np = eq + nb;
  for (size_t b = 0; b < nb; b++) {
    double n = c->n[b];
    rr[b] = (b + 0.5) * w;
    np[b] = n;
    cp[b] = n ? c->spar[b] / n / unit : NAN;
    cq[b] = n ? c->sperp[b] / n / unit : NAN;
    /* error of a mean of n products (independent pairs assumed: a lower bound otherwise) */
    ep[b] = n > 1 ? sqrt(fmax(c->qpar[b] / n - pow(c->spar[b] / n, 2), 0) / n) / unit : NAN;
    eq[b] = n > 1 ? sqrt(fmax(c->qperp[b] / n - pow(c->sperp[b] / n, 2), 0) / n) / unit : NAN;
  }
  bl_result_array(r, "r", rr, nb);
  bl_result_array(r, "C_par", cp, nb), bl_result_array(r, "C_perp", cq, nb);
  bl_result_array(r, "C_par_err", ep, nb), bl_result_array(r, "C_perp_err", eq, nb);
  bl_result_array(r, "pairs", np, nb);
  bl_result_scalar(r, "v2", unit);
  bl_result_attr(r, "C",
                 "sum v_i v_j / N_r over pairs at distance r in the xy plane, along "
                 "(par) and across (perp) the separation, in units of <vx^2>");
}

static void release(bl_observer *o) {
  correlation *c = o->state;
  if (!c) return;
  free(c->n);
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
}

static const bl_option_decl options[] = {
    {"species", BL_OPT_SPECIES, -1, 0, 0, "the species (required)"},
    {"rmax", BL_OPT_NUMBER, 0, 0, 1e3, "largest separation, m (0: 20 radii)"},
    {"bins", BL_OPT_INTEGER, 40, 1, 100000, "bins in r"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_correlation = {
    .options = options,
    .name = "correlation",
    .doc = "C_par(r), C_perp(r) of species= in the xy plane, in units of <vx^2>",
    .default_interval = 0.01,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
