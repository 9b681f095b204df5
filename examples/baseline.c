/* SPDX-License-Identifier: GPL-3.0-or-later */
/* baseline.c: the paper's baseline from C, with the engine library alone (no Lua, no HDF5): 2500
 * heavy spheres on a plate vibrated at Gamma = 2, f = 50 Hz, light ones at coverage c on top;
 * after a transient, the light layer's horizontal flatness F = <v^4>/<v^2>^2 (vx, vy pooled) and
 * granular temperature are computed here from the particle velocities.
 *   examples/baseline [seconds=2] [transient=1]     (built as build/examples/baseline) */
#include "bilayer.h"

#include <stdio.h>
#include <stdlib.h>

static int fail(bl_sim *sim, const char *what) {
  fprintf(stderr, "baseline: %s: %s\n", what, bl_sim_error(sim));
  bl_sim_free(sim);
  return 1;
}

/* The baseline's species, laws, plate and particles (docs/model.md, the system). */
static int build(bl_sim *sim, int *heavy, int *light) {
  const double radius = 1.5e-3, tn = 1e-3, mu = 0.5, kt_kn = 2.0 / 7;
  if (bl_species_add(sim, "heavy", 92.5e-6, radius, heavy) != BL_OK ||
      bl_species_add(sim, "light", 22.9e-6, radius, light) != BL_OK)
    return 0;
  if (bl_contact_from_restitution(sim, *heavy, *heavy, 0.5, tn, mu, kt_kn, 0) != BL_OK) return 0;
  const int pairs[4][2] = {
      {*heavy, *light}, {*light, *light}, {*heavy, BL_PLATE}, {*light, BL_PLATE}};
  for (int k = 0; k < 4; k++)
    if (bl_contact_from_restitution(sim, pairs[k][0], pairs[k][1], 0.7, tn, mu, kt_kn, 0) != BL_OK)
      return 0;
  return bl_plate_gamma(sim, 2, 50, 0) == BL_OK &&
         bl_sim_lattice(sim, *heavy, 50, 50, 0.9) == BL_OK &&
         bl_sim_scatter(sim, *light, (size_t)(0.2 * bl_sim_close_packed(sim, *light) + 0.5)) ==
             BL_OK;
}

int main(int argc, char **argv) {
  double seconds = argc > 1 ? atof(argv[1]) : 2, transient = argc > 2 ? atof(argv[2]) : 1;
  bl_config cfg = {.dt = 1e-5, .gravity = 9.81, .seed = 1};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK)
    return fprintf(stderr, "baseline: %s\n", err), 1;
  int heavy, light;
  if (!build(sim, &heavy, &light)) return fail(sim, "building the scene");
  if (bl_sim_run(sim, (uint64_t)(transient / cfg.dt), NULL) != BL_OK) return fail(sim, "transient");
  double m2 = 0, m4 = 0, samples = 0;
  const uint64_t every = 130; /* 1.3 ms, incommensurate with the plate's 20 ms */
  for (double t = 0; t < seconds - transient; t += every * cfg.dt) {
    if (bl_sim_run(sim, every, NULL) != BL_OK) return fail(sim, "run");
    for (size_t i = 0; i < bl_particle_count(sim); i++) {
      if (bl_particle_species(sim, i) != light) continue;
      double r[3], v[3], w[3];
      bl_particle_get(sim, i, r, v, w);
      for (int c = 0; c < 2; c++) m2 += v[c] * v[c], m4 += v[c] * v[c] * v[c] * v[c], samples++;
    }
  }
  double v2 = m2 / samples, flatness = (m4 / samples) / (v2 * v2);
  printf(
      "light layer after %.3g s: F = %.3f, T_g = %.4g J (%zu particles, %.0f velocity samples)\n",
      seconds, flatness, 22.9e-6 * v2, bl_particle_count(sim), samples);
  bl_sim_free(sim);
  return flatness > 1 && flatness < 10 ? 0 : 1; /* a layer that moves at all */
}
