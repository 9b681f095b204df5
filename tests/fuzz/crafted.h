/* SPDX-License-Identifier: GPL-3.0-or-later */
/* crafted.h: hand-made damage to the file-reader harness's seeds (crafted.c). */
#ifndef BL_CRAFTED_H
#define BL_CRAFTED_H

/* Edits copies of seeds/checkpoint and seeds/output, one damage each (only the case named only,
 * unless NULL), and runs each through the file readers (bl_files_run); returns 1 if a reader
 * left an HDF5 identifier open. */
int bl_crafted_run(const char *seeds, const char *only);

#endif
