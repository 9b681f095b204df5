/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_files.c: the libFuzzer target over the file readers (built with -DBILAYER_FUZZ=ON, run by
 * tests/fuzz/run.sh files): each input is an HDF5 file read in-process (files_gen.c). */
#include "files_gen.h"

#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (bl_files_run(data, size) && getenv("BL_FUZZ_IDS")) abort(); /* leaks as findings */
  return 0;
}
