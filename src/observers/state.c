/* SPDX-License-Identifier: GPL-3.0-or-later */
/* state.c: every kind of field an observer checkpoints (series, lazily made buffers, GSL
 * histograms and running statistics, the collision tracker), built on the visitor's one
 * primitive, raw() (the I/O ring implements it in HDF5). Each observer type lists its fields once
 * (its state() function), so saving and loading cannot drift apart. */
#include "collision_track.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bl_io_loading(const bl_state_io *io) { return io->loading; }

void bl_io_doubles(bl_state_io *io, const char *name, double *v, size_t n) {
  io->raw(io, name, BL_IO_DOUBLE, v, n);
}

void bl_io_bytes(bl_state_io *io, const char *name, void *p, size_t n) {
  io->raw(io, name, BL_IO_UCHAR, p, n);
}

/* A series: its length first (a separate dataset, so that an empty series is exact). */
void bl_io_series(bl_state_io *io, const char *name, bl_series *s) {
  char key[96];
  snprintf(key, sizeof key, "%s.n", name);
  unsigned long long n = s->n;
  io->raw(io, key, BL_IO_ULLONG, &n, 1);
  if (!io->ok) return;
  if (io->loading) {
    size_t cap = n ? (size_t)n : 1;
    if (io->length(io, name) != (long long)cap) {
      io->ok = 0;
      return;
    } /* before allocating */
    double *v = realloc(s->v, cap * sizeof *v);
    if (!v) {
      io->ok = 0;
      return;
    }
    s->v = v, s->cap = cap, s->n = (size_t)n;
  }
  io->raw(io, name, BL_IO_DOUBLE, s->v, s->n);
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
  io->raw(io, key, BL_IO_UCHAR, &flag, 1);
  return io->ok && flag;
}

/* A buffer allocated on first use (NULL until then): a flag, then its bytes. */
void bl_io_buffer(bl_state_io *io, const char *name, void **p, size_t bytes) {
  if (!present(io, name, *p != NULL)) return;
  if (io->loading && !*p && !(*p = malloc(bytes ? bytes : 1))) {
    io->ok = 0;
    return;
  }
  io->raw(io, name, BL_IO_UCHAR, *p, bytes);
}

/* A GSL histogram made at the first sample (NULL before): ranges and bins. */
void bl_io_histogram(bl_state_io *io, const char *name, gsl_histogram **h, size_t nbins) {
  if (!present(io, name, *h != NULL)) return;
  char key[96];
  if (io->loading && !*h && !(*h = gsl_histogram_alloc(nbins))) {
    io->ok = 0;
    return;
  }
  if ((*h)->n != nbins) {
    io->ok = 0;
    return;
  }
  snprintf(key, sizeof key, "%s.range", name);
  io->raw(io, key, BL_IO_DOUBLE, (*h)->range, nbins + 1);
  snprintf(key, sizeof key, "%s.bin", name);
  io->raw(io, key, BL_IO_DOUBLE, (*h)->bin, nbins);
}

/* GSL's running statistics: the public fields of gsl_rstat_workspace (gsl_rstat.h) and of its
 * median workspace, which holds no pointers. */
void bl_io_rstat(bl_state_io *io, const char *name, gsl_rstat_workspace *w) {
  char key[96];
  double m[6] = {w->min, w->max, w->mean, w->M2, w->M3, w->M4};
  unsigned long long n = w->n;
  snprintf(key, sizeof key, "%s.moments", name);
  io->raw(io, key, BL_IO_DOUBLE, m, 6);
  snprintf(key, sizeof key, "%s.n", name);
  io->raw(io, key, BL_IO_ULLONG, &n, 1);
  /* the median's P^2 workspace field by field (as bytes it would carry its padding) */
  gsl_rstat_quantile_workspace *q = w->median_workspace_p;
  double qd[16] = {q->p};
  memcpy(qd + 1, q->q, sizeof q->q), memcpy(qd + 6, q->np, sizeof q->np);
  memcpy(qd + 11, q->dnp, sizeof q->dnp);
  int npos[5];
  memcpy(npos, q->npos, sizeof npos);
  unsigned long long qn = q->n;
  snprintf(key, sizeof key, "%s.median", name);
  io->raw(io, key, BL_IO_DOUBLE, qd, 16);
  snprintf(key, sizeof key, "%s.median_npos", name);
  io->raw(io, key, BL_IO_INT, npos, 5);
  snprintf(key, sizeof key, "%s.median_n", name);
  io->raw(io, key, BL_IO_ULLONG, &qn, 1);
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
  io->raw(io, key, BL_IO_UCHAR, t->open, t->n * BL_TRACK_SLOTS * sizeof *t->open);
  snprintf(key, sizeof key, "%s.dropped", name);
  io->raw(io, key, BL_IO_DOUBLE, &t->dropped, 1);
}

void bl_columns_state(bl_observer *o, bl_state_io *io, int n) {
  bl_io_series_n(io, "column", o->state, n);
}
