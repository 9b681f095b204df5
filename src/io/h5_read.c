/* SPDX-License-Identifier: GPL-3.0-or-later */
/* h5_read.c: reading datasets and attributes of any HDF5 file, for the plot and export
 * commands (which never trust what a file declares without checking it). */
#include "bilayer_io.h"
#include "io_internal.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

/* Reads a whole dataset of doubles; returns its element count (0 on failure). */
size_t bl_h5_read_all(hid_t file, const char *path, double **out) {
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return 0;
  hssize_t n = bl_h5_count(d);
  *out = n > 0 ? malloc((size_t)n * sizeof **out) : NULL;
  if (*out && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *out) < 0)
    free(*out), *out = NULL;
  H5Dclose(d);
  return *out ? (size_t)n : 0;
}

/* Whether attribute a holds one element (H5Aread writes them all). */
int bl_h5_attr_one(hid_t a) {
  hid_t sp = H5Aget_space(a);
  int one = sp >= 0 && H5Sget_simple_extent_npoints(sp) == 1;
  if (sp >= 0) H5Sclose(sp);
  return one;
}

/* ---- reading, for the plot and export commands ---- */
size_t bl_h5_read_doubles(const char *file, const char *path, double **out) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  *out = NULL;
  hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return 0;
  size_t n = H5Lexists(f, path, H5P_DEFAULT) > 0 ? bl_h5_read_all(f, path, out) : 0;
  H5Fclose(f);
  return n;
}

typedef struct {
  char (*names)[64];
  int n, max;
} name_list;

static herr_t add_name(hid_t g, const char *name, const H5L_info_t *info, void *ctx) {
  (void)g, (void)info;
  name_list *l = ctx;
  if (l->n < l->max) snprintf(l->names[l->n++], 64, "%s", name);
  return 0;
}

int bl_h5_list(const char *file, const char *group, char (*names)[64], int max) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  name_list l = {names, 0, max};
  hid_t g = H5Lexists(f, group, H5P_DEFAULT) > 0 ? H5Gopen2(f, group, H5P_DEFAULT) : -1;
  if (g >= 0) H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, NULL, add_name, &l), H5Gclose(g);
  H5Fclose(f);
  return l.n;
}

/* Opens attribute `name` of object `obj` in `file` for reading: a, with f and o to close by
 * attr_done; a < 0 if any of them is missing. */
static hid_t attr_open(const char *file, const char *obj, const char *name, hid_t *f, hid_t *o) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  *o = -1;
  *f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (*f < 0) return -1;
  *o = H5Oopen(*f, obj, H5P_DEFAULT);
  return *o >= 0 && H5Aexists(*o, name) > 0 ? H5Aopen(*o, name, H5P_DEFAULT) : -1;
}

static void attr_done(hid_t f, hid_t o, hid_t a) {
  if (a >= 0) H5Aclose(a);
  if (o >= 0) H5Oclose(o);
  if (f >= 0) H5Fclose(f);
}

/* A numeric attribute of an object; 0 if absent. */
int bl_h5_read_attr(const char *file, const char *obj, const char *name, double *value) {
  hid_t f, o, a = attr_open(file, obj, name, &f, &o);
  int ok = a >= 0 && bl_h5_attr_one(a) && H5Aread(a, H5T_NATIVE_DOUBLE, value) >= 0;
  attr_done(f, o, a);
  return ok;
}

/* A string attribute of an object into out; 0 if absent. */
int bl_h5_read_attr_string(const char *file, const char *obj, const char *name, char *out,
                           size_t len) {
  hid_t f, o, a = attr_open(file, obj, name, &f, &o);
  int ok = 0;
  if (a >= 0 && bl_h5_attr_one(a)) {
    hid_t t = H5Aget_type(a);
    size_t n = H5Tget_size(t);
    int text = H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0 && n < (1 << 26);
    char *buf = text ? malloc(n + 1) : NULL; /* a fixed-length string of a sane size */
    if (buf && H5Aread(a, t, buf) >= 0) {
      buf[n] = 0;
      snprintf(out, len, "%s", buf);
      ok = 1;
    }
    free(buf);
    H5Tclose(t);
  }
  attr_done(f, o, a);
  return ok;
}
