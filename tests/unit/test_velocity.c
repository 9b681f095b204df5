/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_velocity.c: the velocity observer on velocities drawn by GSL: Gaussian components give
 * F = 3 within its own block error (about sqrt(24/N)), uniform ones F = 1.8, and the histogram
 * integrates to 1. Particles are far apart, without gravity: velocities pass a step unchanged. */
#include "bilayer_observers.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fails;

static double scalar(const bl_result *r, const char *name) {
  for (int k = 0; k < r->nscalars; k++)
    if (!strcmp(r->scalars[k].name, name)) return r->scalars[k].value;
  return NAN;
}

static const bl_array *array(const bl_result *r, const char *name) {
  for (int k = 0; k < r->narrays; k++)
    if (!strcmp(r->arrays[k].name, name)) return &r->arrays[k];
  return NULL;
}

static void run(int uniform, double want) {
  bl_config cfg = {.lx = 0.5, .ly = 0.5, .dt = 1e-6, .gravity = 0, .seed = 3, .skin = 1e-4};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) exit(1);
  int s;
  bl_species_add(sim, "g", 1e-5, 1e-3, &s);
  bl_contact_from_restitution(sim, s, s, 0.7, 1e-4, 0, 0, 0);
  bl_contact_from_restitution(sim, s, BL_PLATE, 0.7, 1e-4, 0, 0, 0);
  double zero[3] = {0, 0, 0};
  for (int k = 0; k < 2500; k++) {
    double r[3] = {0.01 + 0.0095 * (k % 50), 0.01 + 0.0095 * (k / 50), 0.05};
    bl_particle_add(sim, s, r, zero, NULL);
  }
  bl_observer_opts o;
  bl_observer_opts_default(&o);
  o.interval = cfg.dt;
  bl_observer_opts_set(&o, "species", s);
  bl_observer_opts_set(&o, "range", 8);
  bl_observer *obs = bl_observe(sim, "velocity", &o);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 11);
  for (int sample = 0; sample < 160; sample++) {
    for (size_t i = 0; i < bl_particle_count(sim); i++) {
      double v[3];
      for (int c = 0; c < 3; c++)
        v[c] = uniform ? gsl_ran_flat(rng, -1, 1) : gsl_ran_gaussian(rng, 1.0);
      bl_particle_set_velocity(sim, i, v);
    }
    if (bl_sim_run(sim, 1, NULL) != BL_OK) fprintf(stderr, "%s\n", bl_sim_error(sim)), exit(1);
  }
  bl_result r;
  bl_observer_result(obs, &r);
  double f = scalar(&r, "F_h"), e = scalar(&r, "F_h_err"), n = scalar(&r, "values_h");
  double fz = scalar(&r, "F_z"), ez = scalar(&r, "F_z_err");
  const char *what = uniform ? "uniform" : "Gaussian";
  int ok = fabs(f - want) < 3 * e && fabs(fz - want) < 3 * ez;
  printf("%s: F_h = %.4f +- %.4f, F_z = %.4f +- %.4f (expected %.1f) from %.0f values: %s\n", what,
         f, e, fz, ez, want, n, ok ? "ok" : "FAIL");
  fails += !ok;
  if (!uniform) {
    double expect = sqrt(24.0 / n); /* independent Gaussian samples */
    int ok2 = e > 0.5 * expect && e < 2 * expect;
    printf("%s: block error %.4f against sqrt(24/N) = %.4f: %s\n", what, e, expect,
           ok2 ? "ok" : "FAIL");
    fails += !ok2;
  }
  const bl_array *x = array(&r, "x_h"), *p = array(&r, "p_h");
  double integral = 0;
  for (size_t b = 0; b < p->len; b++) integral += p->data[b] * (x->data[1] - x->data[0]);
  int ok3 = fabs(integral - 1) < 1e-9 && scalar(&r, "overflow_h") == 0;
  printf("%s: the histogram integrates to %.12f: %s\n", what, integral, ok3 ? "ok" : "FAIL");
  fails += !ok3;
  bl_result_free(&r);
  gsl_rng_free(rng);
  bl_sim_free(sim);
}

int main(void) {
  run(0, 3.0);
  run(1, 1.8);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails != 0;
}
