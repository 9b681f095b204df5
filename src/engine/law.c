/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law.c: the (species + plate) x (species + plate) table of contact laws, the registry of law
 * types (law.h: BL_LAWS) and the public contact API, which asks the laws' types. */
#include "sim_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BL_LAW_ENTRY(n) &bl_law_##n,
static const bl_law_type *const law_types[] = {BL_LAWS(BL_LAW_ENTRY) NULL};
#undef BL_LAW_ENTRY

const bl_law_type *bl_law_type_find(const char *name) {
  for (int k = 0; name && law_types[k]; k++)
    if (strcmp(law_types[k]->name, name) == 0) return law_types[k];
  return NULL;
}

int bl_law_option_has(const bl_law_option *opts, int n, const char *name) {
  for (int k = 0; k < n; k++)
    if (strcmp(opts[k].name, name) == 0) return 1;
  return 0;
}

double bl_law_option_get(const bl_law_option *opts, int n, const char *name, double dflt) {
  for (int k = 0; k < n; k++)
    if (strcmp(opts[k].name, name) == 0) return opts[k].value;
  return dflt;
}

static int law_index(int dim, int a, int b) {
  if (a == BL_PLATE) a = dim - 1;
  if (b == BL_PLATE) b = dim - 1;
  return a * dim + b;
}

bl_law *bl_law_at(bl_sim *sim, int a, int b) { return &sim->laws[law_index(sim->laws_dim, a, b)]; }

const bl_law *bl_law_at_const(const bl_sim *sim, int a, int b) {
  return &sim->laws[law_index(sim->laws_dim, a, b)];
}

void bl_law_pair(const bl_sim *sim, size_t k, int *a, int *b) {
  int dim = sim->laws_dim;
  *a = (int)(k / (size_t)dim), *b = (int)(k % (size_t)dim);
  if (*a == dim - 1) *a = BL_PLATE;
  if (*b == dim - 1) *b = BL_PLATE;
}

/* Grows the law table to (nspecies + 1)^2, keeping the laws already set. */
bl_status bl_laws_grow(bl_sim *sim, int nspecies) {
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

static int valid_species(const bl_sim *sim, int s) {
  return s == BL_PLATE || (s >= 0 && s < sim->nspecies);
}

static int valid_pair(const bl_sim *sim, int a, int b) {
  return valid_species(sim, a) && valid_species(sim, b) && !(a == BL_PLATE && b == BL_PLATE);
}

/* The pair's reduced mass and radius; the plate is an infinitely heavy flat body. */
static void pair_reduced(const bl_sim *sim, int a, int b, double *m, double *r) {
  if (a == BL_PLATE) a = b, b = BL_PLATE;
  const bl_species *sa = &sim->species[a];
  if (b == BL_PLATE) {
    *m = sa->mass, *r = sa->radius;
    return;
  }
  const bl_species *sb = &sim->species[b];
  *m = sa->mass * sb->mass / (sa->mass + sb->mass);
  *r = sa->radius * sb->radius / (sa->radius + sb->radius);
}

bl_status bl_law_install(bl_sim *sim, int a, int b, const bl_law_type *t, const double *field) {
  if (!valid_pair(sim, a, b)) return bl_fail(sim, BL_EINVAL, "contact: unknown species");
  bl_law l = {.type = t, .set = 1, .dt = sim->cfg.dt};
  pair_reduced(sim, a, b, &l.m_eff, &l.r_eff);
  memcpy(l.field, field, sizeof l.field);
  char err[BL_ERR_MAX];
  if (!t->build(&l, err, sizeof err)) return bl_fail(sim, BL_EINVAL, "%s", err);
  *bl_law_at(sim, a, b) = l;
  *bl_law_at(sim, b, a) = l;
  sim->forces_valid = 0;
  return BL_OK;
}

bl_status bl_contact_model(bl_sim *sim, int a, int b, const char *model, const bl_law_option *opts,
                           int nopts) {
  const bl_law_type *t = bl_law_type_find(model ? model : "linear");
  if (!t) return bl_fail(sim, BL_EINVAL, "contact: unknown model '%s'", model);
  if (!valid_pair(sim, a, b)) return bl_fail(sim, BL_EINVAL, "contact: unknown species");
  for (int k = 0; k < nopts; k++) {
    int known = 0;
    for (const char *const *o = t->options; *o && !known; o++)
      known = strcmp(*o, opts[k].name) == 0;
    if (!known)
      return bl_fail(sim, BL_EINVAL, "contact: model '%s' has no option '%s'", t->name,
                     opts[k].name);
  }
  bl_law l = {.type = t};
  pair_reduced(sim, a, b, &l.m_eff, &l.r_eff);
  char err[BL_ERR_MAX];
  if (!t->from_user(&l, opts, nopts, err, sizeof err)) return bl_fail(sim, BL_EINVAL, "%s", err);
  return bl_law_install(sim, a, b, t, l.field);
}

const char *const *bl_contact_model_options(const char *model) {
  const bl_law_type *t = bl_law_type_find(model);
  return t ? t->options : NULL;
}

bl_status bl_contact_set(bl_sim *sim, int a, int b, const bl_contact_law *law) {
  double f[BL_LAW_FIELDS] = {law->kn, law->gamma_n, law->kt, law->mu, law->clamp != 0, 1};
  return bl_law_install(sim, a, b, &bl_law_linear, f);
}

bl_status bl_contact_from_restitution(bl_sim *sim, int a, int b, double e_n, double t_n, double mu,
                                      double kt_kn, int clamp) {
  const bl_law_option o[] = {
      {"e", e_n}, {"tn", t_n}, {"mu", mu}, {"kt_kn", kt_kn}, {"clamp", clamp != 0}};
  return bl_contact_model(sim, a, b, "linear", o, 5);
}

/* The pair's law, NULL if unset or not a pair. */
static const bl_law *law_get(const bl_sim *sim, int a, int b) {
  if (!sim->laws || !valid_species(sim, a) || !valid_species(sim, b))
    return NULL; /* no species yet */
  const bl_law *l = bl_law_at_const(sim, a, b);
  return l->set ? l : NULL;
}

int bl_contact_get(const bl_sim *sim, int a, int b, bl_contact_law *law) {
  const bl_law *l = law_get(sim, a, b);
  if (!l || !l->linear) return 0;
  /* the stated coefficients (the linear law's fields kn, gamma, kt), not the kernel's */
  if (law) *law = (bl_contact_law){l->field[0], l->field[1], l->field[2], l->mu, l->clamp};
  return 1;
}

int bl_contact_fields(const bl_sim *sim, int a, int b, const char **model, const char **names,
                      double *values, int cap) {
  const bl_law *l = law_get(sim, a, b);
  if (!l) return 0;
  if (model) *model = l->type->name;
  int n = 0;
  for (; l->type->fields[n]; n++)
    if (n < cap) names[n] = l->type->fields[n], values[n] = l->field[n];
  return n;
}

double bl_contact_duration(const bl_sim *sim, int a, int b, double v) {
  const bl_law *l = law_get(sim, a, b);
  return l ? l->type->duration(l, v) : 0;
}

double bl_contact_restitution(const bl_sim *sim, int a, int b, double v) {
  const bl_law *l = law_get(sim, a, b);
  return l ? l->type->restitution(l, v) : 0;
}

double bl_contact_overlap(const bl_sim *sim, int a, int b, double force) {
  const bl_law *l = law_get(sim, a, b);
  return l ? l->type->overlap(l, force) : 0;
}

/* Every pair that can touch has a law, and dt resolves every contact (dt <= t_n / 10, for
 * speed-dependent laws at the speed guard's speed, 10 m/s when it is off). */
bl_status bl_laws_check(bl_sim *sim) {
  sim->rotation = 0, sim->laws_linear = 1;
  for (int k = 0; k < sim->laws_dim * sim->laws_dim; k++) {
    sim->rotation |= sim->laws[k].set && sim->laws[k].mu > 0 && sim->laws[k].kt > 0;
    sim->laws_linear &= !sim->laws[k].set || sim->laws[k].linear;
  }
  const double vmax = sim->guards.speed > 0 ? sim->guards.speed : 10;
  for (int a = 0; a < sim->nspecies; a++)
    for (int b = a; b <= sim->nspecies; b++) {
      int bb = b == sim->nspecies ? BL_PLATE : b;
      if (!bl_law_at(sim, a, bb)->set)
        return bl_fail(sim, BL_ENOCONTACT,
                       "no contact law between '%s' and '%s': call sim:contact(%s, %s, {...})",
                       sim->species[a].name, bl_species_name(sim, bb), sim->species[a].name,
                       bl_species_name(sim, bb));
      const bl_law *l = bl_law_at(sim, a, bb);
      double t = l->type->resolve(l, vmax);
      /* (t is recovered from the law's coefficients, rounded: a dt of exactly t_n/10 as given
       * could come out a few ulps above it and be refused with both printed equal) */
      if (sim->cfg.dt > t / 10 * (1 + 1e-9))
        return bl_fail(sim, BL_EDT,
                       "dt = %g s is larger than t_n/10 = %g s for the contact '%s'-'%s': "
                       "use dt <= %g",
                       sim->cfg.dt, t / 10, sim->species[a].name, bl_species_name(sim, bb), t / 10);
    }
  return BL_OK;
}
