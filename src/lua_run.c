/* lua_run.c: sim:run{time= | steps=, every= | interval=, callback=, progress=}: runs the engine
 * in chunks between callbacks, draws the progress line, and turns engine errors into Lua
 * errors at the script's line. */
#include "lua_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double wall_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Asks the Lua library whether every command-line parameter has been declared. */
static void check_params(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  if (lua_istable(L, -1) && lua_getfield(L, -1, "check_params") == LUA_TFUNCTION) {
    lua_call(L, 0, 0); /* raises the error itself, at the caller's line */
    lua_pop(L, 1);
    return;
  }
  lua_pop(L, lua_istable(L, -1) ? 2 : 1);
}

typedef struct {
  int on;
  double start, last;
  uint64_t step0, total;
} progress;

static void progress_draw(progress *p, bl_sim *sim, uint64_t done, int final) {
  double now = wall_now();
  if (!p->on || (!final && now - p->last < 0.5)) return;
  p->last = now;
  double rate = (now - p->start) > 0 ? done / (now - p->start) : 0;
  double eta = rate > 0 ? (p->total - done) / rate : 0;
  fprintf(stderr, "\r  t = %.4f s  step %llu/%llu  %.3g steps/s  ETA %02d:%02d:%02d  ",
          bl_sim_time(sim), (unsigned long long)done, (unsigned long long)p->total, rate,
          (int)(eta / 3600), (int)fmod(eta / 60, 60), (int)fmod(eta, 60));
  if (final) fprintf(stderr, "\r%78s\r", "");
  fflush(stderr);
}

static uint64_t steps_of(lua_State *L, bl_sim *sim, double t, const char *what) {
  if (!(t >= 0)) luaL_error(L, "sim:run: %s must be >= 0 (got %f)", what, t);
  double n = floor(t / bl_sim_dt(sim) + 0.5);
  if (n > 1e15) luaL_error(L, "sim:run: %s = %f s is too many steps", what, t);
  return (uint64_t)n;
}

/* Where an interrupted run without checkpoint= saves its state: SCENARIO.ck.h5 in the current
 * folder (bilayer.ck.h5 at the prompt). */
static const char *default_checkpoint(lua_State *L, char *buf, size_t len) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_script");
  const char *script = lua_tostring(L, -1);
  const char *base = script && *script ? script : "bilayer";
  if (strrchr(base, '/')) base = strrchr(base, '/') + 1;
  size_t n = strlen(base);
  if (n > 4 && !strcmp(base + n - 4, ".lua")) n -= 4;
  snprintf(buf, len, "%.*s.ck.h5", (int)n, base);
  lua_pop(L, 2);
  return buf;
}

/* Runs the callback; returns 0 when it asked to stop (returned false). */
static int callback(lua_State *L, int fn) {
  lua_pushvalue(L, fn);
  lua_pushvalue(L, 1);
  if (lua_pcall(L, 1, 1, 0) != LUA_OK) lua_error(L); /* keeps the callback's file:line */
  int stop = lua_isboolean(L, -1) && !lua_toboolean(L, -1);
  lua_pop(L, 1);
  return !stop;
}

/* Counts s as running until sim:run returns or raises (a to-be-closed value). */
static int running_end(lua_State *L) {
  (*(lsim **)lua_touserdata(L, 1))->running--;
  return 0;
}

static void running_begin(lua_State *L, lsim *s) {
  *(lsim **)lua_newuserdatauv(L, sizeof s, 0) = s; /* s lives: the sim is argument 1 */
  if (luaL_newmetatable(L, "bilayer.running"))
    lua_pushcfunction(L, running_end), lua_setfield(L, -2, "__close");
  lua_setmetatable(L, -2);
  s->running++;
  lua_toclose(L, -1);
}

int lsim_run(lua_State *L) {
  lsim *s = lsim_check(L, 1);
  bl_sim *sim = s->sim;
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"time", "steps", "every", "interval", "callback",
                                     "progress", "checkpoint", NULL};
  opt_only(L, 2, "sim:run", keys);
  check_params(L);
  if (opt_has(L, 2, "time") == opt_has(L, 2, "steps"))
    return luaL_error(L, "sim:run: give exactly one of time= (seconds) or steps=");
  lua_Integer nst = opt_integer(L, 2, "steps", 0);
  if (nst < 0) return luaL_error(L, "sim:run: steps must be >= 0");
  uint64_t total = opt_has(L, 2, "steps") ? (uint64_t)nst
                                          : steps_of(L, sim, opt_number(L, 2, "time", 0), "time");
  uint64_t every = 0;
  int fn = 0;
  if (lua_getfield(L, 2, "callback") != LUA_TNIL) {
    luaL_argexpected(L, lua_isfunction(L, -1), 2, "callback to be a function");
    fn = lua_gettop(L);
    if (opt_has(L, 2, "every")) {
      lua_Integer e = opt_integer(L, 2, "every", 0);
      if (e < 1) return luaL_error(L, "sim:run: every must be >= 1 step");
      every = (uint64_t)e;
    } else if (opt_has(L, 2, "interval")) {
      every = steps_of(L, sim, opt_number(L, 2, "interval", 0), "interval");
      if (every < 1) every = 1;
    } else {
      return luaL_error(L, "sim:run: a callback needs every= (steps) or interval= (seconds)");
    }
  }
  /* checkpoint = {file=, interval= (simulated seconds)}: periodic, and on an interrupt */
  const char *ck_file = NULL;
  uint64_t ck_every = 0;
  if (lua_getfield(L, 2, "checkpoint") != LUA_TNIL) {
    int t = lua_gettop(L);
    luaL_argexpected(L, lua_istable(L, t), 2, "checkpoint = {file=, interval=}");
    if (lua_getfield(L, t, "file") != LUA_TSTRING)
      return luaL_error(L, "sim:run: checkpoint needs file=");
    ck_file = lua_tostring(L, -1); /* stays on the stack, so stays alive */
    ck_every = steps_of(L, sim, opt_number(L, t, "interval", 60), "checkpoint interval");
    if (ck_every < 1) ck_every = 1;
  }
  uint64_t done = 0;
  /* bilayer resume: runs that ended before the checkpoint are skipped (the clock moves on), the
   * run during which it was written restores it and goes on from there */
  uint64_t resume_step;
  if (lresume_pending(L, &resume_step)) {
    uint64_t start = bl_sim_step(sim);
    if (resume_step < start) return luaL_error(L, "resume: the checkpoint is older than this run");
    if (start + total < resume_step) {
      bl_sim_skip_to(sim, start + total);
      lua_pushinteger(L, (lua_Integer)total);
      return 1;
    }
    lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
    lua_getfield(L, -1, "_resume");
    bl_sim_skip_to(sim, resume_step);
    if (bl_sim_resume(sim, lua_tostring(L, -1)) != BL_OK) return lsim_fail(L, sim);
    fprintf(stderr, "bilayer: resumed at t = %.6g s (step %llu) from %s\n", bl_sim_time(sim),
            (unsigned long long)bl_sim_step(sim), lua_tostring(L, -1));
    lua_pushnil(L), lua_setfield(L, -3, "_resume");
    lua_pop(L, 2);
    done = resume_step - start;
  }
  progress pr = {isatty(2) && opt_boolean(L, 2, "progress", 1), wall_now(), 0,
                 bl_sim_step(sim) - done, total};
  s->L = L;
  s->motion_err[0] = 0;
  running_begin(L, s);
  bl_interrupt_clear();
  while (done < total) {
    uint64_t chunk = total - done;
    if (every && chunk > every - done % every) chunk = every - done % every;
    if (ck_every && chunk > ck_every - done % ck_every) chunk = ck_every - done % ck_every;
    if (pr.on && chunk > 1000) chunk = 1000;
    uint64_t k = 0;
    bl_status st = bl_sim_run(sim, chunk, &k);
    done += k;
    if (st != BL_OK) {
      progress_draw(&pr, sim, done, 1);
      if (st == BL_INTERRUPTED) lua_sethook(L, NULL, 0, 0); /* the host's stop hook is moot */
      char default_ck[1100];
      if (st == BL_INTERRUPTED && !ck_file) ck_file = default_checkpoint(L, default_ck, sizeof default_ck);
      if (st == BL_INTERRUPTED && ck_file) { /* stopped between steps: save, then say so */
        char msg[512];
        snprintf(msg, sizeof msg, "%s", bl_sim_error(sim));
        if (bl_sim_checkpoint(sim, ck_file) == BL_OK)
          return luaL_error(L, "%s; state saved to %s (continue with: bilayer resume %s)", msg,
                            ck_file, ck_file);
        return luaL_error(L, "%s; saving %s failed: %s", msg, ck_file, bl_sim_error(sim));
      }
      if ((st == BL_EMOTION || st == BL_EOBSERVER) && s->motion_err[0])
        return luaL_error(L, "%s", s->motion_err);
      return lsim_fail(L, sim);
    }
    if (ck_every && done % ck_every == 0 && bl_sim_checkpoint(sim, ck_file) != BL_OK)
      return lsim_fail(L, sim);
    if (every && done % every == 0 && !callback(L, fn)) break;
    progress_draw(&pr, sim, done, 0);
  }
  progress_draw(&pr, sim, done, 1);
  bl_guards *g = bl_sim_guards(sim);
  if (g->warnings > s->warnings_seen) { /* guards set to warn: one line per run */
    lua_Debug ar;
    int line = lua_getstack(L, 1, &ar) && lua_getinfo(L, "Sl", &ar) ? ar.currentline : -1;
    fprintf(stderr, "bilayer: warning (%s:%d): %lu guard warning(s), the last %s\n",
            line >= 0 ? ar.short_src : "?", line, g->warnings - s->warnings_seen, g->message);
    s->warnings_seen = g->warnings;
  }
  lua_pushinteger(L, (lua_Integer)done);
  return 1;
}
