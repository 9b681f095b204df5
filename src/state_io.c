/* state_io.c: an observer's accumulators to a checkpoint and back, from one description. Each
 * observer type lists its fields once (its state() function); writing stores each field as a
 * dataset of the observer's group, reading fills the same fields (series resized, histograms
 * and lazily made buffers allocated), so saving and loading cannot drift apart. */
#include "collision_track.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

struct bl_state_io {
  hid_t group;
  int loading, ok;
};

int bl_io_loading(const bl_state_io *io) { return io->loading; }

/* The bytes dataset d may occupy: its elements, rounded up to whole chunks when chunked. */
static hsize_t most_bytes(hid_t d, hid_t sp, size_t size) {
  hsize_t dims[H5S_MAX_RANK], chunk[H5S_MAX_RANK], bytes = size;
  int rank = H5Sget_simple_extent_dims(sp, dims, NULL);
  hid_t pl = H5Dget_create_plist(d);
  int chunked = pl >= 0 && H5Pget_layout(pl) == H5D_CHUNKED &&
                H5Pget_chunk(pl, rank, chunk) == rank;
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
  hsize_t most = n >= 0 && size ? most_bytes(d, sp, size) : 0;
  if (sp >= 0) H5Sclose(sp);
  if (t >= 0) H5Tclose(t);
  if (n < 0 || !size || (hsize_t)n > ((hsize_t)1 << 50) / size) return -1;
  hsize_t stored = H5Dget_storage_size(d);
  return stored >= (hsize_t)n * size && stored <= most ? n : -1;
}

static hssize_t length(hid_t g, const char *name) {
  hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return -1;
  hssize_t n = bl_h5_count(d);
  H5Dclose(d);
  return n;
}

/* One dataset of n elements (n = 0 is stored as one element, flagged by the "empty" name). */
static void raw(bl_state_io *io, const char *name, hid_t type, void *p, size_t n) {
  if (!io->ok) return;
  hsize_t dims = n ? n : 1;
  if (io->loading) {
    if (length(io->group, name) != (hssize_t)dims) { io->ok = 0; return; }
    if (!n) return;
    hid_t d = H5Dopen2(io->group, name, H5P_DEFAULT);
    io->ok = d >= 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p) >= 0;
    if (d >= 0) H5Dclose(d);
    return;
  }
  static const double zero[2] = {0, 0};
  hid_t sp = H5Screate_simple(1, &dims, NULL);
  hid_t d = H5Dcreate2(io->group, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  io->ok = d >= 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, n ? p : zero) >= 0;
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
}

void bl_io_doubles(bl_state_io *io, const char *name, double *v, size_t n) {
  raw(io, name, H5T_NATIVE_DOUBLE, v, n);
}

void bl_io_bytes(bl_state_io *io, const char *name, void *p, size_t n) {
  raw(io, name, H5T_NATIVE_UCHAR, p, n);
}

/* A series: its length first (a separate dataset, so that an empty series is exact). */
void bl_io_series(bl_state_io *io, const char *name, bl_series *s) {
  char key[96];
  snprintf(key, sizeof key, "%s.n", name);
  unsigned long long n = s->n;
  raw(io, key, H5T_NATIVE_ULLONG, &n, 1);
  if (!io->ok) return;
  if (io->loading) {
    size_t cap = n ? (size_t)n : 1;
    if (length(io->group, name) != (hssize_t)cap) { io->ok = 0; return; } /* before allocating */
    double *v = realloc(s->v, cap * sizeof *v);
    if (!v) { io->ok = 0; return; }
    s->v = v, s->cap = cap, s->n = (size_t)n;
  }
  raw(io, name, H5T_NATIVE_DOUBLE, s->v, s->n);
}

void bl_io_series_n(bl_state_io *io, const char *prefix, bl_series *s, int n) {
  for (int k = 0; k < n; k++) {
    char key[80];
    snprintf(key, sizeof key, "%s%d", prefix, k);
    bl_io_series(io, key, &s[k]);
  }
}

/* The "made on first use" flag of a lazily allocated field: stored, or read back; returns
 * whether the field's contents follow. */
static int present(bl_state_io *io, const char *name, int made) {
  char key[96];
  snprintf(key, sizeof key, "%s.present", name);
  unsigned char flag = made != 0;
  raw(io, key, H5T_NATIVE_UCHAR, &flag, 1);
  return io->ok && flag;
}

/* A buffer allocated on first use (NULL until then): a flag, then its bytes. */
void bl_io_buffer(bl_state_io *io, const char *name, void **p, size_t bytes) {
  if (!present(io, name, *p != NULL)) return;
  if (io->loading && !*p && !(*p = malloc(bytes ? bytes : 1))) { io->ok = 0; return; }
  raw(io, name, H5T_NATIVE_UCHAR, *p, bytes);
}

/* A GSL histogram made at the first sample (NULL before): ranges and bins. */
void bl_io_histogram(bl_state_io *io, const char *name, gsl_histogram **h, size_t nbins) {
  if (!present(io, name, *h != NULL)) return;
  char key[96];
  if (io->loading && !*h && !(*h = gsl_histogram_alloc(nbins))) { io->ok = 0; return; }
  if ((*h)->n != nbins) { io->ok = 0; return; }
  snprintf(key, sizeof key, "%s.range", name);
  raw(io, key, H5T_NATIVE_DOUBLE, (*h)->range, nbins + 1);
  snprintf(key, sizeof key, "%s.bin", name);
  raw(io, key, H5T_NATIVE_DOUBLE, (*h)->bin, nbins);
}

/* GSL's running statistics: the public fields of gsl_rstat_workspace (gsl_rstat.h) and of its
 * median workspace, which holds no pointers. */
void bl_io_rstat(bl_state_io *io, const char *name, gsl_rstat_workspace *w) {
  char key[96];
  double m[6] = {w->min, w->max, w->mean, w->M2, w->M3, w->M4};
  unsigned long long n = w->n;
  snprintf(key, sizeof key, "%s.moments", name);
  raw(io, key, H5T_NATIVE_DOUBLE, m, 6);
  snprintf(key, sizeof key, "%s.n", name);
  raw(io, key, H5T_NATIVE_ULLONG, &n, 1);
  /* the median's P^2 workspace field by field (as bytes it would carry its padding) */
  gsl_rstat_quantile_workspace *q = w->median_workspace_p;
  double qd[16] = {q->p};
  memcpy(qd + 1, q->q, sizeof q->q), memcpy(qd + 6, q->np, sizeof q->np);
  memcpy(qd + 11, q->dnp, sizeof q->dnp);
  int npos[5];
  memcpy(npos, q->npos, sizeof npos);
  unsigned long long qn = q->n;
  snprintf(key, sizeof key, "%s.median", name);
  raw(io, key, H5T_NATIVE_DOUBLE, qd, 16);
  snprintf(key, sizeof key, "%s.median_npos", name);
  raw(io, key, H5T_NATIVE_INT, npos, 5);
  snprintf(key, sizeof key, "%s.median_n", name);
  raw(io, key, H5T_NATIVE_ULLONG, &qn, 1);
  if (io->loading && io->ok) {
    q->p = qd[0];
    memcpy(q->q, qd + 1, sizeof q->q), memcpy(q->np, qd + 6, sizeof q->np);
    memcpy(q->dnp, qd + 11, sizeof q->dnp), memcpy(q->npos, npos, sizeof npos);
    q->n = (size_t)qn;
    w->min = m[0], w->max = m[1], w->mean = m[2], w->M2 = m[3], w->M3 = m[4], w->M4 = m[5];
    w->n = (size_t)n;
  }
}

/* The collision tracker: the contacts open now, by particle. */
void bl_io_tracker(bl_state_io *io, const char *name, bl_tracker *t) {
  char key[96];
  snprintf(key, sizeof key, "%s.open", name);
  raw(io, key, H5T_NATIVE_UCHAR, t->open, t->n * BL_TRACK_SLOTS * sizeof *t->open);
  snprintf(key, sizeof key, "%s.dropped", name);
  raw(io, key, H5T_NATIVE_DOUBLE, &t->dropped, 1);
}

void bl_columns_state(bl_observer *o, bl_state_io *io, int n) {
  bl_io_series_n(io, "column", o->state, n);
}

/* Every observer of sim under group g: its type and options must match what the script attached
 * again when loading. Returns 1 on success; on failure writes the reason to err. */
int bl_observers_state(bl_sim *sim, hid_t g, int loading, char *err, size_t errlen) {
  int n = sim->nobservers;
  int saved = n;
  bl_state_io top = {g, loading, 1};
  raw(&top, "count", H5T_NATIVE_INT, &saved, 1);
  if (!top.ok) return snprintf(err, errlen, "no observer state in the checkpoint"), 0;
  if (saved != n)
    return snprintf(err, errlen, "the checkpointed run had %d observer(s), this one attached %d",
                    saved, n), 0;
  for (int k = 0; k < n; k++) {
    bl_observer *o = sim->observers[k];
    char gname[32], type[64] = {0};
    snprintf(gname, sizeof gname, "o%d", k);
    hid_t og = loading ? H5Gopen2(g, gname, H5P_DEFAULT)
                       : H5Gcreate2(g, gname, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (og < 0) return snprintf(err, errlen, "observer %d: missing from the checkpoint", k + 1), 0;
    bl_state_io io = {og, loading, 1};
    snprintf(type, sizeof type, "%s", o->type->name);
    char want[64];
    memcpy(want, type, sizeof want);
    raw(&io, "type", H5T_NATIVE_CHAR, type, sizeof type);
    type[sizeof type - 1] = 0;
    if (io.ok && strcmp(type, want)) {
      H5Gclose(og);
      return snprintf(err, errlen, "observer %d is '%s' here but '%s' in the checkpoint", k + 1,
                      want, type), 0;
    }
    bl_io_doubles(&io, "next", &o->next, 1);
    if (o->type->state) o->type->state(o, &io);
    H5Gclose(og);
    if (!io.ok)
      return snprintf(err, errlen, "observer %d ('%s'): its state does not match the checkpoint "
                                   "(other options?)", k + 1, want), 0;
  }
  return 1;
}
