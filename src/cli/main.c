/* SPDX-License-Identifier: GPL-3.0-or-later */
/* main.c: the bilayer command: scenario runner, resume, export, help (the prompt is repl.c).
 * Modelled on lua.c: everything runs under lua_pcall, and SIGINT only sets the engine's
 * interrupt flag and a hook that stops Lua code at its next instruction. */
#include "bilayer_io.h"
#include "cli.h"
#include "lua_util.h"

#include <lualib.h>
#include <signal.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef BL_SCENARIO_DIR
#define BL_SCENARIO_DIR "scenarios"
#endif

enum { EXIT_ERROR = 1, EXIT_USAGE = 2, EXIT_INTERRUPTED = 130 };

volatile sig_atomic_t cli_signal, cli_reading;
static volatile sig_atomic_t got_signal; /* as cli_signal, but never cleared: the exit status */
static lua_State *running;               /* for the signal handler, as lua.c's globalL */

/* Raised at the next Lua instruction after a signal: stops code stuck in Lua (a loop at the
 * prompt, a callback that never returns), as the engine's flag stops sim:run. The message names
 * the line it stopped at. */
static void stop_hook(lua_State *L, lua_Debug *ar) {
  lua_sethook(L, NULL, 0, 0);
  const char *name = cli_signal == SIGTERM ? "SIGTERM" : "SIGINT";
  lua_Debug up;
  int found = lua_getinfo(L, "Sl", ar) && ar->currentline > 0;
  for (int level = 1; !found && lua_getstack(L, level, &up); level++) /* stopped in a C function */
    if (lua_getinfo(L, "Sl", &up) && up.currentline > 0) *ar = up, found = 1;
  if (found)
    lua_pushfstring(L, "%s:%d: interrupted (%s)", ar->short_src, ar->currentline, name);
  else
    lua_pushfstring(L, "interrupted (%s)", name);
  lua_error(L);
}

static void on_signal(int sig) {
  cli_signal = sig, got_signal = sig;
  if (cli_reading) return; /* the prompt's select() returns EINTR and drops the line */
  bl_interrupt();
  if (running) /* lua_sethook is the one Lua call that is safe here (see lua.c) */
    lua_sethook(running, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

static void usage(FILE *out) {
  fprintf(
      out,
      "usage: bilayer scenario FILE.lua [name=value ...]   run a scenario\n"
      "       bilayer -i [--view[=PORT]] [FILE.lua] [name=value ...]  interactive prompt\n"
      "       bilayer resume CHECKPOINT.h5 [name=value ...]   continue a checkpointed run\n"
      "       bilayer export FILE.h5 [OUT.dump] [--overwrite]  LAMMPS text dump (OVITO)\n"
      "       bilayer plot FILE.h5 [PREFIX]                  PNG + PDF figures here (gnuplot)\n"
      "       bilayer test [FILES|DIRS] [-j N] [--timeout S] [--junit FILE] [name=value ...]\n"
      "                                           run *_test.lua, each in its own process\n"
      "       bilayer sweep SWEEP.lua [--on local|slurm|parallel] [options]  run a study\n"
      "       bilayer sweep status DIR | collect DIR | task DIR ID...   (bilayer sweep --help)\n"
      "       bilayer --help | --version\n"
      "\n"
      "A relative scenario name that is not a file here is looked up in %s.\n"
      "name=value pairs set the scenario's parameters, declared in the script with\n"
      "param(\"name\", default); an undeclared name is an error. view=PORT (and -i\n"
      "--view, port 8080) serves a live view of the first simulation on 127.0.0.1.\n"
      "Exit status: 0 done, 1 error (one line on stderr), 2 usage, 130 interrupted.\n",
      BL_SCENARIO_DIR);
}

static int file_exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* FILE if it exists, else the shipped scenario of that relative name (paper/coverage.lua). */
static const char *resolve(const char *name, char *buf, size_t len) {
  if (file_exists(name) || name[0] == '/') return name;
  snprintf(buf, len, "%s/%s", BL_SCENARIO_DIR, name);
  if (file_exists(buf)) return buf;
  return name;
}

/* The chunk whose locals become globals (post-mortem, and after bilayer -i FILE). */
static const char *keep_source;

/* Copies the locals of the frame `ar` into globals and notes their names in bilayer._kept_locals. */
static void keep_locals(lua_State *L, lua_Debug *ar) {
  luaL_Buffer names;
  luaL_buffinit(L, &names);
  const char *name;
  int n = 0;
  for (int k = 1; (name = lua_getlocal(L, ar, k)) != NULL; k++) {
    if (name[0] == '(') { /* a temporary */
      lua_pop(L, 1);
      continue;
    }
    lua_setglobal(L, name);
    if (n++) luaL_addstring(&names, ", ");
    luaL_addstring(&names, name);
  }
  luaL_pushresult(&names);
  lua_getglobal(L, "bilayer");
  if (lua_istable(L, -1) && n) lua_pushvalue(L, -2), lua_setfield(L, -2, "_kept_locals");
  lua_pop(L, 2);
}

/* The frame of the kept chunk on the stack, from level `from` up; 1 if found. */
static int find_kept_frame(lua_State *L, int from, lua_Debug *ar) {
  for (int level = from; keep_source && lua_getstack(L, level, ar); level++)
    if (lua_getinfo(L, "S", ar) && strcmp(ar->what, "main") == 0 &&
        strcmp(ar->source, keep_source) == 0)
      return 1;
  return 0;
}

/* When the kept chunk returns, its locals are still alive: keep them. */
static void return_hook(lua_State *L, lua_Debug *ar) {
  if (ar->event != LUA_HOOKRET || !lua_getinfo(L, "S", ar)) return;
  if (strcmp(ar->what, "main") == 0 && keep_source && strcmp(ar->source, keep_source) == 0) {
    keep_locals(L, ar);
    keep_source = NULL;
    lua_sethook(L, NULL, 0, 0);
  }
}

/* Message handler: one line, the error as Lua reported it (file:line: message), or for an error
 * object that is not a string, what lua.c says. The kept chunk's locals are saved first. */
static int on_error(lua_State *L) {
  lua_Debug ar;
  if (find_kept_frame(L, 1, &ar)) keep_locals(L, &ar), keep_source = NULL;
  if (lua_isstring(L, 1)) return 1;
  if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
  for (int level = 1; lua_getstack(L, level, &ar); level++) /* where error() was called */
    if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0) {
      lua_pushfstring(L, "%s:%d: (error object is a %s value)", ar.short_src, ar.currentline,
                      luaL_typename(L, 1));
      return 1;
    }
  lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  return 1;
}

int cli_pcall(lua_State *L, int nargs, int nres) {
  int base = lua_gettop(L) - nargs;
  lua_pushcfunction(L, on_error);
  lua_insert(L, base);
  int st = lua_pcall(L, nargs, nres, base);
  lua_remove(L, base);
  if (st != LUA_OK) {
    fprintf(stderr, "bilayer: %s\n", lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  return st;
}

int cli_pcall_keeping_locals(lua_State *L, const char *source) {
  keep_source = source;
  lua_sethook(L, return_hook, LUA_MASKRET, 0);
  int st = cli_pcall(L, 0, 0);
  keep_source = NULL;
  if (lua_gethook(L) == return_hook) lua_sethook(L, NULL, 0, 0);
  return st;
}

/* view=PORT (and -i --view[=PORT]): bilayer._view, which the first simulation made reads
 * (src/lua/lua_view.c); not a parameter of the scenario, nor of its provenance. */
static int set_view(lua_State *L, const char *value) {
  char *end;
  long port = strtol(value, &end, 10);
  if (!*value || *end || port < 0 || port > 65535) {
    fprintf(stderr, "bilayer: view=%s: the view's port is 0 (any free one) to 65535\n", value);
    return 0;
  }
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushinteger(L, port);
  lua_setfield(L, -2, "_view");
  lua_pop(L, 1);
  return 1;
}

/* Where argv[k]'s name (len bytes) was given before it, among argv[from..k); -1: nowhere. */
static int given_before(char **argv, int from, int k, size_t len) {
  for (int q = from; q < k; q++)
    if (!strncmp(argv[q], argv[k], len) && argv[q][len] == '=') return q;
  return -1;
}

/* Puts name=value arguments into bilayer._params and the script's arg table. The first `saved`
 * (a checkpoint's, at bilayer resume) may be overridden by a later one; a name given twice
 * otherwise is refused (the later won silently). */
static int set_params(lua_State *L, int argc, char **argv, const char *script, int saved) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_newtable(L);
  for (int k = 0; k < argc; k++) {
    char *eq = strchr(argv[k], '=');
    if (!eq || eq == argv[k]) {
      fprintf(stderr, "bilayer: argument '%s' is not name=value\n", argv[k]);
      return 0;
    }
    if (!strncmp(argv[k], "view=", 5)) {
      if (!set_view(L, argv[k] + 5)) return 0;
      continue;
    }
    const size_t len = (size_t)(eq - argv[k]);
    const int before = given_before(argv, k < saved ? 0 : saved, k, len);
    if (before >= 0) {
      fprintf(stderr, "bilayer: parameter '%.*s' given twice (%s, then %s)\n", (int)len, argv[k],
              argv[before], argv[k]);
      return 0;
    }
    lua_pushlstring(L, argv[k], (size_t)(eq - argv[k]));
    lua_pushstring(L, eq + 1);
    lua_settable(L, -3);
  }
  lua_setfield(L, -2, "_params");
  lua_newtable(L); /* the names given after the saved ones: they win over a saved alias too */
  for (int k = saved; saved > 0 && k < argc; k++) {
    const char *eq = strchr(argv[k], '=');
    lua_pushlstring(L, argv[k], (size_t)(eq - argv[k]));
    lua_pushboolean(L, 1);
    lua_settable(L, -3);
  }
  lua_setfield(L, -2, "_param_overrides");
  lua_pushstring(L, script ? script : "");
  lua_setfield(L, -2, "_script");
  lua_pop(L, 1);
  lua_createtable(L, argc, 1);
  lua_pushstring(L, script ? script : "bilayer");
  lua_rawseti(L, -2, 0);
  for (int k = 0; k < argc; k++) lua_pushstring(L, argv[k]), lua_rawseti(L, -2, k + 1);
  lua_setglobal(L, "arg");
  return 1;
}

static int open_state(lua_State *L) {
  luaL_openlibs(L);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_bilayer);
  lua_setfield(L, -2, "bilayer");
  lua_pop(L, 1);
  lua_getglobal(L, "require");
  lua_pushliteral(L, "bilayer");
  if (cli_pcall(L, 1, 1) != LUA_OK) return 0;
  lua_pushliteral(L, BL_SCENARIO_DIR); /* where the sweep resolves a shipped scenario's name */
  lua_setfield(L, -2, "_scenario_dir");
  lua_getfield(L, -1, "param");
  lua_setglobal(L, "param");
  lua_setglobal(L, "bilayer");
  return 1;
}

/* A whole file as a malloc'ed string (NULL if unreadable). */
static char *read_text(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0, k;
  char *text = malloc(cap);
  while (text && (k = fread(text + n, 1, cap - n - 1, f)) > 0) {
    n += k;
    if (n + 1 == cap) {
      char *more = realloc(text, cap *= 2);
      if (!more) free(text);
      text = more;
    }
  }
  fclose(f);
  if (text) text[n] = 0, *len = n;
  return text;
}

/* Runs a scenario's text, named `path` in messages; the text is kept as the provenance that
 * outputs and checkpoints store (bilayer resume runs it again). */
static int interactive_run; /* bilayer -i FILE: keep the file's locals */

static int run_text(lua_State *L, const char *text, size_t len, const char *path) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushlstring(L, text, len);
  lua_setfield(L, -2, "_script_text");
  lua_pop(L, 1);
  char chunk[1100];
  snprintf(chunk, sizeof chunk, "@%s", path);
  if (luaL_loadbufferx(L, text, len, chunk, "t") !=
      LUA_OK) { /* text only: bytecode can crash Lua */
    const char *msg = lua_tostring(L, -1);
    int named = strstr(msg, path) != NULL; /* syntax errors already say file:line */
    fprintf(stderr, "bilayer: %s%s%s\n", named ? "" : path, named ? "" : ": ", msg);
    lua_pop(L, 1);
    return 0;
  }
  if ((interactive_run ? cli_pcall_keeping_locals(L, chunk) : cli_pcall(L, 0, 0)) != LUA_OK)
    return 0;
  /* bilayer._finish: the parameter check, then the summary a sweep asked for and the sweeps'
   * failures as this script's status (lua/bilayer/sweep.lua) */
  lua_getglobal(L, "bilayer");
  lua_getfield(L, -1, "_finish");
  lua_remove(L, -2);
  return cli_pcall(L, 0, 0) == LUA_OK;
}

static int run_file(lua_State *L, const char *path) {
  size_t len = 0;
  char *text = read_text(path, &len);
  if (!text) return fprintf(stderr, "bilayer: cannot read '%s'\n", path), 0;
  int ok = run_text(L, text, len, path);
  free(text);
  return ok;
}

/* A script stopped by a signal ends with 130 (its error line says where); one that caught the
 * interruption (pcall) and went on to its end ends as it ended, as in lua.c. */
static int exit_status(int ok) {
  if (ok) return EXIT_SUCCESS;
  return got_signal ? EXIT_INTERRUPTED : EXIT_ERROR;
}

/* bilayer export FILE.h5 [OUT] [--overwrite]: every frame of the file as a LAMMPS text dump;
 * --overwrite may come anywhere after `export`. */
static int export_command(int argc, char **argv) {
  const char *files[2] = {NULL, NULL};
  int nfiles = 0, overwrite = 0;
  for (int k = 2; k < argc; k++) {
    if (!strcmp(argv[k], "--overwrite"))
      overwrite = 1;
    else if (argv[k][0] == '-')
      return fprintf(stderr, "bilayer: export: unknown option '%s' (--overwrite is the one)\n",
                     argv[k]),
             EXIT_USAGE;
    else if (nfiles == 2)
      return fprintf(stderr,
                     "bilayer: export: one FILE.h5 and one OUT.dump at most (got '%s' too)\n",
                     argv[k]),
             EXIT_USAGE;
    else
      files[nfiles++] = argv[k];
  }
  if (!nfiles)
    return fprintf(stderr, "usage: bilayer export FILE.h5 [OUT.dump] [--overwrite]\n"), EXIT_USAGE;
  char out[4096], err[1024];
  size_t n = strlen(files[0]);
  if (n > 3 && !strcmp(files[0] + n - 3, ".h5")) n -= 3;
  if (files[1])
    snprintf(out, sizeof out, "%s", files[1]);
  else
    snprintf(out, sizeof out, "%.*s.dump", (int)n, files[0]);
  if (bl_output_export_lammps(files[0], out, overwrite, err, sizeof err) != BL_OK)
    return fprintf(stderr, "bilayer: export: %s\n", err), EXIT_ERROR;
  printf("wrote %s\n", out);
  return EXIT_SUCCESS;
}

static void install_signals(void) {
  struct sigaction sa = {0};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* A scenario ran to its end: its runs' checkpoints are marked finished (a resume of one would
 * run the rest again, to the same end, without a word). */
static void mark_finished(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  if (lua_getfield(L, -1, "_checkpoints") == LUA_TTABLE) {
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      lua_pop(L, 1);
      const char *path = lua_tostring(L, -1);
      if (bl_checkpoint_mark_finished(path) != BL_OK)
        fprintf(stderr, "bilayer: warning: could not mark the checkpoint '%s' finished\n", path);
    }
  }
  lua_pop(L, 2);
}

/* bilayer resume CHECKPOINT.h5 [name=value ...]: the checkpointed scenario runs again with its
 * parameters (those given here override them); its runs before the checkpoint are skipped, and
 * the one during which it was written restores the state and continues (lua_run.c). */
static int resume_command(lua_State *L, int argc, char **argv) {
  if (argc < 3)
    return fprintf(stderr, "usage: bilayer resume CHECKPOINT.h5 [name=value ...]\n"), EXIT_USAGE;
  const char *ck = argv[2];
  unsigned long long step = 0;
  FILE *probe = fopen(ck, "rb");
  if (!probe)
    return fprintf(stderr, "bilayer: resume: cannot open '%s': %s\n", ck, strerror(errno)),
           EXIT_ERROR;
  fclose(probe);
  char *text = bl_checkpoint_meta(ck, "scenario", &step);
  char *file = bl_checkpoint_meta(ck, "scenario_file", NULL);
  char *params = bl_checkpoint_meta(ck, "parameters", NULL);
  char *early = bl_checkpoint_meta(ck, "early_runs", NULL); /* (lua_run.c) */
  char *dir = bl_checkpoint_meta(ck, "directory", NULL);    /* (lua_output.c) */
  char *finished = bl_checkpoint_meta(ck, BL_CHECKPOINT_FINISHED, NULL);
  int status = EXIT_ERROR;
  char **args = NULL;
  if (!text || !*text) {
    fprintf(stderr,
            "bilayer: resume: '%s' is not a checkpoint with a scenario in it (written by "
            "`bilayer scenario`, format 2)\n",
            ck);
    goto done;
  }
  int n = 0;
  args = calloc((size_t)argc + strlen(params ? params : "") / 2 + 2, sizeof *args);
  if (!args) goto done;
  for (char *save = NULL, *line = params ? strtok_r(params, "\n", &save) : NULL; line;
       line = strtok_r(NULL, "\n", &save))
    args[n++] = line;
  const int saved = n;
  for (int k = 3; k < argc; k++) args[n++] = argv[k]; /* later ones win */
  if (!set_params(L, n, args, file && *file ? file : ck, saved)) {
    status = EXIT_USAGE;
    goto done;
  }
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushstring(L, ck);
  lua_setfield(L, -2, "_resume");
  lua_pushinteger(L, (lua_Integer)step);
  lua_setfield(L, -2, "_resume_step");
  lua_pushstring(L, early ? early : "");
  lua_setfield(L, -2, "_resume_early");
  lua_pushstring(L, dir ? dir : "");
  lua_setfield(L, -2, "_resume_directory");
  lua_pop(L, 1);
  fprintf(stderr, "bilayer: resuming %s from %s (step %llu)\n", file && *file ? file : "?", ck,
          step);
  int ok = run_text(L, text, strlen(text), file && *file ? file : ck);
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  /* the checkpoint never reached (a script that failed meanwhile did so on the replay's state:
   * this is why); a refusal has said why (lresume_refused) */
  lua_getfield(L, -1, "_resume_refused");
  if (!lua_toboolean(L, -1) && lua_getfield(L, -2, "_resume") != LUA_TNIL) {
    fprintf(stderr,
            "bilayer: resume: the scenario ended before reaching step %llu of the "
            "checkpoint (other parameters?)\n",
            step);
    ok = 0;
  }
  if (ok && finished) /* said, since resuming a finished run is likely a mistake */
    fprintf(stderr,
            "bilayer: resume: note: the run that wrote '%s' (at step %llu) had gone on to the "
            "end of %s before: its rest ran again, %s\n",
            ck, step, file && *file ? file : "its scenario",
            argc > 3 ? "with the parameters given here"
                     : "to the same end, rewriting its outputs' later frames with the same values");
  if (ok) mark_finished(L), bl_checkpoint_mark_finished(ck); /* (this one too, if not rewritten) */
  status = exit_status(ok);
done:
  free(args), free(text), free(file), free(params), free(early), free(dir), free(finished);
  return status;
}

/* bilayer sweep ...: the workflow of lua/bilayer/sweep.lua (bilayer._sweep_command), under
 * the same signal handling as a scenario; its result is the exit status. */
static int sweep_command(int argc, char **argv) {
  install_signals();
  lua_State *L = luaL_newstate();
  if (!L) return fprintf(stderr, "bilayer: out of memory\n"), EXIT_ERROR;
  running = L;
  int status = EXIT_ERROR;
  if (open_state(L)) {
    lua_getglobal(L, "bilayer");
    lua_getfield(L, -1, "_sweep_command");
    lua_remove(L, -2);
    for (int k = 2; k < argc; k++) lua_pushstring(L, argv[k]);
    if (cli_pcall(L, argc - 2, 1) == LUA_OK)
      status = (int)luaL_optinteger(L, -1, EXIT_SUCCESS);
    else
      status = exit_status(0);
  }
  lua_close(L);
  return status;
}

int main(int argc, char **argv) {
  if (argc < 2) return usage(stderr), EXIT_USAGE;
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) return usage(stdout), 0;
  if (!strcmp(argv[1], "--version")) return printf("bilayer %s\n", BL_VERSION), 0;
  if (!strcmp(argv[1], "export")) return export_command(argc, argv);
  if (!strcmp(argv[1], "plot")) return bl_plot_command(argc, argv);
  if (!strcmp(argv[1], "test")) return bl_test_command(argc, argv);
  if (!strcmp(argv[1], "sweep")) return sweep_command(argc, argv);
  int interactive = !strcmp(argv[1], "-i"), resuming = !strcmp(argv[1], "resume");
  if (resuming) {
    install_signals();
    lua_State *L = luaL_newstate();
    if (!L) return fprintf(stderr, "bilayer: out of memory\n"), EXIT_ERROR;
    running = L;
    if (!open_state(L)) return lua_close(L), EXIT_ERROR;
    int status = resume_command(L, argc, argv);
    lua_close(L);
    return status;
  }
  if (!interactive && strcmp(argv[1], "scenario"))
    return fprintf(stderr, "bilayer: unknown command '%s' (try --help)\n", argv[1]), EXIT_USAGE;
  const char *view = NULL; /* -i --view[=PORT]: a live view of the first simulation */
  for (int k = 2; interactive && k < argc; k++)
    if (!strcmp(argv[k], "--view") || !strncmp(argv[k], "--view=", 7)) {
      view = argv[k][6] ? argv[k] + 7 : "8080";
      memmove(argv + k, argv + k + 1, (size_t)(argc - k) * sizeof *argv); /* argv[argc] too */
      argc--;
      break;
    }
  const char *script = NULL;
  char buf[4096];
  int first_param = 2;
  if (argc > 2 && argv[2][0] == '-') /* (a misspelt --view) */
    return fprintf(stderr, "bilayer: unknown option '%s' (try --help)\n", argv[2]), EXIT_USAGE;
  if (argc > 2 && !strchr(argv[2], '='))
    script = resolve(argv[2], buf, sizeof buf), first_param = 3;
  if (!script && !interactive)
    return fprintf(stderr, "bilayer: scenario needs a FILE.lua\n"), EXIT_USAGE;
  if (script && !file_exists(script))
    return fprintf(stderr, "bilayer: cannot open scenario '%s': no such file here or in %s\n",
                   argv[2], BL_SCENARIO_DIR),
           EXIT_ERROR;
  install_signals();
  lua_State *L = luaL_newstate();
  if (!L) return fprintf(stderr, "bilayer: out of memory\n"), EXIT_ERROR;
  running = L;
  interactive_run = interactive;
  if (!open_state(L)) return lua_close(L), EXIT_ERROR;
  if (!set_params(L, argc - first_param, argv + first_param, script, 0) ||
      (view && !set_view(L, view)))
    return lua_close(L), EXIT_USAGE;
  int ok = 1;
  if (script) ok = run_file(L, script);
  if (ok && script && !interactive) mark_finished(L); /* (at the prompt it goes on) */
  int status = exit_status(ok);
  if (interactive) { /* after an error too: the objects are there to look at (post-mortem) */
    if (!ok) fprintf(stderr, "bilayer: the scenario stopped; its objects are at hand\n");
    got_signal = 0, cli_signal = 0;
    lua_sethook(L, NULL, 0, 0);
    bl_interrupt_clear();
    status = cli_repl(L);
  }
  lua_close(L);
  return status;
}
