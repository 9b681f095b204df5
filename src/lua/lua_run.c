/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_run.c: sim:run{time= | steps=, every= | interval=, callback=, progress=, thermo=,
 * checkpoint=}: runs the engine in chunks between callbacks, checkpoints and thermo lines, draws
 * the progress line, and turns engine errors and interruptions into Lua errors at the script's
 * line. */
#include "lua_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Wall seconds between the checkpoints of a scenario run that names none (README). */
#define DEFAULT_CHECKPOINT_WALL 30.0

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

/* A string field of the module table (NULL when absent); the module stays referenced by the
 * registry, so the string stays alive. */
static const char *module_string(lua_State *L, const char *key) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, key);
  const char *v = lua_tostring(L, -1);
  lua_pop(L, 2);
  return v;
}

static int module_flag(lua_State *L, const char *key) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, key);
  int on = lua_toboolean(L, -1);
  lua_pop(L, 2);
  return on;
}

/* What a run was asked to do. */
typedef struct {
  uint64_t total, every, ck_every, thermo_every;
  int fn;              /* stack index of the callback, 0 without */
  const char *ck_file; /* NULL: no checkpoint at all */
  double ck_wall;      /* wall seconds between checkpoints, 0: none */
  int progress;
} run_opts;

/* What a run has done so far. */
typedef struct {
  uint64_t done, ran; /* steps of this run (skipped ones of a resume included), steps integrated */
  double start, last_draw, last_ck;
  int shown;                  /* the progress line is on the terminal */
  uint64_t index, first_step; /* the sim's sim:run calls before this one; its first step */
} run_state;

static uint64_t steps_of(lua_State *L, bl_sim *sim, double t, const char *what) {
  if (!(t >= 0)) luaL_error(L, "sim:run: %s must be >= 0 (got %f)", what, t);
  double n = floor(t / bl_sim_dt(sim) + 0.5);
  if (n > 1e15) luaL_error(L, "sim:run: %s = %f s is too many steps", what, t);
  return (uint64_t)n;
}

/* ---- progress and thermo lines ---- */

static void progress_clear(run_state *rs) {
  if (!rs->shown) return;
  fprintf(stderr, "\r%78s\r", "");
  fflush(stderr);
  rs->shown = 0;
}

static void progress_draw(const run_opts *o, run_state *rs, bl_sim *sim) {
  double now = wall_now();
  if (!o->progress || now - rs->last_draw < 0.5) return;
  rs->last_draw = now;
  double rate = now > rs->start ? rs->ran / (now - rs->start) : 0;
  double eta = rate > 0 ? (o->total - rs->done) / rate : 0;
  fprintf(stderr, "\r  t = %.4f s  step %llu/%llu  %.3g steps/s  ETA %02d:%02d:%02d  ",
          bl_sim_time(sim), (unsigned long long)rs->done, (unsigned long long)o->total, rate,
          (int)(eta / 3600), (int)fmod(eta / 60, 60), (int)fmod(eta, 60));
  fflush(stderr);
  rs->shown = 1;
}

static void thermo_header(bl_sim *sim) {
  printf("%10s %12s %12s", "time(s)", "kinetic(J)", "elastic(J)");
  int n = bl_species_count(sim) < BL_THERMO_SPECIES ? bl_species_count(sim) : BL_THERMO_SPECIES;
  for (int s = 0; s < n; s++) {
    char t[64], z[64];
    snprintf(t, sizeof t, "T_%s(J)", bl_species_name(sim, s));
    snprintf(z, sizeof z, "z_%s(mm)", bl_species_name(sim, s));
    printf(" %12s %10s", t, z);
  }
  printf(" %9s %7s %9s\n", "contacts", "plate", "rebuilds");
}

static void thermo_line(bl_sim *sim) {
  bl_thermo t;
  bl_sim_thermo(sim, &t);
  printf("%10.4f %12.5e %12.5e", t.time, t.kinetic, t.elastic);
  for (int s = 0; s < t.nspecies; s++)
    printf(" %12.5e %10.4f", t.temperature[s], 1e3 * t.height[s]);
  printf(" %9zu %7zu %9llu\n", t.contacts, t.plate_contacts, (unsigned long long)t.rebuilds);
  fflush(stdout);
}

/* ---- options ---- */

/* Where a run's checkpoint goes when it names none: the file BILAYER_CHECKPOINT names (a
 * sweep's task: DIR/STEM.ck.h5, its own even where the scenario takes no output=), else next
 * to the output (NAME.h5 -> NAME.ck.h5), else SCENARIO.ck.h5 in the current folder,
 * bilayer.ck.h5 at the prompt. */
static const char *default_checkpoint(lua_State *L, const lsim *s, char *buf, size_t len) {
  const char *given = getenv("BILAYER_CHECKPOINT");
  if (given && *given) return snprintf(buf, len, "%s", given), buf;
  const char *base = s->output_path[0] ? s->output_path : module_string(L, "_script");
  if (!base || !*base) base = "bilayer";
  if (!s->output_path[0] && strrchr(base, '/')) base = strrchr(base, '/') + 1;
  size_t n = strlen(base);
  if (n > 4 && !strcmp(base + n - 4, ".lua"))
    n -= 4;
  else if (n > 3 && !strcmp(base + n - 3, ".h5"))
    n -= 3;
  snprintf(buf, len, "%.*s.ck.h5", (int)n, base);
  return buf;
}

static void parse_callback(lua_State *L, bl_sim *sim, run_opts *o) {
  if (lua_getfield(L, 2, "callback") == LUA_TNIL) {
    lua_pop(L, 1);
    if (lopt_has(L, 2, "every") || lopt_has(L, 2, "interval"))
      luaL_error(L, "sim:run: every= and interval= set how often the callback runs: give "
                    "callback= too");
    return;
  }
  if (!lua_isfunction(L, -1))
    luaL_error(L, "sim:run: callback must be a function (got %s)", luaL_typename(L, -1));
  o->fn = lua_gettop(L);
  if (lopt_has(L, 2, "every") && lopt_has(L, 2, "interval"))
    luaL_error(L, "sim:run: give every= (steps) or interval= (seconds), not both");
  if (lopt_has(L, 2, "every")) {
    lua_Integer e = lopt_integer(L, 2, "every", 0);
    if (e < 1) luaL_error(L, "sim:run: every must be >= 1 step");
    o->every = (uint64_t)e;
  } else if (lopt_has(L, 2, "interval")) {
    o->every = steps_of(L, sim, lopt_number(L, 2, "interval", 0), "interval");
    if (o->every < 1) o->every = 1;
  } else {
    luaL_error(L, "sim:run: a callback needs every= (steps) or interval= (seconds)");
  }
}

/* checkpoint = {file=, interval= (simulated s, default 60), wall= (wall s, default 30)} or
 * false; left out, a scenario run checkpoints every 30 s of wall time next to its output. */
static void parse_checkpoint(lua_State *L, lsim *s, run_opts *o, char *buf, size_t len) {
  int type = lua_getfield(L, 2, "checkpoint");
  if (type == LUA_TBOOLEAN && !lua_toboolean(L, -1)) return; /* checkpoint = false: none */
  if (type == LUA_TNIL) {
    o->ck_file = default_checkpoint(L, s, buf, len);
    const char *script = module_string(L, "_script");
    if (script && *script && !module_flag(L, "_interactive")) o->ck_wall = DEFAULT_CHECKPOINT_WALL;
    return;
  }
  int t = lua_gettop(L);
  if (type != LUA_TTABLE)
    luaL_error(L, "sim:run: checkpoint must be {file=, interval=, wall=} or false (got %s)",
               type == LUA_TBOOLEAN ? "true" : luaL_typename(L, -1));
  static const char *const keys[] = {"file", "interval", "wall", NULL};
  lopt_only(L, t, "sim:run checkpoint", keys);
  if (lua_getfield(L, t, "file") != LUA_TSTRING) luaL_error(L, "sim:run: checkpoint needs file=");
  o->ck_file = lua_tostring(L, -1); /* stays on the stack, so stays alive */
  o->ck_every = steps_of(L, s->sim, lopt_number(L, t, "interval", 60), "checkpoint interval");
  if (o->ck_every < 1) o->ck_every = 1;
  o->ck_wall = lopt_number(L, t, "wall", DEFAULT_CHECKPOINT_WALL);
  if (!(o->ck_wall >= 0)) luaL_error(L, "sim:run: checkpoint wall must be >= 0 s (0: none)");
}

static void parse_options(lua_State *L, lsim *s, run_opts *o, char *ckbuf, size_t cklen) {
  bl_sim *sim = s->sim;
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"time",     "steps",      "every",  "interval", "callback",
                                     "progress", "checkpoint", "thermo", NULL};
  lopt_only(L, 2, "sim:run", keys);
  if (lopt_has(L, 2, "time") == lopt_has(L, 2, "steps"))
    luaL_error(L, "sim:run: give exactly one of time= (seconds) or steps=");
  lua_Integer nst = lopt_integer(L, 2, "steps", 0);
  if (nst < 0) luaL_error(L, "sim:run: steps must be >= 0");
  o->total = lopt_has(L, 2, "steps") ? (uint64_t)nst
                                     : steps_of(L, sim, lopt_number(L, 2, "time", 0), "time");
  parse_callback(L, sim, o);
  parse_checkpoint(L, s, o, ckbuf, cklen);
  if (lopt_has(L, 2, "thermo")) {
    double th = lopt_number(L, 2, "thermo", 0);
    if (!(th > 0)) luaL_error(L, "sim:run: thermo must be > 0 s (got %f)", th);
    o->thermo_every = steps_of(L, sim, th, "thermo");
    if (o->thermo_every < 1) o->thermo_every = 1;
  }
  o->progress = isatty(2) && lopt_boolean(L, 2, "progress", 1);
}

/* ---- resume ---- */

/* The runs that ended before their last step (a callback returned false, an error or an
 * interrupt that the script caught), which a replay cannot know from the script: one line
 * "index start end" each (the sim's sim:run calls counted from 0, steps), in the checkpoints'
 * metadata "early_runs". */
#define EARLY_RUNS "early_runs"
static void note_early_end(lua_State *L, lsim *s, uint64_t index, uint64_t start, uint64_t end) {
  if (s->early_noted == index + 1) return; /* (the interrupt path noted it before its checkpoint) */
  s->early_noted = index + 1;
  bl_sim *sim = s->sim;
  const char *old = bl_sim_meta(sim, EARLY_RUNS);
  lua_pushfstring(L, "%s%I %I %I\n", old ? old : "", (lua_Integer)index, (lua_Integer)start,
                  (lua_Integer)end);
  if (bl_sim_set_meta(sim, EARLY_RUNS, lua_tostring(L, -1)) != BL_OK) lsim_fail(L, sim);
  lua_pop(L, 1);
}

/* Where the checkpoint's run `index` ended early: 1 and its start and end steps. */
static int early_end(lua_State *L, uint64_t index, uint64_t *start, uint64_t *end) {
  const char *log = module_string(L, "_resume_early");
  for (const char *line = log; line && *line;
       line = strchr(line, '\n') ? strchr(line, '\n') + 1 : "") {
    unsigned long long k, a, b;
    if (sscanf(line, "%llu %llu %llu", &k, &a, &b) == 3 && k == index)
      return *start = a, *end = b, 1;
  }
  return 0;
}

/* A periodic checkpoint falls on a step where the run's callback is due too (a wall-time one on
 * a multiple of 1000 steps: a callback's every= or interval= often is), and is written before
 * the callback runs: "callback_due" in its metadata says that the resumed run owes that step's
 * callback (a checkpoint written on an interrupt, by sim:checkpoint or a guard comes after it,
 * or from within it). */
#define CALLBACK_DUE "callback_due"
static int callback(lua_State *L, lsim *s, const run_opts *o);

/* bilayer resume: runs that ended before the checkpoint are skipped (the clock moves on to where
 * each ended: its last step, or where the checkpoint says it stopped early; returns 1), the run
 * during which it was written restores it and goes on from there. */
static int resume_pending_run(lua_State *L, lsim *s, const run_opts *o, run_state *rs) {
  bl_sim *sim = s->sim;
  uint64_t resume_step;
  if (!lresume_pending(L, &resume_step)) return 0;
  uint64_t start = bl_sim_step(sim), early_start, early_stop;
  if (resume_step < start) luaL_error(L, "resume: the checkpoint is older than this run");
  if (early_end(L, s->runs - 1, &early_start, &early_stop)) {
    if (early_start != start || early_stop > start + o->total || early_stop > resume_step)
      luaL_error(L,
                 "resume: this run starts at step %I, the checkpoint's run %I at step %I "
                 "(other parameters?)",
                 (lua_Integer)start, (lua_Integer)s->runs, (lua_Integer)early_start);
    bl_sim_skip_to(sim, early_stop);
    rs->done = early_stop - start;
    return 1;
  }
  if (start + o->total < resume_step) {
    bl_sim_skip_to(sim, start + o->total);
    rs->done = o->total;
    return 1;
  }
  const char *ck = module_string(L, "_resume");
  bl_sim_skip_to(sim, resume_step);
  const bl_status restored = bl_sim_resume(sim, ck);
  if (restored != BL_OK) {
    lresume_refused(L);
    luaL_error(L, "resume: %s%s", bl_sim_error(sim),
               restored == BL_EINVAL ? " (other parameters?)" : "");
  }
  char *due = bl_checkpoint_meta(ck, CALLBACK_DUE, NULL); /* (ck lives while _resume is set) */
  const int owed = due && !strcmp(due, "1");
  free(due);
  fprintf(stderr, "bilayer: resumed at t = %.6g s (step %llu) from %s\n", bl_sim_time(sim),
          (unsigned long long)bl_sim_step(sim), ck);
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushnil(L), lua_setfield(L, -2, "_resume");
  lua_pop(L, 1);
  rs->done = resume_step - start;
  /* the callback the run never stopped ran after writing the checkpoint; its false ends the
   * run here, as it did there */
  return owed && o->fn && !callback(L, s, o);
}

/* ---- interruption ---- */

/* A run stopped by a signal, between steps: save the state, then raise one error naming the
 * script's line (unless `msg`, what stopped it, already names one), the moment and how to go
 * on. */
static int interrupted(lua_State *L, lsim *s, const run_opts *o, const char *msg, int located) {
  char what[512], saved[1400] = "";
  snprintf(what, sizeof what, "%s", msg);
  lua_sethook(L, NULL, 0, 0); /* the host's stop hook is moot now */
  bl_sim *sim = s->sim;
  if (o->ck_file) {
    if (bl_sim_checkpoint(sim, o->ck_file) != BL_OK)
      snprintf(saved, sizeof saved, "; saving %s failed: %s", o->ck_file, bl_sim_error(sim));
    else if (module_flag(L, "_interactive"))
      snprintf(saved, sizeof saved,
               "; the simulation is intact (another sim:run continues it), "
               "and saved to %s (sim:restore(\"%s\") loads it into a simulation built the same "
               "way)",
               o->ck_file, o->ck_file);
    else
      snprintf(saved, sizeof saved, "; state saved to %s (continue with: bilayer resume %s)",
               o->ck_file, o->ck_file);
  }
  if (located) {
    lua_pushfstring(L, "%s%s", what, saved);
    return lua_error(L);
  }
  return luaL_error(L, "%s%s", what, saved);
}

/* Runs the callback; returns 0 when it asked to stop (returned false). An error inside it is
 * raised again with its own file:line; an interrupt inside it saves the state first. */
static int callback(lua_State *L, lsim *s, const run_opts *o) {
  lua_pushvalue(L, o->fn);
  lua_pushvalue(L, 1);
  if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
    if (!bl_interrupt_pending() || !lua_isstring(L, -1)) lua_error(L);
    char msg[512];
    snprintf(msg, sizeof msg, "%s, in the callback at t = %.6g s (step %llu)", lua_tostring(L, -1),
             bl_sim_time(s->sim), (unsigned long long)bl_sim_step(s->sim));
    return interrupted(L, s, o, msg, 1);
  }
  int stop = lua_isboolean(L, -1) && !lua_toboolean(L, -1);
  lua_pop(L, 1);
  return !stop;
}

/* ---- the loop ---- */

/* Steps to the next event of the run: callback, checkpoint, thermo line, progress or wall-clock
 * check, or the end. */
static uint64_t next_chunk(const run_opts *o, uint64_t done) {
  uint64_t chunk = o->total - done;
  const uint64_t period[] = {o->every, o->ck_every, o->thermo_every};
  for (int k = 0; k < 3; k++)
    if (period[k] && chunk > period[k] - done % period[k]) chunk = period[k] - done % period[k];
  if ((o->progress || o->ck_wall > 0) && chunk > 1000) chunk = 1000;
  return chunk;
}

/* The run's own checkpoints (periodic), listed in bilayer._checkpoints (path -> true): the
 * bilayer command marks them finished when the scenario has run to its end (main.c). */
static void note_checkpoint(lua_State *L, const char *path) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  if (lua_getfield(L, -1, "_checkpoints") != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "_checkpoints");
  }
  lua_pushboolean(L, 1);
  lua_setfield(L, -2, path);
  lua_pop(L, 2);
}

static int is_due(uint64_t period, uint64_t done) { return period && done % period == 0; }

/* A guard stopped the run between steps: the state is saved for inspection (the guard's
 * checkpoint=), then the guard's sentence is raised at the script's line. */
static void guard_stopped(lua_State *L, bl_sim *sim) {
  const char *path = bl_sim_guards(sim)->checkpoint;
  char msg[1024];
  snprintf(msg, sizeof msg, "%s", bl_sim_error(sim));
  if (!path[0]) luaL_error(L, "%s", msg);
  if (bl_sim_checkpoint(sim, path) == BL_OK) luaL_error(L, "%s; state saved to %s", msg, path);
  luaL_error(L, "%s; saving %s failed: %s", msg, path, bl_sim_error(sim));
}

static void run_loop(lua_State *L, lsim *s, const run_opts *o, run_state *rs) {
  bl_sim *sim = s->sim;
  if (o->thermo_every) thermo_header(sim), thermo_line(sim);
  while (rs->done < o->total) {
    uint64_t k = 0;
    bl_status st = bl_sim_run(sim, next_chunk(o, rs->done), &k);
    rs->done += k, rs->ran += k;
    if (st == BL_INTERRUPTED) {
      progress_clear(rs);
      /* the step it stopped after is complete: a callback due there runs, as it would have */
      if (o->fn && is_due(o->every, rs->done)) {
        lua_sethook(L, NULL, 0, 0); /* the signal's stop hook is for code stuck in Lua */
        bl_interrupt_clear();
        /* its false ends the run here: recorded before the checkpoint is written, so that a
         * resume ends it here too (running_end would note it only after) */
        if (!callback(L, s, o)) note_early_end(L, s, rs->index, rs->first_step, bl_sim_step(sim));
      }
      interrupted(L, s, o, bl_sim_error(sim), 0);
    }
    if (st != BL_OK) {
      progress_clear(rs);
      if ((st == BL_EMOTION || st == BL_EOBSERVER) && s->motion_err[0]) {
        if (!s->motion_err_placed) luaL_error(L, "%s", s->motion_err); /* (at sim:run's line) */
        lua_pushstring(L, s->motion_err); /* (an observer function's: one place, its own) */
        lua_error(L);
      }
      if (st == BL_EGUARD) guard_stopped(L, sim);
      lsim_fail(L, sim);
    }
    double now = wall_now();
    int wall_due = o->ck_wall > 0 && now - rs->last_ck >= o->ck_wall;
    if (o->ck_file && (is_due(o->ck_every, rs->done) || wall_due)) {
      /* written before this step's callback runs: a resume runs it (resume_pending_run) */
      const int due = o->fn && is_due(o->every, rs->done);
      if (due && bl_sim_set_meta(sim, CALLBACK_DUE, "1") != BL_OK) lsim_fail(L, sim);
      const bl_status written = bl_sim_checkpoint(sim, o->ck_file);
      if (due) bl_sim_set_meta(sim, CALLBACK_DUE, "0"); /* (other checkpoints: none pending) */
      if (written != BL_OK) lsim_fail(L, sim);
      note_checkpoint(L, o->ck_file);
      rs->last_ck = now;
    }
    if (is_due(o->thermo_every, rs->done)) progress_clear(rs), thermo_line(sim);
    if (o->fn && is_due(o->every, rs->done)) {
      progress_clear(rs); /* what the callback prints starts on a clean line */
      if (!callback(L, s, o)) break;
    }
    progress_draw(o, rs, sim);
  }
  progress_clear(rs);
}

/* Guards set to warn: one line per run, at the script's line. */
static void report_warnings(lua_State *L, lsim *s) {
  bl_guards *g = bl_sim_guards(s->sim);
  if (g->warnings <= s->warnings_seen) return;
  lua_Debug ar;
  int line = lua_getstack(L, 1, &ar) && lua_getinfo(L, "Sl", &ar) ? ar.currentline : -1;
  fprintf(stderr, "bilayer: warning (%s:%d): %lu guard warning(s), the last %s\n",
          line >= 0 ? ar.short_src : "?", line, g->warnings - s->warnings_seen, g->message);
  s->warnings_seen = g->warnings;
}

/* Counts s as running until sim:run returns or raises (a to-be-closed value): sim:close from a
 * callback is refused meanwhile (lsim_close); and notes a run that ended before its last step
 * (note_early_end). */
typedef struct {
  lsim *s;
  uint64_t index, start, total;
} running_run;
static int running_end(lua_State *L) {
  running_run *r = lua_touserdata(L, 1);
  r->s->running--;
  const uint64_t now = r->s->sim ? bl_sim_step(r->s->sim) : 0;
  if (r->s->sim && now < r->start + r->total) note_early_end(L, r->s, r->index, r->start, now);
  return 0;
}

static void running_begin(lua_State *L, lsim *s, uint64_t total) {
  running_run *r = lua_newuserdatauv(L, sizeof *r, 0); /* s lives: the sim is argument 1 */
  *r = (running_run){s, s->runs++, bl_sim_step(s->sim), total};
  if (luaL_newmetatable(L, "bilayer.running"))
    lua_pushcfunction(L, running_end), lua_setfield(L, -2, "__close");
  lua_setmetatable(L, -2);
  s->running++;
  lua_toclose(L, -1);
}

/* Returns the steps of the run (skipped ones of a resume included) and the steps integrated. */
int lsim_run(lua_State *L) {
  lsim *s = lsim_check(L, 1);
  run_opts o = {0};
  char ckbuf[1100];
  parse_options(L, s, &o, ckbuf, sizeof ckbuf);
  check_params(L);
  double now = wall_now();
  run_state rs = {
      .start = now, .last_ck = now, .index = s->runs, .first_step = bl_sim_step(s->sim)};
  s->L = L;
  s->motion_err[0] = 0;
  running_begin(L, s, o.total);
  bl_interrupt_clear();
  if (!resume_pending_run(L, s, &o, &rs)) run_loop(L, s, &o, &rs);
  report_warnings(L, s);
  lua_pushinteger(L, (lua_Integer)rs.done);
  lua_pushinteger(L, (lua_Integer)rs.ran);
  return 2;
}
