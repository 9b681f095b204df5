/* SPDX-License-Identifier: GPL-3.0-or-later */
/* options_gen.h: bytes to a Lua script that calls the bilayer API with hostile option tables
 * (the option-layer fuzzer's input language), and its in-process runner. */
#ifndef BL_OPTIONS_GEN_H
#define BL_OPTIONS_GEN_H

#include <stddef.h>
#include <stdint.h>

/* Writes into out (NUL-terminated, at most cap bytes) a small scene and up to 24 API calls
 * chosen and filled from data; every call is wrapped in pcall. */
size_t bl_options_from_bytes(const uint8_t *data, size_t size, char *out, size_t cap);

/* Runs a script in a Lua state reused between calls (its globals apart), runs of more than
 * 5 ms of CPU interrupted; returns 0 (errors inside the script are expected). */
int bl_options_run(const char *script);

#endif
