/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_util.c: argument checking shared by the Lua bindings. */
#include "lua_util.h"

#include <math.h>
#include <string.h>

lsim *lsim_check(lua_State *L, int idx) {
  lsim *s = luaL_checkudata(L, idx, BL_SIM_MT);
  if (!s->sim) luaL_error(L, "the simulation has been closed");
  return s;
}

bl_sim *lsim_sim(lua_State *L, int idx) { return lsim_check(L, idx)->sim; }

int lsim_fail(lua_State *L, bl_sim *sim) { return luaL_error(L, "%s", bl_sim_error(sim)); }

lhandle *lhandle_new(lua_State *L, int sim_idx, size_t index, const char *mt) {
  sim_idx = lua_absindex(L, sim_idx);
  lhandle *h = lua_newuserdatauv(L, sizeof *h, 1);
  h->owner = lsim_check(L, sim_idx);
  h->index = index;
  lua_pushvalue(L, sim_idx);
  lua_setiuservalue(L, -2, 1); /* keeps the simulation alive as long as the handle */
  luaL_setmetatable(L, mt);
  return h;
}

int lopt_has(lua_State *L, int idx, const char *key) {
  int t = lua_getfield(L, idx, key);
  lua_pop(L, 1);
  return t != LUA_TNIL;
}

/* The value at the top, as the messages show it: a number or a string itself (steps = 10.5 is
 * "got 10.5", not "got number"), else its type (as bilayer.check_options does). */
static void field_error(lua_State *L, const char *key, const char *want) {
  const int t = lua_type(L, -1);
  if (t == LUA_TNUMBER)
    luaL_error(L, "option '%s' must be %s (got %s)", key, want, luaL_tolstring(L, -1, NULL));
  if (t == LUA_TSTRING)
    luaL_error(L, "option '%s' must be %s (got string \"%s\")", key, want, lua_tostring(L, -1));
  luaL_error(L, "option '%s' must be %s (got %s)", key, want, luaL_typename(L, -1));
}

double lopt_number(lua_State *L, int idx, const char *key, double dflt) {
  int t = lua_getfield(L, idx, key);
  double v = dflt;
  if (t != LUA_TNIL) {
    if (!lua_isnumber(L, -1)) field_error(L, key, "a number");
    v = lua_tonumber(L, -1);
    if (!isfinite(v)) luaL_error(L, "option '%s' must be a finite number (got %f)", key, v);
  }
  lua_pop(L, 1);
  return v;
}

double lopt_required(lua_State *L, int idx, const char *key, const char *fn) {
  if (!lopt_has(L, idx, key)) luaL_error(L, "%s: option '%s' is required", fn, key);
  return lopt_number(L, idx, key, 0);
}

lua_Integer lopt_integer(lua_State *L, int idx, const char *key, lua_Integer dflt) {
  int t = lua_getfield(L, idx, key);
  lua_Integer v = dflt;
  if (t != LUA_TNIL) {
    int ok;
    v = lua_tointegerx(L, -1, &ok);
    if (!ok) field_error(L, key, "an integer");
  }
  lua_pop(L, 1);
  return v;
}

int lopt_boolean(lua_State *L, int idx, const char *key, int dflt) {
  int t = lua_getfield(L, idx, key), v = dflt;
  if (t != LUA_TNIL) {
    if (t != LUA_TBOOLEAN) field_error(L, key, "true or false");
    v = lua_toboolean(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

void lopt_only(lua_State *L, int idx, const char *fn, const char *const *keys) {
  idx = lua_absindex(L, idx);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);
    int known = 0;
    if (lua_type(L, -1) == LUA_TSTRING)
      for (const char *const *k = keys; *k && !known; k++)
        known = strcmp(*k, lua_tostring(L, -1)) == 0;
    if (!known) {
      const char *key = luaL_tolstring(L, -1, NULL);
      luaL_Buffer b;
      luaL_buffinit(L, &b);
      for (const char *const *k = keys; *k; k++) {
        luaL_addstring(&b, *k);
        if (k[1]) luaL_addstring(&b, ", ");
      }
      luaL_pushresult(&b);
      luaL_error(L, "%s: unknown option '%s' (known: %s)", fn, key, lua_tostring(L, -1));
    }
  }
}

void lutil_check_vec3(lua_State *L, int idx, double v[3], const char *what) {
  idx = lua_absindex(L, idx);
  if (!lua_istable(L, idx))
    luaL_error(L, "%s must be a table {x, y, z} (got %s)", what, luaL_typename(L, idx));
  static const char *const names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; k++) {
    if (lua_geti(L, idx, k + 1) == LUA_TNIL) {
      lua_pop(L, 1);
      lua_getfield(L, idx, names[k]);
    }
    if (!lua_isnumber(L, -1))
      luaL_error(L, "%s: component %d must be a number (got %s)", what, k + 1,
                 luaL_typename(L, -1));
    v[k] = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (!isfinite(v[k])) luaL_error(L, "%s: component %d is not finite", what, k + 1);
  }
}

void lutil_push_vec3(lua_State *L, const double v[3]) {
  lua_createtable(L, 3, 0);
  for (int k = 0; k < 3; k++) {
    lua_pushnumber(L, v[k]);
    lua_rawseti(L, -2, k + 1);
  }
}

int lutil_check_species(lua_State *L, int idx, bl_sim *sim, int allow_plate) {
  lhandle *h = luaL_testudata(L, idx, BL_SPECIES_MT);
  if (h) { /* a handle of another simulation (or of a closed one) names nothing here */
    if (h->owner->sim != sim || (int)h->index >= bl_species_count(sim))
      return luaL_argerror(L, idx, "species of another simulation");
    return (int)h->index;
  }
  if (lua_type(L, idx) != LUA_TSTRING)
    return luaL_argerror(L, idx,
                         lua_pushfstring(L, "species expected, got %s", luaL_typename(L, idx)));
  const char *name = lua_tostring(L, idx);
  if (allow_plate && strcmp(name, "plate") == 0) return BL_PLATE;
  int s = bl_species_find(sim, name);
  if (s < 0) return luaL_error(L, "unknown species '%s'", name);
  return s;
}
