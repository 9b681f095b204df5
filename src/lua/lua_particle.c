/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_particle.c: one particle seen from Lua, by index: position, velocity, spin, species,
 * glued; all settable but species; force and torque (read only) at the last force evaluation. */
#include "lua_util.h"

#include <string.h>

int lparticle_push(lua_State *L, int sim_idx, size_t i) {
  lhandle_new(L, sim_idx, i, BL_PARTICLE_MT);
  return 1;
}

static lhandle *particle_check(lua_State *L) {
  lhandle *h = luaL_checkudata(L, 1, BL_PARTICLE_MT);
  if (!h->owner->sim) luaL_error(L, "the simulation has been closed");
  return h;
}

static int lparticle_index(lua_State *L) {
  lhandle *h = particle_check(L);
  bl_sim *sim = h->owner->sim;
  const char *key = luaL_checkstring(L, 2);
  double r[3], v[3], w[3];
  bl_particle_get(sim, h->index, r, v, w);
  static const char *const scalars[] = {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"};
  for (int k = 0; k < 9; k++)
    if (strcmp(key, scalars[k]) == 0) {
      lua_pushnumber(L, k < 3 ? r[k] : k < 6 ? v[k - 3] : w[k - 6]);
      return 1;
    }
  if (strcmp(key, "position") == 0)
    lutil_push_vec3(L, r);
  else if (strcmp(key, "velocity") == 0)
    lutil_push_vec3(L, v);
  else if (strcmp(key, "spin") == 0)
    lutil_push_vec3(L, w);
  else if (strcmp(key, "force") == 0 || strcmp(key, "torque") == 0) {
    double f[3], t[3];
    if (bl_particle_force(sim, h->index, f, t) != BL_OK) return lsim_fail(L, sim);
    if (bl_particle_glued(sim, h->index)) return lua_pushnil(L), 1;
    lutil_push_vec3(L, key[0] == 'f' ? f : t);
  } else if (strcmp(key, "glued") == 0)
    lua_pushboolean(L, bl_particle_glued(sim, h->index));
  else if (strcmp(key, "index") == 0)
    lua_pushinteger(L, (lua_Integer)h->index + 1);
  else if (strcmp(key, "species") == 0) {
    lua_getiuservalue(L, 1, 1);
    return lspecies_push(L, lua_gettop(L), bl_particle_species(sim, h->index));
  } else
    return luaL_error(L, "particle has no field '%s'", key);
  return 1;
}

static int lparticle_newindex(lua_State *L) {
  lhandle *h = particle_check(L);
  bl_sim *sim = h->owner->sim;
  const char *key = luaL_checkstring(L, 2);
  double a[3];
  bl_status st;
  if (strcmp(key, "glued") == 0) {
    luaL_checktype(L, 3, LUA_TBOOLEAN);
    st = bl_particle_glue(sim, h->index, lua_toboolean(L, 3));
  } else if (strcmp(key, "position") == 0) {
    lutil_check_vec3(L, 3, a, "position");
    st = bl_particle_set_position(sim, h->index, a);
  } else if (strcmp(key, "velocity") == 0) {
    lutil_check_vec3(L, 3, a, "velocity");
    st = bl_particle_set_velocity(sim, h->index, a);
  } else if (strcmp(key, "spin") == 0) {
    lutil_check_vec3(L, 3, a, "spin");
    st = bl_particle_set_spin(sim, h->index, a);
  } else {
    return luaL_error(L,
                      "particle field '%s' cannot be set (position, velocity, spin, glued "
                      "can)",
                      key);
  }
  if (st != BL_OK) return lsim_fail(L, sim);
  return 0;
}

void lparticle_register(lua_State *L) {
  static const luaL_Reg meta[] = {
      {"__index", lparticle_index}, {"__newindex", lparticle_newindex}, {NULL, NULL}};
  luaL_newmetatable(L, BL_PARTICLE_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
