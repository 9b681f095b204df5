/* SPDX-License-Identifier: GPL-3.0-or-later */
/* registry.c: the observer types (the list BL_OBSERVER_TYPES of observer.h) and attaching one
 * by name. */
#include "observer.h"

#include <stdio.h>
#include <string.h>

#define BL_LIST_OBSERVER(name) &bl_obs_##name,
static const bl_observer_type *const registry[] = {BL_OBSERVER_TYPES(BL_LIST_OBSERVER)};
#define NTYPES (sizeof registry / sizeof *registry)

const char *const *bl_observer_types(void) {
  static const char *names[NTYPES + 1];
  for (size_t k = 0; k < NTYPES; k++) names[k] = registry[k]->name;
  return names;
}

const char *bl_observer_doc(const char *name) {
  for (size_t k = 0; k < NTYPES; k++)
    if (strcmp(registry[k]->name, name) == 0) return registry[k]->doc;
  return NULL;
}

const bl_option_decl *bl_observer_options(const char *name) {
  static const bl_option_decl none[] = {{NULL, 0, 0, 0, 0, NULL}};
  if (strcmp(name, bl_obs_function.name) == 0) return none;
  for (size_t k = 0; k < NTYPES; k++)
    if (strcmp(registry[k]->name, name) == 0)
      return registry[k]->options ? registry[k]->options : none;
  return NULL;
}

bl_observer *bl_observe(bl_sim *sim, const char *name, const bl_observer_opts *opts) {
  for (size_t k = 0; k < NTYPES; k++)
    if (strcmp(registry[k]->name, name) == 0) return bl_observe_type(sim, registry[k], opts);
  char known[512] = "";
  for (size_t k = 0; k < NTYPES; k++) /* the list comes from the registry: it cannot go stale */
    snprintf(known + strlen(known), sizeof known - strlen(known), "%s, ", registry[k]->name);
  bl_fail(sim, BL_EINVAL, "unknown observer '%s' (known: %sor a function)", name, known);
  return NULL;
}

bl_observer *bl_observe_fn(bl_sim *sim, bl_observer_fn fn, void *user,
                           const bl_observer_opts *opts) {
  bl_observer *o = bl_observe_type(sim, &bl_obs_function, opts);
  if (o) o->fn = fn, o->user = user;
  return o;
}
