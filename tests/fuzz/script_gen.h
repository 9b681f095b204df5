/* SPDX-License-Identifier: GPL-3.0-or-later */
/* script_gen.h: bytes to a Lua script of bilayer API calls (the fuzzer's input language). */
#ifndef BL_SCRIPT_GEN_H
#define BL_SCRIPT_GEN_H

#include <stddef.h>
#include <stdint.h>

/* Writes into out (NUL-terminated, at most cap bytes) a script of up to 48 API calls chosen and
 * filled from data; every call is wrapped in pcall, so errors are expected and harmless. */
size_t bl_script_from_bytes(const uint8_t *data, size_t size, char *out, size_t cap);

/* Runs a script in a fresh Lua state with the bilayer module, with an instruction budget;
 * returns 0 (errors inside the script are not failures of the harness). */
int bl_script_run(const char *script);

#endif
