/* obs_energy.c: the energy observer: kinetic, rotational, potential and elastic energy. */
#include "observer.h"

void bl_sim_energy(bl_sim *sim, int species, bl_energy *e) {
  const bl_particles *p = &sim->p;
  double kin = 0, rot = 0, pot = 0, g = sim->cfg.gravity;
  for (size_t i = 0; i < p->n; i++) {
    if (p->glued[i] || (species >= 0 && p->species[i] != species)) continue;
    double m = 1.0 / p->inv_mass[i], in = 1.0 / p->inv_inertia[i];
    kin += 0.5 * m * (p->vx[i] * p->vx[i] + p->vy[i] * p->vy[i] + p->vz[i] * p->vz[i]);
    rot += 0.5 * in * (p->wx[i] * p->wx[i] + p->wy[i] * p->wy[i] + p->wz[i] * p->wz[i]);
    pot += m * g * p->z[i];
  }
  e->kinetic = kin, e->rotational = rot, e->potential = pot;
  e->elastic = bl_contact_elastic_energy(sim, species);
}

static const char *const columns[] = {"time",     "kinetic", "rotational",
                                      "potential", "elastic", "total"};

static void sample(bl_sim *sim, const bl_observer_opts *opts, double *row) {
  bl_energy e;
  bl_sim_energy(sim, opts->species, &e);
  row[1] = e.kinetic, row[2] = e.rotational, row[3] = e.potential, row[4] = e.elastic;
  row[5] = e.kinetic + e.rotational + e.potential + e.elastic;
}

const bl_observer_type bl_obs_energy = {
    .name = "energy",
    .doc = "kinetic, rotational, potential (m g z) and elastic (contact springs) energy, J",
    .ncolumns = 6,
    .columns = columns,
    .sample = sample,
};
