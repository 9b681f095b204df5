/* SPDX-License-Identifier: GPL-3.0-or-later */
/* obs_function.c: the function observer: calls a callback (a Lua function from a script). */
#include "observer.h"

static void function_sample(bl_observer *o, bl_sim *sim) {
  if (o->fn && o->fn(o->user, sim) != 0) sim->observer_failed = 1;
}

const bl_observer_type bl_obs_function = {
    .name = "function",
    .doc = "calls a function (a Lua function from a script) at its interval",
    .sample = function_sample,
};
