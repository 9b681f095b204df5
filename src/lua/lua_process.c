/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_process.c: bilayer.spawn(args, {log=, env=}) and bilayer.wait(): independent runs of the bilayer
 * command side by side, so that a sweep's points use every core (lua/bilayer/sweep.lua). A
 * separate process per point keeps each point's output file, parameters and failure its own. */
#include "lua_util.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#ifndef BL_BINARY
#define BL_BINARY "bilayer"
#endif

/* The bilayer command: this process when it is the command, else the one built with the module
 * (stock lua5.4 loading build/bilayer.so). Sets *path to what to execute: /proc/self/exe when
 * this process is the command, so that every task of a sweep runs this very binary even when
 * build/bilayer is relinked or removed during the sweep (the kernel keeps the running file; its
 * name then reads "bilayer (deleted)"), and *name to the name the child sees as argv[0]. */
static void executable(char *buf, size_t len, const char **path, const char **name) {
  *path = *name = BL_BINARY;
  ssize_t n = readlink("/proc/self/exe", buf, len - 1);
  if (n <= 0) return;
  buf[n] = 0;
  static const char deleted[] = " (deleted)";
  size_t m = (size_t)n, d = sizeof deleted - 1;
  if (m > d && !strcmp(buf + m - d, deleted)) buf[m - d] = 0;
  const char *base = strrchr(buf, '/');
  if (base && !strcmp(base + 1, "bilayer")) *path = "/proc/self/exe", *name = buf;
}

/* The environment of a child: this one's, with the NAME=value strings of the table at idx added
 * (replacing a NAME already set). A userdatum on the stack owns the array; the strings are kept
 * by the table and by environ. */
static char **child_environment(lua_State *L, int idx) {
  size_t n = 0, added = 0;
  while (environ[n]) n++;
  lua_newtable(L); /* the NAME=value strings, kept alive here */
  int list = lua_gettop(L);
  for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
    if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TSTRING)
      luaL_error(L, "bilayer.spawn: env= must map names to strings");
    lua_pushfstring(L, "%s=%s", lua_tostring(L, -2), lua_tostring(L, -1));
    lua_rawseti(L, list, (lua_Integer)++added);
  }
  char **env = lua_newuserdatauv(L, (n + added + 1) * sizeof *env, 0);
  lua_rawseti(L, list, 0); /* the array lives as long as the strings */
  for (size_t j = 0; j < added; j++) {
    lua_rawgeti(L, list, (lua_Integer)j + 1);
    env[j] = (char *)lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  size_t m = added;
  for (size_t k = 0; k < n; k++) {
    int replaced = 0;
    for (size_t j = 0; j < added && !replaced; j++)
      replaced = !strncmp(environ[k], env[j], strcspn(env[j], "=") + 1);
    if (!replaced) env[m++] = environ[k];
  }
  env[m] = NULL;
  return env;
}

/* bilayer.spawn({"scenario", "x.lua", "c=0.2", ...}, {log = "x.log", append = false,
 * env = {NAME = "value"}}):
 * starts the bilayer command with these arguments (stdout and stderr into log when given,
 * appended to it with append=true, NAME=value added to its environment) and returns its process id. */
static int lbilayer_spawn(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_Integer n = luaL_len(L, 1);
  luaL_argcheck(L, n > 0 && n < 250, 1, "between 1 and 249 arguments expected");
  char exe[4096];
  const char *argv[256], *path;
  executable(exe, sizeof exe, &path, &argv[0]);
  for (lua_Integer k = 1; k <= n; k++) {
    lua_geti(L, 1, k);
    if (!lua_isstring(L, -1))
      return luaL_error(L, "bilayer.spawn: argument %d is not a string", (int)k);
    argv[k] = lua_tostring(L, -1); /* kept alive by the table */
    lua_pop(L, 1);
  }
  argv[n + 1] = NULL;
  char **env = environ;
  if (lua_istable(L, 2) && lua_getfield(L, 2, "env") == LUA_TTABLE) {
    env = child_environment(L, lua_gettop(L));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (lua_istable(L, 2) && lua_getfield(L, 2, "log") == LUA_TSTRING) {
    const char *log = lua_tostring(L, -1);
    lua_getfield(L, 2, "append"); /* a resumed task's log goes on after the first attempt's */
    int mode = lua_toboolean(L, -1) ? O_APPEND : O_TRUNC;
    lua_pop(L, 1);
    posix_spawn_file_actions_addopen(&actions, 1, log, O_WRONLY | O_CREAT | mode, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid;
  int err = posix_spawn(&pid, path, &actions, NULL, (char *const *)argv, env);
  posix_spawn_file_actions_destroy(&actions);
  if (err) return luaL_error(L, "bilayer.spawn: cannot run %s: %s", argv[0], strerror(err));
  lua_pushinteger(L, pid);
  return 1;
}

/* bilayer.wait(): waits for any child started by bilayer.spawn; returns its pid and exit status
 * (128 + signal when a signal ended it), or nil when none is left; nil, "interrupted" when
 * SIGINT or SIGTERM came while it waited (the sweep then stops its children: a wait that went
 * on would leave them running and the sweep deaf to the signal until one of them ends). */
static int lbilayer_wait(lua_State *L) {
  int status;
  pid_t pid;
  while ((pid = waitpid(-1, &status, 0)) < 0 && errno == EINTR)
    if (bl_interrupt_pending()) return lua_pushnil(L), lua_pushliteral(L, "interrupted"), 2;
  if (pid < 0) return lua_pushnil(L), 1;
  lua_pushinteger(L, pid);
  lua_pushinteger(L, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  return 2;
}

/* bilayer.kill(pid, "INT" | "TERM"): sends the signal to a process bilayer.spawn started (a
 * stopped sweep passes its signal on to its running tasks, which save their checkpoints).
 * Returns true, or nil and the reason. */
static int lbilayer_kill(lua_State *L) {
  lua_Integer pid = luaL_checkinteger(L, 1);
  static const char *const names[] = {"INT", "TERM", NULL};
  static const int sigs[] = {SIGINT, SIGTERM};
  int sig = sigs[luaL_checkoption(L, 2, "INT", names)];
  luaL_argcheck(L, pid > 0 && pid <= INT_MAX, 1, "a process id expected");
  if (kill((pid_t)pid, sig) != 0) return lua_pushnil(L), lua_pushstring(L, strerror(errno)), 2;
  lua_pushboolean(L, 1);
  return 1;
}

/* bilayer.executable(): the path of the bilayer command (the sweep writes it into job scripts,
 * which run on other nodes of a shared file system: the file's name, not /proc/self/exe). */
static int lbilayer_executable(lua_State *L) {
  char exe[4096];
  const char *path, *name;
  executable(exe, sizeof exe, &path, &name);
  lua_pushstring(L, name);
  return 1;
}

void lprocess_register(lua_State *L) {
  static const luaL_Reg fns[] = {{"spawn", lbilayer_spawn},
                                 {"wait", lbilayer_wait},
                                 {"kill", lbilayer_kill},
                                 {"executable", lbilayer_executable},
                                 {NULL, NULL}};
  luaL_setfuncs(L, fns, 0);
}
