/* SPDX-License-Identifier: GPL-3.0-or-later */
/* replay.c: runs saved fuzzer inputs (the crashes they found, kept as regressions) through the
 * same harnesses in the normal and sanitizer builds, so that each finding stays a test.
 *   fuzz_replay [--print] FILE...     the Lua API harness (script_gen.c; --print: the Lua)
 *   fuzz_replay --options [--print] FILE...   the option-layer harness (options_gen.c); a
 *                                    FILE.lua is run as it is (a finding, reduced by hand)
 *   fuzz_replay --files FILE...       the file-reader harness (files_gen.c)
 *   fuzz_replay --http FILE...        the live view's HTTP harness (http_gen.c)
 *   fuzz_replay --seeds CK.h5 OUT.h5  writes the file-reader harness's seeds
 *   fuzz_replay --crafted SEEDS [NAME]   hand-made damage to the seeds in SEEDS (crafted.c) */
#include "crafted.h"
#include "files_gen.h"
#include "http_gen.h"
#include "options_gen.h"
#include "script_gen.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint8_t data[1 << 22];

static size_t slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return (size_t)-1;
  size_t n = fread(data, 1, sizeof data, f);
  fclose(f);
  return n;
}

int main(int argc, char **argv) {
  static char script[1 << 16];
  int k = 1, options = 0, files = 0, http = 0, print = 0, status = 0;
  if (k < argc && !strcmp(argv[k], "--seeds"))
    return argc == 4 && bl_files_seeds(argv[2], argv[3]) ? 0 : 1;
  if (k < argc && !strcmp(argv[k], "--crafted"))
    return argc == 3 || argc == 4 ? bl_crafted_run(argv[2], argc == 4 ? argv[3] : NULL) : 2;
  if (k < argc && !strcmp(argv[k], "--options"))
    options = 1, k++;
  else if (k < argc && !strcmp(argv[k], "--files"))
    files = 1, k++;
  else if (k < argc && !strcmp(argv[k], "--http"))
    http = 1, k++;
  if (k < argc && !strcmp(argv[k], "--print")) print = 1, k++;
  for (; k < argc; k++) {
    size_t n = slurp(argv[k]);
    if (n == (size_t)-1) return fprintf(stderr, "fuzz_replay: cannot open %s\n", argv[k]), 1;
    if (http) {
      bl_http_run(data, n);
      printf("ok %s\n", argv[k]);
      continue;
    }
    if (files) {
      int leak = bl_files_run(data, n);
      status |= leak;
      printf("%s %s\n", leak ? "LEAK" : "ok", argv[k]);
      continue;
    }
    size_t len = strlen(argv[k]);
    if (options && len > 4 && !strcmp(argv[k] + len - 4, ".lua"))
      snprintf(script, sizeof script, "%.*s", (int)n, (const char *)data);
    else if (options)
      bl_options_from_bytes(data, n, script, sizeof script);
    else
      bl_script_from_bytes(data, n, script, sizeof script);
    if (print)
      printf("-- %s\n%s", argv[k], script);
    else
      (options ? bl_options_run : bl_script_run)(script), printf("ok %s\n", argv[k]);
  }
  return status;
}
