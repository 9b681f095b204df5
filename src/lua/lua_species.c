/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_species.c: a species seen from Lua: name, mass, radius, count, glue()/unglue(). */
#include "lua_util.h"

#include <string.h>

int lspecies_push(lua_State *L, int sim_idx, int s) {
  lhandle_new(L, sim_idx, (size_t)s, BL_SPECIES_MT);
  return 1;
}

static lhandle *species_check(lua_State *L) {
  lhandle *h = luaL_checkudata(L, 1, BL_SPECIES_MT);
  if (!h->owner->sim) luaL_error(L, "the simulation has been closed");
  return h;
}

static int species_glue_to(lua_State *L, int on) {
  lhandle *h = species_check(L);
  if (bl_species_glue(h->owner->sim, (int)h->index, on) != BL_OK)
    return lsim_fail(L, h->owner->sim);
  return 0;
}
static int lspecies_glue(lua_State *L) { return species_glue_to(L, 1); }
static int lspecies_unglue(lua_State *L) { return species_glue_to(L, 0); }

static int lspecies_count(lua_State *L) {
  lhandle *h = species_check(L);
  bl_sim *sim = h->owner->sim;
  lua_Integer n = 0;
  for (size_t i = 0; i < bl_particle_count(sim); i++)
    n += bl_particle_species(sim, i) == (int)h->index;
  lua_pushinteger(L, n);
  return 1;
}

static int lspecies_index(lua_State *L) {
  lhandle *h = species_check(L);
  bl_sim *sim = h->owner->sim;
  int s = (int)h->index;
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "name") == 0)
    lua_pushstring(L, bl_species_name(sim, s));
  else if (strcmp(key, "mass") == 0)
    lua_pushnumber(L, bl_species_mass(sim, s));
  else if (strcmp(key, "radius") == 0)
    lua_pushnumber(L, bl_species_radius(sim, s));
  else if (strcmp(key, "index") == 0)
    lua_pushinteger(L, s + 1);
  else if (strcmp(key, "glue") == 0)
    lua_pushcfunction(L, lspecies_glue);
  else if (strcmp(key, "unglue") == 0)
    lua_pushcfunction(L, lspecies_unglue);
  else if (strcmp(key, "count") == 0)
    lua_pushcfunction(L, lspecies_count);
  else
    return luaL_error(L, "species has no field '%s'", key);
  return 1;
}

static int lspecies_tostring(lua_State *L) {
  lhandle *h = species_check(L);
  lua_pushfstring(L, "species '%s'", bl_species_name(h->owner->sim, (int)h->index));
  return 1;
}

static int lspecies_eq(lua_State *L) {
  lhandle *a = luaL_checkudata(L, 1, BL_SPECIES_MT), *b = luaL_checkudata(L, 2, BL_SPECIES_MT);
  lua_pushboolean(L, a->owner == b->owner && a->index == b->index);
  return 1;
}

void lspecies_register(lua_State *L) {
  static const luaL_Reg meta[] = {{"__index", lspecies_index},
                                  {"__tostring", lspecies_tostring},
                                  {"__eq", lspecies_eq},
                                  {NULL, NULL}};
  luaL_newmetatable(L, BL_SPECIES_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
