/* replay.c: runs saved fuzzer inputs (the crashes it found, kept as regressions) through the
 * same script generator in the normal and sanitizer builds, so that each finding stays a test.
 *   fuzz_replay [--print] FILE...   (--print: show the generated Lua instead of running it) */
#include "script_gen.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv) {
  static char script[1 << 16];
  int print = argc > 1 && !strcmp(argv[1], "--print");
  for (int k = 1 + print; k < argc; k++) {
    FILE *f = fopen(argv[k], "rb");
    if (!f) return fprintf(stderr, "fuzz_replay: cannot open %s\n", argv[k]), 1;
    static uint8_t data[1 << 16];
    size_t n = fread(data, 1, sizeof data, f);
    fclose(f);
    bl_script_from_bytes(data, n, script, sizeof script);
    if (print) printf("-- %s\n%s", argv[k], script);
    else bl_script_run(script), printf("ok %s\n", argv[k]);
  }
  return 0;
}
