/* SPDX-License-Identifier: GPL-3.0-or-later */
/* state_io.c: the observers' accumulators to a checkpoint's HDF5 group and back: the checkpoint
 * visitor's primitive (one dataset per field; src/observers/state.c builds every field kind on
 * it) and the walk over the attached observers, whose types must match when loading. */
#include "io_internal.h"
#include "observer_type.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

static hid_t kind_type(bl_io_kind kind) {
  switch (kind) {
  case BL_IO_DOUBLE: return H5T_NATIVE_DOUBLE;
  case BL_IO_UCHAR: return H5T_NATIVE_UCHAR;
  case BL_IO_ULLONG: return H5T_NATIVE_ULLONG;
  case BL_IO_INT: return H5T_NATIVE_INT;
  case BL_IO_CHAR: return H5T_NATIVE_CHAR;
  }
  return H5T_NATIVE_UCHAR;
}

/* The bytes dataset d may occupy: its elements, rounded up to whole chunks when chunked. */
static hsize_t most_bytes(hid_t d, hid_t sp, size_t size) {
  hsize_t dims[H5S_MAX_RANK], chunk[H5S_MAX_RANK], bytes = size;
  int rank = H5Sget_simple_extent_dims(sp, dims, NULL);
  hid_t pl = H5Dget_create_plist(d);
  int chunked =
      pl >= 0 && H5Pget_layout(pl) == H5D_CHUNKED && H5Pget_chunk(pl, rank, chunk) == rank;
  if (pl >= 0) H5Pclose(pl);
  for (int k = 0; k < rank; k++) {
    hsize_t c = chunked && chunk[k] ? chunk[k] : 1, m = (dims[k] + c - 1) / c * c;
    if (m && bytes > ((hsize_t)1 << 50) / m) return 0;
    bytes *= m;
  }
  return bytes;
}

/* The element count of dataset d if the file holds all of its elements, and no more than
 * they fill, else -1. A damaged or hostile file may declare more elements than it stores (or
 * than its compact storage holds), or chunks larger than they can be: nothing is allocated for,
 * or read from, such a dataset. Shared by checkpoint.c and h5md.c. */
hssize_t bl_h5_count(hid_t d) {
  hid_t sp = H5Dget_space(d), t = H5Dget_type(d);
  hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
  size_t size = t >= 0 ? H5Tget_size(t) : 0;
  int ok = n >= 0 && size && (hsize_t)n <= ((hsize_t)1 << 50) / size;
  hsize_t stored = ok ? H5Dget_storage_size(d) : 0;
  /* storage of exactly the elements' bytes (every contiguous dataset we write) is consistent;
   * only more than that needs the chunk layout, whose property list is costly to fetch */
  ok = ok && stored >= (hsize_t)n * size &&
       (stored == (hsize_t)n * size || stored <= most_bytes(d, sp, size));
  if (sp >= 0) H5Sclose(sp);
  if (t >= 0) H5Tclose(t);
  return ok ? n : -1;
}

static hssize_t length(hid_t g, const char *name) {
  hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return -1;
  hssize_t n = bl_h5_count(d);
  H5Dclose(d);
  return n;
}

/* The visitor's question before an allocation: the elements stored under name, -1 if none. */
static long long stored(bl_state_io *io, const char *name) {
  return (long long)length(*(hid_t *)io->impl, name);
}

/* The visitor's primitive: one dataset of n elements of the group io->impl (n = 0 is stored
 * as one element). */
static void raw(bl_state_io *io, const char *name, bl_io_kind kind, void *p, size_t n) {
  if (!io->ok) return;
  hid_t type = kind_type(kind);
  hid_t group = *(hid_t *)io->impl;
  hsize_t dims = n ? n : 1;
  if (io->loading) { /* (opened once: a dataset's open is most of a small read's cost) */
    hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
    io->ok = d >= 0 && bl_h5_count(d) == (hssize_t)dims &&
             (!n || H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p) >= 0);
    if (d >= 0) H5Dclose(d);
    return;
  }
  static const double zero[2] = {0, 0};
  hid_t sp = H5Screate_simple(1, &dims, NULL);
  hid_t d = H5Dcreate2(group, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  io->ok = d >= 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, n ? p : zero) >= 0;
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
}

/* Every observer of sim under group g: its type and options must match what the script attached
 * again when loading. Returns 1 on success; on failure writes the reason to err. */
int bl_observers_state(bl_sim *sim, hid_t g, int loading, char *err, size_t errlen) {
  int n = sim->nobservers;
  int saved = n;
  bl_state_io top = {raw, stored, loading, 1, &g};
  raw(&top, "count", BL_IO_INT, &saved, 1);
  if (!top.ok) return snprintf(err, errlen, "no observer state in the checkpoint"), 0;
  if (saved != n)
    return snprintf(err, errlen, "the checkpointed run had %d observer(s), this one attached %d",
                    saved, n),
           0;
  for (int k = 0; k < n; k++) {
    bl_observer *o = sim->observers[k];
    char gname[32], type[64] = {0};
    snprintf(gname, sizeof gname, "o%d", k);
    hid_t og = loading ? H5Gopen2(g, gname, H5P_DEFAULT)
                       : H5Gcreate2(g, gname, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (og < 0) return snprintf(err, errlen, "observer %d: missing from the checkpoint", k + 1), 0;
    bl_state_io io = {raw, stored, loading, 1, &og};
    snprintf(type, sizeof type, "%s", o->type->name);
    char want[64];
    memcpy(want, type, sizeof want);
    raw(&io, "type", BL_IO_CHAR, type, sizeof type);
    type[sizeof type - 1] = 0;
    if (io.ok && strcmp(type, want)) {
      H5Gclose(og);
      return snprintf(err, errlen, "observer %d is '%s' here but '%s' in the checkpoint", k + 1,
                      want, type),
             0;
    }
    raw(&io, "next", BL_IO_DOUBLE, &o->next, 1);
    if (o->type->state) o->type->state(o, &io);
    H5Gclose(og);
    if (!io.ok)
      return snprintf(err, errlen,
                      "observer %d ('%s'): its state does not match the checkpoint "
                      "(other options?)",
                      k + 1, want),
             0;
  }
  return 1;
}
