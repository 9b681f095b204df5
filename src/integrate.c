/* integrate.c: velocity Verlet over the mobile particles (translation, and rotation when some
 * contact has friction); glued particles ride the plate instead of being integrated. */
#include "sim_internal.h"

/* Kick by half a step, drift by a step; returns the largest squared displacement since the
 * last list build (NaN or inf propagates, which the caller checks). */
double bl_integrate_first_half(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double dt = sim->cfg.dt, h = 0.5 * dt;
  double worst = 0;
  for (size_t i = 0; i < p->n; i++) {
    if (p->glued[i]) continue;
    const double im = h * p->inv_mass[i];
    p->vx[i] += im * p->fx[i], p->vy[i] += im * p->fy[i], p->vz[i] += im * p->fz[i];
    p->x[i] += dt * p->vx[i], p->y[i] += dt * p->vy[i], p->z[i] += dt * p->vz[i];
    const double dx = p->x[i] - p->x0[i], dy = p->y[i] - p->y0[i], dz = p->z[i] - p->z0[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    worst = d2 > worst || d2 != d2 ? d2 : worst;
  }
  if (sim->rotation)
    for (size_t i = 0; i < p->n; i++) {
      if (p->glued[i]) continue;
      const double ii = h * p->inv_inertia[i];
      p->wx[i] += ii * p->tx[i], p->wy[i] += ii * p->ty[i], p->wz[i] += ii * p->tz[i];
    }
  return worst;
}

void bl_integrate_second_half(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double h = 0.5 * sim->cfg.dt;
  for (size_t i = 0; i < p->n; i++) {
    if (p->glued[i]) continue;
    const double im = h * p->inv_mass[i];
    p->vx[i] += im * p->fx[i], p->vy[i] += im * p->fy[i], p->vz[i] += im * p->fz[i];
  }
  if (sim->rotation)
    for (size_t i = 0; i < p->n; i++) {
      if (p->glued[i]) continue;
      const double ii = h * p->inv_inertia[i];
      p->wx[i] += ii * p->tx[i], p->wy[i] += ii * p->ty[i], p->wz[i] += ii * p->tz[i];
    }
}

/* e = v(t + dt/2) + a(t) dt/2 = v(t) + a(t) dt: the dashpot's second-order estimate of
 * v(t + dt). The forces still hold a(t) here. Glued particles move with the plate exactly. */
void bl_velocity_estimate(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double h = 0.5 * sim->cfg.dt;
  for (size_t i = 0; i < p->n; i++) {
    const double im = p->glued[i] ? 0 : h * p->inv_mass[i];
    p->ex[i] = p->vx[i] + im * p->fx[i];
    p->ey[i] = p->vy[i] + im * p->fy[i];
    p->ez[i] = p->vz[i] + im * p->fz[i];
  }
}

void bl_glued_follow_plate(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double zp = sim->plate.z, vp = sim->plate.vz;
  for (size_t i = 0; i < p->n; i++) {
    if (!p->glued[i]) continue;
    p->z[i] = zp + p->glue_dz[i];
    p->vx[i] = p->vy[i] = 0, p->vz[i] = vp;
    p->wx[i] = p->wy[i] = p->wz[i] = 0;
  }
}
