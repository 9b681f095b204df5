/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_height_profile.c: the height-profile observer: number density and granular temperature
 * of each species against the height above the plate, averaged over the samples (the mixing
 * and Gamma-ramp studies look at where each layer sits and how hot it is there). */
#include "observer.h"

#include <math.h>
#include <stdio.h>

typedef struct {
  int nspecies, bins;
  double zmax, samples;
  double *count, *energy;     /* per species and bin: particles seen, sum of m (vx^2 + vy^2) / 2 */
  double *z, *density, *temp; /* the result, per bin and per species and bin */
  char (*names)[2][80];       /* density_<species>, temperature_<species> */
} profile;

static bl_status init(bl_observer *o, bl_sim *sim) {
  profile *p = calloc(1, sizeof *p);
  if (!p) return bl_fail(sim, BL_ENOMEM, "out of memory");
  o->state = p;
  p->nspecies = sim->nspecies;
  p->bins = (int)bl_option(o, "bins");
  p->zmax = bl_option(o, "zmax") > 0 ? bl_option(o, "zmax") : 30 * bl_max_radius(sim);
  size_t n = (size_t)p->nspecies * (size_t)p->bins;
  p->count = calloc(n, sizeof *p->count), p->energy = calloc(n, sizeof *p->energy);
  p->density = calloc(n, sizeof *p->density), p->temp = calloc(n, sizeof *p->temp);
  p->z = calloc((size_t)p->bins, sizeof *p->z);
  p->names = calloc((size_t)p->nspecies + 1, sizeof *p->names);
  if (!p->count || !p->energy || !p->density || !p->temp || !p->z || !p->names)
    return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (int s = 0; s < p->nspecies; s++) {
    snprintf(p->names[s][0], sizeof p->names[s][0], "density_%s", sim->species[s].name);
    snprintf(p->names[s][1], sizeof p->names[s][1], "temperature_%s", sim->species[s].name);
  }
  return BL_OK;
}

/* Mobile particles by height above the plate now; those above zmax are not counted. */
static void sample(bl_observer *o, bl_sim *sim) {
  profile *p = o->state;
  const bl_particles *q = &sim->p;
  double w = p->zmax / p->bins;
  BL_FOR_IDS(q, id, i) { /* (in id order: the sums whatever the storage order) */
    double h = q->z[i] - sim->plate.z;
    if (q->glued[i] || !(h >= 0) || h >= p->zmax || q->species[i] >= p->nspecies) continue;
    size_t k = (size_t)q->species[i] * (size_t)p->bins + (size_t)(h / w);
    p->count[k] += 1;
    p->energy[k] +=
        0.5 * sim->species[q->species[i]].mass * (q->vx[i] * q->vx[i] + q->vy[i] * q->vy[i]);
  }
  p->samples += 1;
}

static void result(bl_observer *o, bl_sim *sim, bl_result *r) {
  profile *p = o->state;
  double w = p->zmax / p->bins, volume = sim->cfg.lx * sim->cfg.ly * w;
  for (int b = 0; b < p->bins; b++) p->z[b] = (b + 0.5) * w;
  bl_result_array(r, "z", p->z, (size_t)p->bins);
  for (int s = 0; s < p->nspecies; s++) {
    double *d = p->density + (size_t)s * p->bins, *t = p->temp + (size_t)s * p->bins;
    const double *c = p->count + (size_t)s * p->bins, *e = p->energy + (size_t)s * p->bins;
    for (int b = 0; b < p->bins; b++) {
      d[b] = p->samples > 0 ? c[b] / (p->samples * volume) : NAN;
      t[b] = c[b] > 0 ? e[b] / c[b] : NAN;
    }
    bl_result_array(r, p->names[s][0], d, (size_t)p->bins);
    bl_result_array(r, p->names[s][1], t, (size_t)p->bins);
  }
  bl_result_scalar(r, "samples", p->samples);
  bl_result_attr(r, "z", "height of the centres above the plate, m (bin centres)");
  bl_result_attr(r, "density", "particles per m^3 in the bin, averaged over the samples");
  bl_result_attr(r, "temperature",
                 "<m (vx^2 + vy^2) / 2> of the particles in the bin, J (NaN: none)");
}

static void release(bl_observer *o) {
  profile *p = o->state;
  if (!p) return;
  free(p->count), free(p->energy), free(p->density), free(p->temp), free(p->z), free(p->names);
}

static void state(bl_observer *o, bl_state_io *io) {
  profile *p = o->state;
  size_t n = (size_t)p->nspecies * (size_t)p->bins;
  bl_io_doubles(io, "count", p->count, n);
  bl_io_doubles(io, "energy", p->energy, n);
  bl_io_doubles(io, "samples", &p->samples, 1);
}

static const bl_option_decl options[] = {
    {"bins", BL_OPT_INTEGER, 60, 1, 100000, "bins in height"},
    {"zmax", BL_OPT_NUMBER, 0, 0, 1e3, "top of the profile above the plate, m (0: 30 radii)"},
    {NULL, 0, 0, 0, 0, NULL}};

const bl_observer_type bl_obs_height_profile = {
    .name = "height_profile",
    .options = options,
    .doc = "number density and granular temperature <m (vx^2 + vy^2) / 2> of each species "
           "against the height above the plate",
    .default_interval = 0.01,
    .init = init,
    .sample = sample,
    .result = result,
    .free = release,
    .state = state,
};
