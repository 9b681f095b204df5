/* SPDX-License-Identifier: GPL-3.0-or-later */
/* files_gen.h: the file-reader fuzzer: an HDF5 file's bytes through every reader of bilayer's
 * checkpoint and output files, in-process. */
#ifndef BL_FILES_GEN_H
#define BL_FILES_GEN_H

#include <stddef.h>
#include <stdint.h>

/* Writes the bytes to fz_in.h5 here and hands that file to the checkpoint, resume, export and
 * plot readers; returns 1 if a reader left an HDF5 identifier open, else 0. */
int bl_files_run(const uint8_t *data, size_t size);

/* Writes a real checkpoint and output file of the harness's scene (the fuzzer's seeds). */
int bl_files_seeds(const char *checkpoint, const char *output);

#endif
