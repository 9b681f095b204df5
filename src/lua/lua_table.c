/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_table.c: bilayer.write_table(path, columns, attributes): a results table as HDF5 (the
 * I/O ring's bl_table_write), for bilayer sweep collect. Every buffer is a Lua userdatum, so a
 * bad argument raised halfway leaks nothing. */
#include "bilayer_io.h"
#include "lua_util.h"

#include <string.h>

/* A buffer of len bytes owned by the table at `keep`. */
static void *kept_buffer(lua_State *L, int keep, size_t len) {
  void *buf = lua_newuserdatauv(L, len ? len : 1, 0);
  lua_rawseti(L, keep, (lua_Integer)lua_rawlen(L, keep) + 1);
  return buf;
}

/* Fills c from the column table at idx ({name=, values={...}} or {name=, text={...}}), all of
 * them nrows long (nrows < 0: this column sets it). Strings stay alive in the argument. */
static void check_column(lua_State *L, int idx, int keep, int k, bl_table_column *c,
                         lua_Integer *nrows) {
  if (!lua_istable(L, idx)) luaL_error(L, "bilayer.write_table: column %d is not a table", k);
  if (lua_getfield(L, idx, "name") != LUA_TSTRING)
    luaL_error(L, "bilayer.write_table: column %d has no name", k);
  c->name = lua_tostring(L, -1);
  int text = lua_getfield(L, idx, "text") == LUA_TTABLE;
  if (!text && (lua_pop(L, 1), lua_getfield(L, idx, "values")) != LUA_TTABLE)
    luaL_error(L, "bilayer.write_table: column '%s' has neither values= nor text=", c->name);
  int list = lua_gettop(L);
  lua_Integer n = (lua_Integer)lua_rawlen(L, list);
  if (*nrows >= 0 && n != *nrows)
    luaL_error(L, "bilayer.write_table: column '%s' has %d rows, not %d", c->name, (int)n,
               (int)*nrows);
  *nrows = n;
  double *values = text ? NULL : kept_buffer(L, keep, (size_t)n * sizeof(double));
  const char **cells = text ? kept_buffer(L, keep, (size_t)n * sizeof(char *)) : NULL;
  for (lua_Integer r = 1; r <= n; r++) {
    int isnum = 1, type = lua_rawgeti(L, list, r);
    if (text && type == LUA_TSTRING)
      cells[r - 1] = lua_tostring(L, -1);
    else if (!text)
      values[r - 1] = lua_tonumberx(L, -1, &isnum);
    if ((text && type != LUA_TSTRING) || !isnum)
      luaL_error(L, "bilayer.write_table: column '%s', row %d: not a %s", c->name, (int)r,
                 text ? "string" : "number");
    lua_pop(L, 1);
  }
  c->values = values, c->text = cells;
}

/* bilayer.write_table(path, {{name=, values={...}} or {name=, text={...}}, ...}, {key=value}) */
static int lbilayer_write_table(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  if (!lua_isnoneornil(L, 3)) luaL_checktype(L, 3, LUA_TTABLE);
  lua_settop(L, 3);
  lua_newtable(L); /* 4: owns the buffers */
  int ncols = (int)lua_rawlen(L, 2);
  luaL_argcheck(L, ncols > 0, 2, "at least one column expected");
  bl_table_column *cols = kept_buffer(L, 4, (size_t)ncols * sizeof *cols);
  lua_Integer nrows = -1;
  for (int k = 1; k <= ncols; k++) {
    lua_rawgeti(L, 2, k);
    check_column(L, 5, 4, k, &cols[k - 1], &nrows);
    lua_settop(L, 4);
  }
  int nattrs = 0;
  if (lua_istable(L, 3))
    for (lua_pushnil(L); lua_next(L, 3); lua_pop(L, 1)) nattrs++;
  const char **attrs = kept_buffer(L, 4, (size_t)(2 * nattrs) * sizeof(char *));
  int k = 0;
  if (lua_istable(L, 3))
    for (lua_pushnil(L); lua_next(L, 3); lua_pop(L, 1)) {
      if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TSTRING)
        return luaL_error(L, "bilayer.write_table: attributes must be strings");
      attrs[k++] = lua_tostring(L, -2), attrs[k++] = lua_tostring(L, -1);
    }
  char err[1024] = "";
  if (bl_table_write(path, cols, ncols, (size_t)nrows, attrs, nattrs, err, sizeof err) != BL_OK)
    return luaL_error(L, "bilayer.write_table: %s", err);
  return 0;
}

void ltable_register(lua_State *L) {
  lua_pushcfunction(L, lbilayer_write_table);
  lua_setfield(L, -2, "write_table");
}
