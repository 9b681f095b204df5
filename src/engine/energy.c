/* SPDX-License-Identifier: GPL-3.0-or-later */
/* energy.c: the energies of the mobile particles now (sim:energy, the energy observer, thermo). */
#include "observer_type.h"

void bl_sim_energy(bl_sim *sim, int species, bl_energy *e) {
  const bl_particles *p = &sim->p;
  double kin = 0, rot = 0, pot = 0, g = sim->cfg.gravity;
  for (size_t i = 0; i < p->n; i++) {
    if (!bl_observed(sim, i, species)) continue;
    const bl_species *sp = &sim->species[p->species[i]];
    double m = sp->mass, in = 1.0 / sp->inv_inertia; /* (1 / (1 / I), as when it was stored) */
    kin += 0.5 * m * (p->vx[i] * p->vx[i] + p->vy[i] * p->vy[i] + p->vz[i] * p->vz[i]);
    rot += 0.5 * in * (p->wx[i] * p->wx[i] + p->wy[i] * p->wy[i] + p->wz[i] * p->wz[i]);
    pot += m * g * p->z[i];
  }
  e->kinetic = kin, e->rotational = rot, e->potential = pot;
  e->elastic = bl_contact_elastic_energy(sim, species);
}
