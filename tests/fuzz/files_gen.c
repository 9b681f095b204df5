/* SPDX-License-Identifier: GPL-3.0-or-later */
/* files_gen.c: the file-reader fuzzer's input and its readers. An input is an HDF5 file (a
 * real checkpoint or output file, truncated, bit-flipped or spliced by libFuzzer): it is
 * written to fz_in.h5 in the current folder (a tmpfs one when fuzzing) and handed in-process to
 * everything that reads such a file: the checkpoint's metadata (`bilayer resume`),
 * bilayer.restore and sim:restore into the scene that wrote it (each then runs a few steps),
 * `bilayer export` and the readers of `bilayer plot` (plot.c itself, drawing to /dev/null).
 * A clear error is the expected outcome; a crash, a sanitizer report, an allocation beyond
 * libFuzzer's limit or a leaked HDF5 identifier is a bug. */
#include "files_gen.h"

#include "bilayer_io.h"

#include <hdf5.h>
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

/* plot.c's drawing functions are static: the harness compiles them in, so that they read the
 * input as `bilayer plot` would, without gnuplot */
#include "../../src/cli/plot.c"

int luaopen_bilayer(lua_State *L);

/* The scene that writes the seeds; restoring into it reaches the observers' state. */
static const char scene[] =
    "function scene()\n"
    "  local sim = bilayer.new{dt = 1e-5, box = {0.01, 0.01}, seed = 3}\n"
    "  local a = sim:species{name = 'a', mass = 1e-4, radius = 1e-3}\n"
    "  local b = sim:species{name = 'b', mass = 2e-5, radius = 1e-3}\n"
    "  for _, p in ipairs{{a, a}, {a, b}, {b, b}, {a, 'plate'}, {b, 'plate'}} do\n"
    "    sim:contact(p[1], p[2], {e = 0.7, tn = 1e-3, mu = 0.5}) end\n"
    "  sim:plate{gamma = 2, frequency = 50}\n"
    "  sim:lattice(a, {nx = 3, ny = 4, packing = 0.9})\n"
    "  sim:add(b, {0.001, 0.001, 0.0032}, {0.1, 0, -0.2})\n"
    "  sim:add(b, {0.002, 0.002, 0.006}, {-0.1, 0.1, 0})\n"
    "  sim:observe('energy', {interval = 1e-5})\n"
    "  sim:observe('velocity', {species = b, interval = 1e-5, bins = 8})\n"
    "  sim:observe('collisions', {species = a, partner = b})\n"
    "  sim:observe('first_collision', {species = b, partner = a})\n"
    "  sim:observe('trajectory', {particles = {13}})\n"
    "  sim:observe('correlation', {species = a, rmax = 1.5e-3, bins = 4, interval = 1e-5})\n"
    "  sim:observe('mixing', {species = a, partner = b, interval = 1e-5})\n"
    "  return sim\n"
    "end\n"
    "function seeds(ck, out)\n"
    "  local sim = scene()\n"
    "  sim:output{file = out, interval = 5e-5, overwrite = true}\n"
    "  sim:run{steps = 30}\n"
    "  sim:checkpoint(ck)\n"
    "  sim:close()\n"
    "end\n"
    "function resume(path)\n"
    "  local sim = scene()\n"
    "  local ok, err = pcall(sim.restore, sim, path)\n"
    "  if os.getenv('BL_FUZZ_VERBOSE') then print('restore', ok, err) end\n"
    "  if ok then pcall(sim.run, sim, {steps = 3}) end\n"
    "  sim:close()\n"
    "end\n";

static lua_State *state(void) {
  static lua_State *L;
  if (L) return L;
  L = luaL_newstate();
  luaL_openlibs(L);
  luaL_requiref(L, "bilayer", luaopen_bilayer, 1);
  lua_pop(L, 1);
  if (luaL_loadbufferx(L, scene, strlen(scene), "=files", "t") != LUA_OK || lua_pcall(L, 0, 0, 0))
    fprintf(stderr, "files_gen: %s\n", lua_tostring(L, -1)), lua_pop(L, 1);
  return L;
}

static int call(const char *fn, const char *a, const char *b) {
  lua_State *L = state();
  lua_getglobal(L, fn);
  lua_pushstring(L, a), lua_pushstring(L, b);
  int ok = lua_pcall(L, 2, 0, 0) == LUA_OK;
  if (!ok) fprintf(stderr, "files_gen: %s\n", lua_tostring(L, -1)), lua_pop(L, 1);
  lua_gc(L, LUA_GCCOLLECT);
  return ok;
}

int bl_files_seeds(const char *checkpoint, const char *output) {
  return call("seeds", checkpoint, output);
}

/* What `bilayer resume` reads before it runs the scenario again. */
static void meta(const char *path) {
  static const char *const keys[] = {"scenario", "scenario_file", "parameters"};
  for (int k = 0; k < 3; k++) {
    unsigned long long step = 0;
    free(bl_checkpoint_meta(path, keys[k], &step));
  }
}

static void restore(const char *path) {
  bl_sim *sim;
  char err[512];
  if (bl_sim_restore(path, &sim, err, sizeof err) == BL_OK) {
    uint64_t done;
    bl_sim_run(sim, 3, &done);
    bl_sim_free(sim);
  }
}

/* bilayer plot's reading of one file, as bl_plot_command does it, gnuplot's input discarded. */
static void plot(const char *path) {
  char groups[64][64];
  int ng = bl_h5_list(path, "/observables", groups, 64);
  if (ng < 0) return;
  plotter p = {path, "fz_plot", fopen("/dev/null", "w"), 0, NULL, NULL, 0, ""};
  if (!p.gp) return;
  draw_all(&p, groups, ng);
  char *two[2] = {(char *)path, (char *)path}, param[80];
  swept_parameter(two, 2, param, sizeof param);
  fclose(p.gp);
}

/* Every HDF5 identifier a reader left open is a leak (and would keep the file open for the
 * next input): reported, then closed. */
static int leaked(void) {
  ssize_t n = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
  if (n <= 0) return 0;
  fprintf(stderr, "files_gen: %zd HDF5 identifier(s) left open\n", n);
  H5close(); /* closes them all; the library opens again on the next call */
  return 1;
}

int bl_files_run(const uint8_t *data, size_t size) {
  static const char *const path = "fz_in.h5";
  FILE *f = fopen(path, "wb");
  if (!f) return 0;
  fwrite(data, 1, size, f);
  fclose(f);
  state();
  meta(path);
  restore(path);
  call("resume", path, "");
  char err[512];
  bl_output_export_lammps(path, "fz_out.dump", 1, err, sizeof err);
  plot(path);
  return leaked();
}
