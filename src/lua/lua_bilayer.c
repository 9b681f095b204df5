/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_bilayer.c: luaopen_bilayer, the module that the command preloads and that stock lua5.4
 * can require: the C core plus the Lua library of lua/bilayer/ compiled into the binary. */
#include "lua_util.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "embedded_lua.h"

/* The keys of table t (at idx) that are not in the snapshot table at snap, copied into a new
 * table on the stack: what one file of the library added. */
static void added_keys(lua_State *L, int t, int snap) {
  lua_newtable(L);
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pushvalue(L, -2);
    if (lua_rawget(L, snap) == LUA_TNIL) {
      lua_pop(L, 1);
      lua_pushvalue(L, -2);
      lua_insert(L, -2);
      lua_rawset(L, -4);
    } else {
      lua_pop(L, 2);
    }
  }
}

/* A shallow copy of the table at idx. */
static void snapshot(lua_State *L, int idx) {
  lua_newtable(L);
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_rawset(L, -4);
  }
}

/* "@lua/bilayer/sweep.lua" -> "bilayer.sweep" */
static void module_name(const char *chunk, char *out, size_t len) {
  const char *base = strrchr(chunk, '/');
  base = base ? base + 1 : chunk;
  size_t n = strcspn(base, ".");
  snprintf(out, len, "bilayer.%.*s", (int)n, base);
}

/* Each file of the library is a submodule, `require "bilayer.sweep"`: the table it returns, or
 * else what it added to the module table (which also keeps everything, for bilayer.sweep{...}).
 * No file calls another while it loads, so the order they load in does not matter. */
static int load_library(lua_State *L, int module) {
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  int loaded = lua_gettop(L);
  for (const bl_embedded *e = bl_embedded_lua; e->name; e++) {
    snapshot(L, module);
    int snap = lua_gettop(L);
    if (luaL_loadbufferx(L, (const char *)e->text, e->len, e->name, "t") != LUA_OK)
      return lua_error(L);
    lua_pushvalue(L, module);
    lua_call(L, 1, 1); /* each file extends the module table it is given */
    if (!lua_istable(L, -1)) lua_pop(L, 1), added_keys(L, module, snap);
    char name[64];
    module_name(e->name, name, sizeof name);
    lua_setfield(L, loaded, name);
    lua_settop(L, snap - 1);
  }
  lua_pop(L, 1);
  return 0;
}

int luaopen_bilayer(lua_State *L) {
  luaopen_bilayer_core(L);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  load_library(L, lua_gettop(L));
  return 1;
}
