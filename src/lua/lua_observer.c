/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_observer.c: sim:observe(name or function, options) and the observer handle, whose
 * obs:result() returns the observer's arrays, numbers and attributes as a table. */
#include "lua_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  bl_observer *obs;
} lobserver;

int lobserver_push(lua_State *L, int sim_idx, bl_observer *o) {
  sim_idx = lua_absindex(L, sim_idx);
  lobserver *h = lua_newuserdatauv(L, sizeof *h, 1);
  h->obs = o; /* owned by the simulation, which the user value keeps alive */
  lua_pushvalue(L, sim_idx);
  lua_setiuservalue(L, -2, 1);
  luaL_setmetatable(L, BL_OBSERVER_MT);
  return 1;
}

/* Pushes a result as {name = {...}, name = number, attributes = {name = text}}. */
void lresult_push(lua_State *L, const bl_result *r) {
  lua_createtable(L, 0, r->narrays + r->nscalars + 1);
  for (int a = 0; a < r->narrays; a++) {
    lua_createtable(L, (int)r->arrays[a].len, 0);
    for (size_t k = 0; k < r->arrays[a].len; k++) {
      lua_pushnumber(L, r->arrays[a].data[k]);
      lua_rawseti(L, -2, (lua_Integer)k + 1);
    }
    lua_setfield(L, -2, r->arrays[a].name);
  }
  for (int s = 0; s < r->nscalars; s++) {
    lua_pushnumber(L, r->scalars[s].value);
    lua_setfield(L, -2, r->scalars[s].name);
  }
  lua_createtable(L, 0, r->nattrs);
  for (int s = 0; s < r->nattrs; s++) {
    lua_pushstring(L, r->attrs[s].value);
    lua_setfield(L, -2, r->attrs[s].name);
  }
  lua_setfield(L, -2, "attributes");
}

/* The observer of the handle at idx; an error once its simulation is closed (sim:close frees
 * the observers, while the handle, and the simulation's userdata it keeps, live on). */
static bl_observer *check_observer(lua_State *L, int idx) {
  lobserver *h = luaL_checkudata(L, idx, BL_OBSERVER_MT);
  lua_getiuservalue(L, idx, 1);
  lsim *s = luaL_testudata(L, -1, BL_SIM_MT);
  lua_pop(L, 1);
  if (!s || !s->sim) luaL_error(L, "observer: the simulation has been closed");
  return h->obs;
}

static int lobserver_result(lua_State *L) {
  bl_observer *o = check_observer(L, 1);
  bl_result r;
  bl_observer_result(o, &r);
  if (r.failed) return bl_result_free(&r), luaL_error(L, "observer: out of memory for its result");
  lresult_push(L, &r);
  bl_result_free(&r);
  return 1;
}

static int lobserver_index(lua_State *L) {
  luaL_checkudata(L, 1, BL_OBSERVER_MT);
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "result") == 0)
    lua_pushcfunction(L, lobserver_result);
  else if (strcmp(key, "name") == 0)
    lua_pushstring(L, bl_observer_name(check_observer(L, 1)));
  else
    return luaL_error(L, "observer has no field '%s'", key);
  return 1;
}

/* A Lua function as an observer: the closure lives in the sim's user value table. */
typedef struct {
  lsim *owner;
  int ref;
} lfunction_observer;

static int function_trampoline(void *user, bl_sim *sim) {
  lfunction_observer *f = user;
  lua_State *L = f->owner->L;
  if (!L) return 1;
  lua_rawgeti(L, LUA_REGISTRYINDEX, f->ref);
  lua_pushvalue(L, 1); /* we run inside sim:run, whose first argument is the sim */
  if (lua_pcall(L, 1, 0, 0) != LUA_OK) { /* raised again as a callback's error is (lua_run.c) */
    snprintf(f->owner->motion_err, sizeof f->owner->motion_err,
             "%s, in the observer function at t = %.6g s (step %llu)", lua_tostring(L, -1),
             bl_sim_time(sim), (unsigned long long)bl_sim_step(sim));
    f->owner->motion_err_placed = 1;
    lua_pop(L, 1);
    return 1;
  }
  return 0;
}

/* The options every type has, then the type's own: "unknown option" names them all. */
static void unknown_option(lua_State *L, const char *type, const bl_option_decl *decl,
                           const char *key) {
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  luaL_addstring(&b, "interval, every, start");
  for (const bl_option_decl *d = decl; d->name; d++)
    luaL_addstring(&b, ", "), luaL_addstring(&b, d->name);
  luaL_pushresult(&b);
  luaL_error(L, "sim:observe: unknown option '%s' for observer '%s' (its options: %s)", key, type,
             lua_tostring(L, -1));
}

/* particles = {i, ...} (1-based) into a buffer the GC frees. */
static int particles_ref = LUA_NOREF; /* the list, alive until the observer has copied it */

static void read_particles(lua_State *L, int v, bl_sim *sim, bl_observer_opts *o) {
  if (!lua_istable(L, v)) luaL_error(L, "sim:observe: particles must be a table of indices");
  size_t n = lua_rawlen(L, v);
  size_t *list = lua_newuserdatauv(L, (n + 1) * sizeof *list, 0);
  luaL_unref(L, LUA_REGISTRYINDEX, particles_ref);
  particles_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  for (size_t k = 0; k < n; k++) {
    lua_rawgeti(L, v, (lua_Integer)k + 1);
    lua_Integer i = lua_tointeger(L, -1);
    if (i < 1 || (size_t)i > bl_particle_count(sim))
      luaL_error(L, "sim:observe: particles[%d] = %d is not a particle", (int)k + 1, (int)i);
    list[k] = (size_t)i - 1;
    lua_pop(L, 1);
  }
  o->particles = list, o->nparticles = n;
}

/* One of the type's own options, by its declaration. */
static void read_declared(lua_State *L, int v, bl_sim *sim, const bl_option_decl *d,
                          bl_observer_opts *o) {
  if (d->kind == BL_OPT_PARTICLES) {
    read_particles(L, v, sim, o);
    return;
  }
  double x = 0;
  if (d->kind == BL_OPT_SPECIES) {
    x = lutil_check_species(L, v, sim, 0);
  } else if (!lua_isnumber(L, v)) {
    luaL_error(L, "sim:observe: option '%s' must be a number (got %s)", d->name,
               luaL_typename(L, v));
  } else {
    x = lua_tonumber(L, v);
    if (d->kind == BL_OPT_INTEGER && x != floor(x))
      luaL_error(L, "sim:observe: option '%s' must be an integer (got %g)", d->name, x);
  }
  if (bl_observer_opts_set(o, d->name, x) != BL_OK) luaL_error(L, "sim:observe: too many options");
}

/* The options table at idx, checked against the type's declarations (bl_observer_options):
 * the engine then checks ranges and required species at attach. */
static void read_options(lua_State *L, int idx, bl_sim *sim, const char *type,
                         bl_observer_opts *o) {
  const bl_option_decl *decl = bl_observer_options(type);
  if (!decl) return; /* an unknown type: bl_observe names the known ones */
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    int v = lua_gettop(L);
    if (lua_type(L, -2) != LUA_TSTRING) luaL_error(L, "sim:observe: option names must be strings");
    const char *key = lua_tostring(L, -2);
    if (!strcmp(key, "interval") || !strcmp(key, "every") || !strcmp(key, "start")) {
      lua_pop(L, 1);
      continue;
    }
    const bl_option_decl *d = decl;
    while (d->name && strcmp(d->name, key)) d++;
    if (!d->name) unknown_option(L, type, decl, key);
    read_declared(L, v, sim, d, o);
    lua_settop(L, v - 1);
  }
  o->interval = lopt_number(L, idx, "interval", 0);
  if (lopt_has(L, idx, "every")) o->interval = lopt_integer(L, idx, "every", 1) * bl_sim_dt(sim);
  o->start = lopt_number(L, idx, "start", 0);
}

int lsim_observe(lua_State *L) {
  lsim *s = lsim_check(L, 1);
  bl_sim *sim = s->sim;
  bl_observer_opts o;
  bl_observer_opts_default(&o);
  if (!lua_isnoneornil(L, 3)) {
    luaL_checktype(L, 3, LUA_TTABLE);
    read_options(L, 3, sim, lua_isfunction(L, 2) ? "function" : luaL_checkstring(L, 2), &o);
  }
  bl_observer *obs;
  if (lua_isfunction(L, 2)) {
    lfunction_observer *f = lua_newuserdatauv(L, sizeof *f, 1);
    lua_pushvalue(L, 2);
    f->ref = luaL_ref(L, LUA_REGISTRYINDEX);
    f->owner = s;
    lua_getiuservalue(L, 1, 1); /* the sim's keep-alive table */
    lua_pushvalue(L, -2);
    luaL_ref(L, -2);
    lua_pop(L, 2);
    obs = bl_observe_fn(sim, function_trampoline, f, &o);
  } else {
    obs = bl_observe(sim, luaL_checkstring(L, 2), &o);
  }
  luaL_unref(L, LUA_REGISTRYINDEX, particles_ref); /* copied by the observer, or not needed */
  particles_ref = LUA_NOREF;
  if (!obs) return lsim_fail(L, sim);
  return lobserver_push(L, 1, obs);
}

/* bilayer.observer_types(): {{name=, doc=, options={{name=, kind=, default=, min=, max=, doc=}}}}
 * from the declarations (help() and docs/api.md print them). */
int lbilayer_observer_types(lua_State *L) {
  static const char *const kinds[] = {"number", "integer", "species", "particles"};
  const char *const *names = bl_observer_types();
  lua_newtable(L);
  for (int k = 0; names[k]; k++) {
    lua_createtable(L, 0, 3);
    lua_pushstring(L, names[k]), lua_setfield(L, -2, "name");
    lua_pushstring(L, bl_observer_doc(names[k])), lua_setfield(L, -2, "doc");
    lua_newtable(L);
    int n = 0;
    for (const bl_option_decl *d = bl_observer_options(names[k]); d->name; d++) {
      lua_createtable(L, 0, 6);
      lua_pushstring(L, d->name), lua_setfield(L, -2, "name");
      lua_pushstring(L, kinds[d->kind]), lua_setfield(L, -2, "kind");
      lua_pushnumber(L, d->dflt), lua_setfield(L, -2, "default");
      lua_pushnumber(L, d->min), lua_setfield(L, -2, "min");
      lua_pushnumber(L, d->max), lua_setfield(L, -2, "max");
      lua_pushstring(L, d->doc), lua_setfield(L, -2, "doc");
      lua_rawseti(L, -2, ++n);
    }
    lua_setfield(L, -2, "options");
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

void lobserver_register(lua_State *L) {
  static const luaL_Reg meta[] = {{"__index", lobserver_index}, {NULL, NULL}};
  luaL_newmetatable(L, BL_OBSERVER_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
