/* SPDX-License-Identifier: GPL-3.0-or-later */
/* h5_write.c: what the I/O ring's writers share: files in HDF5 1.8's format, groups whose
 * attributes have no size limit, and text attributes. The scenario's text is an attribute of the
 * outputs, the checkpoints and the sweeps' tables; in the object header, where the earliest
 * format keeps attributes, one over 64 KB could not be written and was lost without a word (a
 * scenario of 82 kB could not be resumed): dense attribute storage, which the 1.8 format has,
 * takes any size. */
#include "io_internal.h"

#include <string.h>

static hid_t dense_plist(hid_t cls) {
  hid_t pl = H5Pcreate(cls);
  H5Pset_attr_phase_change(pl, 0, 0); /* every attribute in dense storage */
  return pl;
}

hid_t bl_h5_create(const char *path, int dense_root) {
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  hid_t fcpl = dense_root ? dense_plist(H5P_FILE_CREATE) : H5P_DEFAULT;
  hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, fcpl, fapl);
  if (dense_root) H5Pclose(fcpl);
  H5Pclose(fapl);
  return f;
}

hid_t bl_h5_group_dense(hid_t parent, const char *name) {
  hid_t gcpl = dense_plist(H5P_GROUP_CREATE);
  hid_t g = H5Gcreate2(parent, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  return g;
}

int bl_h5_attr_text(hid_t obj, const char *name, const char *value) {
  hid_t type = H5Tcopy(H5T_C_S1), space = H5Screate(H5S_SCALAR);
  H5Tset_size(type, strlen(value) + 1);
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  int ok = a >= 0 && H5Awrite(a, type, value) >= 0;
  if (a >= 0) H5Aclose(a);
  H5Sclose(space), H5Tclose(type);
  return ok;
}
