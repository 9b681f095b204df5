/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_options.c: the libFuzzer target over the option and argument layer (built with
 * -DBILAYER_FUZZ=ON, run by tests/fuzz/run.sh options): each input becomes a small scene and
 * API calls with hostile options (options_gen.c). */
#include "options_gen.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static char script[1 << 16];
  bl_options_from_bytes(data, size, script, sizeof script);
  return bl_options_run(script);
}
