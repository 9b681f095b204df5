/* lua_observer.c: an observer seen from Lua: obs:result() returns its columns as tables. */
#include "lua_util.h"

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

static int observer_result(lua_State *L) {
  lobserver *h = luaL_checkudata(L, 1, BL_OBSERVER_MT);
  const bl_observer *o = h->obs;
  size_t rows = bl_observer_rows(o);
  lua_createtable(L, 0, (int)bl_observer_columns(o));
  for (size_t c = 0; c < bl_observer_columns(o); c++) {
    const double *col = bl_observer_column(o, c);
    lua_createtable(L, (int)rows, 0);
    for (size_t r = 0; r < rows; r++) {
      lua_pushnumber(L, col[r]);
      lua_rawseti(L, -2, (lua_Integer)r + 1);
    }
    lua_setfield(L, -2, bl_observer_column_name(o, c));
  }
  return 1;
}

static int observer_index(lua_State *L) {
  lobserver *h = luaL_checkudata(L, 1, BL_OBSERVER_MT);
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "result") == 0) lua_pushcfunction(L, observer_result);
  else if (strcmp(key, "name") == 0) lua_pushstring(L, bl_observer_name(h->obs));
  else if (strcmp(key, "rows") == 0) lua_pushinteger(L, (lua_Integer)bl_observer_rows(h->obs));
  else return luaL_error(L, "observer has no field '%s'", key);
  return 1;
}

void lobserver_register(lua_State *L) {
  static const luaL_Reg meta[] = {{"__index", observer_index}, {NULL, NULL}};
  luaL_newmetatable(L, BL_OBSERVER_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
