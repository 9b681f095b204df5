/* SPDX-License-Identifier: GPL-3.0-or-later */
/* thermo.c: the one-line state summary of a run (sim:run{thermo=}), as LAMMPS's thermo output:
 * energies, and per species the granular temperature and mean height, contacts, rebuilds. */
#include "sim_internal.h"

#include <math.h>

/* Particle-particle contacts (listed pairs closer than touching) and plate contacts now. */
static void count_contacts(const bl_sim *sim, size_t *pairs, size_t *plate) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  size_t np = 0, nw = 0;
  for (size_t i = 0; nl->valid && i < p->n; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) {
      size_t j = nl->nbr[k];
      double dx = bl_min_image(p->x[j] - p->x[i], sim->cfg.lx);
      double dy = bl_min_image(p->y[j] - p->y[i], sim->cfg.ly), dz = p->z[j] - p->z[i];
      double s = bl_radius(p, i) + bl_radius(p, j);
      np += dx * dx + dy * dy + dz * dz < s * s;
    }
  for (size_t i = 0; i < p->n; i++) nw += !p->glued[i] && p->z[i] - sim->plate.z < bl_radius(p, i);
  *pairs = np, *plate = nw;
}

void bl_sim_thermo(bl_sim *sim, bl_thermo *t) {
  const bl_particles *p = &sim->p;
  bl_energy all;
  bl_sim_energy(sim, -1, &all);
  t->time = sim->time;
  t->kinetic = all.kinetic + all.rotational;
  t->elastic = all.elastic;
  t->nspecies = sim->nspecies < BL_THERMO_SPECIES ? sim->nspecies : BL_THERMO_SPECIES;
  for (int s = 0; s < t->nspecies; s++) t->count[s] = 0, t->temperature[s] = 0, t->height[s] = 0;
  for (size_t i = 0; i < p->n; i++) {
    int s = p->species[i];
    if (s >= t->nspecies) continue;
    t->count[s]++;
    t->temperature[s] += 0.5 * sim->species[s].mass * (p->vx[i] * p->vx[i] + p->vy[i] * p->vy[i]);
    t->height[s] += p->z[i];
  }
  for (int s = 0; s < t->nspecies; s++) {
    double n = t->count[s] ? (double)t->count[s] : NAN;
    t->temperature[s] /= n, t->height[s] /= n;
  }
  count_contacts(sim, &t->contacts, &t->plate_contacts);
  t->rebuilds = sim->stats.rebuilds;
}
