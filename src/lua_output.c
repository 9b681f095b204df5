/* lua_output.c: sim:output{file=, interval=, flush=, overwrite=}: the HDF5 output of a run,
 * with the provenance (program version, scenario text, parameters, seed) stored in it. */
#include "lua_util.h"

#include <stdio.h>
#include <stdlib.h>

/* The scenario's text, for provenance; empty when run interactively. */
static void push_scenario_text(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_script");
  const char *path = lua_tostring(L, -1);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  FILE *f = path && *path ? fopen(path, "r") : NULL;
  if (f) {
    char chunk[4096];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) luaL_addlstring(&b, chunk, n);
    fclose(f);
  }
  luaL_pushresult(&b);
  lua_replace(L, -3);
  lua_pop(L, 1);
}

/* "name=value" lines of the command-line parameters. */
static void push_params(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_params");
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  if (lua_istable(L, -2)) {
    lua_pushnil(L);
    while (lua_next(L, -3)) {
      lua_pushfstring(L, "%s=%s\n", lua_tostring(L, -2), lua_tostring(L, -1));
      luaL_addvalue(&b);
      lua_pop(L, 1);
    }
  }
  luaL_pushresult(&b);
  lua_replace(L, -3);
  lua_pop(L, 1);
}

int lsim_output(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"file", "interval", "flush", "overwrite", NULL};
  opt_only(L, 2, "sim:output", keys);
  if (lua_getfield(L, 2, "file") != LUA_TSTRING)
    return luaL_error(L, "sim:output: option 'file' must be a file name");
  const char *file = lua_tostring(L, -1);
  double interval = opt_number(L, 2, "interval", 0.01), flush = opt_number(L, 2, "flush", 10);
  bl_output *out;
  if (bl_output_open(sim, file, opt_boolean(L, 2, "overwrite", 0), interval, flush, &out) !=
      BL_OK)
    return lsim_fail(L, sim);
  push_scenario_text(L);
  bl_output_attr(out, "scenario", lua_tostring(L, -1));
  push_params(L);
  bl_output_attr(out, "command_line_parameters", lua_tostring(L, -1));
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_script");
  bl_output_attr(out, "scenario_file", lua_isstring(L, -1) ? lua_tostring(L, -1) : "");
  lua_pop(L, 4);
  return 0;
}
