/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_bilayer.h: the small vibrated bilayer the kernel and checkpoint tests run: a 12 x 12
 * heavy lattice near close packing under `light` light spheres on a plate at Gamma = 0.8,
 * 50 Hz, e = 0.5, mu = 0.5: many contacts that go on, sticking and slipping, and collisions.
 * `mixed` makes the heavy-light pairs frictionless and the light-light ones spring-less;
 * `clamp` clamps every law. One thread, thread_min 0 (set_threads then uses them all). */
#ifndef BL_TEST_BILAYER_H
#define BL_TEST_BILAYER_H

#include "sim_internal.h"

#include <stdio.h>

static bl_sim *test_bilayer(size_t light, int clamp, int mixed) {
  bl_config cfg = {.dt = 1e-5, .gravity = 9.81, .seed = 7};
  bl_sim *sim;
  char err[256];
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) return fprintf(stderr, "%s\n", err), NULL;
  int s[3] = {0, 0, BL_PLATE};
  if (bl_species_add(sim, "heavy", 9.25e-5, 1.5e-3, &s[0]) != BL_OK ||
      bl_species_add(sim, "light", 2.29e-5, 1.5e-3, &s[1]) != BL_OK)
    goto fail;
  for (int a = 0; a < 2; a++)
    for (int b = a; b < 3; b++) {
      const double mu = mixed && a == 0 && b == 1 ? 0 : 0.5;
      const double kt_kn = mixed && a == 1 && b == 1 ? 0 : 2.0 / 7;
      if (bl_contact_from_restitution(sim, s[a], s[b], 0.5, 2e-4, mu, kt_kn, clamp) != BL_OK)
        goto fail;
    }
  if (bl_sim_lattice(sim, s[0], 12, 12, 0.9) == BL_OK &&
      bl_sim_scatter(sim, s[1], light) == BL_OK && bl_plate_gamma(sim, 0.8, 50, 0) == BL_OK &&
      bl_sim_set_thread_min(sim, 0) == BL_OK)
    return sim;
fail:
  fprintf(stderr, "test bilayer: %s\n", bl_sim_error(sim));
  bl_sim_free(sim);
  return NULL;
}

#endif
