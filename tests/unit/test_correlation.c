/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_correlation.c: the correlation observer on prescribed velocities, particles far apart
 * without gravity (nothing changes a velocity but the test). One common velocity gives C = 1
 * (units of <v^2>) and C_par + C_perp = 2 (units of <vx^2>) in every bin; independent Gaussian
 * velocities give zero within the bins' errors; with frame= the velocities are displacements
 * over the frame: constant velocities are measured exactly, and a velocity reversed at
 * mid-frame is measured as zero (an instantaneous reading would see it whole). */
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

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAIL");
  fails += !ok;
}

enum { COMMON, RANDOM, REVERSED };

/* Runs 200 samples (10 steps apart; frame: 4 steps) of 900 particles on a 30 x 30 grid. */
static void run(int kind, int frame) {
  const double dt = 1e-6;
  bl_config cfg = {.lx = 0.3, .ly = 0.3, .dt = dt, .gravity = 0, .seed = 3, .skin = 1e-4};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) exit(1);
  int s;
  bl_species_add(sim, "g", 1e-5, 1e-3, &s);
  bl_contact_from_restitution(sim, s, s, 0.7, 1e-4, 0, 0, 0);
  bl_contact_from_restitution(sim, s, BL_PLATE, 0.7, 1e-4, 0, 0, 0);
  double zero[3] = {0, 0, 0};
  for (int k = 0; k < 900; k++) {
    double r[3] = {0.005 + 0.01 * (k % 30), 0.005 + 0.01 * (k / 30), 0.05};
    bl_particle_add(sim, s, r, zero, NULL);
  }
  bl_observer_opts o;
  bl_observer_opts_default(&o);
  o.interval = 10 * dt;
  bl_observer_opts_set(&o, "species", s);
  bl_observer_opts_set(&o, "rmax", 0.04);
  bl_observer_opts_set(&o, "bins", 4);
  if (frame) bl_observer_opts_set(&o, "frame", 4 * dt);
  bl_observer *obs = bl_observe(sim, "correlation", &o);
  if (!obs) fprintf(stderr, "%s\n", bl_sim_error(sim)), exit(1);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 5);
  double v2 = 0, nv = 0, vel[900][3];
  for (int sample = 0; sample < 200; sample++) {
    for (size_t i = 0; i < bl_particle_count(sim); i++) {
      double v[3] = {1, 0.5, 0};
      if (kind != COMMON) v[0] = gsl_ran_gaussian(rng, 1), v[1] = gsl_ran_gaussian(rng, 1);
      v2 += 0.5 * (v[0] * v[0] + v[1] * v[1]), nv++;
      memcpy(vel[i], v, sizeof v);
      bl_particle_set_velocity(sim, i, v);
    }
    for (int step = 0; step < 10; step++) {
      if (kind == REVERSED && step == 2) /* the frame runs over steps 0-4 */
        for (size_t i = 0; i < bl_particle_count(sim); i++) {
          vel[i][0] = -vel[i][0], vel[i][1] = -vel[i][1];
          bl_particle_set_velocity(sim, i, vel[i]);
        }
      if (bl_sim_run(sim, 1, NULL) != BL_OK) fprintf(stderr, "%s\n", bl_sim_error(sim)), exit(1);
    }
  }
  bl_result r;
  bl_observer_result(obs, &r);
  const bl_array *c = array(&r, "C"), *ce = array(&r, "C_err"), *cp = array(&r, "C_par"),
                 *cq = array(&r, "C_perp"), *n = array(&r, "pairs");
  double unit = scalar(&r, "v2");
  char what[160];
  const char *mode = frame ? "frame" : "instantaneous";
  if (kind == COMMON) {
    double worst = 0;
    for (size_t b = 1; b < c->len; b++)
      worst = fmax(worst, fmax(fabs(c->data[b] - 1), fabs(cp->data[b] + cq->data[b] - 2)));
    snprintf(
        what, sizeof what,
        "%s, one common velocity: C = 1, C_par + C_perp = 2 (worst %.2g), <vx^2> = %.6f of %.6f",
        mode, worst, unit, v2 / nv);
    check(worst < 1e-9 && fabs(unit - v2 / nv) < 1e-9 * unit, what);
  } else if (kind == RANDOM) {
    double worst = 0;
    for (size_t b = 1; b < c->len; b++) worst = fmax(worst, fabs(c->data[b]) / ce->data[b]);
    /* independent pairs: v_i . v_j has variance 2 <vx^2>^2 and <v^2> = 2 <vx^2> */
    double expect = sqrt(0.5 / n->data[c->len - 1]);
    double e = ce->data[c->len - 1];
    snprintf(what, sizeof what,
             "%s, independent Gaussian velocities: worst abs(C) / error %.2f (limit 4), error %.2g "
             "against sqrt(1 / (2 pairs)) = %.2g",
             mode, worst, e, expect);
    check(worst < 4 && e > 0.8 * expect && e < 1.25 * expect, what);
  } else {
    snprintf(what, sizeof what,
             "%s, velocity reversed at mid-frame: <vx^2> = %.3g against %.3g instantaneous", mode,
             unit, v2 / nv);
    /* instantaneous: the samples see the drawn speeds (their own subset of the draws) */
    check(frame ? unit < 1e-20 : fabs(unit - v2 / nv) < 0.02 * unit, what);
  }
  bl_result_free(&r);
  gsl_rng_free(rng);
  bl_sim_free(sim);
}

int main(void) {
  for (int frame = 0; frame < 2; frame++)
    for (int kind = COMMON; kind <= REVERSED; kind++) run(kind, frame);
  printf("%s\n", fails ? "FAILED" : "ok");
  return fails != 0;
}
