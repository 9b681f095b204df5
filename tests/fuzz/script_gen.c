/* SPDX-License-Identifier: GPL-3.0-or-later */
/* script_gen.c: the fuzzer's input language. Each input byte picks an API call of the Lua
 * interface, or an argument for one, from tables of valid, edge and hostile values (0, negative,
 * NaN, infinities, huge counts, wrong types, unknown species). A crash, a sanitizer report or a
 * hang on any script is a bug; a Lua error is the expected outcome of a bad call. */
#include "script_gen.h"

#include "bilayer_observers.h"

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/time.h>
#include <unistd.h>

int luaopen_bilayer(lua_State *L);

typedef struct {
  const uint8_t *d;
  size_t n, at;
} bytes;

static unsigned next(bytes *b) { return b->at < b->n ? b->d[b->at++] : 0; }

static const char *const numbers[] = {"0",
                                      "1",
                                      "-1",
                                      "0.5",
                                      "1e-3",
                                      "1e-5",
                                      "1.5e-3",
                                      "92.5e-6",
                                      "2",
                                      "50",
                                      "0.2",
                                      "0.7",
                                      "1e300",
                                      "-1e300",
                                      "0/0",
                                      "math.huge",
                                      "-math.huge",
                                      "1e-300",
                                      "math.maxinteger",
                                      "math.mininteger",
                                      "3",
                                      "1e9",
                                      "'str'",
                                      "nil",
                                      "{}",
                                      "true",
                                      "2.5e-4",
                                      "0.9",
                                      "-0.5",
                                      "10"};
static const char *const integers[] = {"0",   "1", "2",   "3",    "5",   "10",  "-1", "1e9",
                                       "100", "7", "0/0", "2^53", "'x'", "nil", "4",  "20"};
static const char *const strings[] = {
    "'a'",     "'heavy'", "''",  "'plate'", "string.rep('x', 300)",
    "'light'", "1",       "nil", "'stop'",  "'warn'"};
static const char *const species[] = {"sp[1]", "sp[2]", "'plate'", "'nope'",
                                      "7",     "nil",   "sp[3]",   "sp[1]"};
static const char *const observers[] = {"'energy'",
                                        "'velocity'",
                                        "'collisions'",
                                        "'first_collision'",
                                        "'trajectory'",
                                        "'correlation'",
                                        "'mixing'",
                                        "'snapshot'",
                                        "'nope'",
                                        "function() end",
                                        "function() error('boom') end",
                                        "7"};

#define PICK(table) table[next(b) % (sizeof table / sizeof *table)]

/* One call; %N in the template: N = n number, i integer, s string, p species, o observer name. */
static const char *const calls[] = {
    "sim = bilayer.new{dt = %n, seed = %i, gravity = %n, box = {%n, %n}, skin = %n, threads = %i}",
    "sim = bilayer.new{dt = 1e-5, box = {0.03, 0.03}}",
    "sp[#sp + 1] = sim:species{name = %s, mass = %n, radius = %n}",
    "sp[#sp + 1] = sim:species{name = 'h' .. #sp, mass = 92.5e-6, radius = 1.5e-3}",
    "sim:contact(%p, %p, {e = %n, tn = %n, mu = %n, kt_kn = %n, clamp = %n})",
    "sim:contact(%p, %p, {e = 0.7, tn = 1e-3, mu = 0.5})",
    "sim:contact(%p, %p, {kn = %n, gamma = %n, kt = %n, mu = %n})",
    "plate = sim:plate{gamma = %n, frequency = %n}",
    "plate = sim:plate{amplitude = %n, frequency = %n}",
    "sim:lattice(%p, {nx = %i, ny = %i, packing = %n})",
    "sim:scatter(%p, {coverage = %n})",
    "sim:scatter(%p, {count = %i})",
    "sim:add(%p, {%n, %n, %n}, {%n, %n, %n})",
    "sim:add(%p, {0.01, 0.01, 0.005}, {%n, 0, 0})",
    "sim:run{steps = %i}",
    "sim:run{time = %n}",
    "sim:run{steps = %i, every = %i, callback = function(s) return %n end}",
    "sim:run{steps = 50, interval = %n, callback = function(s) s:particle(1).velocity = {%n, 0, 0} "
    "end}",
    "obs[#obs + 1] = sim:observe(%o, {species = %p, partner = %p, interval = %n, start = %n})",
    "obs[#obs + 1] = sim:observe(%o, {species = %p, bins = %i, range = %n, frame = %n})",
    "obs[#obs + 1] = sim:observe('trajectory', {particles = {%i, %i}})",
    "obs[#obs + 1] = sim:observe('correlation', {species = %p, rmax = %n, bins = %i})",
    "local o = obs[%i] or obs[1]; if o then o:result() end",
    "local p = sim:particle(%i); p.velocity = {%n, %n, %n}",
    "local p = sim:particle(%i); p.position = {%n, %n, %n}",
    "local p = sim:particle(%i); p.glued = %n",
    "local p = sim:particle(%i); p.spin = {%n, %n, %n}",
    "sim:glue(%i)",
    "sim:unglue(%i)",
    "(%p):glue()",
    "(%p):unglue()",
    "sim:state(%p)",
    "sim:energy(%p)",
    "sim:stats()",
    "sim:law(%p, %p)",
    "sim:guards{overlap = %n, speed = %n, height = %n, action = %s}",
    "sim:checkpoint('fz.ck.h5')",
    "sim = bilayer.restore('fz.ck.h5'); sp = {sim:get_species('h0'), sim:get_species('h1')}",
    "sim:output{file = 'fz.h5', interval = %n, flush = %n, overwrite = true}",
    "plate.gamma = %n",
    "plate.frequency = %n",
    "plate:ramp{gamma = %n, frequency = %n, time = %n}",
    "plate.ramp_time = %n",
    "sim:plate{motion = function(t) return %n, %n end}",
    "sim:close()",
    "sim, sp[1], sp[2], plate = bilayer.baseline{nx = %i, ny = %i, c = %n, mu = %n, e = %n}",
    "sim, sp[1], sp[2], plate = bilayer.baseline{nx = 6, ny = 6, c = 0.2}",
    "tostring(sim); tostring(%p); local _ = sim.time + sim.step + sim.n",
    "sim.dt = %n",
    "collectgarbage()",
};

size_t bl_script_from_bytes(const uint8_t *data, size_t size, char *out, size_t cap) {
  bytes bb = {data, size, 0}, *b = &bb;
  size_t len = (size_t)snprintf(out, cap, "sp, obs = {}, {}\n");
  for (int k = 0; k < 48 && b->at < b->n && len + 512 < cap; k++) {
    const char *t = PICK(calls);
    len += (size_t)snprintf(out + len, cap - len, "pcall(function() ");
    for (; *t && len + 256 < cap; t++) {
      if (*t != '%') {
        out[len++] = *t;
        continue;
      }
      const char *v = "nil";
      switch (*++t) {
      case 'n': v = PICK(numbers); break;
      case 'i': v = PICK(integers); break;
      case 's': v = PICK(strings); break;
      case 'p': v = PICK(species); break;
      case 'o': v = PICK(observers); break;
      default: break;
      }
      len += (size_t)snprintf(out + len, cap - len, "%s", v);
    }
    len += (size_t)snprintf(out + len, cap - len, " end)\n");
  }
  out[len < cap ? len : cap - 1] = 0;
  return len;
}

/* A long sim:run is stopped as Ctrl-C would stop it: a script may ask for 1e14 steps. The
 * timer is the process's CPU-time one (SIGVTALRM): libFuzzer keeps SIGALRM for its timeouts. */
static void on_timer(int sig) {
  (void)sig;
  bl_interrupt(); /* every 0.25 s of CPU: sim:run clears the flag when it starts */
}

static void set_timer(double first, double every) {
  struct itimerval t = {{(time_t)every, (suseconds_t)(1e6 * (every - (time_t)every))},
                        {(time_t)first, (suseconds_t)(1e6 * (first - (time_t)first))}};
  setitimer(ITIMER_VIRTUAL, &t, NULL);
}

static void budget(lua_State *L, lua_Debug *ar) {
  (void)ar;
  luaL_error(L, "instruction budget spent");
}

int bl_script_run(const char *script) {
  lua_State *L = luaL_newstate();
  if (!L) return 0;
  luaL_openlibs(L);
  luaL_requiref(L, "bilayer", luaopen_bilayer, 1);
  lua_getfield(L, -1, "param");
  lua_setglobal(L, "param");
  lua_pop(L, 1);
  lua_sethook(L, budget, LUA_MASKCOUNT, 2000000);
  struct sigaction sa = {0};
  sa.sa_handler = on_timer;
  sa.sa_flags = SA_RESTART;
  sigaction(SIGVTALRM, &sa, NULL);
  set_timer(0.5, 0.25);
  if (luaL_loadbufferx(L, script, strlen(script), "=fuzz", "t") == LUA_OK) lua_pcall(L, 0, 0, 0);
  set_timer(0, 0);
  lua_close(L);
  return 0;
}
