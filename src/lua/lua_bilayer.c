/* lua_bilayer.c: luaopen_bilayer, the module that the command preloads and that stock lua5.4
 * can require: the C core plus the Lua library of lua/bilayer/ compiled into the binary. */
#include "lua_util.h"

#include <stddef.h>

#include "embedded_lua.h"

static int return_module(lua_State *L) {
  lua_pushvalue(L, lua_upvalueindex(1));
  return 1;
}

/* The library's submodules (bilayer._modules["bilayer.test"] = table) become require-able. */
static void preload_submodules(lua_State *L) {
  if (lua_getfield(L, -1, "_modules") != LUA_TTABLE) {
    lua_pop(L, 1);
    return;
  }
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushnil(L);
  while (lua_next(L, -3)) { /* _modules, preload, name, module */
    lua_pushcclosure(L, return_module, 1);
    lua_pushvalue(L, -2);
    lua_insert(L, -2);
    lua_settable(L, -4); /* preload[name] = function returning the module */
  }
  lua_pop(L, 2);
}

int luaopen_bilayer(lua_State *L) {
  luaopen_bilayer_core(L);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  for (const bl_embedded *e = bl_embedded_lua; e->name; e++) {
    if (luaL_loadbufferx(L, (const char *)e->text, e->len, e->name, "t") != LUA_OK)
      return lua_error(L);
    lua_pushvalue(L, -2);
    lua_call(L, 1, 0); /* each file extends the module table it is given */
  }
  preload_submodules(L);
  return 1;
}
