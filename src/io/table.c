/* SPDX-License-Identifier: GPL-3.0-or-later */
/* table.c: a results table as an HDF5 file: one dataset per column under /table (numbers as
 * doubles, text as fixed-length strings), the column order in /table's attribute "columns", and
 * provenance as string attributes of the root (bilayer sweep collect). */
#include "bilayer_io.h"
#include "io_internal.h"

#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Text column: fixed-length strings as wide as the longest cell, packed into one buffer. */
static int text_column(hid_t g, const bl_table_column *c, size_t nrows, hid_t space) {
  size_t width = 1;
  for (size_t r = 0; r < nrows; r++)
    if (strlen(c->text[r]) + 1 > width) width = strlen(c->text[r]) + 1;
  char *buf = calloc(nrows ? nrows : 1, width);
  if (!buf) return 0;
  for (size_t r = 0; r < nrows; r++) memcpy(buf + r * width, c->text[r], strlen(c->text[r]));
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, width);
  hid_t d = H5Dcreate2(g, c->name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int ok = d >= 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0;
  if (d >= 0) H5Dclose(d);
  H5Tclose(type), free(buf);
  return ok;
}

static int column(hid_t g, const bl_table_column *c, size_t nrows) {
  hsize_t n = nrows;
  hid_t space = H5Screate_simple(1, &n, NULL);
  int ok;
  if (c->text)
    ok = text_column(g, c, nrows, space);
  else {
    hid_t d =
        H5Dcreate2(g, c->name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    ok = d >= 0 && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c->values) >= 0;
    if (d >= 0) H5Dclose(d);
  }
  H5Sclose(space);
  return ok;
}

bl_status bl_table_write(const char *path, const bl_table_column *cols, int ncols, size_t nrows,
                         const char *const *attrs, int nattrs, char *err, size_t errlen) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* failures are reported here, in one sentence */
  hid_t f = bl_h5_create(path, 1);       /* (the root's attributes hold the scenario's text) */
  if (f < 0) return snprintf(err, errlen, "cannot create '%s'", path), BL_EIO;
  hid_t g = H5Gcreate2(f, "table", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int ok = g >= 0;
  size_t len = 1;
  for (int k = 0; ok && k < ncols; k++) {
    ok = column(g, &cols[k], nrows);
    if (!ok) snprintf(err, errlen, "'%s': cannot write column '%s'", path, cols[k].name);
    len += strlen(cols[k].name) + 1;
  }
  char *names = ok ? calloc(len, 1) : NULL;
  for (int k = 0; names && k < ncols; k++)
    strcat(names, cols[k].name), strcat(names, k + 1 < ncols ? "," : "");
  if (ok) ok = names && bl_h5_attr_text(g, "columns", names);
  free(names);
  for (int k = 0; ok && k + 1 < 2 * nattrs; k += 2) ok = bl_h5_attr_text(f, attrs[k], attrs[k + 1]);
  if (!ok && !*err) snprintf(err, errlen, "'%s': cannot write the table's attributes", path);
  if (g >= 0) H5Gclose(g);
  if (H5Fclose(f) < 0 && ok) ok = 0, snprintf(err, errlen, "'%s': cannot close", path);
  return ok ? BL_OK : BL_EIO;
}
