/* SPDX-License-Identifier: GPL-3.0-or-later */
/* contact.c: the plate's forces on the particles, the step's force evaluation on one thread
 * and the contacts' elastic energy; the pair forces are in pair_kernel.c, the terms both use in
 * contact_terms.h. */
#include "contact_terms.h"
#include "observer_type.h"

/* Whether particle i meets the plate, or did at the last step: the flags of [a, b) (at most
 * PLATE_BLOCK), in a loop that the compiler vectorises, the particle's own test repeated. */
enum { PLATE_BLOCK = 128 };
static void plate_flags(const bl_particles *p, size_t a, size_t b, double zp,
                        unsigned char *restrict flags) {
  const double *restrict z = p->z, *restrict xyzr = p->xyzr;
  const unsigned char *restrict touch = p->plate_touch;
  for (size_t i = a; i < b; i++) {
    const double xi = xyzr[4 * i + 3] - (z[i] - zp);
    flags[i - a] = (unsigned char)((xi <= 0 ? 0 : 1) | touch[i]);
  }
}

/* The plate's force on particle i (a flagged one). */
static void plate_one(bl_sim *sim, size_t i, double zp, double vp) {
  bl_particles *p = &sim->p;
  const double dt = sim->cfg.dt;
  const int dim = sim->laws_dim, plate = dim - 1;
  const double h = p->z[i] - zp, xi = bl_radius(p, i) - h;
  if (xi <= 0) {
    if (!p->plate_touch[i]) return;
    const unsigned char state = p->plate_touch[i];
    p->plate_touch[i] = APART;
    if (sim->want_events) bl_event_push(sim, 0, i, BL_NONE);
    const bl_law *law = &sim->laws[p->species[i] * dim + plate];
    const double vn = vp - p->ez[i]; /* < 0: leaving the plate */
    if (!law->clamp && vn < 0) {
      p->fz[i] += edge_force(law, vn, dt - xi / vn, dt, 0);
      if (law->mu > 0 && law->kt > 0) {
        const double hm = h + 0.5 * dt * (vp - p->vz[i]); /* the height at mid-step */
        const vec3 slip = v3(p->vx[i] - hm * p->wy[i], p->vy[i] + hm * p->wx[i], 0);
        const vec3 ft = release_force(law, v3(p->px[i], p->py[i], 0), state, slip, xi,
                                      vp - p->vz[i], vn, dt, 0);
        p->fx[i] += ft.x, p->fy[i] += ft.y;
        p->tx[i] += h * ft.y, p->ty[i] -= h * ft.x;
      }
    }
    p->px[i] = p->py[i] = 0;
    return;
  }
  const bl_law *law = &sim->laws[p->species[i] * dim + plate];
  const double vn = vp - p->ez[i];
  double kt;
  double fn = normal_force(law, xi, vn, &kt, 0);
  if (law->clamp && fn < 0) fn = 0;
  if (!p->plate_touch[i]) {
    if (vn > 0) fn += edge_force(law, vn, xi / vn, dt, 0);
    if (sim->want_events) bl_event_push(sim, 1, i, BL_NONE);
  }
  p->fz[i] += fn;
  if (law->mu > 0 && law->kt > 0) {
    /* contact point velocity: v + w x (h n), n = -z, at the mid-step height */
    const double hm = h + 0.5 * dt * (vp - p->vz[i]);
    const vec3 vc = v3(p->vx[i] - hm * p->wy[i], p->vy[i] + hm * p->wx[i], 0);
    vec3 zeta = p->plate_touch[i] ? v3(p->px[i], p->py[i], 0) : v3(0, 0, 0), corr;
    unsigned char state = p->plate_touch[i];
    vec3 ft = tangential(law, &zeta, &state, vc, kt, fn, xi, vp - p->vz[i], vn, dt, 0, &corr);
    ft = add(ft, corr);
    p->px[i] = zeta.x, p->py[i] = zeta.y;
    p->plate_touch[i] = state;
    p->fx[i] += ft.x, p->fy[i] += ft.y;
    p->tx[i] += h * ft.y, p->ty[i] -= h * ft.x;
  } else {
    p->plate_touch[i] = STICKING;
  }
}

/* The plate is the plane z = z_p moving at v_p; its normal (from a particle) is -z. Its forces
 * on the mobile particles of [a, b), which the caller takes from the mobile runs. (The plate's
 * height and speed come as arguments: in a threaded run the master may already move the plate
 * to the next step while another thread is still here.) */
/* Most particles of a bilayer are off the plate at a given step (6 % of the baseline's touch
 * it): their flags in a vector loop, the flagged ones compacted (bl_compact_flags), and the
 * branchy force computed for those alone, where one loop with the test and the force took
 * 21 instructions a particle. */
void bl_plate_forces_range(bl_sim *sim, size_t a, size_t b, double zp, double vp) {
  unsigned char flags[PLATE_BLOCK];
  uint32_t at[PLATE_BLOCK];
  for (size_t c = a; c < b; c += PLATE_BLOCK) {
    const size_t e = b - c < PLATE_BLOCK ? b : c + PLATE_BLOCK;
    plate_flags(&sim->p, c, e, zp, flags);
    const size_t m = bl_compact_flags(at, flags, c, e - c);
    for (size_t q = 0; q < m; q++) plate_one(sim, at[q], zp, vp);
  }
}

int bl_touch_valid(unsigned char t) {
  return t == APART || t == STICKING || t == SLIPPING || t == (STICKING | PULLING) ||
         t == (SLIPPING | PULLING);
}

/* Adds the contact forces to the accumulators, which hold gravity already (one thread). */
void bl_forces(bl_sim *sim) {
  bl_pair_forces(sim, 0, 1);
  const bl_particles *p = &sim->p;
  for (size_t r = 0; r < p->nmobile_runs; r++)
    bl_plate_forces_range(sim, p->mobile_runs[2 * r], p->mobile_runs[2 * r + 1], sim->plate.z,
                          sim->plate.vz);
}

/* Elastic energy of the contacts now: normal springs and tangential springs (the laws'). */
double bl_contact_elastic_energy(bl_sim *sim, int species) {
  bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const int dim = sim->laws_dim;
  double e = 0;
  for (size_t i = 0; i < p->n && nl->valid; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) {
      size_t j = nl->nbr[k];
      if (species >= 0 && p->species[i] != species && p->species[j] != species) continue;
      double dx = p->x[j] - p->x[i], dy = p->y[j] - p->y[i], dz = p->z[j] - p->z[i];
      dx = bl_min_image(dx, lx), dy = bl_min_image(dy, ly);
      double s = bl_radius(p, i) + bl_radius(p, j), r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= s) continue;
      const bl_law *law = &sim->laws[p->species[i] * dim + p->species[j]];
      double z2 = nl->zx[k] * nl->zx[k] + nl->zy[k] * nl->zy[k] + nl->zz[k] * nl->zz[k];
      e += law->type->energy(law, s - r, z2);
    }
  for (size_t i = 0; i < p->n; i++) {
    double xi = bl_radius(p, i) - (p->z[i] - sim->plate.z);
    if (xi <= 0 || p->glued[i] || (species >= 0 && p->species[i] != species)) continue;
    const bl_law *law = &sim->laws[p->species[i] * dim + dim - 1];
    e += law->type->energy(law, xi, p->px[i] * p->px[i] + p->py[i] * p->py[i]);
  }
  return e;
}
