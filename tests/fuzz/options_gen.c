/* SPDX-License-Identifier: GPL-3.0-or-later */
/* options_gen.c: the option-layer fuzzer's input language. Each input builds a small scene (a
 * few particles) and calls the Lua API with option tables whose keys and values the bytes pick:
 * a known key with a sensible value, a known key with a hostile value (wrong type, NaN, inf,
 * huge, negative, a string where a number goes, nested tables, tables whose __index raises or
 * answers differently each time, functions that raise, handles of the wrong kind) or an
 * unknown key. Runs are a few steps; the state is reused between inputs, so that a million
 * inputs take minutes, not hours. A Lua error is the expected outcome; a crash, a sanitizer
 * report or a hang is a bug. */
#include "options_gen.h"

#include "bilayer_observers.h"

#include <hdf5.h>
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <unistd.h>

int luaopen_bilayer(lua_State *L);

typedef struct {
  const uint8_t *d;
  size_t n, at;
} bytes;

static unsigned next(bytes *b) { return b->at < b->n ? b->d[b->at++] : 0; }

#define COUNT(table) (sizeof table / sizeof *table)
#define PICK(table) table[next(b) % COUNT(table)]

/* Values that no option should take without a clear error. */
static const char *const hostile[] = {"0",
                                      "-1",
                                      "0/0",
                                      "-(0/0)",
                                      "math.huge",
                                      "-math.huge",
                                      "1e308",
                                      "-1e308",
                                      "1e-308",
                                      "5e-324",
                                      "math.maxinteger",
                                      "math.mininteger",
                                      "2^63",
                                      "-2^63",
                                      "2^53 + 1",
                                      "-0.0",
                                      "0.5",
                                      "1e9",
                                      "'1e-3'",
                                      "'2'",
                                      "'abc'",
                                      "''",
                                      "'0x10'",
                                      "' 3 '",
                                      "string.rep('a', 300)",
                                      "true",
                                      "false",
                                      "{}",
                                      "{1, 2, 3}",
                                      "{{}}",
                                      "{0/0, 0, 0}",
                                      "{x = 1, y = 2, z = 3}",
                                      "{1, 2}",
                                      "{math.huge, 1, 1}",
                                      "{'a', 'b', 'c'}",
                                      "function() end",
                                      "function() return 0/0 end",
                                      "function() error('fn') end",
                                      "print",
                                      "sim",
                                      "sp[1]",
                                      "sp[2]",
                                      "plate",
                                      "obs[1]",
                                      "io.stdout",
                                      "coroutine.create(print)",
                                      "raising",
                                      "flipping",
                                      "proxy",
                                      "nil"};

typedef struct {
  const char *key;
  const char *good[4]; /* sensible values; NULL ends a shorter list */
} key_values;

#define KEYS(name, ...) static const key_values name[] = {__VA_ARGS__}
KEYS(k_new, {"dt", {"1e-5", "2e-5"}}, {"box", {"{0.01, 0.01}", "{0.006, 0.008}"}},
     {"gravity", {"9.81", "0"}}, {"seed", {"1", "7"}}, {"skin", {"2e-4", "0"}},
     {"threads", {"1"}}); /* 2 only from the hostile values: threads cost wall time */
KEYS(k_species, {"name", {"'a'", "'b'", "'c'"}}, {"mass", {"1e-4", "2e-5"}},
     {"radius", {"1e-3", "5e-4"}});
KEYS(k_contact, {"e", {"0.7", "0.5", "1"}}, {"tn", {"1e-3", "1e-4"}}, {"mu", {"0.5", "0"}},
     {"kt_kn", {"2/7", "0"}}, {"kn", {"1e3", "10"}}, {"gamma", {"0.1", "0"}}, {"kt", {"100", "0"}},
     {"clamp", {"true", "false"}}, {"match_dt", {"true", "false"}},
     {"model", {"'hertz'", "'linear'", "'nope'"}}, {"E", {"1e7", "1e9"}}, {"nu", {"0.3", "0.5"}});
KEYS(k_lattice, {"nx", {"2", "3", "1"}}, {"ny", {"2", "4"}}, {"packing", {"0.9", "0.5"}});
KEYS(k_scatter, {"count", {"2", "3", "0"}}, {"coverage", {"0.01", "0.05"}});
KEYS(k_run, {"steps", {"1", "2", "5", "0"}}, {"time", {"1e-5", "3e-5", "0"}}, {"every", {"1", "2"}},
     {"interval", {"1e-5", "2e-5"}},
     {"callback",
      {"function(s) end", "function(s) return false end", "function(s) s:particle(1).vz = 1 end",
       "function(s) s:close() end"}},
     {"progress", {"false", "true"}},
     {"checkpoint", {"{file = 'fz_o.ck.h5', interval = 1e-5}", "{file = 'fz_o.ck.h5'}", "{}"}},
     {"thermo", {"1e-5", "2e-5"}});
KEYS(k_observe, {"interval", {"1e-5", "0"}}, {"every", {"1", "2"}}, {"start", {"0", "1e-5"}},
     {"species", {"sp[1]", "sp[2]", "'a'"}}, {"partner", {"sp[2]", "sp[1]", "'plate'"}},
     {"bins", {"4", "1", "10"}}, {"range", {"5", "1e-3"}}, {"rmax", {"3e-3", "1e-3"}},
     {"frame", {"0", "1e-5"}}, {"particles", {"{1, 2}", "{1}", "{}"}}, {"max_events", {"10", "1"}},
     {"zmax", {"5e-3", "1e-3"}}, {"fit_lo", {"-4", "0"}}, {"fit_hi", {"-0.5", "1"}});
KEYS(k_output, {"file", {"'fz_o.h5'", "'fz_o2.h5'"}}, {"interval", {"1e-5", "1"}},
     {"flush", {"1e-9", "10"}}, {"overwrite", {"true", "true", "false"}});
KEYS(k_plate, {"gamma", {"2", "0"}}, {"frequency", {"50", "10"}}, {"amplitude", {"1e-4", "0"}},
     {"motion", {"function(t) return 0, 0 end", "function(t) return t, 1 end"}},
     {"ramp", {"1e-4", "0"}});
KEYS(k_ramp, {"gamma", {"3", "0"}}, {"frequency", {"60", "20"}}, {"amplitude", {"2e-4"}},
     {"time", {"1e-4", "0"}});
KEYS(k_guards, {"overlap", {"0.1", "0.5"}}, {"speed", {"10", "100"}}, {"height", {"1", "0.1"}},
     {"action", {"'stop'", "'warn'"}}, {"checkpoint", {"'fz_g.ck.h5'"}});
KEYS(k_table, {"name", {"'a'", "'b'"}}, {"values", {"{1, 2}", "{0.5}", "{}"}},
     {"text", {"{'x', 'y'}", "{'z'}"}});
KEYS(k_baseline, {"nx", {"2", "3"}}, {"ny", {"2", "3"}}, {"c", {"0.05", "0.2"}}, {"gamma", {"2"}},
     {"frequency", {"50"}}, {"mu", {"0.5"}}, {"e", {"0.7"}}, {"e_hh", {"0.5"}},
     {"mass_ratio", {"0.25"}}, {"dt", {"1e-5"}}, {"tn", {"1e-3"}}, {"seed", {"3"}},
     {"clamp", {"true"}}, {"threads", {"1"}}, {"skin", {"1e-4"}}, {"thread_min", {"0", "1000"}});

typedef struct {
  const key_values *keys;
  size_t n;
} key_set;

#define SET(k)                                                                                     \
  { k, COUNT(k) }
static const key_set sets[] = {SET(k_new),     SET(k_species), SET(k_contact), SET(k_lattice),
                               SET(k_scatter), SET(k_run),     SET(k_observe), SET(k_output),
                               SET(k_plate),   SET(k_ramp),    SET(k_guards),  SET(k_baseline),
                               SET(k_table)};
enum {
  O_NEW,
  O_SPECIES,
  O_CONTACT,
  O_LATTICE,
  O_SCATTER,
  O_RUN,
  O_OBSERVE,
  O_OUTPUT,
  O_PLATE,
  O_RAMP,
  O_GUARDS,
  O_BASELINE,
  O_TABLE
};

static const char *const unknown_keys[] = {"nope", "[1]", "[true]", "DT", "['']", "[2.5]"};
static const char *const species_args[] = {"sp[1]", "sp[2]", "'a'",      "'plate'", "'nope'", "7",
                                           "nil",   "sp[3]", "other_sp", "plate",   "{}"};
static const char *const observers[] = {"'energy'",
                                        "'velocity'",
                                        "'collisions'",
                                        "'first_collision'",
                                        "'trajectory'",
                                        "'correlation'",
                                        "'mixing'",
                                        "'height'",
                                        "'snapshot'",
                                        "'height_profile'",
                                        "'contacts'",
                                        "'power'",
                                        "'contact_list'",
                                        "'nope'",
                                        "function(s) end",
                                        "function() error('boom') end",
                                        "7",
                                        "nil"};
static const char *const indices[] = {
    "1", "2", "3", "0", "-1", "sim.n", "sim.n + 1", "0/0", "math.maxinteger", "1.5", "'1'", "nil"};
static const char *const fields[] = {"position", "velocity", "spin", "glued", "x",     "vz",
                                     "species",  "index",    "nope", "force", "torque"};

static void put(char *out, size_t cap, size_t *len, const char *s) {
  size_t k = strlen(s);
  if (*len + k + 1 >= cap) return;
  memcpy(out + *len, s, k + 1);
  *len += k;
}

/* A value for key kv: mostly a sensible one, else a hostile one. */
static const char *value(bytes *b, const key_values *kv) {
  unsigned r = next(b);
  if (r % 8 < 5) {
    int n = 0;
    while (n < 4 && kv->good[n]) n++;
    return kv->good[(r / 8) % n];
  }
  return PICK(hostile);
}

/* An option table of set s: up to 5 entries; once in a while a proxy that answers every key
 * through __index (lua_next sees no keys, so it passes the unknown-key check). */
static void options(bytes *b, int s, char *out, size_t cap, size_t *len) {
  const key_set *ks = &sets[s];
  unsigned shape = next(b);
  int proxy = shape % 16 == 0;
  /* not the full-size baseline unless asked: its nx and ny are also the proxy's own keys, since
   * options are read raw (a proxy's __index answers nothing) and a proxy alone built the 3004
   * particles of the default scene, whose correlation observer then took a tenth of a second */
  const char *size = s == O_BASELINE ? "nx = 3, ny = 4, " : "";
  put(out, cap, len, proxy ? "setmetatable({" : "{");
  put(out, cap, len, size);
  if (proxy) put(out, cap, len, "}, {__index = {");
  int n = 1 + (int)(shape / 16) % 5;
  for (int k = 0; k < n; k++) {
    unsigned r = next(b);
    if (r % 16 == 0) {
      put(out, cap, len, PICK(unknown_keys));
      put(out, cap, len, " = 1, ");
      continue;
    }
    const key_values *kv = &ks->keys[(r / 16) % ks->n];
    put(out, cap, len, kv->key), put(out, cap, len, " = ");
    put(out, cap, len, value(b, kv)), put(out, cap, len, ", ");
  }
  put(out, cap, len, proxy ? "}})" : "}");
}

/* One call: %O<c> an option table of set c ('a' + the enum), %p a species argument, %o an
 * observer type, %i an index, %h a hostile value, %f a particle field. */
static const char *const calls[] = {
    "sim = bilayer.new(%Oa); sp = {}",
    "sp[#sp + 1] = sim:species(%Ob)",
    "sim:contact(%p, %p, %Oc)",
    "sim:lattice(%p, %Od)",
    "sim:scatter(%p, %Oe)",
    "sim:run(%Of)",
    "sim:run(%Of)",
    "sim:run{steps = 2}",
    "obs[#obs + 1] = sim:observe(%o, %Og)",
    "obs[#obs + 1] = sim:observe(%o)",
    "sim:output(%Oh)",
    "plate = sim:plate(%Oi)",
    "plate:ramp(%Oj)",
    "sim:guards(%Ok)",
    "sim:guards()",
    "sim, sp[1], sp[2], plate = bilayer.baseline(%Ol)",
    "sim:add(%p, %h, %h)",
    "sim:add(%p, {0.002, 0.003, 0.002}, {%h, 0, 0})",
    "sim:particle(%i).%f = %h",
    "local _ = sim:particle(%i).%f",
    "sim:glue(%i)",
    "sim:unglue(%i)",
    "(%p):glue()",
    "(%p):unglue()",
    "local _ = (%p):count()",
    "sim:state(%p)",
    "sim:energy(%p)",
    "sim:law(%p, %p)",
    "sim:get_species(%h)",
    "sim:stats()",
    "plate.%f = %h",
    "plate.gamma = %h",
    "plate.frequency = %h",
    "plate.ramp_time = %h",
    "plate.motion = %h",
    "local _ = plate.gamma_now + plate.phase",
    "local o = obs[%i] or obs[1]; if o then o:result() end",
    "sim:checkpoint('fz_o.ck.h5')",
    "sim:checkpoint(%h)",
    "sim:restore('fz_o.ck.h5')",
    "sim:restore(%h)",
    "sim = bilayer.restore('fz_o.ck.h5'); sp = {sim:get_species('a'), sim:get_species('b')}",
    "bilayer.mean_height(sim, %p)",
    "bilayer.param('fz' .. %i, %h)",
    "bilayer.numbers(%h)",
    ("other = bilayer.new{dt = 1e-5, box = {0.01, 0.01}}; "
     "other_sp = other:species{name = 'a', mass = 1, radius = 1e-3}"),
    "sim:close()",
    "tostring(sim); tostring(%p); tostring(plate); local _ = sim.time + sim.step + sim.n",
    "sim[%h] = %h",
    "local _ = sim[%h]",
    "sim.methods = nil; local _ = sim.box",
    "local c = sim:contacts(); if c and c[1] then local _ = c[1].force end",
    "sim:power(); sim:coordination()",
    "local _ = sim:law(%p, %p, %h)",
    "local _ = plate.force + plate.power + plate.height + plate.velocity",
    "bilayer.write_table('fz_t.h5', {%Om, %Om}, {key = %h})",
    "local _ = sim.threads_used + sim.thread_min",
    "local o = obs[#obs]; if o then local r = o:result(); for k, v in pairs(r or {}) do local _ = "
    "k end end",
};

/* The scene every input starts from: two species, their contact laws, a few particles. */
static const char scene[] =
    "sp, obs = {}, {}\n"
    "sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}, seed = 5}\n"
    "sp[1] = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}\n"
    "sp[2] = sim:species{name = 'b', mass = 2e-5, radius = 1e-3}\n"
    "for _, p in ipairs{{sp[1], sp[1]}, {sp[1], sp[2]}, {sp[2], sp[2]}, {sp[1], 'plate'}, "
    "{sp[2], 'plate'}} do sim:contact(p[1], p[2], {e = 0.7, tn = 1e-3, mu = 0.5}) end\n"
    "plate = sim:plate{gamma = 2, frequency = 50}\n"
    "sim:lattice(sp[1], {nx = 2, ny = 2, packing = 0.9})\n"
    "sim:add(sp[2], {0.005, 0.005, 0.004}, {0.1, 0, 0})\n"
    "raising = setmetatable({}, {__index = function() error('index raises') end})\n"
    "local flip = 0\n"
    "flipping = setmetatable({}, {__index = function() flip = flip + 1; "
    "if flip % 2 == 0 then return 1 end end})\n"
    "proxy = setmetatable({}, {__index = function() return 1e-5 end})\n";

size_t bl_options_from_bytes(const uint8_t *data, size_t size, char *out, size_t cap) {
  bytes bb = {data, size, 0}, *b = &bb;
  size_t len = 0;
  put(out, cap, &len, scene);
  for (int k = 0; k < 24 && b->at < b->n && len + 1024 < cap; k++) {
    const char *t = PICK(calls);
    put(out, cap, &len, "pcall(function() ");
    for (; *t && len + 512 < cap; t++) {
      if (*t != '%') {
        out[len++] = *t, out[len] = 0;
        continue;
      }
      switch (*++t) {
      case 'O': options(b, *++t - 'a', out, cap, &len); break;
      case 'p': put(out, cap, &len, PICK(species_args)); break;
      case 'o': put(out, cap, &len, PICK(observers)); break;
      case 'i': put(out, cap, &len, PICK(indices)); break;
      case 'h': put(out, cap, &len, PICK(hostile)); break;
      case 'f': put(out, cap, &len, PICK(fields)); break;
      default: break;
      }
    }
    put(out, cap, &len, " end)\n");
  }
  return len;
}

/* A run that asks for millions of steps is stopped as Ctrl-C would stop it, after 2 ms of
 * CPU (SIGVTALRM: libFuzzer keeps SIGALRM for its timeouts). */
static void on_timer(int sig) {
  (void)sig;
  bl_interrupt();
}

static void set_timer(double every) {
  struct itimerval t = {{0, (suseconds_t)(1e6 * every)}, {0, (suseconds_t)(1e6 * every)}};
  setitimer(ITIMER_VIRTUAL, &t, NULL);
}

static void budget(lua_State *L, lua_Debug *ar) {
  (void)ar;
  luaL_error(L, "instruction budget spent");
}

static lua_State *state(void) {
  lua_State *L = luaL_newstate();
  if (!L) return NULL;
  /* HDF5 keeps freed blocks of any size for reuse: each file it opens allocates a metadata
   * cache of over half a megabyte, which the sanitizer's allocator would map afresh (and fault
   * in page by page) for every checkpoint and output an input writes or reads */
  H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
  luaL_openlibs(L);
  luaL_requiref(L, "bilayer", luaopen_bilayer, 1);
  lua_pop(L, 1);
  struct sigaction sa = {0};
  sa.sa_handler = on_timer;
  sa.sa_flags = SA_RESTART;
  sigaction(SIGVTALRM, &sa, NULL);
  return L;
}

/* One Lua state serves many inputs: each script runs with its own globals (an _ENV table
 * that reads through to the real ones), and a full collection afterwards closes what it made.
 * The state is made again every 1000 inputs, so that nothing a script left behind builds up. */
/* Runs the chunk on top of the stack with the globals at index env; 1 if it ran without error. */
static int run_in(lua_State *L, int env) {
  lua_pushvalue(L, env);
  lua_setupvalue(L, -2, 1);
  return lua_pcall(L, 0, 0, 0) == LUA_OK;
}

/* The scene every script starts with is compiled once per state (its parse was a twentieth of
 * an input's time) and run with each script's globals; the rest of the script after it. A
 * script that does not start with it (a reduced regression) is compiled whole. */
/* Every input runs in an empty folder, options_work/ under the current one: a checkpoint or
 * output an earlier input left would otherwise be restored or appended to by a later one, so
 * that an input's outcome (and its cost: a leftover checkpoint of the full-size scene was read
 * by every run that named it) depended on what ran before it. The current folder is given back
 * after each input (libFuzzer's and the replay's paths are relative to it). Returns the folder
 * to go back to, or -1 where the input runs where it is. */
static int enter_empty_folder(void) {
  const int back = open(".", O_RDONLY | O_DIRECTORY);
  if (back < 0) return -1;
  mkdir("options_work", 0755);
  if (chdir("options_work") != 0) return close(back), -1;
  DIR *d = opendir(".");
  for (struct dirent *e; d && (e = readdir(d));)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) unlink(e->d_name);
  if (d) closedir(d);
  return back;
}

static void leave_folder(int back) {
  if (back < 0) return;
  if (fchdir(back) != 0) abort(); /* the fuzzer's own paths would go wrong */
  close(back);
}

int bl_options_run(const char *script) {
  static lua_State *L;
  static int uses, scene_ref = LUA_NOREF;
  if (L && ++uses % 1000 == 0) lua_close(L), L = NULL;
  if (!L) {
    if (!(L = state())) return 0;
    scene_ref = luaL_loadbufferx(L, scene, sizeof scene - 1, "=options", "t") == LUA_OK
                    ? luaL_ref(L, LUA_REGISTRYINDEX)
                    : (lua_pop(L, 1), LUA_NOREF);
  }
  const int back = enter_empty_folder();
  lua_sethook(L, budget, LUA_MASKCOUNT, 300000);
  set_timer(0.002);
  lua_newtable(L); /* the script's globals */
  lua_createtable(L, 0, 1);
  lua_pushglobaltable(L);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  const int env = lua_gettop(L);
  const size_t ns = sizeof scene - 1;
  int ok = 1;
  if (scene_ref != LUA_NOREF && !strncmp(script, scene, ns)) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, scene_ref);
    ok = run_in(L, env);
    script += ns;
  }
  if (ok && luaL_loadbufferx(L, script, strlen(script), "=options", "t") == LUA_OK) run_in(L, env);
  lua_settop(L, 0);
  lua_gc(L, LUA_GCCOLLECT);
  set_timer(0);
  bl_interrupt_clear();
  leave_folder(back);
  return 0;
}
