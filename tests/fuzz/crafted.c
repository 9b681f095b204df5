/* SPDX-License-Identifier: GPL-3.0-or-later */
/* crafted.c: hand-made damage to the file-reader harness's seeds, each case one edit through the
 * HDF5 API (a count the file does not hold, a string attribute of many elements, a neighbour
 * list that points outside itself, ...), so that the cases stay readable and the repository
 * small. Each edited file goes through the same readers as a fuzzer input (files_gen.c). */
#include "crafted.h"

#include "files_gen.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Element k of a dataset of doubles (or of unsigned long longs, or bytes) set to v. */
static void set_at(hid_t f, const char *path, hid_t type, size_t size, size_t k, const void *v) {
  hid_t d = H5Dopen2(f, path, H5P_DEFAULT), sp = H5Dget_space(d);
  hssize_t n = H5Sget_simple_extent_npoints(sp);
  char *buf = malloc((size_t)n * size);
  H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  memcpy(buf + k * size, v, size);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  free(buf), H5Sclose(sp), H5Dclose(d);
}

static void set_double(hid_t f, const char *path, size_t k, double v) {
  set_at(f, path, H5T_NATIVE_DOUBLE, sizeof v, k, &v);
}

static void set_ull(hid_t f, const char *path, size_t k, unsigned long long v) {
  set_at(f, path, H5T_NATIVE_ULLONG, sizeof v, k, &v);
}

/* A dataset replaced by one that declares dims but stores nothing (chunked, never written). */
static void unstored(hid_t f, const char *path, int rank, const hsize_t *dims) {
  H5Ldelete(f, path, H5P_DEFAULT);
  hsize_t chunk[3] = {1, 1, 1};
  hid_t sp = H5Screate_simple(rank, dims, NULL), pl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(pl, rank, chunk);
  H5Dclose(H5Dcreate2(f, path, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT));
  H5Pclose(pl), H5Sclose(sp);
}

/* Attribute name of object obj replaced by n elements of type (data: n elements). */
static void attr(hid_t f, const char *obj, const char *name, hid_t type, hsize_t n,
                 const void *data) {
  hid_t o = H5Oopen(f, obj, H5P_DEFAULT);
  if (H5Aexists(o, name) > 0) H5Adelete(o, name);
  hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  hid_t a = H5Acreate2(o, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, data);
  H5Aclose(a), H5Sclose(sp), H5Oclose(o);
}

static hid_t fixed_string(size_t size) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, size);
  return t;
}

static void huge_particle_count(hid_t f) {
  unstored(f, "particles/x", 1, (hsize_t[]){1000000000000ULL});
}
static void huge_pair_count(hid_t f) { set_ull(f, "neighbours/counts", 0, 1000000000000000ULL); }
static void first_out_of_range(hid_t f) { set_ull(f, "neighbours/first", 3, 1000000000ULL); }
static void built_n_too_big(hid_t f) { set_ull(f, "neighbours/counts", 1, 1000000ULL); }
static void threads_seed_out_of_range(hid_t f) {
  set_double(f, "simulation/config", 6, 1e300), set_double(f, "simulation/config", 7, -5);
}
static void law_flags_nan(hid_t f) {
  set_double(f, "simulation/laws", 4, NAN), set_double(f, "simulation/laws", 5, 1e300);
}
static void rng_index_negative(hid_t f) {
  unsigned char b = 0x80;
  set_at(f, "simulation/rng", H5T_NATIVE_UCHAR, 1, 624 * sizeof(unsigned long) + 3, &b);
}
static void positions_nan_huge(hid_t f) {
  set_double(f, "particles/x", 0, NAN), set_double(f, "particles/x", 1, 1e300);
  set_double(f, "particles/vz", 2, INFINITY);
}
static void species_out_of_range(hid_t f) {
  int s = 7;
  set_at(f, "particles/species", H5T_NATIVE_INT, sizeof s, 0, &s);
}
static void series_length_huge(hid_t f) { set_ull(f, "observers/o0/column0.n", 0, 1ULL << 60); }
static void scenario_string_array(hid_t f) {
  static char many[1000][64];
  memset(many, 'x', sizeof many);
  hid_t t = fixed_string(64);
  attr(f, "resume", "scenario", t, 1000, many);
  H5Tclose(t);
}
static void scenario_variable_length(hid_t f) {
  hid_t t = fixed_string(H5T_VARIABLE);
  const char *text = "print('from a checkpoint')";
  attr(f, "resume", "scenario", t, 1, &text);
  H5Tclose(t);
}
static void scenario_number(hid_t f) {
  double v[4] = {1, 2, 3, 4};
  attr(f, "resume", "parameters", H5T_NATIVE_DOUBLE, 4, v);
}
static void radius_array(hid_t f) {
  static double v[100];
  attr(f, "particles/a", "radius", H5T_NATIVE_DOUBLE, 100, v);
}
static void no_velocity(hid_t f) { H5Ldelete(f, "particles/b/velocity/value", H5P_DEFAULT); }
static void short_velocity(hid_t f) {
  unstored(f, "particles/b/velocity/value", 3, (hsize_t[]){1, 1, 3});
}
static void huge_positions(hid_t f) {
  unstored(f, "particles/a/position/value", 3, (hsize_t[]){1000000, 1000000, 3});
}
static void attributes_arrays(hid_t f) {
  static double v[500];
  attr(f, "observables/first_collision_b", "beta_same", H5T_NATIVE_DOUBLE, 500, v);
  static char text[300][40];
  memset(text, 'a', sizeof text);
  hid_t t = fixed_string(40);
  attr(f, "parameters", "command_line_parameters", t, 300, text);
  H5Tclose(t);
}
static void strings_for_numbers(hid_t f) {
  H5Ldelete(f, "particles/a/box/edges", H5P_DEFAULT);
  hsize_t three = 3;
  hid_t t = fixed_string(4), sp = H5Screate_simple(1, &three, NULL);
  hid_t d = H5Dcreate2(f, "particles/a/box/edges", t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, "abc\0def\0ghi");
  H5Dclose(d), H5Sclose(sp), H5Tclose(t);
}

typedef struct {
  const char *name, *seed; /* seed: "checkpoint" or "output" */
  void (*edit)(hid_t f);
} crafted_case;

static const crafted_case cases[] = {
    {"huge_particle_count", "checkpoint", huge_particle_count},
    {"huge_pair_count", "checkpoint", huge_pair_count},
    {"first_out_of_range", "checkpoint", first_out_of_range},
    {"built_n_too_big", "checkpoint", built_n_too_big},
    {"threads_seed_out_of_range", "checkpoint", threads_seed_out_of_range},
    {"law_flags_nan", "checkpoint", law_flags_nan},
    {"rng_index_negative", "checkpoint", rng_index_negative},
    {"positions_nan_huge", "checkpoint", positions_nan_huge},
    {"species_out_of_range", "checkpoint", species_out_of_range},
    {"series_length_huge", "checkpoint", series_length_huge},
    {"scenario_string_array", "checkpoint", scenario_string_array},
    {"scenario_variable_length", "checkpoint", scenario_variable_length},
    {"scenario_number", "checkpoint", scenario_number},
    {"radius_array", "output", radius_array},
    {"no_velocity", "output", no_velocity},
    {"short_velocity", "output", short_velocity},
    {"huge_positions", "output", huge_positions},
    {"attributes_arrays", "output", attributes_arrays},
    {"strings_for_numbers", "output", strings_for_numbers},
};

static int copy(const char *from, const char *to) {
  FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
  char buf[1 << 16];
  size_t n;
  while (out && (n = fread(buf, 1, sizeof buf, in)) > 0) fwrite(buf, 1, n, out);
  if (in) fclose(in);
  if (out) fclose(out);
  return out != NULL;
}

int bl_crafted_run(const char *seeds, const char *only) {
  static unsigned char data[1 << 20];
  int status = 0;
  for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
    if (only && strcmp(only, cases[k].name)) continue;
    char from[1024];
    snprintf(from, sizeof from, "%s/%s", seeds, cases[k].seed);
    if (!copy(from, "fz_craft.h5")) return fprintf(stderr, "crafted: cannot read %s\n", from), 1;
    hid_t f = H5Fopen("fz_craft.h5", H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) return fprintf(stderr, "crafted: %s is not HDF5\n", from), 1;
    cases[k].edit(f);
    H5Fclose(f);
    FILE *in = fopen("fz_craft.h5", "rb");
    size_t n = in ? fread(data, 1, sizeof data, in) : 0;
    if (in) fclose(in);
    int leak = bl_files_run(data, n);
    status |= leak;
    printf("%s crafted %s\n", leak ? "LEAK" : "ok", cases[k].name);
  }
  return status;
}
