/* SPDX-License-Identifier: GPL-3.0-or-later */
/* repl.c: the interactive prompt (bilayer -i), modelled on lua.c: a line is tried as an
 * expression first (its values printed by bilayer.pretty), an incomplete statement continues on
 * the next line, Tab completes names, fields and methods (bilayer.complete), history is kept
 * across sessions. Lines are read with readline's callback interface around select(), so that
 * Ctrl-C at the prompt cancels the line and Ctrl-C in running code stops it (main.c's handler). */
#include "cli.h"
#include "lua_util.h"

#include <errno.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <unistd.h>

enum { HISTORY_LINES = 1000 };

static lua_State *completing; /* the state bilayer.complete runs in */

/* ~/.bilayer_history, or $BILAYER_HISTORY ("" for none). */
static const char *history_path(char *buf, size_t len) {
  const char *env = getenv("BILAYER_HISTORY");
  if (env) return *env ? env : NULL;
  const char *home = getenv("HOME");
  if (!home || !*home) return NULL;
  snprintf(buf, len, "%s/.bilayer_history", home);
  return buf;
}

/* ---- reading a line ---- */

static char *line_read;
static int line_done;

static void on_line(char *line) {
  line_read = line;
  line_done = 1;
  rl_callback_handler_remove(); /* no second prompt before the line has run */
}

/* One line (malloc'ed), NULL at end of input; *signal gets the signal that cancelled it. */
static char *read_line(const char *prompt, int *signal) {
  *signal = 0;
  line_done = 0, line_read = NULL;
  cli_signal = 0;
  cli_reading = 1;
  rl_callback_handler_install(prompt, on_line);
  while (!line_done) {
    fd_set in;
    FD_ZERO(&in);
    FD_SET(fileno(rl_instream ? rl_instream : stdin), &in);
    int n = select(fileno(rl_instream ? rl_instream : stdin) + 1, &in, NULL, NULL, NULL);
    if (n < 0 && errno == EINTR && cli_signal) { /* Ctrl-C: drop the line */
      *signal = (int)cli_signal;
      rl_free_line_state();
      rl_callback_sigcleanup();
      rl_callback_handler_remove();
      rl_crlf();
      break;
    }
    if (n > 0) rl_callback_read_char();
  }
  cli_reading = 0;
  return *signal ? NULL : line_read;
}

/* ---- completion ---- */

static char **candidates;
static size_t ncandidates, next_candidate;

static void candidates_free(void) {
  for (size_t k = next_candidate; k < ncandidates; k++) free(candidates[k]);
  free(candidates);
  candidates = NULL, ncandidates = next_candidate = 0;
}

static char *candidate(const char *text, int state) {
  (void)text;
  if (state == 0) next_candidate = 0;
  if (next_candidate >= ncandidates) return NULL;
  return candidates[next_candidate++]; /* readline frees it */
}

/* bilayer.complete(word) from the library, under pcall: a completion never raises. */
static char **complete(const char *text, int start, int end) {
  (void)start, (void)end;
  rl_attempted_completion_over = 1; /* never file names */
  candidates_free();
  lua_State *L = completing;
  int top = lua_gettop(L);
  lua_getglobal(L, "bilayer");
  if (lua_istable(L, -1) && lua_getfield(L, -1, "complete") == LUA_TFUNCTION) {
    lua_pushstring(L, text);
    if (lua_pcall(L, 1, 1, 0) == LUA_OK && lua_istable(L, -1)) {
      size_t n = lua_rawlen(L, -1);
      candidates = calloc(n + 1, sizeof *candidates);
      for (size_t k = 0; candidates && k < n; k++) {
        lua_rawgeti(L, -1, (lua_Integer)k + 1);
        const char *s = lua_tostring(L, -1);
        if (s && (candidates[ncandidates] = strdup(s))) ncandidates++;
        lua_pop(L, 1);
      }
    }
  }
  lua_settop(L, top);
  if (ncandidates == 0) return NULL;
  rl_completion_append_character = '\0';
  return rl_completion_matches(text, candidate);
}

/* ---- running a line ---- */

/* A chunk that failed to load only because it ended early (lua.c's test). */
static int incomplete(lua_State *L, int status) {
  if (status != LUA_ERRSYNTAX) return 0;
  size_t len;
  const char *msg = lua_tolstring(L, -1, &len);
  return len >= 5 && strcmp(msg + len - 5, "<eof>") == 0;
}

/* Loads `text` as `return text` (an expression, `=x` too) or else as a statement. */
static int load_line(lua_State *L, const char *text) {
  if (text[0] == '=') text++;
  lua_pushfstring(L, "return %s;", text);
  int st = luaL_loadbufferx(L, lua_tostring(L, -1), lua_rawlen(L, -1), "=stdin", "t");
  lua_remove(L, -2);
  if (st == LUA_OK) return st;
  lua_pop(L, 1);
  return luaL_loadbufferx(L, text, strlen(text), "=stdin", "t");
}

/* Prints the values above `top`: strings as they are, anything else by bilayer.pretty. */
static void print_values(lua_State *L, int top) {
  int n = lua_gettop(L) - top;
  for (int k = 1; k <= n; k++) {
    int v = top + k;
    if (k > 1) fputs("\t", stdout);
    if (lua_type(L, v) == LUA_TSTRING) {
      fputs(lua_tostring(L, v), stdout);
      continue;
    }
    lua_getglobal(L, "bilayer");
    lua_getfield(L, -1, "pretty");
    lua_pushvalue(L, v);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK || !lua_isstring(L, -1)) {
      lua_pop(L, 1);
      luaL_tolstring(L, v, NULL);
    }
    fputs(lua_tostring(L, -1), stdout);
    lua_pop(L, 2);
  }
  if (n > 0) fputs("\n", stdout);
  fflush(stdout);
}

static void run_chunk(lua_State *L, int top) {
  if (cli_pcall(L, 0, LUA_MULTRET) == LUA_OK) print_values(L, top);
  lua_settop(L, top);
  lua_sethook(L, NULL, 0, 0); /* a stop hook that came too late to act */
  bl_interrupt_clear();
}

/* Reads and runs one statement, over as many lines as it takes; 0 at end of input. */
static int one_statement(lua_State *L, const char *history, int *quit) {
  int sig;
  char *line = read_line("bilayer> ", &sig);
  if (sig == SIGTERM) return *quit = 1, 0;
  if (sig) return 1; /* Ctrl-C: a fresh prompt */
  if (!line) return 0;
  int top = lua_gettop(L);
  lua_pushstring(L, line);
  free(line);
  int st;
  while ((st = load_line(L, lua_tostring(L, top + 1))) != LUA_OK && incomplete(L, st)) {
    lua_pop(L, 1);
    char *more = read_line(">> ", &sig);
    if (sig == SIGTERM) return lua_settop(L, top), *quit = 1, 0;
    if (sig || !more) return lua_settop(L, top), sig != 0; /* Ctrl-C: cancelled; Ctrl-D: done */
    lua_pushfstring(L, "%s\n%s", lua_tostring(L, top + 1), more);
    lua_replace(L, top + 1);
    free(more);
  }
  const char *text = lua_tostring(L, top + 1);
  if (*text) {
    add_history(text);
    if (history) append_history(1, history);
  }
  if (st != LUA_OK) { /* a syntax error: marked as the program's, as a runtime error is */
    fprintf(stderr, "bilayer: %s\n", lua_tostring(L, -1));
    lua_settop(L, top);
    return 1;
  }
  lua_remove(L, top + 1);
  run_chunk(L, top);
  if (cli_signal == SIGTERM) *quit = 1;
  return !*quit;
}

/* Names the script left behind, so that the user knows what is at hand. */
static void greet(lua_State *L) {
  printf("bilayer %s interactive (Lua 5.4). help() for the API; Tab completes; Ctrl-C stops "
         "running code, Ctrl-D quits.\n",
         BL_VERSION);
  lua_getglobal(L, "bilayer");
  lua_getfield(L, -1, "_kept_locals");
  if (lua_isstring(L, -1))
    printf("The scenario's locals are globals here: %s\n", lua_tostring(L, -1));
  lua_pop(L, 2);
}

int cli_repl(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BL_MODULE_KEY);
  lua_pushboolean(L, 1), lua_setfield(L, -2, "_interactive");
  lua_getfield(L, -1, "help"), lua_setglobal(L, "help");
  lua_pop(L, 1);
  char buf[4096];
  const char *history = history_path(buf, sizeof buf);
  if (history) {
    read_history(history);
    FILE *f = fopen(history, "a"); /* append_history needs the file */
    if (f) fclose(f);
  }
  completing = L;
  rl_catch_signals = 0; /* main.c's handler owns SIGINT and SIGTERM */
  rl_readline_name = "bilayer";
  rl_basic_word_break_characters = " \t\n\"'`><=;+-*/%^~#&|{}()[],";
  rl_attempted_completion_function = complete;
  greet(L);
  int quit = 0;
  while (one_statement(L, history, &quit)) {}
  if (history) history_truncate_file(history, HISTORY_LINES);
  candidates_free();
  printf("\n");
  return quit ? 130 : EXIT_SUCCESS;
}
