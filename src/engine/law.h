/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law.h: contact laws as const type objects, one file per law (law_<name>.c) and one line in
 * the registry below. A law computes its force, builds its parameters from what users give
 * and answers the inverse questions (duration, restitution, static overlap) that the time-step
 * check, the initial states and the observers ask. The pair and plate kernels inline the
 * linear law (law_linear.h) and call the others through their type. */
#ifndef BL_LAW_H
#define BL_LAW_H

#include "bilayer.h"

#define BL_LAW_FIELDS 8 /* at most this many stored fields per law */

typedef struct bl_law_type bl_law_type;

/* A contact law of one pair of species, as the kernels use it. */
typedef struct {
  double kn, gamma_n, kt, mu; /* the kernel's coefficients (the linear law's by these names) */
  int clamp, set;
  int linear; /* the inlined linear law: the kernels skip the type's calls */
  const bl_law_type *type;
  double m_eff, r_eff;         /* the pair's reduced mass and radius (the plate: the particle's) */
  double dt;                   /* the simulation's step, which a law may build for */
  double field[BL_LAW_FIELDS]; /* the stored parameters, named by type->fields */
  double aux[4];               /* what the law derives once (build) for its own use */
} bl_law;

struct bl_law_type {
  const char *name;           /* sim:contact's model = */
  const char *const *options; /* what users may give, NULL-terminated */
  const char *const *fields;  /* what is stored (checkpoints, sim:law), NULL-terminated */
  /* Fills law->field from the user's options; returns 0 and writes one sentence into err if
   * they are not a law. */
  int (*from_user)(bl_law *law, const bl_law_option *opts, int nopts, char *err, size_t errlen);
  /* Derives the kernel's coefficients from law->field, m_eff and r_eff (0 and err: invalid). */
  int (*build)(bl_law *law, char *err, size_t errlen);
  /* The normal force at overlap xi > 0 and overlap rate vn (repulsive when > 0, unclamped) and
   * the tangential stiffness there; NULL for the inlined linear law. */
  double (*normal)(const bl_law *law, double xi, double vn, double *kt);
  /* The impulse Verlet misses at a contact edge, as a force (contact_terms.h); NULL: none. */
  double (*edge)(const bl_law *law, double vn, double inside, double dt);
  /* The elastic energy at overlap xi with a tangential spring of squared length zeta2. */
  double (*energy)(const bl_law *law, double xi, double zeta2);
  /* Duration and restitution of a head-on collision at impact speed v (0: no rebound). */
  double (*duration)(const bl_law *law, double v);
  double (*restitution)(const bl_law *law, double v);
  /* The time dt must resolve (dt <= it / 10) for impacts up to speed vmax. */
  double (*resolve)(const bl_law *law, double vmax);
  /* The static overlap under a load force (a particle resting on the plate). */
  double (*overlap)(const bl_law *law, double force);
};

/* The registry: one line per law, whose type object is bl_law_<name> in law_<name>.c. */
#define BL_LAWS(X) X(linear) X(hertz)

#define BL_LAW_DECLARE(n) extern const bl_law_type bl_law_##n;
BL_LAWS(BL_LAW_DECLARE)
#undef BL_LAW_DECLARE

const bl_law_type *bl_law_type_find(const char *name); /* NULL if unknown */
/* The law's value of the user option `name` (dflt if not given); bl_law_option_has: given? */
double bl_law_option_get(const bl_law_option *opts, int n, const char *name, double dflt);
int bl_law_option_has(const bl_law_option *opts, int n, const char *name);
/* Installs a law of type t with these fields for the pair (a, b), both orders, and builds it;
 * used by bl_contact_model and by checkpoints. */
bl_status bl_law_install(bl_sim *sim, int a, int b, const bl_law_type *t, const double *field);
/* The pair (a, b) of the table index k (b may be BL_PLATE). */
void bl_law_pair(const bl_sim *sim, size_t k, int *a, int *b);

#endif
