/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_lua_api.c: the libFuzzer target (clang -fsanitize=fuzzer,address,undefined; built by
 * tests/fuzz/run.sh): each input becomes a script of bilayer API calls (script_gen.c). */
#include "script_gen.h"

#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static char script[1 << 16];
  bl_script_from_bytes(data, size, script, sizeof script);
  return bl_script_run(script);
}
