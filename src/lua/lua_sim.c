/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_sim.c: the simulation seen from Lua: bilayer.new and the sim:... methods that build a
 * scene (sim:run is in lua_run.c, the plate in lua_plate.c). */
#include "lua_util.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* A new, empty simulation handle on the stack (its bl_sim is set by the caller). */
static lsim *lsim_push(lua_State *L) {
  lsim *s = lua_newuserdatauv(L, sizeof *s, 1);
  memset(s, 0, sizeof *s);
  s->motion_ref = LUA_NOREF;
  s->ramp_time = -1;
  luaL_setmetatable(L, BL_SIM_MT);
  lua_newtable(L); /* keeps function observers' state alive with the sim */
  lua_setiuservalue(L, -2, 1);
  return s;
}

/* bilayer.restore(path): the simulation saved by sim:checkpoint, ready to continue. */
static int lbilayer_restore(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  lsim *s = lsim_push(L);
  char err[512];
  if (bl_sim_restore(path, &s->sim, err, sizeof err) != BL_OK)
    return luaL_error(L, "bilayer.restore: %s", err);
  return 1;
}

/* sim:restore(path): the checkpoint's state into this simulation, which must hold the same
 * scene (species, particles, box, dt) and the same observers; their accumulators are loaded. */
static int lsim_restore(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  if (bl_sim_resume(sim, luaL_checkstring(L, 2)) != BL_OK)
    return luaL_error(L, "sim:restore: %s", bl_sim_error(sim));
  return 0;
}

/* sim:checkpoint(path). While bilayer resume replays the script up to its checkpoint, the runs
 * before it are skipped and the state is not the run's: nothing is written (the checkpoint
 * being resumed holds the later state; writing this one would overwrite it with the replay's). */
static int lsim_checkpoint(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  const char *path = luaL_checkstring(L, 2);
  uint64_t step;
  if (lresume_pending(L, &step)) return 0;
  if (bl_sim_checkpoint(sim, path) != BL_OK) return lsim_fail(L, sim);
  return 0;
}

/* seed=: a positive integer (GSL's mt19937 makes seed 0 an alias of 4357). */
static unsigned long check_seed(lua_State *L) {
  lua_Integer seed = 1;
  int ok = lua_getfield(L, 1, "seed") == LUA_TNIL;
  if (!ok) seed = lua_tointegerx(L, -1, &ok);
  if (!ok || seed <= 0)
    luaL_error(L, "bilayer.new: seed must be a positive integer (got %s)",
               luaL_tolstring(L, -1, NULL));
  lua_pop(L, 1);
  return (unsigned long)seed;
}

static int lbilayer_new(lua_State *L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  static const char *const keys[] = {"box",     "dt",         "gravity",    "seed", "skin",
                                     "threads", "thread_min", "sort_every", NULL};
  lopt_only(L, 1, "bilayer.new", keys);
  bl_config cfg = {0};
  cfg.dt = lopt_required(L, 1, "dt", "bilayer.new");
  cfg.gravity = lopt_number(L, 1, "gravity", 9.81);
  cfg.seed = check_seed(L);
  cfg.skin = lopt_number(L, 1, "skin", 0);
  if (lua_getfield(L, 1, "box") != LUA_TNIL) {
    if (!lua_istable(L, -1)) return luaL_error(L, "bilayer.new: box must be {lx, ly}");
    lua_geti(L, -1, 1), lua_geti(L, -2, 2);
    if (!lua_isnumber(L, -2) || !lua_isnumber(L, -1))
      return luaL_error(L, "bilayer.new: box must be {lx, ly} in metres");
    cfg.lx = lua_tonumber(L, -2), cfg.ly = lua_tonumber(L, -1);
    if (!(cfg.lx > 0 && cfg.ly > 0))
      return luaL_error(L, "bilayer.new: box lengths must be positive (got %f, %f)", cfg.lx,
                        cfg.ly);
    lua_pop(L, 2);
  }
  lua_pop(L, 1);
  lsim *s = lsim_push(L);
  char err[256];
  if (bl_sim_new(&cfg, &s->sim, err, sizeof err) != BL_OK)
    return luaL_error(L, "bilayer.new: %s", err);
  lua_Integer threads = lopt_integer(L, 1, "threads", 1);
  if (bl_sim_set_threads(s->sim, threads < 1 || threads > 256 ? -1 : (int)threads) != BL_OK)
    return luaL_error(L, "bilayer.new: %s", bl_sim_error(s->sim));
  lua_Integer per_thread = lopt_integer(L, 1, "thread_min", BL_THREAD_MIN);
  if (bl_sim_set_thread_min(
          s->sim, per_thread < 0 || per_thread > INT_MAX ? -1 : (long)per_thread) != BL_OK)
    return luaL_error(L, "bilayer.new: %s", bl_sim_error(s->sim));
  lua_Integer sort_every = lopt_integer(L, 1, "sort_every", BL_SORT_EVERY);
  if (bl_sim_set_sort_every(
          s->sim, sort_every < 0 || sort_every > INT_MAX ? -1 : (long)sort_every) != BL_OK)
    return luaL_error(L, "bilayer.new: %s", bl_sim_error(s->sim));
  /* what `bilayer resume` needs, saved with every checkpoint of this simulation */
  lprovenance_scenario(L);
  bl_sim_set_meta(s->sim, "scenario", lua_tostring(L, -1));
  lprovenance_params(L);
  bl_sim_set_meta(s->sim, "parameters", lua_tostring(L, -1));
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_getfield(L, -1, "_script");
  bl_sim_set_meta(s->sim, "scenario_file", lua_isstring(L, -1) ? lua_tostring(L, -1) : "");
  char cwd[4096]; /* (named by bilayer resume where the output is not found) */
  bl_sim_set_meta(s->sim, "directory", getcwd(cwd, sizeof cwd) ? cwd : "");
  lua_pop(L, 4);
  lview_auto(L, -1);
  return 1;
}

/* The simulation's end (its userdata collected, or closed): output and observers finished. */
static int lsim_gc(lua_State *L) {
  lsim *s = luaL_checkudata(L, 1, BL_SIM_MT);
  if (s->motion_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, s->motion_ref);
  s->motion_ref = LUA_NOREF;
  bl_sim_free(s->sim); /* closes an open output file, writing the observers' results */
  s->sim = NULL;
  return 0;
}

/* sim:close() (and <close>): refused from a callback of a running sim:run, whose step would
 * go on with the freed simulation. */
static int lsim_close(lua_State *L) {
  lsim *s = luaL_checkudata(L, 1, BL_SIM_MT);
  if (s->running)
    return luaL_error(L, "sim:close: the simulation is running (close it after sim:run)");
  return lsim_gc(L);
}

static int lsim_species(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"name", "mass", "radius", NULL};
  lopt_only(L, 2, "sim:species", keys);
  if (lua_getfield(L, 2, "name") != LUA_TSTRING)
    return luaL_error(L, "sim:species: option 'name' must be a string");
  const char *name = lua_tostring(L, -1);
  double m = lopt_required(L, 2, "mass", "sim:species"),
         r = lopt_required(L, 2, "radius", "sim:species");
  int idx;
  if (bl_species_add(sim, name, m, r, &idx) != BL_OK) return lsim_fail(L, sim);
  return lspecies_push(L, 1, idx);
}

/* sim:contact(a, b, {model = "linear" | "hertz", ...}): the options go to the model's law
 * (bl_contact_model), which checks them; booleans travel as 0 or 1. */
static int lsim_contact(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int a = lutil_check_species(L, 2, sim, 1), b = lutil_check_species(L, 3, sim, 1);
  luaL_checktype(L, 4, LUA_TTABLE);
  const char *model = "linear";
  if (lua_getfield(L, 4, "model") != LUA_TNIL) {
    if (!lua_isstring(L, -1)) return luaL_error(L, "sim:contact: option 'model' must be a string");
    model = lua_tostring(L, -1);
  }
  const char *const *keys = bl_contact_model_options(model);
  if (!keys) return luaL_error(L, "sim:contact: unknown model '%s' (known: linear, hertz)", model);
  const char *known[BL_LAW_OPTIONS_MAX + 2] = {"model"};
  int nkeys = 0;
  while (keys[nkeys] && nkeys < BL_LAW_OPTIONS_MAX) known[1 + nkeys] = keys[nkeys], nkeys++;
  known[1 + nkeys] = NULL;
  lopt_only(L, 4, "sim:contact", known);
  bl_law_option opts[BL_LAW_OPTIONS_MAX];
  int n = 0;
  for (int k = 0; k < nkeys; k++) {
    int type = lua_getfield(L, 4, keys[k]);
    if (type == LUA_TBOOLEAN)
      opts[n++] = (bl_law_option){keys[k], lua_toboolean(L, -1)};
    else if (type == LUA_TNUMBER)
      opts[n++] = (bl_law_option){keys[k], lua_tonumber(L, -1)};
    else if (type != LUA_TNIL)
      return luaL_error(L, "sim:contact: option '%s' must be a number", keys[k]);
    lua_pop(L, 1);
  }
  if (bl_contact_model(sim, a, b, model, opts, n) != BL_OK) return lsim_fail(L, sim);
  return 0;
}

static int lsim_lattice(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int s = lutil_check_species(L, 2, sim, 0);
  luaL_checktype(L, 3, LUA_TTABLE);
  static const char *const keys[] = {"nx", "ny", "packing", NULL};
  lopt_only(L, 3, "sim:lattice", keys);
  lua_Integer nx = lopt_integer(L, 3, "nx", 0), ny = lopt_integer(L, 3, "ny", 0);
  if (nx < 1 || ny < 1 || nx > 100000000 / ny) /* no nx * ny: it may overflow */
    return luaL_error(L, "sim:lattice: nx and ny must be positive, nx*ny <= 1e8");
  double eta = lopt_number(L, 3, "packing", 0.9);
  size_t before = bl_particle_count(sim);
  if (bl_sim_lattice(sim, s, (int)nx, (int)ny, eta) != BL_OK) return lsim_fail(L, sim);
  lua_pushinteger(L, (lua_Integer)(bl_particle_count(sim) - before));
  return 1;
}

static int lsim_scatter(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int s = lutil_check_species(L, 2, sim, 0);
  luaL_checktype(L, 3, LUA_TTABLE);
  static const char *const keys[] = {"count", "coverage", NULL};
  lopt_only(L, 3, "sim:scatter", keys);
  double lx, ly;
  bl_sim_box(sim, &lx, &ly);
  if (!(lx > 0)) return luaL_error(L, "sim:scatter: the box is not set (lattice first)");
  lua_Integer count;
  if (lopt_has(L, 3, "coverage")) {
    double c = lopt_number(L, 3, "coverage", 0);
    if (!(c >= 0 && c <= 10)) return luaL_error(L, "sim:scatter: coverage must be in [0, 10]");
    count = (lua_Integer)floor(c * bl_sim_close_packed(sim, s) + 0.5);
  } else {
    count = lopt_integer(L, 3, "count", -1);
    if (count < 0) return luaL_error(L, "sim:scatter: give count= or coverage=");
  }
  if (count > 100000000) return luaL_error(L, "sim:scatter: count %d exceeds 1e8", (int)count);
  if (bl_sim_scatter(sim, s, (size_t)count) != BL_OK) return lsim_fail(L, sim);
  lua_pushinteger(L, count);
  return 1;
}

static int lsim_add(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int s = lutil_check_species(L, 2, sim, 0);
  double r[3], v[3] = {0, 0, 0};
  lutil_check_vec3(L, 3, r, "sim:add: position");
  if (!lua_isnoneornil(L, 4)) lutil_check_vec3(L, 4, v, "sim:add: velocity");
  size_t i;
  if (bl_particle_add(sim, s, r, v, &i) != BL_OK) return lsim_fail(L, sim);
  lua_pushinteger(L, (lua_Integer)i + 1);
  return 1;
}

static size_t check_index(lua_State *L, int idx, bl_sim *sim) {
  lua_Integer i = luaL_checkinteger(L, idx);
  if (i < 1 || (size_t)i > bl_particle_count(sim))
    luaL_error(L, "no particle %d (the simulation has %d)", (int)i, (int)bl_particle_count(sim));
  return (size_t)i - 1;
}

static int lsim_particle(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  return lparticle_push(L, 1, check_index(L, 2, sim));
}

static int glue(lua_State *L, int on) {
  bl_sim *sim = lsim_sim(L, 1);
  if (bl_particle_glue(sim, check_index(L, 2, sim), on) != BL_OK) return lsim_fail(L, sim);
  return 0;
}
static int lsim_glue(lua_State *L) { return glue(L, 1); }
static int lsim_unglue(lua_State *L) { return glue(L, 0); }

static void set_number(lua_State *L, const char *key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

static int lsim_energy(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int s = lua_isnoneornil(L, 2) ? -1 : lutil_check_species(L, 2, sim, 0);
  bl_energy e;
  bl_sim_energy(sim, s, &e);
  lua_createtable(L, 0, 5);
  set_number(L, "kinetic", e.kinetic);
  set_number(L, "rotational", e.rotational);
  set_number(L, "potential", e.potential);
  set_number(L, "elastic", e.elastic);
  set_number(L, "total", e.kinetic + e.rotational + e.potential + e.elastic);
  return 1;
}

/* sim:positions([species]) -> x, y, z arrays (and vx, vy, vz with "velocities" as arg 3) */
static int lsim_state(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int s = lua_isnoneornil(L, 2) ? -1 : lutil_check_species(L, 2, sim, 0);
  for (int c = 0; c < 6; c++) lua_newtable(L);
  lua_Integer k = 0;
  for (size_t i = 0; i < bl_particle_count(sim); i++) {
    if (s >= 0 && bl_particle_species(sim, i) != s) continue;
    double r[3], v[3];
    bl_particle_get(sim, i, r, v, NULL);
    k++;
    for (int c = 0; c < 6; c++) {
      lua_pushnumber(L, c < 3 ? r[c] : v[c - 3]);
      lua_rawseti(L, -6 + c - 1, k);
    }
  }
  return 6;
}

/* sim:law(a, b [, v]) -> {model=, the law's fields..., tn=, e_n=} of a pair (b may be
 * "plate"): the fields as stored (linear: kn, gamma, kt, mu, clamp; hertz: E, nu, e, mu,
 * clamp), and the duration and restitution of a head-on collision at impact speed v (1 m/s). */
static int lsim_law(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int a = lutil_check_species(L, 2, sim, 1), b = lutil_check_species(L, 3, sim, 1);
  double v = luaL_optnumber(L, 4, 1);
  const char *model, *names[BL_LAW_OPTIONS_MAX];
  double values[BL_LAW_OPTIONS_MAX];
  int n = bl_contact_fields(sim, a, b, &model, names, values, BL_LAW_OPTIONS_MAX);
  if (n == 0) return luaL_error(L, "sim:law: no contact law for this pair");
  lua_createtable(L, 0, n + 3);
  lua_pushstring(L, model);
  lua_setfield(L, -2, "model");
  for (int k = 0; k < n && k < BL_LAW_OPTIONS_MAX; k++) {
    if (strcmp(names[k], "clamp") == 0 || strcmp(names[k], "match_dt") == 0)
      lua_pushboolean(L, values[k] != 0); /* the flags */
    else
      lua_pushnumber(L, values[k]);
    lua_setfield(L, -2, names[k]);
  }
  set_number(L, "tn", bl_contact_duration(sim, a, b, v));
  set_number(L, "e_n", bl_contact_restitution(sim, a, b, v));
  return 1;
}

/* sim:guards{overlap=, speed=, height=, action="stop"|"warn", checkpoint=} sets the guards and
 * returns them with the warnings so far ({..., warnings=, message=}); 0 turns a guard off. */
static int lsim_guards(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  bl_guards *g = bl_sim_guards(sim);
  if (!lua_isnoneornil(L, 2)) {
    luaL_checktype(L, 2, LUA_TTABLE);
    static const char *const keys[] = {"overlap", "speed", "height", "action", "checkpoint", NULL};
    lopt_only(L, 2, "sim:guards", keys);
    double o = lopt_number(L, 2, "overlap", g->overlap), v = lopt_number(L, 2, "speed", g->speed);
    double h = lopt_number(L, 2, "height", g->height);
    if (o < 0 || v < 0 || h < 0) return luaL_error(L, "sim:guards: limits must be >= 0 (0: off)");
    g->overlap = o, g->speed = v, g->height = h;
    if (lua_getfield(L, 2, "action") != LUA_TNIL) {
      const char *a = lua_tostring(L, -1);
      if (!a || (strcmp(a, "stop") && strcmp(a, "warn")))
        return luaL_error(L, "sim:guards: action must be \"stop\" or \"warn\"");
      g->warn = a[0] == 'w';
    }
    lua_pop(L, 1);
    if (lua_getfield(L, 2, "checkpoint") != LUA_TNIL) {
      if (!lua_isstring(L, -1)) return luaL_error(L, "sim:guards: checkpoint must be a file name");
      snprintf(g->checkpoint, sizeof g->checkpoint, "%s", lua_tostring(L, -1));
    }
    lua_pop(L, 1);
  }
  lua_createtable(L, 0, 7);
  set_number(L, "overlap", g->overlap), set_number(L, "speed", g->speed);
  set_number(L, "height", g->height), set_number(L, "warnings", (double)g->warnings);
  lua_pushstring(L, g->warn ? "warn" : "stop"), lua_setfield(L, -2, "action");
  lua_pushstring(L, g->checkpoint), lua_setfield(L, -2, "checkpoint");
  lua_pushstring(L, g->message), lua_setfield(L, -2, "message");
  return 1;
}

static int lsim_stats(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  bl_stats st;
  bl_sim_stats(sim, &st);
  lua_createtable(L, 0, 5);
  set_number(L, "rebuilds", (double)st.rebuilds);
  set_number(L, "sorts", (double)st.sorts);
  set_number(L, "pair_checks", (double)st.pair_checks);
  set_number(L, "list_pairs", (double)st.list_pairs);
  set_number(L, "threaded_steps", (double)st.threaded_steps);
  return 1;
}

static int lsim_get_species(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  return lspecies_push(L, 1, lutil_check_species(L, 2, sim, 0));
}

/* sim:all_species(): every species, in the order they were made. */
static int lsim_all_species(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  int n = bl_species_count(sim);
  lua_createtable(L, n, 0);
  for (int s = 0; s < n; s++) lspecies_push(L, 1, s), lua_rawseti(L, -2, s + 1);
  return 1;
}

static int lsim_index(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  const char *key = luaL_checkstring(L, 2);
  double lx, ly;
  bl_sim_box(sim, &lx, &ly);
  if (strcmp(key, "time") == 0)
    lua_pushnumber(L, bl_sim_time(sim));
  else if (strcmp(key, "step") == 0)
    lua_pushinteger(L, (lua_Integer)bl_sim_step(sim));
  else if (strcmp(key, "dt") == 0)
    lua_pushnumber(L, bl_sim_dt(sim));
  else if (strcmp(key, "n") == 0)
    lua_pushinteger(L, (lua_Integer)bl_particle_count(sim));
  else if (strcmp(key, "skin") == 0)
    lua_pushnumber(L, bl_sim_skin(sim));
  else if (strcmp(key, "threads") == 0)
    lua_pushinteger(L, bl_sim_threads(sim));
  else if (strcmp(key, "thread_min") == 0)
    lua_pushinteger(L, (lua_Integer)bl_sim_thread_min(sim));
  else if (strcmp(key, "sort_every") == 0)
    lua_pushinteger(L, (lua_Integer)bl_sim_sort_every(sim));
  else if (strcmp(key, "threads_used") == 0)
    lua_pushinteger(L, bl_sim_threads_used(sim));
  else if (strcmp(key, "box") == 0) {
    lua_createtable(L, 2, 0);
    lua_pushnumber(L, lx), lua_rawseti(L, -2, 1);
    lua_pushnumber(L, ly), lua_rawseti(L, -2, 2);
  } else if (strcmp(key, "plate_object") == 0)
    return lplate_push(L, 1);
  else {
    luaL_getmetatable(L, BL_SIM_MT);
    lua_getfield(L, -1, "methods");
    lua_getfield(L, -1, key);
  }
  return 1;
}

static int lsim_tostring(lua_State *L) {
  lsim *s = luaL_checkudata(L, 1, BL_SIM_MT);
  if (!s->sim) return lua_pushliteral(L, "bilayer.sim (closed)"), 1;
  lua_pushfstring(L, "bilayer.sim (%d particles, t = %f s)", (int)bl_particle_count(s->sim),
                  bl_sim_time(s->sim));
  return 1;
}

static const luaL_Reg methods[] = {{"species", lsim_species},
                                   {"contact", lsim_contact},
                                   {"lattice", lsim_lattice},
                                   {"scatter", lsim_scatter},
                                   {"add", lsim_add},
                                   {"particle", lsim_particle},
                                   {"glue", lsim_glue},
                                   {"unglue", lsim_unglue},
                                   {"run", lsim_run},
                                   {"energy", lsim_energy},
                                   {"contacts", lsim_contacts},
                                   {"power", lsim_power},
                                   {"coordination", lsim_coordination},
                                   {"state", lsim_state},
                                   {"observe", lsim_observe},
                                   {"output", lsim_output},
                                   {"view", lsim_view},
                                   {"close", lsim_close},
                                   {"law", lsim_law},
                                   {"checkpoint", lsim_checkpoint},
                                   {"restore", lsim_restore},
                                   {"guards", lsim_guards},
                                   {"stats", lsim_stats},
                                   {"get_species", lsim_get_species},
                                   {"all_species", lsim_all_species},
                                   {"plate", lsim_plate},
                                   {NULL, NULL}};

/* sim.x = v: the simulation's fields are read only (one message naming the field, where Lua
 * said "attempt to index a bilayer.sim value"). */
static int lsim_newindex(lua_State *L) {
  lsim_sim(L, 1);
  return luaL_error(L,
                    "sim.%s cannot be set: the simulation's fields are read only (methods set "
                    "things: sim:plate{}, sim:particle(i).velocity = ..., docs/api.md)",
                    luaL_checkstring(L, 2));
}

static const luaL_Reg meta[] = {
    {"__index", lsim_index}, {"__newindex", lsim_newindex}, {"__gc", lsim_gc},
    {"__close", lsim_close}, {"__tostring", lsim_tostring}, {NULL, NULL}};

/* bilayer.clock(): wall-clock seconds (monotonic), for timing runs; os.clock() counts the CPU
 * time of every thread. */
static int lbilayer_clock(lua_State *L) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  lua_pushnumber(L, ts.tv_sec + 1e-9 * ts.tv_nsec);
  return 1;
}

static const luaL_Reg module[] = {{"new", lbilayer_new},
                                  {"clock", lbilayer_clock},
                                  {"restore", lbilayer_restore},
                                  {"observer_types", lbilayer_observer_types},
                                  {NULL, NULL}};

int luaopen_bilayer_core(lua_State *L) {
  luaL_newmetatable(L, BL_SIM_MT);
  luaL_setfuncs(L, meta, 0);
  luaL_newlib(L, methods);
  lua_setfield(L, -2, "methods");
  lua_pop(L, 1);
  lspecies_register(L);
  lplate_register(L);
  lparticle_register(L);
  lobserver_register(L);
  luaL_newlib(L, module);
  lprocess_register(L);
  ltable_register(L);
  lua_pushliteral(L, BL_VERSION);
  lua_setfield(L, -2, "version");
  return 1;
}
