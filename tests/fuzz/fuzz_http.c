/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_http.c: the libFuzzer target over the live view's HTTP server (built with
 * -DBILAYER_FUZZ=ON, run by tests/fuzz/run.sh http): each input is one connection's bytes to a
 * view that stays open (http_gen.c). */
#include "http_gen.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return bl_http_run(data, size); }
