/* SPDX-License-Identifier: GPL-3.0-or-later */
/* species.c: the species table (their contact laws are in law.c). */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

bl_status bl_species_add(bl_sim *sim, const char *name, double mass, double radius, int *index) {
  if (!name || !*name || strlen(name) >= BL_NAME_MAX || strcmp(name, "plate") == 0)
    return bl_fail(sim, BL_EINVAL, "species name must be 1-%d characters and not 'plate'",
                   BL_NAME_MAX - 1);
  if (bl_species_find(sim, name) >= 0)
    return bl_fail(sim, BL_EINVAL, "species '%s' already exists", name);
  if (!(mass > 0) || !isfinite(mass))
    return bl_fail(sim, BL_EINVAL, "species '%s': mass must be positive (got %g)", name, mass);
  if (!(radius > 0) || !isfinite(radius))
    return bl_fail(sim, BL_EINVAL, "species '%s': radius must be positive (got %g)", name, radius);
  if (sim->nspecies == sim->species_cap) {
    int cap = sim->species_cap ? 2 * sim->species_cap : 4;
    bl_species *s = realloc(sim->species, (size_t)cap * sizeof *s);
    if (!s) return bl_fail(sim, BL_ENOMEM, "out of memory");
    sim->species = s;
    sim->species_cap = cap;
  }
  bl_status st = bl_laws_grow(sim, sim->nspecies + 1);
  if (st != BL_OK) return st;
  bl_species *s = &sim->species[sim->nspecies];
  memset(s, 0, sizeof *s);
  strcpy(s->name, name);
  s->mass = mass;
  s->radius = radius;
  s->inertia = 0.4 * mass * radius * radius; /* solid sphere */
  s->inv_mass = 1.0 / mass, s->inv_inertia = 1.0 / s->inertia;
  if (index) *index = sim->nspecies;
  sim->nspecies++;
  sim->nl.valid = 0;
  return BL_OK;
}

int bl_species_count(const bl_sim *sim) { return sim->nspecies; }

int bl_species_find(const bl_sim *sim, const char *name) {
  for (int s = 0; s < sim->nspecies; s++)
    if (strcmp(sim->species[s].name, name) == 0) return s;
  return -1;
}

const char *bl_species_name(const bl_sim *sim, int s) {
  return s == BL_PLATE ? "plate" : sim->species[s].name;
}
double bl_species_mass(const bl_sim *sim, int s) { return sim->species[s].mass; }
double bl_species_radius(const bl_sim *sim, int s) { return sim->species[s].radius; }

double bl_max_radius(const bl_sim *sim) {
  double r = 0;
  for (int s = 0; s < sim->nspecies; s++)
    if (sim->species[s].radius > r) r = sim->species[s].radius;
  return r;
}

/* Glues (or frees) every particle of species s. */
bl_status bl_species_glue(bl_sim *sim, int s, int glued) {
  if (s < 0 || s >= sim->nspecies) return bl_fail(sim, BL_EINVAL, "glue: unknown species");
  for (size_t i = 0; i < sim->p.n; i++)
    if (sim->p.species[i] == s) bl_particle_glue(sim, bl_id(&sim->p, i), glued);
  return BL_OK;
}
