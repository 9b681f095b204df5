/* main.c: the bilayer command: scenario runner, interactive prompt, help. Modelled on lua.c:
 * everything runs under lua_pcall, and SIGINT only sets the engine's interrupt flag. */
#include "bilayer.h"
#include "lua_util.h"

int bl_plot_command(int argc, char **argv);

#include <lualib.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef BL_SCENARIO_DIR
#define BL_SCENARIO_DIR "scenarios"
#endif

enum { EXIT_ERROR = 1, EXIT_USAGE = 2, EXIT_INTERRUPTED = 130 };

static volatile sig_atomic_t got_signal;
static lua_State *running; /* for the signal handler, as lua.c's globalL */

/* Raised at the next Lua instruction after a signal: stops scripts stuck in Lua code (a
 * callback that never returns), as the engine's flag stops sim:run. */
static void stop_hook(lua_State *L, lua_Debug *ar) {
  (void)ar;
  lua_sethook(L, NULL, 0, 0);
  luaL_error(L, "interrupted by signal %d", (int)got_signal);
}

static void on_signal(int sig) {
  got_signal = sig;
  bl_interrupt();
  if (running) /* lua_sethook is the one Lua call that is safe here (see lua.c) */
    lua_sethook(running, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

static void usage(FILE *out) {
  fprintf(out,
          "usage: bilayer scenario FILE.lua [name=value ...]   run a scenario\n"
          "       bilayer -i [FILE.lua] [name=value ...]       interactive prompt (after FILE)\n"
          "       bilayer resume CHECKPOINT.h5 [name=value ...]   continue a checkpointed run\n"
          "       bilayer export FILE.h5 [OUT.dump] [--overwrite]  LAMMPS text dump (OVITO)\n"
          "       bilayer plot FILE.h5 [PREFIX]                  PNG figures with gnuplot\n"
          "       bilayer --help | --version\n"
          "\n"
          "A relative scenario name that is not a file here is looked up in %s.\n"
          "name=value pairs set the scenario's parameters, declared in the script with\n"
          "param(\"name\", default); an undeclared name is an error.\n"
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

/* Message handler: one line, the error as Lua reported it (file:line: message). */
static int on_error(lua_State *L) {
  if (!lua_isstring(L, 1)) {
    luaL_tolstring(L, 1, NULL);
  }
  return 1;
}

static int pcall_report(lua_State *L, int nargs, int nres) {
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

/* Puts name=value arguments into bilayer._params and the script's arg table. */
static int set_params(lua_State *L, int argc, char **argv, const char *script) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_newtable(L);
  for (int k = 0; k < argc; k++) {
    char *eq = strchr(argv[k], '=');
    if (!eq || eq == argv[k]) {
      fprintf(stderr, "bilayer: argument '%s' is not name=value\n", argv[k]);
      return 0;
    }
    lua_pushlstring(L, argv[k], (size_t)(eq - argv[k]));
    lua_pushstring(L, eq + 1);
    lua_settable(L, -3);
  }
  lua_setfield(L, -2, "_params");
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
  if (pcall_report(L, 1, 1) != LUA_OK) return 0;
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
static int run_text(lua_State *L, const char *text, size_t len, const char *path) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushlstring(L, text, len);
  lua_setfield(L, -2, "_script_text");
  lua_pop(L, 1);
  char chunk[1100];
  snprintf(chunk, sizeof chunk, "@%s", path);
  if (luaL_loadbufferx(L, text, len, chunk, "t") != LUA_OK) { /* text only: bytecode can crash Lua */
    const char *msg = lua_tostring(L, -1);
    int named = strstr(msg, path) != NULL; /* syntax errors already say file:line */
    fprintf(stderr, "bilayer: %s%s%s\n", named ? "" : path, named ? "" : ": ", msg);
    lua_pop(L, 1);
    return 0;
  }
  if (pcall_report(L, 0, 0) != LUA_OK) return 0;
  lua_getglobal(L, "bilayer");
  lua_getfield(L, -1, "check_params");
  lua_remove(L, -2);
  return pcall_report(L, 0, 0) == LUA_OK;
}

static int run_file(lua_State *L, const char *path) {
  size_t len = 0;
  char *text = read_text(path, &len);
  if (!text) return fprintf(stderr, "bilayer: cannot read '%s'\n", path), 0;
  int ok = run_text(L, text, len, path);
  free(text);
  return ok;
}

static int exit_status(int ok) {
  if (got_signal) { /* the error line already says where it stopped */
    if (ok) fprintf(stderr, "bilayer: stopped by signal %d\n", (int)got_signal);
    return EXIT_INTERRUPTED;
  }
  return ok ? EXIT_SUCCESS : EXIT_ERROR;
}

/* One line at the prompt: as an expression first (printing its values), then as a statement. */
static void repl_line(lua_State *L, const char *line) {
  int top = lua_gettop(L);
  lua_pushfstring(L, "return %s", line);
  int st = luaL_loadbufferx(L, lua_tostring(L, -1), lua_rawlen(L, -1), "=stdin", "t");
  lua_remove(L, -2);
  if (st != LUA_OK) {
    lua_pop(L, 1);
    st = luaL_loadbufferx(L, line, strlen(line), "=stdin", "t");
  }
  if (st != LUA_OK) {
    fprintf(stderr, "%s\n", lua_tostring(L, -1));
    lua_settop(L, top);
    return;
  }
  if (pcall_report(L, 0, LUA_MULTRET) == LUA_OK && lua_gettop(L) > top) {
    lua_getglobal(L, "print");
    lua_insert(L, top + 1);
    pcall_report(L, lua_gettop(L) - top - 1, 0);
  }
  lua_settop(L, top);
  got_signal = 0;
}

static int repl(lua_State *L) {
  printf("bilayer %s interactive (Lua 5.4). `sim = bilayer.new{dt=1e-5}` to start; Ctrl-C "
         "stops a running sim:run, Ctrl-D quits.\n", BL_VERSION);
  char *line;
  while ((line = readline("bilayer> ")) != NULL) {
    if (*line) add_history(line), repl_line(L, line);
    free(line);
  }
  printf("\n");
  return EXIT_SUCCESS;
}

/* bilayer export FILE.h5 [OUT] [--overwrite]: every frame of the file as a LAMMPS text dump;
 * --overwrite may come anywhere after `export`. */
static int export_command(int argc, char **argv) {
  const char *files[2] = {NULL, NULL};
  int nfiles = 0, overwrite = 0;
  for (int k = 2; k < argc; k++) {
    if (!strcmp(argv[k], "--overwrite")) overwrite = 1;
    else if (argv[k][0] == '-' || nfiles == 2) return usage(stderr), EXIT_USAGE;
    else files[nfiles++] = argv[k];
  }
  if (!nfiles) return usage(stderr), EXIT_USAGE;
  char out[4096], err[1024];
  size_t n = strlen(files[0]);
  if (n > 3 && !strcmp(files[0] + n - 3, ".h5")) n -= 3;
  if (files[1]) snprintf(out, sizeof out, "%s", files[1]);
  else snprintf(out, sizeof out, "%.*s.dump", (int)n, files[0]);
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

/* bilayer resume CHECKPOINT.h5 [name=value ...]: the checkpointed scenario runs again with its
 * parameters (those given here override them); its runs before the checkpoint are skipped, and
 * the one during which it was written restores the state and continues (lua_run.c). */
static int resume_command(lua_State *L, int argc, char **argv) {
  if (argc < 3) return fprintf(stderr, "usage: bilayer resume CHECKPOINT.h5 [name=value ...]\n"), EXIT_USAGE;
  const char *ck = argv[2];
  unsigned long long step = 0;
  char *text = bl_checkpoint_meta(ck, "scenario", &step);
  char *file = bl_checkpoint_meta(ck, "scenario_file", NULL);
  char *params = bl_checkpoint_meta(ck, "parameters", NULL);
  int status = EXIT_ERROR;
  char **args = NULL;
  if (!text || !*text) {
    fprintf(stderr, "bilayer: resume: '%s' is not a checkpoint with a scenario in it (written by "
                    "`bilayer scenario`, format 2)\n", ck);
    goto done;
  }
  int n = 0;
  args = calloc((size_t)argc + strlen(params ? params : "") / 2 + 2, sizeof *args);
  if (!args) goto done;
  for (char *save = NULL, *line = params ? strtok_r(params, "\n", &save) : NULL; line;
       line = strtok_r(NULL, "\n", &save))
    args[n++] = line;
  for (int k = 3; k < argc; k++) args[n++] = argv[k]; /* later ones win */
  if (!set_params(L, n, args, file && *file ? file : ck)) { status = EXIT_USAGE; goto done; }
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushstring(L, ck);
  lua_setfield(L, -2, "_resume");
  lua_pushinteger(L, (lua_Integer)step);
  lua_setfield(L, -2, "_resume_step");
  lua_pop(L, 1);
  fprintf(stderr, "bilayer: resuming %s from %s (step %llu)\n", file && *file ? file : "?", ck, step);
  int ok = run_text(L, text, strlen(text), file && *file ? file : ck);
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  if (lua_getfield(L, -1, "_resume") != LUA_TNIL) {
    fprintf(stderr, "bilayer: resume: the scenario ended before reaching step %llu of the "
                    "checkpoint (other parameters?)\n", step);
    ok = 0;
  }
  status = exit_status(ok);
done:
  free(args), free(text), free(file), free(params);
  return status;
}

int main(int argc, char **argv) {
  if (argc < 2) return usage(stderr), EXIT_USAGE;
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) return usage(stdout), 0;
  if (!strcmp(argv[1], "--version")) return printf("bilayer %s\n", BL_VERSION), 0;
  if (!strcmp(argv[1], "export")) return export_command(argc, argv);
  if (!strcmp(argv[1], "plot")) return bl_plot_command(argc, argv);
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
  const char *script = NULL;
  char buf[4096];
  int first_param = 2;
  if (argc > 2 && !strchr(argv[2], '=')) script = resolve(argv[2], buf, sizeof buf), first_param = 3;
  if (!script && !interactive)
    return fprintf(stderr, "bilayer: scenario needs a FILE.lua\n"), EXIT_USAGE;
  if (script && !file_exists(script))
    return fprintf(stderr, "bilayer: cannot open scenario '%s': no such file here or in %s\n",
                   argv[2], BL_SCENARIO_DIR), EXIT_ERROR;
  install_signals();
  lua_State *L = luaL_newstate();
  if (!L) return fprintf(stderr, "bilayer: out of memory\n"), EXIT_ERROR;
  running = interactive ? NULL : L; /* at the prompt, Ctrl-C only stops sim:run */
  if (!open_state(L)) return lua_close(L), EXIT_ERROR;
  if (!set_params(L, argc - first_param, argv + first_param, script))
    return lua_close(L), EXIT_USAGE;
  int ok = 1;
  if (script) ok = run_file(L, script);
  int status = exit_status(ok);
  if (interactive && (ok || !script)) status = repl(L);
  lua_close(L);
  return status;
}
