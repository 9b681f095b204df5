/* species.c: the species table and the (species + plate) x (species + plate) contact laws. */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int law_index(int dim, int a, int b) {
  if (a == BL_PLATE) a = dim - 1;
  if (b == BL_PLATE) b = dim - 1;
  return a * dim + b;
}

bl_law *bl_law_at(bl_sim *sim, int a, int b) { return &sim->laws[law_index(sim->laws_dim, a, b)]; }

const bl_law *bl_law_at_const(const bl_sim *sim, int a, int b) {
  return &sim->laws[law_index(sim->laws_dim, a, b)];
}

/* Grows the law table to (nspecies + 1)^2, keeping the laws already set. */
static bl_status laws_grow(bl_sim *sim, int nspecies) {
  int dim = nspecies + 1, old = sim->laws_dim;
  bl_law *laws = calloc((size_t)dim * dim, sizeof *laws);
  if (!laws) return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (int a = 0; a < old; a++)
    for (int b = 0; b < old; b++) {
      int na = a == old - 1 ? dim - 1 : a, nb = b == old - 1 ? dim - 1 : b;
      laws[na * dim + nb] = sim->laws[a * old + b];
    }
  free(sim->laws);
  sim->laws = laws;
  sim->laws_dim = dim;
  return BL_OK;
}

bl_status bl_species_add(bl_sim *sim, const char *name, double mass, double radius, int *index) {
  if (!name || !*name || strlen(name) >= BL_NAME_MAX || strcmp(name, "plate") == 0)
    return bl_fail(sim, BL_EINVAL, "species name must be 1-%d characters and not 'plate'",
                   BL_NAME_MAX - 1);
  if (bl_species_find(sim, name) >= 0)
    return bl_fail(sim, BL_EINVAL, "species '%s' already exists", name);
  if (!(mass > 0) || !isfinite(mass))
    return bl_fail(sim, BL_EINVAL, "species '%s': mass must be positive (got %g)", name, mass);
  if (!(radius > 0) || !isfinite(radius))
    return bl_fail(sim, BL_EINVAL, "species '%s': radius must be positive (got %g)", name,
                   radius);
  if (sim->nspecies == sim->species_cap) {
    int cap = sim->species_cap ? 2 * sim->species_cap : 4;
    bl_species *s = realloc(sim->species, (size_t)cap * sizeof *s);
    if (!s) return bl_fail(sim, BL_ENOMEM, "out of memory");
    sim->species = s;
    sim->species_cap = cap;
  }
  bl_status st = laws_grow(sim, sim->nspecies + 1);
  if (st != BL_OK) return st;
  bl_species *s = &sim->species[sim->nspecies];
  memset(s, 0, sizeof *s);
  strcpy(s->name, name);
  s->mass = mass;
  s->radius = radius;
  s->inertia = 0.4 * mass * radius * radius; /* solid sphere */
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

static int valid_species(const bl_sim *sim, int s) {
  return s == BL_PLATE || (s >= 0 && s < sim->nspecies);
}

/* The pair's reduced mass; the plate is infinitely heavy. */
static double reduced_mass(const bl_sim *sim, int a, int b) {
  if (a == BL_PLATE) return sim->species[b].mass;
  if (b == BL_PLATE) return sim->species[a].mass;
  double ma = sim->species[a].mass, mb = sim->species[b].mass;
  return ma * mb / (ma + mb);
}

bl_status bl_contact_set(bl_sim *sim, int a, int b, const bl_contact_law *law) {
  if (!valid_species(sim, a) || !valid_species(sim, b))
    return bl_fail(sim, BL_EINVAL, "contact: unknown species");
  if (a == BL_PLATE && b == BL_PLATE)
    return bl_fail(sim, BL_EINVAL, "contact: the plate cannot touch itself");
  if (!(law->kn > 0) || !isfinite(law->kn))
    return bl_fail(sim, BL_EINVAL, "contact: kn must be positive (got %g)", law->kn);
  if (!(law->gamma_n >= 0) || !isfinite(law->gamma_n))
    return bl_fail(sim, BL_EINVAL, "contact: gamma must be >= 0 (got %g)", law->gamma_n);
  if (!(law->kt >= 0) || !isfinite(law->kt))
    return bl_fail(sim, BL_EINVAL, "contact: kt must be >= 0 (got %g)", law->kt);
  if (!(law->mu >= 0) || !isfinite(law->mu))
    return bl_fail(sim, BL_EINVAL, "contact: mu must be >= 0 (got %g)", law->mu);
  bl_law l = {law->kn, law->gamma_n, law->kt, law->mu, law->clamp != 0, 1};
  *bl_law_at(sim, a, b) = l;
  *bl_law_at(sim, b, a) = l;
  sim->forces_valid = 0;
  return BL_OK;
}

bl_status bl_contact_from_restitution(bl_sim *sim, int a, int b, double e_n, double t_n,
                                      double mu, double kt_kn, int clamp) {
  if (!valid_species(sim, a) || !valid_species(sim, b) || (a == BL_PLATE && b == BL_PLATE))
    return bl_fail(sim, BL_EINVAL, "contact: unknown species");
  if (!(e_n > 0 && e_n <= 1))
    return bl_fail(sim, BL_EINVAL, "contact: e must be in (0, 1] (got %g)", e_n);
  if (!(t_n > 0) || !isfinite(t_n))
    return bl_fail(sim, BL_EINVAL, "contact: tn must be positive (got %g)", t_n);
  if (!(kt_kn >= 0) || !isfinite(kt_kn))
    return bl_fail(sim, BL_EINVAL, "contact: kt_kn must be >= 0 (got %g)", kt_kn);
  double m = reduced_mass(sim, a, b), le = log(e_n);
  bl_contact_law law = {
      .kn = m * (M_PI * M_PI + le * le) / (t_n * t_n),
      .gamma_n = -2.0 * m * le / t_n,
      .mu = mu,
      .clamp = clamp,
  };
  law.kt = kt_kn * law.kn;
  return bl_contact_set(sim, a, b, &law);
}

int bl_contact_get(const bl_sim *sim, int a, int b, bl_contact_law *law) {
  if (!sim->laws || !valid_species(sim, a) || !valid_species(sim, b)) return 0; /* no species yet */
  const bl_law *l = bl_law_at_const(sim, a, b);
  if (!l->set) return 0;
  if (law) *law = (bl_contact_law){l->kn, l->gamma_n, l->kt, l->mu, l->clamp};
  return 1;
}

double bl_contact_duration(const bl_sim *sim, int a, int b) {
  if (!valid_species(sim, a) || !valid_species(sim, b)) return 0;
  const bl_law *l = bl_law_at_const(sim, a, b);
  if (!l->set) return 0;
  double m = reduced_mass(sim, a, b), g = l->gamma_n / (2 * m);
  double w2 = l->kn / m - g * g;
  return w2 > 0 ? M_PI / sqrt(w2) : 0;
}

/* Every pair that can touch has a law, and dt resolves every contact (dt <= t_n / 10). */
bl_status bl_laws_check(bl_sim *sim) {
  sim->rotation = 0;
  for (int k = 0; k < sim->laws_dim * sim->laws_dim; k++)
    sim->rotation |= sim->laws[k].set && sim->laws[k].mu > 0 && sim->laws[k].kt > 0;
  for (int a = 0; a < sim->nspecies; a++)
    for (int b = a; b <= sim->nspecies; b++) {
      int bb = b == sim->nspecies ? BL_PLATE : b;
      if (!bl_law_at(sim, a, bb)->set)
        return bl_fail(sim, BL_ENOCONTACT,
                       "no contact law between '%s' and '%s': call sim:contact(%s, %s, {...})",
                       sim->species[a].name, bl_species_name(sim, bb), sim->species[a].name,
                       bl_species_name(sim, bb));
      const bl_law *l = bl_law_at(sim, a, bb);
      double m = reduced_mass(sim, a, bb);
      double period = 2 * M_PI * sqrt(m / l->kn); /* the undamped oscillation */
      double tn = bl_contact_duration(sim, a, bb);
      double t = tn > 0 ? tn : period / 2;
      if (sim->cfg.dt > t / 10)
        return bl_fail(sim, BL_EDT,
                       "dt = %g s is larger than t_n/10 = %g s for the contact '%s'-'%s': "
                       "use dt <= %g",
                       sim->cfg.dt, t / 10, sim->species[a].name, bl_species_name(sim, bb),
                       t / 10);
    }
  return BL_OK;
}
