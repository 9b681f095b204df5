/* lua_observer.c: sim:observe(name or function, options) and the observer handle, whose
 * obs:result() returns the observer's arrays, numbers and attributes as a table. */
#include "lua_util.h"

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
    lua_pushstring(L, r->attrs[s][1]);
    lua_setfield(L, -2, r->attrs[s][0]);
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
  lresult_push(L, &r);
  return 1;
}

static int lobserver_index(lua_State *L) {
  luaL_checkudata(L, 1, BL_OBSERVER_MT);
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "result") == 0) lua_pushcfunction(L, lobserver_result);
  else if (strcmp(key, "name") == 0) lua_pushstring(L, bl_observer_name(check_observer(L, 1)));
  else return luaL_error(L, "observer has no field '%s'", key);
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
  (void)sim;
  if (!L) return 1;
  lua_rawgeti(L, LUA_REGISTRYINDEX, f->ref);
  lua_pushvalue(L, 1); /* we run inside sim:run, whose first argument is the sim */
  if (lua_pcall(L, 1, 0, 0) != LUA_OK) {
    snprintf(f->owner->motion_err, sizeof f->owner->motion_err, "%s", lua_tostring(L, -1));
    lua_pop(L, 1);
    return 1;
  }
  return 0;
}

static void read_options(lua_State *L, int idx, bl_sim *sim, bl_observer_opts *o,
                         size_t **particles) {
  static const char *const keys[] = {"interval", "every", "start",     "species", "partner",
                                     "bins",     "range", "rmax",      "frame",   "particles",
                                     "max_events", NULL};
  lopt_only(L, idx, "sim:observe", keys);
  o->interval = lopt_number(L, idx, "interval", 0);
  if (lopt_has(L, idx, "every")) o->interval = lopt_integer(L, idx, "every", 1) * bl_sim_dt(sim);
  o->start = lopt_number(L, idx, "start", 0);
  static const char *const sp[2] = {"species", "partner"};
  for (int k = 0; k < 2; k++) {
    lua_getfield(L, idx, sp[k]);
    if (!lua_isnil(L, -1)) *(k ? &o->partner : &o->species) = lutil_check_species(L, lua_gettop(L), sim, 0);
    lua_pop(L, 1);
  }
  lua_Integer bins = lopt_integer(L, idx, "bins", 0);
  if (bins < 0 || bins > 100000) luaL_error(L, "sim:observe: bins must be in [1, 100000]");
  o->nbins = (int)bins;
  o->range = lopt_number(L, idx, "range", 0);
  o->rmax = lopt_number(L, idx, "rmax", 0);
  o->frame = lopt_number(L, idx, "frame", 0);
  lua_Integer me = lopt_integer(L, idx, "max_events", 0);
  if (me < 0) luaL_error(L, "sim:observe: max_events must be >= 0");
  o->max_events = (size_t)me;
  if (lua_getfield(L, idx, "particles") == LUA_TTABLE) {
    size_t n = lua_rawlen(L, -1);
    *particles = lua_newuserdatauv(L, (n + 1) * sizeof **particles, 0); /* freed by the GC */
    lua_insert(L, -2);
    for (size_t k = 0; k < n; k++) {
      lua_rawgeti(L, -1, (lua_Integer)k + 1);
      lua_Integer i = lua_tointeger(L, -1);
      if (i < 1 || (size_t)i > bl_particle_count(sim))
        luaL_error(L, "sim:observe: particles[%d] = %d is not a particle", (int)k + 1, (int)i);
      (*particles)[k] = (size_t)i - 1;
      lua_pop(L, 1);
    }
    o->particles = *particles, o->nparticles = n;
  } else if (!lua_isnil(L, -1)) {
    luaL_error(L, "sim:observe: particles must be a table of indices");
  }
  lua_pop(L, 1);
}

int lsim_observe(lua_State *L) {
  lsim *s = lsim_check(L, 1);
  bl_sim *sim = s->sim;
  bl_observer_opts o;
  bl_observer_opts_default(&o);
  size_t *particles = NULL;
  if (!lua_isnoneornil(L, 3)) {
    luaL_checktype(L, 3, LUA_TTABLE);
    read_options(L, 3, sim, &o, &particles);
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
  if (!obs) return lsim_fail(L, sim);
  return lobserver_push(L, 1, obs);
}

void lobserver_register(lua_State *L) {
  static const luaL_Reg meta[] = {{"__index", lobserver_index}, {NULL, NULL}};
  luaL_newmetatable(L, BL_OBSERVER_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
