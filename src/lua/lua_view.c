/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_view.c: sim:view{port=, fps=}, the live view in the browser (src/view/), and the view the
 * command line asks for (view=PORT, -i --view), opened on the first simulation made. */
#include "lua_util.h"

#include <stdio.h>

static int push_url(lua_State *L, const bl_view *v) {
  lua_pushfstring(L, "http://127.0.0.1:%d/", bl_view_port(v));
  return 1;
}

static int open_view(lua_State *L, bl_sim *sim, lua_Integer port, double fps) {
  if (port < 0 || port > 65535)
    return luaL_error(L, "sim:view: port must be 0 (any free one) to 65535 (got %I)", port);
  bl_view *old = bl_sim_view(sim), *v;
  if (old) bl_view_close(old); /* at the prompt, a second call moves the view */
  if (bl_view_open(sim, (int)port, fps, &v) != BL_OK) return lsim_fail(L, sim);
  fprintf(stderr, "bilayer: live view at http://127.0.0.1:%d/ (view-only, this machine only)\n",
          bl_view_port(v));
  return push_url(L, v);
}

/* sim:view{port = 8080, fps = 10} -> its URL; sim:view(false) closes it; sim:view() -> the URL
 * of the open one, or nil. */
int lsim_view(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  if (lua_isnoneornil(L, 2)) {
    bl_view *v = bl_sim_view(sim);
    return v ? push_url(L, v) : (lua_pushnil(L), 1);
  }
  if (lua_isboolean(L, 2) && !lua_toboolean(L, 2)) {
    bl_view *v = bl_sim_view(sim);
    if (v) bl_view_close(v);
    return 0;
  }
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"port", "fps", NULL};
  lopt_only(L, 2, "sim:view", keys);
  return open_view(L, sim, lopt_integer(L, 2, "port", 8080), lopt_number(L, 2, "fps", 10));
}

/* bilayer._view (set by `view=PORT` or `-i --view`): the first simulation made gets the view. */
void lview_auto(lua_State *L, int sim_idx) {
  sim_idx = lua_absindex(L, sim_idx);
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  int wanted = lua_getfield(L, -1, "_view") == LUA_TNUMBER;
  lua_Integer port = lua_tointeger(L, -1);
  lua_pop(L, 1);
  if (wanted) {
    lua_pushnil(L);
    lua_setfield(L, -2, "_view");
  }
  lua_pop(L, 1);
  if (wanted) {
    open_view(L, lsim_sim(L, sim_idx), port, 10);
    lua_pop(L, 1);
  }
}
