/* SPDX-License-Identifier: GPL-3.0-or-later */
/* contacts.c: the contacts now, for those who ask (sim:contacts, the contacts and power
 * observers): each one's overlap, forces and powers, re-evaluated from the state the last
 * force evaluation left. Nothing here runs inside the step, so a simulation that never asks
 * pays nothing; the kernels of pair_kernel.c and contact.c stay as they are.
 *
 * The re-evaluation is exact for what the kernel stores: positions and the dashpot's velocity
 * estimate e are those the forces were computed from, and the tangential force is -k_t zeta
 * with the spring as the kernel left it (capped). What it leaves out is the edge impulse that
 * the kernel adds in the step a contact starts or ends (contact_terms.h: edge_force), a correction of
 * O(gamma xi' dt) spread over that one step.
 *
 * The powers split the work of each contact force exactly (with the velocities and spins now):
 * the force on a mobile particle times its velocity, plus the torque times its spin, is
 *   injected - dashpot - d/dt(k_n xi^2 / 2) - friction,
 * injected: the force times the velocity of the driving body (the plate, a glued particle);
 * dashpot: the non-elastic part of the normal force times the overlap rate;
 * friction: the power the tangential force takes from the contact point's relative motion,
 * which loads the tangential spring and is lost in Coulomb slip (its mean over a steady state
 * is the slip's, as the spring's energy is bounded). */
#include "law_linear.h"
#include "observer_type.h"

#include <math.h>
#include <string.h>

/* The applied normal force (the kernel's, clamped if the law is) and its elastic part. */
static double normal_now(const bl_law *law, double xi, double vn, double *elastic, double *kt) {
  double fn;
  if (law->linear) {
    *kt = law->kt, fn = bl_linear_normal(law, xi, vn), *elastic = bl_linear_normal(law, xi, 0);
  } else {
    double kt0;
    fn = law->type->normal(law, xi, vn, kt);
    *elastic = law->type->normal(law, xi, 0, &kt0);
  }
  return law->clamp && fn < 0 ? 0 : fn;
}

/* The contact of listed pair k (i, j = nbr[k]) if they overlap; 0 otherwise. */
static int pair_contact(const bl_sim *sim, size_t i, size_t k, bl_contact *c) {
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const size_t j = nl->nbr[k];
  /* the separation as the kernel forms it (the image fixed at the list build) */
  const int im = nl->image[k]; /* BL_IMAGE: the shift is an exact multiple of the box */
  const double dx = p->x[j] + (im % 3 - 1) * sim->cfg.lx - p->x[i];
  const double dy = p->y[j] + (im / 3 - 1) * sim->cfg.ly - p->y[i];
  const double dz = p->z[j] - p->z[i];
  const double s = bl_radius(p, i) + bl_radius(p, j), r2 = dx * dx + dy * dy + dz * dz;
  if (r2 >= s * s) return 0;
  const double r = sqrt(r2), n[3] = {dx / r, dy / r, dz / r};
  const bl_law *law = bl_law_at_const(sim, p->species[i], p->species[j]);
  const double ve =
      (p->ex[i] - p->ex[j]) * n[0] + (p->ey[i] - p->ey[j]) * n[1] + (p->ez[i] - p->ez[j]) * n[2];
  double elastic, kt;
  const double fn = normal_now(law, s - r, ve, &elastic, &kt);
  const double dv[3] = {p->vx[i] - p->vx[j], p->vy[i] - p->vy[j], p->vz[i] - p->vz[j]};
  const double rate = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2]; /* xi' now */
  const double ai = bl_radius(p, i) * r / s, aj = bl_radius(p, j) * r / s;
  const double w[3] = {ai * p->wx[i] + aj * p->wx[j], ai * p->wy[i] + aj * p->wy[j],
                       ai * p->wz[i] + aj * p->wz[j]};
  /* the contact point's relative velocity, as the kernel forms it: dv + w x n */
  const double vc[3] = {dv[0] + w[1] * n[2] - w[2] * n[1], dv[1] + w[2] * n[0] - w[0] * n[2],
                        dv[2] + w[0] * n[1] - w[1] * n[0]};
  *c = (bl_contact){
      .i = bl_id(p, i), .j = bl_id(p, j), .species_i = p->species[i], .species_j = p->species[j]};
  c->overlap = s - r, c->fn = fn;
  for (int a = 0; a < 3; a++) c->normal[a] = n[a];
  if (law->mu > 0 && law->kt > 0)
    c->ft[0] = -kt * nl->zx[k], c->ft[1] = -kt * nl->zy[k], c->ft[2] = -kt * nl->zz[k];
  c->dashpot = (fn - elastic) * rate;
  c->friction = -(c->ft[0] * vc[0] + c->ft[1] * vc[1] + c->ft[2] * vc[2]);
  /* a glued partner drives: the force on the mobile one times the glued one's velocity */
  const double f[3] = {c->ft[0] - fn * n[0], c->ft[1] - fn * n[1], c->ft[2] - fn * n[2]};
  if (p->glued[j])
    c->injected = f[0] * p->vx[j] + f[1] * p->vy[j] + f[2] * p->vz[j];
  else if (p->glued[i])
    c->injected = -(f[0] * p->vx[i] + f[1] * p->vy[i] + f[2] * p->vz[i]);
  return 1;
}

/* The plate contact of mobile particle i, if it touches; 0 otherwise. */
static int plate_contact(const bl_sim *sim, size_t i, bl_contact *c) {
  const bl_particles *p = &sim->p;
  const double h = p->z[i] - sim->plate.z, xi = bl_radius(p, i) - h, vp = sim->plate.vz;
  if (xi <= 0) return 0;
  const bl_law *law = bl_law_at_const(sim, p->species[i], BL_PLATE);
  double elastic, kt;
  const double fn = normal_now(law, xi, vp - p->ez[i], &elastic, &kt);
  *c = (bl_contact){.i = bl_id(p, i), .j = BL_CONTACT_PLATE, .species_i = p->species[i]};
  c->species_j = BL_PLATE;
  c->overlap = xi, c->fn = fn, c->normal[2] = -1;
  if (law->mu > 0 && law->kt > 0) c->ft[0] = -kt * p->px[i], c->ft[1] = -kt * p->py[i];
  const double vc[2] = {p->vx[i] - h * p->wy[i], p->vy[i] + h * p->wx[i]}; /* as the kernel */
  c->dashpot = (fn - elastic) * (vp - p->vz[i]);
  c->friction = -(c->ft[0] * vc[0] + c->ft[1] * vc[1]);
  c->injected = fn * vp; /* the plate moves along z only */
  return 1;
}

bl_status bl_sim_contacts(bl_sim *sim, bl_contact_fn fn, void *user, size_t *count) {
  bl_status st = bl_sim_prepare(sim);
  if (st != BL_OK) return st;
  const bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  size_t n = 0;
  bl_contact c;
  for (size_t i = 0; i < p->n; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++)
      if (pair_contact(sim, i, k, &c)) n++, fn(user, &c);
  for (size_t i = 0; i < p->n; i++)
    if (!p->glued[i] && plate_contact(sim, i, &c)) n++, fn(user, &c);
  if (count) *count = n;
  return BL_OK;
}

int bl_contact_types(const bl_sim *sim) { return (sim->nspecies + 1) * (sim->nspecies + 1); }

int bl_contact_type(const bl_sim *sim, int a, int b) {
  const int n = sim->nspecies;
  a = a == BL_PLATE ? n : a, b = b == BL_PLATE ? n : b;
  return a <= b ? a * (n + 1) + b : b * (n + 1) + a;
}

typedef struct {
  bl_contact_sums *s;
  const bl_sim *sim;
} sums_pass;

static void sums_add(void *user, const bl_contact *c) {
  bl_contact_sums *s = ((sums_pass *)user)->s;
  const bl_sim *sim = ((sums_pass *)user)->sim;
  const int type = bl_contact_type(sim, c->species_i, c->species_j);
  const int plate = c->j == BL_CONTACT_PLATE;
  s->injected += c->injected;
  if (plate) {
    s->plate_contacts++;
    s->plate_force[0] += c->ft[0], s->plate_force[1] += c->ft[1], s->plate_force[2] += c->fn;
  } else {
    s->contacts++;
    const double f[3] = {c->ft[0] - c->fn * c->normal[0], c->ft[1] - c->fn * c->normal[1],
                         c->ft[2] - c->fn * c->normal[2]}; /* on i */
    const int glued_i = bl_particle_glued(sim, c->i), glued_j = bl_particle_glued(sim, c->j);
    const double sign = glued_j ? 1 : glued_i ? -1 : 0; /* (i, j: indices, not slots) */
    for (int a = 0; a < 3; a++) s->plate_force[a] += sign * f[a];
  }
  if (s->dashpot) s->dashpot[type] += c->dashpot;
  if (s->friction) s->friction[type] += c->friction;
  if (s->normal_force) s->normal_force[type] += c->fn;
  if (s->count) s->count[type]++;
  if (!s->coordination) return;
  /* each mobile end of a particle contact counts for its species */
  if (plate) return;
  if (!bl_particle_glued(sim, c->i)) s->coordination[c->species_i]++;
  if (!bl_particle_glued(sim, c->j)) s->coordination[c->species_j]++;
}

bl_status bl_sim_contact_sums(bl_sim *sim, bl_contact_sums *s) {
  const int types = bl_contact_types(sim), ns = sim->nspecies;
  s->contacts = s->plate_contacts = 0;
  s->injected = 0, s->plate_force[0] = s->plate_force[1] = s->plate_force[2] = 0;
  if (s->dashpot) memset(s->dashpot, 0, (size_t)types * sizeof *s->dashpot);
  if (s->friction) memset(s->friction, 0, (size_t)types * sizeof *s->friction);
  if (s->normal_force) memset(s->normal_force, 0, (size_t)types * sizeof *s->normal_force);
  if (s->count) memset(s->count, 0, (size_t)types * sizeof *s->count);
  if (s->coordination) memset(s->coordination, 0, (size_t)ns * sizeof *s->coordination);
  sums_pass pass = {s, sim};
  bl_status st = bl_sim_contacts(sim, sums_add, &pass, NULL);
  if (st != BL_OK || !s->coordination) return st;
  for (int a = 0; a < ns; a++) {
    size_t mobile = 0;
    for (size_t i = 0; i < sim->p.n; i++) mobile += bl_observed(sim, i, a);
    s->coordination[a] = mobile ? s->coordination[a] / (double)mobile : 0;
  }
  return BL_OK;
}

bl_status bl_particle_force(bl_sim *sim, size_t q, double f[3], double t[3]) {
  if (q >= sim->p.n) return bl_fail(sim, BL_EINVAL, "no particle %zu", q + 1);
  bl_status st = bl_sim_prepare(sim);
  if (st != BL_OK) return st;
  const bl_particles *p = &sim->p;
  const size_t i = bl_slot(p, q); /* (after the preparation: a list build may sort) */
  if (p->glued[i]) { /* riding the plate, a glued particle's accumulators are never summed */
    f[0] = f[1] = f[2] = t[0] = t[1] = t[2] = NAN;
    return BL_OK;
  }
  f[0] = p->fx[i], f[1] = p->fy[i], f[2] = p->fz[i];
  t[0] = p->tx[i], t[1] = p->ty[i], t[2] = p->tz[i];
  return BL_OK;
}
