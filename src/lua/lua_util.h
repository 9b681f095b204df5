/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_util.h: helpers shared by the Lua bindings (argument checking, the sim handle). */
#ifndef BL_LUA_UTIL_H
#define BL_LUA_UTIL_H

#include "bilayer_io.h"
#include "bilayer_observers.h"
#include "bilayer_view.h"
#include <lauxlib.h>
#include <lua.h>

#define BL_SIM_MT "bilayer.sim"
#define BL_SPECIES_MT "bilayer.species"
#define BL_PLATE_MT "bilayer.plate"
#define BL_PARTICLE_MT "bilayer.particle"
#define BL_OBSERVER_MT "bilayer.observer"
#define BL_MODULE_KEY "bilayer.module"

/* The simulation as Lua holds it. The motion function lives in the registry. */
typedef struct {
  bl_sim *sim;
  lua_State *L;   /* the state running sim:run, for the plate-motion trampoline */
  int motion_ref; /* LUA_NOREF when the plate is not scripted */
  char motion_err[256];
  int motion_err_placed; /* motion_err is a Lua error's that names its place: raised as it is */
  double ramp_time;      /* seconds over which plate changes act; < 0: one plate period */
  unsigned long warnings_seen; /* guard warnings already reported */
  char output_path[1024];      /* sim:output's file ("" without one): names the checkpoint */
  int running;   /* sim:run calls under way (a callback may not close the simulation) */
  uint64_t runs; /* sim:run calls so far (bilayer resume matches them with the checkpoint's) */
  uint64_t early_noted; /* 1 + the last run recorded as ended early (0: none; lua_run.c) */
} lsim;

/* A handle to something inside a simulation: the sim userdata is its user value. */
typedef struct {
  lsim *owner;
  size_t index;
} lhandle;

lsim *lsim_check(lua_State *L, int idx);
bl_sim *lsim_sim(lua_State *L, int idx);
/* Raises the simulation's error message as a Lua error at the caller's line. */
int lsim_fail(lua_State *L, bl_sim *sim);
lhandle *lhandle_new(lua_State *L, int sim_idx, size_t index, const char *mt);

/* Fields of an options table at idx. */
int lopt_has(lua_State *L, int idx, const char *key);
double lopt_number(lua_State *L, int idx, const char *key, double dflt);
double lopt_required(lua_State *L, int idx, const char *key, const char *fn);
lua_Integer lopt_integer(lua_State *L, int idx, const char *key, lua_Integer dflt);
int lopt_boolean(lua_State *L, int idx, const char *key, int dflt);
/* Rejects keys of an options table that are not in the NULL-terminated list. */
void lopt_only(lua_State *L, int idx, const char *fn, const char *const *keys);
/* Reads {x, y, z} (or {x=, y=, z=}) at idx. */
void lutil_check_vec3(lua_State *L, int idx, double v[3], const char *what);
void lutil_push_vec3(lua_State *L, const double v[3]);
/* A species argument: a species object, its name or "plate" (BL_PLATE when allow_plate). */
int lutil_check_species(lua_State *L, int idx, bl_sim *sim, int allow_plate);

void lplate_register(lua_State *L);
void lspecies_register(lua_State *L);
void lparticle_register(lua_State *L);
void lobserver_register(lua_State *L);
/* Provenance pushed as strings: the scenario's text, its "name=value" parameter lines. */
void lprovenance_scenario(lua_State *L);
void lprovenance_params(lua_State *L);
/* bilayer resume: 1 (and the checkpoint's step) while the script is replayed up to it. */
int lresume_pending(lua_State *L, uint64_t *step);
/* bilayer resume refused (another scene, the output not there): the error raised next says why,
 * and main.c adds nothing. */
void lresume_refused(lua_State *L);
void lprocess_register(lua_State *L); /* bilayer.spawn, wait, executable into the table on top */
void ltable_register(lua_State *L);   /* bilayer.write_table (HDF5 results tables) */
int lplate_push(lua_State *L, int sim_idx);
int lsim_plate(lua_State *L);
int lspecies_push(lua_State *L, int sim_idx, int s);
int lparticle_push(lua_State *L, int sim_idx, size_t i);
int lobserver_push(lua_State *L, int sim_idx, bl_observer *o);
int lsim_run(lua_State *L);
int lsim_observe(lua_State *L);
int lbilayer_observer_types(lua_State *L);
int lsim_output(lua_State *L);
int lsim_view(lua_State *L);
/* Opens the view asked for on the command line (bilayer._view) on the simulation at sim_idx. */
void lview_auto(lua_State *L, int sim_idx);
/* lua_contacts.c: sim:contacts, sim:power, sim:coordination */
int lsim_contacts(lua_State *L);
int lsim_power(lua_State *L);
int lsim_coordination(lua_State *L);
void lresult_push(lua_State *L, const bl_result *r);

/* Called by the command: the signal handler's flag is the engine's interrupt. */
int luaopen_bilayer(lua_State *L);
/* The C core of the module (lua_sim.c), before the Lua library is loaded on top. */
int luaopen_bilayer_core(lua_State *L);

#endif
