/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cli.h: what the files of the bilayer command share: the signal state, the protected call
 * that reports errors, the prompt and the plot command. */
#ifndef BL_CLI_H
#define BL_CLI_H

#include <lua.h>
#include <signal.h>

/* The last SIGINT or SIGTERM (0: none since it was cleared). */
extern volatile sig_atomic_t cli_signal;
/* The prompt is waiting for a line (a signal then cancels the line instead of stopping code). */
extern volatile sig_atomic_t cli_reading;

/* Runs the function under nargs arguments with the error handler: an error prints one line,
 * `bilayer: FILE:LINE: message`; returns the lua_pcall status. */
int cli_pcall(lua_State *L, int nargs, int nres);
/* Like cli_pcall, and after an error the locals of the chunk `source` ("@FILE") become globals
 * (post-mortem at the prompt); on success they do too. */
int cli_pcall_keeping_locals(lua_State *L, const char *source);

/* The interactive prompt until Ctrl-D or SIGTERM; returns the exit status. */
int cli_repl(lua_State *L);

int bl_plot_command(int argc, char **argv);
int bl_test_command(int argc, char **argv); /* bilayer test (test_command.c) */

#endif
