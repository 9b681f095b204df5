/* SPDX-License-Identifier: GPL-3.0-or-later */
/* export_lammps.c: an output file's frames as a LAMMPS text dump, with the columns OVITO's
 * LAMMPS dump reader maps (docs/output.md), and the check that a file is an output file. */
#include "bilayer_io.h"
#include "io_internal.h"

#include <errno.h>
#include <hdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  char name[64];
  double *pos, *vel, *spin, *steps, *times; /* [frames, n, 3] and [frames] */
  double *id, *index, *mass, *radius;       /* per particle: the datasets, else from attributes */
  size_t n, frames;
} export_species;

typedef struct {
  export_species *list;
  int n, max;
} species_list;

static herr_t collect(hid_t g, const char *name, const H5L_info_t *info, void *ctx) {
  (void)g, (void)info;
  species_list *l = ctx;
  if (l->n < l->max) snprintf(l->list[l->n++].name, sizeof l->list->name, "%s", name);
  return 0;
}

/* The species groups under /particles that hold position frames, as an output file has. */
static int output_species(hid_t f, export_species *list, int max) {
  species_list l = {list, 0, max};
  hid_t parts = H5Gopen2(f, "particles", H5P_DEFAULT);
  if (parts < 0) return 0;
  H5Literate(parts, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, &l);
  H5Gclose(parts);
  int kept = 0;
  for (int s = 0; s < l.n; s++) {
    char path[96];
    snprintf(path, sizeof path, "particles/%s/position", list[s].name);
    int ok = H5Lexists(f, path, H5P_DEFAULT) > 0;
    snprintf(path, sizeof path, "particles/%s/position/value", list[s].name);
    if (ok && H5Lexists(f, path, H5P_DEFAULT) > 0) list[kept++] = list[s];
  }
  return kept;
}

bl_status bl_output_check(const char *h5path, char *err, size_t errlen) {
  FILE *probe = fopen(h5path, "rb");
  if (!probe) return snprintf(err, errlen, "'%s': %s", h5path, strerror(errno)), BL_EIO;
  fclose(probe);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (H5Fis_hdf5(h5path) <= 0)
    return snprintf(err, errlen, "'%s' is not an HDF5 file", h5path), BL_EIO;
  hid_t f = H5Fopen(h5path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    return snprintf(err, errlen, "'%s' is an HDF5 file that cannot be opened (damaged?)", h5path),
           BL_EIO;
  export_species found[64];
  bl_status st = BL_EIO;
  if (H5Lexists(f, "simulation", H5P_DEFAULT) > 0 && H5Lexists(f, "neighbours", H5P_DEFAULT) > 0)
    snprintf(err, errlen,
             "'%s' is a bilayer checkpoint, not an output file: `bilayer resume %s` "
             "continues its run, whose output file holds the frames",
             h5path, h5path);
  else if (H5Lexists(f, "particles", H5P_DEFAULT) <= 0)
    snprintf(err, errlen, "'%s' has no /particles group: not a bilayer output file", h5path);
  else if (output_species(f, found, 64) == 0)
    snprintf(err, errlen,
             "'%s' has no /particles/*/position/value frames: not a bilayer output "
             "file",
             h5path);
  else
    st = BL_OK;
  H5Fclose(f);
  return st;
}

/* Reads a [frames, n, 3] dataset of doubles; 0 frames on failure. */
static double *read_frames(hid_t f, const char *path, size_t *frames, size_t *n) {
  *frames = *n = 0;
  double *data = NULL;
  hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  if (d < 0) return NULL;
  hid_t sp = H5Dget_space(d);
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(sp) == 3 && H5Sget_simple_extent_dims(sp, dims, NULL) == 3 &&
      dims[0] > 0 && dims[1] > 0 && dims[2] == 3 &&
      bl_h5_count(d) == (hssize_t)(dims[0] * dims[1] * 3) && /* the file holds what it declares */
      (data = malloc(dims[0] * dims[1] * 3 * sizeof *data)) &&
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0)
    *frames = dims[0], *n = dims[1];
  H5Sclose(sp), H5Dclose(d);
  if (!*frames) free(data), data = NULL;
  return data;
}

/* A per-particle dataset of n values under /particles/<species>/, or n copies of the group's
 * attribute of that name (files written before the datasets existed), or NULL. */
static double *per_particle(hid_t f, const export_species *s, const char *name) {
  char path[160];
  double *v = NULL, one = 0;
  snprintf(path, sizeof path, "/particles/%s/%s", s->name, name);
  if (H5Lexists(f, path, H5P_DEFAULT) > 0) {
    if (bl_h5_read_all(f, path, &v) == s->n) return v;
    return free(v), NULL;
  }
  snprintf(path, sizeof path, "/particles/%s", s->name);
  hid_t g = H5Gopen2(f, path, H5P_DEFAULT);
  hid_t a = g >= 0 && H5Aexists(g, name) > 0 ? H5Aopen(g, name, H5P_DEFAULT) : -1;
  int ok = a >= 0 && bl_h5_attr_one(a) && H5Aread(a, H5T_NATIVE_DOUBLE, &one) >= 0;
  if (a >= 0) H5Aclose(a);
  if (g >= 0) H5Gclose(g);
  if (ok && (v = malloc((s->n + 1) * sizeof *v)))
    for (size_t i = 0; i < s->n; i++) v[i] = one;
  return v;
}

/* One species' frames: positions, velocities, spins, steps and times, as many frames as all
 * have; its particles' ids, species index, mass and radius. */
static void read_species(hid_t f, export_species *s) {
  char path[160];
  size_t fv, nv, fw, nw;
  snprintf(path, sizeof path, "/particles/%s/position/value", s->name);
  s->pos = read_frames(f, path, &s->frames, &s->n);
  snprintf(path, sizeof path, "/particles/%s/velocity/value", s->name);
  s->vel = read_frames(f, path, &fv, &nv);
  snprintf(path, sizeof path, "/particles/%s/spin/value", s->name);
  s->spin = read_frames(f, path, &fw, &nw);
  snprintf(path, sizeof path, "/particles/%s/position/step", s->name);
  size_t steps = bl_h5_read_all(f, path, &s->steps);
  snprintf(path, sizeof path, "/particles/%s/position/time", s->name);
  size_t times = bl_h5_read_all(f, path, &s->times);
  if (nv != s->n) fv = 0; /* velocities that do not go with the positions */
  if (nw != s->n) fw = 0;
  const size_t *counts[4] = {&fv, &fw, &steps, &times};
  for (int k = 0; k < 4; k++)
    if (*counts[k] < s->frames) s->frames = *counts[k];
  s->id = per_particle(f, s, "id"), s->index = per_particle(f, s, "species");
  s->mass = per_particle(f, s, "mass"), s->radius = per_particle(f, s, "radius");
  if (!s->mass || !s->radius) s->frames = 0; /* not an output file of ours after all */
}

static void free_species(export_species *s) {
  double *const arrays[] = {s->pos, s->vel,   s->spin, s->steps, s->times,
                            s->id,  s->index, s->mass, s->radius};
  for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++) free(arrays[k]);
}

typedef struct {
  int s;
  size_t i;
} particle_ref;

/* The particles in the order of their ids (the 1-based particle index of Lua and of the
 * observables) and their types (the species' 1-based index in the order the script created
 * them): both from the file's id and species datasets. Files without them, or with ids that are
 * not a permutation of 1..N, keep the order of the groups (alphabetical) and number from 1. */
static particle_ref *particle_order(export_species *sp, int nsp, size_t total) {
  particle_ref *order = calloc(total + 1, sizeof *order);
  if (!order) return NULL;
  int by_id = 1;
  for (int s = 0; s < nsp; s++) by_id = by_id && sp[s].id && sp[s].index;
  for (size_t k = 0; k < total; k++) order[k].s = -1;
  for (int s = 0; by_id && s < nsp; s++)
    for (size_t i = 0; by_id && i < sp[s].n; i++) {
      double id = sp[s].id[i];
      size_t k = id >= 1 && id <= (double)total ? (size_t)id - 1 : total;
      if (k == total || order[k].s >= 0 || sp[s].index[i] != sp[s].index[0] ||
          !(sp[s].index[0] >= 1 && sp[s].index[0] <= nsp))
        by_id = 0;
      else
        order[k] = (particle_ref){s, i};
    }
  if (by_id) return order;
  size_t k = 0;
  for (int s = 0; s < nsp; s++) {
    free(sp[s].index), sp[s].index = malloc((sp[s].n + 1) * sizeof *sp[s].index);
    for (size_t i = 0; i < sp[s].n; i++) {
      if (sp[s].index) sp[s].index[i] = s + 1;
      order[k++] = (particle_ref){s, i};
    }
    if (!sp[s].index) return free(order), NULL;
  }
  return order;
}

/* The z extent of every frame's particles, radius included (the layers move with the plate). */
static void z_bounds(const export_species *sp, int nsp, size_t frames, double *lo, double *hi) {
  *lo = 1e300, *hi = -1e300;
  for (int s = 0; s < nsp; s++)
    for (size_t t = 0; t < frames; t++)
      for (size_t i = 0; i < sp[s].n; i++) {
        double z = sp[s].pos[3 * (t * sp[s].n + i) + 2], r = sp[s].radius[i];
        if (z - r < *lo) *lo = z - r;
        if (z + r > *hi) *hi = z + r;
      }
  if (!(*lo < *hi)) *lo = -1, *hi = 1;
}

/* The dump, in the layout LAMMPS writes with `dump_modify time yes` and OVITO's LAMMPS dump
 * reader maps by column name: id, type (named by element), Position, Velocity, Angular
 * Velocity (omegax..., when the file has spins), Radius, Mass; ITEM: TIME is its Time. */
static void write_dump(FILE *out, const export_species *sp, int nsp, size_t frames,
                       const double *edges, const particle_ref *order, size_t total) {
  int spins = 1;
  for (int s = 0; s < nsp; s++) spins = spins && sp[s].spin;
  double zlo, zhi;
  z_bounds(sp, nsp, frames, &zlo, &zhi);
  for (size_t t = 0; t < frames; t++) {
    fprintf(out, "ITEM: TIME\n%.17g\nITEM: TIMESTEP\n%.0f\nITEM: NUMBER OF ATOMS\n%zu\n",
            sp[0].times[t], sp[0].steps[t], total);
    fprintf(out, "ITEM: BOX BOUNDS pp pp ff\n0 %.9g\n0 %.9g\n%.9g %.9g\n", edges[0], edges[1], zlo,
            zhi);
    fprintf(out, "ITEM: ATOMS id type element x y z vx vy vz%s radius mass\n",
            spins ? " omegax omegay omegaz" : "");
    for (size_t k = 0; k < total; k++) {
      const export_species *s = &sp[order[k].s];
      size_t i = order[k].i, at = 3 * (t * s->n + i);
      const double *r = s->pos + at, *v = s->vel + at;
      fprintf(out, "%zu %.0f %s %.9g %.9g %.9g %.9g %.9g %.9g", k + 1, s->index[i], s->name, r[0],
              r[1], r[2], v[0], v[1], v[2]);
      if (spins) fprintf(out, " %.9g %.9g %.9g", s->spin[at], s->spin[at + 1], s->spin[at + 2]);
      fprintf(out, " %.9g %.9g\n", s->radius[i], s->mass[i]);
    }
  }
}

bl_status bl_output_export_lammps(const char *h5path, const char *dumppath, int overwrite,
                                  char *err, size_t errlen) {
  if (bl_output_check(h5path, err, errlen) != BL_OK) return BL_EIO;
  FILE *probe = overwrite ? NULL : fopen(dumppath, "r");
  if (probe)
    return fclose(probe),
           snprintf(err, errlen, "'%s' exists; remove it or pass --overwrite", dumppath), BL_EIO;
  hid_t f = H5Fopen(h5path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return snprintf(err, errlen, "cannot open '%s' as HDF5", h5path), BL_EIO;
  export_species sp[64];
  memset(sp, 0, sizeof sp);
  int nsp = output_species(f, sp, 64);
  double edges[3] = {0, 0, 0}, *e = NULL;
  size_t frames = SIZE_MAX, total = 0;
  for (int s = 0; s < nsp; s++) {
    char path[128];
    snprintf(path, sizeof path, "/particles/%s/box/edges", sp[s].name);
    if (bl_h5_read_all(f, path, &e) == 3) memcpy(edges, e, sizeof edges);
    free(e), e = NULL;
    read_species(f, &sp[s]);
    if (sp[s].frames < frames) frames = sp[s].frames;
    total += sp[s].n;
  }
  H5Fclose(f);
  bl_status st = BL_OK;
  FILE *out = NULL;
  particle_ref *order = nsp && frames ? particle_order(sp, nsp, total) : NULL;
  if (!nsp || !frames) /* a run killed before its first frame reached the disk */
    st = BL_EIO, snprintf(err, errlen, "'%s' holds no particle frames yet", h5path);
  else if (!order)
    st = BL_EIO, snprintf(err, errlen, "out of memory reading '%s'", h5path);
  else if (!(out = fopen(dumppath, "w")))
    st = BL_EIO, snprintf(err, errlen, "cannot write '%s': %s", dumppath, strerror(errno));
  else
    write_dump(out, sp, nsp, frames, edges, order, total);
  if (out && fclose(out) != 0 && st == BL_OK)
    st = BL_EIO, snprintf(err, errlen, "writing '%s' failed", dumppath);
  free(order);
  for (int s = 0; s < nsp; s++) free_species(&sp[s]);
  return st;
}
