/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_output.c: sim:output{file=, interval=, flush=, overwrite=}: the HDF5 output of a run,
 * with the provenance (program version, scenario text, parameters, seed) stored in it. */
#include "lua_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The scenario's text, for provenance; empty when run interactively. The text that ran (set by
 * the command, also when resuming) when there is one, else the file's. */
void lprovenance_scenario(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  if (lua_getfield(L, -1, "_script_text") == LUA_TSTRING) {
    lua_remove(L, -2);
    return;
  }
  lua_pop(L, 1);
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
void lprovenance_params(lua_State *L) {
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

/* bilayer resume: the checkpoint's step while the script is replayed up to it (1), else 0. */
int lresume_pending(lua_State *L, uint64_t *step) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_resume");
  lua_getfield(L, -2, "_resume_step");
  int pending = lua_isstring(L, -2);
  *step = pending ? (uint64_t)lua_tointeger(L, -1) : 0;
  lua_pop(L, 3);
  return pending;
}

void lresume_refused(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushboolean(L, 1), lua_setfield(L, -2, "_resume_refused");
  lua_pop(L, 1);
}

int lsim_output(lua_State *L) {
  lsim *ls = lsim_check(L, 1);
  bl_sim *sim = ls->sim;
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"file", "interval", "flush", "overwrite", NULL};
  lopt_only(L, 2, "sim:output", keys);
  if (lua_getfield(L, 2, "file") != LUA_TSTRING)
    return luaL_error(L, "sim:output: option 'file' must be a file name");
  const char *file = lua_tostring(L, -1);
  double interval = lopt_number(L, 2, "interval", 0.01), flush = lopt_number(L, 2, "flush", 10);
  bl_output *out;
  uint64_t resume_step;
  const int resuming = lresume_pending(L, &resume_step);
  FILE *probe = resuming ? fopen(file, "r") : NULL;
  if (probe) fclose(probe);
  if (resuming && !probe) { /* (a new file would hold the frames from the checkpoint on alone) */
    lresume_refused(L);
    lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
    lua_getfield(L, -1, "_resume_directory");
    const char *dir = lua_tostring(L, -1);
    char cwd[4096];
    if (!dir || !*dir || (getcwd(cwd, sizeof cwd) && !strcmp(cwd, dir)))
      return luaL_error(L, "resume: the output '%s' to continue is not here (other parameters?)",
                        file);
    return luaL_error(L,
                      "resume: the output '%s' to continue is not here: resume in the directory "
                      "the run was started in (%s)",
                      file, dir);
  }
  bl_status st = resuming ? bl_output_reopen(sim, file, resume_step, interval, flush, &out)
                          : bl_output_open(sim, file, lopt_boolean(L, 2, "overwrite", 0), interval,
                                           flush, &out);
  if (st != BL_OK) {
    if (resuming) lresume_refused(L);
    return lsim_fail(L, sim);
  }
  snprintf(ls->output_path, sizeof ls->output_path, "%s", file);
  lprovenance_scenario(L);
  bl_output_attr(out, "scenario", lua_tostring(L, -1));
  lprovenance_params(L);
  bl_output_attr(out, "command_line_parameters", lua_tostring(L, -1));
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_script");
  bl_output_attr(out, "scenario_file", lua_isstring(L, -1) ? lua_tostring(L, -1) : "");
  lua_pop(L, 4);
  /* on disk now: a run killed before its first timed flush still says what it ran */
  return bl_output_flush(out) == BL_OK ? 0 : lsim_fail(L, sim);
}
