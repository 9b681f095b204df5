/* SPDX-License-Identifier: GPL-3.0-or-later */
/* io_internal.h: what the files of the I/O ring share: observers' accumulators in a checkpoint's
 * HDF5 group, the output's next frame. */
#ifndef BL_IO_INTERNAL_H
#define BL_IO_INTERNAL_H

#include "bilayer_io.h"
#include "sim_internal.h"

#include <hdf5.h>

/* Every observer of sim stored under g (or, loading, read from it and checked against what the
 * script attached again); 1 on success, else the reason in err. */
int bl_observers_state(bl_sim *sim, hid_t g, int loading, char *err, size_t errlen);

/* The simulated time of the output's next frame (checkpoints carry it). */
double bl_output_next_frame(const bl_output *o);
void bl_output_set_next_frame(bl_output *o, double t);

/* The element count a dataset declares if the file stores all of it (and no more than whole
 * chunks hold), else -1: nothing is allocated from a count the file does not back. */
hssize_t bl_h5_count(hid_t d);

/* A whole dataset of doubles of an open file (malloc'ed into *out); its element count, 0 on
 * failure. */
size_t bl_h5_read_all(hid_t file, const char *path, double **out);
/* Whether attribute a holds one element (H5Aread writes them all). */
int bl_h5_attr_one(hid_t a);

/* h5_write.c: a new file (truncating) in HDF5 1.8's format, its root's attributes in dense
 * storage where dense_root; a group whose attributes are (no 64 KB limit: the scenario's text);
 * a text attribute, replacing one of that name (1 on success). */
hid_t bl_h5_create(const char *path, int dense_root);
hid_t bl_h5_group_dense(hid_t parent, const char *name);
int bl_h5_attr_text(hid_t obj, const char *name, const char *value);

#endif
