/* SPDX-License-Identifier: GPL-3.0-or-later */
/* statistics.c: what observers compute from their series: the flatness with a block-averaged
 * error, a block-averaged mean, and the table-of-columns storage of time-series observers. */
#include "observer.h"

#include <stdio.h>

#include <gsl/gsl_statistics_double.h>
#include <math.h>

/* Block averaging: 16 blocks of consecutive samples (fewer with few samples); F per block
 * from the block's mean moments; the error is the standard deviation of the block values
 * over sqrt(blocks). With N samples per block far beyond the correlation time, the blocks
 * are independent and this is the standard error of F. */
void bl_flatness(const bl_series *m2, const bl_series *m4, double *f, double *err) {
  size_t n = m2->n;
  double s2 = 0, s4 = 0;
  for (size_t k = 0; k < n; k++) s2 += m2->v[k], s4 += m4->v[k];
  *f = n && s2 > 0 ? (s4 / n) / ((s2 / n) * (s2 / n)) : NAN;
  size_t nb = n >= 64 ? 16 : n / 4;
  *err = NAN;
  if (nb < 2) return;
  double fb[16];
  size_t len = n / nb;
  for (size_t b = 0; b < nb; b++) {
    double a2 = 0, a4 = 0;
    for (size_t k = b * len; k < (b + 1) * len; k++) a2 += m2->v[k], a4 += m4->v[k];
    fb[b] = (a4 / len) / ((a2 / len) * (a2 / len));
  }
  *err = gsl_stats_sd(fb, 1, nb) / sqrt((double)nb);
}

void bl_block_mean(const bl_series *s, double *mean, double *err) {
  size_t n = s->n, nb = n >= 64 ? 16 : n / 4;
  double a = 0;
  for (size_t k = 0; k < n; k++) a += s->v[k];
  *mean = n ? a / n : NAN;
  *err = NAN;
  if (nb < 2) return;
  double mb[16];
  size_t len = n / nb;
  for (size_t b = 0; b < nb; b++) {
    double sum = 0;
    for (size_t k = b * len; k < (b + 1) * len; k++) sum += s->v[k];
    mb[b] = sum / len;
  }
  *err = gsl_stats_sd(mb, 1, nb) / sqrt((double)nb);
}

bl_status bl_columns_init(bl_observer *o, bl_sim *sim, int n) {
  o->state = calloc((size_t)n, sizeof(bl_series));
  return o->state ? BL_OK : bl_fail(sim, BL_ENOMEM, "out of memory");
}

void bl_columns_push(bl_observer *o, const double *row, int n) {
  bl_series *s = o->state;
  for (int c = 0; c < n; c++) bl_series_push(&s[c], row[c]);
}

void bl_columns_result(bl_observer *o, const char *const *names, int n, bl_result *r) {
  bl_series *s = o->state;
  for (int c = 0; c < n; c++) bl_result_series(r, names[c], &s[c]);
}

void bl_columns_free(bl_observer *o, int n) {
  bl_series *s = o->state;
  for (int c = 0; s && c < n; c++) bl_series_free(&s[c]);
}

bl_status bl_named_columns_init(bl_named_columns *c, bl_sim *sim, int n) {
  c->n = n;
  c->col = calloc((size_t)n, sizeof *c->col);
  c->text = calloc((size_t)n, sizeof *c->text);
  c->names = calloc((size_t)n, sizeof *c->names);
  if (!c->col || !c->text || !c->names) return bl_fail(sim, BL_ENOMEM, "out of memory");
  for (int k = 0; k < n; k++) c->names[k] = c->text[k];
  return BL_OK;
}

void bl_named_columns_free(bl_named_columns *c) {
  for (int k = 0; c->col && k < c->n; k++) bl_series_free(&c->col[k]);
  free(c->col), free(c->text), free(c->names);
}

int bl_contact_type_names(const bl_sim *sim, int *type, char (*text)[BL_COLUMN_NAME],
                          const char *prefix) {
  const int ns = bl_species_count(sim);
  int k = 0;
  for (int a = 0; a < ns; a++)
    for (int b = a; b <= ns; b++, k++) {
      const int bb = b == ns ? BL_PLATE : b;
      if (type) type[k] = bl_contact_type(sim, a, bb);
      if (text)
        snprintf(text[k], BL_COLUMN_NAME, "%s%s_%s", prefix, bl_species_name(sim, a),
                 b == ns ? "plate" : bl_species_name(sim, b));
    }
  return k;
}
