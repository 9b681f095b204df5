/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bilayer_observers.h: the observers ring's public interface: attach an observer by the name of
 * its type, or a function; list the types. Each type is one file (obs_<name>.c) and one line of
 * registry.c. */
#ifndef BL_OBSERVERS_H
#define BL_OBSERVERS_H

#include "bilayer.h"

/* Names: energy, velocity, collisions, first_collision, trajectory, correlation, mixing,
 * snapshot (bl_observer_types). Returns NULL and sets the error for an unknown name or bad
 * options. */
bl_observer *bl_observe(bl_sim *sim, const char *name, const bl_observer_opts *opts);
/* An observer that calls fn(user, sim) at its interval; fn returns nonzero to fail the run. */
bl_observer *bl_observe_fn(bl_sim *sim, bl_observer_fn fn, void *user,
                           const bl_observer_opts *opts);
/* The names of the registered observer types, NULL-terminated, and their one-line docs. */
const char *const *bl_observer_types(void);
const char *bl_observer_doc(const char *name);
/* The options a type declares (ended by a NULL name), besides interval and start every type
 * has; NULL for an unknown type. */
const bl_option_decl *bl_observer_options(const char *name);

#endif
