/* SPDX-License-Identifier: GPL-3.0-or-later */
/* view_frame.c: one frame of the live view as JSON text, made on the simulation thread: the
 * clock, the plate, per species T_g and mean height, and every centre in micrometres. */
#include "view_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void bl_view_buf_reserve(bl_view_buf *b, size_t more) {
  if (b->failed || b->len + more < b->cap) return;
  size_t cap = 2 * (b->len + more) + 1024;
  char *t = realloc(b->text, cap);
  if (!t) {
    b->failed = 1;
    return;
  }
  b->text = t, b->cap = cap;
}

void bl_view_buf_free(bl_view_buf *b) {
  free(b->text);
  *b = (bl_view_buf){0};
}

static void put(bl_view_buf *b, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  bl_view_buf_reserve(b, (size_t)n + 1);
  if (b->failed) return;
  va_start(ap, fmt);
  vsnprintf(b->text + b->len, b->cap - b->len, fmt, ap);
  va_end(ap);
  b->len += (size_t)n;
}

/* JSON has no NaN or infinity: an undefined quantity (T_g of an empty species) is null. */
static void put_number(bl_view_buf *b, const char *key, double x) {
  if (isfinite(x))
    put(b, "\"%s\":%.6g", key, x);
  else
    put(b, "\"%s\":null", key);
}

/* Species names are the user's text: quotes, backslashes and control characters escaped. */
static void put_string(bl_view_buf *b, const char *s) {
  put(b, "\"");
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      put(b, "\\%c", c);
    else if (c < 0x20)
      put(b, "\\u%04x", c);
    else
      put(b, "%c", c);
  }
  put(b, "\"");
}

/* The centres are the bulk of a frame: integers written by hand, vsnprintf being ten times
 * slower for the thousands of them. */
static char *put_int(char *p, long v) {
  char digits[24];
  int n = 0;
  unsigned long u = v < 0 ? 0UL - (unsigned long)v : (unsigned long)v;
  if (v < 0) *p++ = '-';
  do digits[n++] = (char)('0' + u % 10), u /= 10;
  while (u);
  while (n) *p++ = digits[--n];
  return p;
}

static long micrometres(double x) {
  return isfinite(x) && fabs(x) < 1e9 ? lround(x * 1e6) : 0; /* 1e9 m: a run already failing */
}

static void put_particles(bl_sim *sim, bl_view_buf *b) {
  size_t n = bl_particle_count(sim);
  put(b, ",\"species_of\":[");
  bl_view_buf_reserve(b, 4 * n + 64);
  if (b->failed) return;
  char *p = b->text + b->len;
  for (size_t i = 0; i < n; i++) {
    if (i) *p++ = ',';
    int s = bl_particle_species(sim, i);
    p = put_int(p, bl_particle_glued(sim, i) ? -(s + 1) : s); /* glued: -(species + 1) */
  }
  b->len = (size_t)(p - b->text);
  put(b, "],\"xyz\":[");
  bl_view_buf_reserve(b, 3 * 24 * n + 64);
  if (b->failed) return;
  p = b->text + b->len;
  for (size_t i = 0; i < n; i++) {
    double r[3], v[3], w[3];
    bl_particle_get(sim, i, r, v, w);
    for (int k = 0; k < 3; k++) {
      if (i || k) *p++ = ',';
      p = put_int(p, micrometres(r[k]));
    }
  }
  b->len = (size_t)(p - b->text);
  put(b, "]");
}

/* Per species T_g = <m (vx^2 + vy^2) / 2> and the mean height of the centres, as the thermo
 * line defines them, in one pass over the particles (bl_sim_thermo would also walk the
 * neighbour list twice, for contacts and elastic energy, which the view does not show). */
static void put_species(bl_sim *sim, bl_view_buf *b) {
  enum { MAX = 64 }; /* species beyond it are listed without statistics */
  int ns = bl_species_count(sim);
  size_t count[MAX] = {0};
  double kinetic[MAX] = {0}, height[MAX] = {0};
  for (size_t i = 0, n = bl_particle_count(sim); i < n; i++) {
    int s = bl_particle_species(sim, i);
    if (s < 0 || s >= MAX) continue;
    double r[3], v[3], w[3];
    bl_particle_get(sim, i, r, v, w);
    count[s]++;
    kinetic[s] += 0.5 * bl_species_mass(sim, s) * (v[0] * v[0] + v[1] * v[1]);
    height[s] += r[2];
  }
  put(b, ",\"species\":[");
  for (int s = 0; s < ns; s++) {
    put(b, "%s{\"name\":", s ? "," : "");
    put_string(b, bl_species_name(sim, s));
    put(b, ",\"radius\":%.6g", bl_species_radius(sim, s));
    if (s < MAX) {
      double n = count[s] ? (double)count[s] : NAN;
      put(b, ",\"count\":%zu,", count[s]);
      put_number(b, "T_g", kinetic[s] / n);
      put(b, ",");
      put_number(b, "height", height[s] / n);
    }
    put(b, "}");
  }
  put(b, "]");
}

void bl_view_frame(bl_sim *sim, unsigned long seq, double wall, bl_view_buf *out) {
  out->len = 0, out->failed = 0;
  double lx, ly, amplitude, frequency;
  bl_sim_box(sim, &lx, &ly);
  bl_plate_now(sim, &amplitude, &frequency);
  double omega = 2 * M_PI * frequency, g = bl_sim_gravity(sim);
  put(out, "data: {\"seq\":%lu,\"step\":%llu,", seq, (unsigned long long)bl_sim_step(sim));
  put_number(out, "time", bl_sim_time(sim));
  put(out, ",\"wall\":%.6f,\"box\":[%.6g,%.6g],", wall, lx, ly);
  put_number(out, "plate", bl_plate_height(sim));
  put(out, ",");
  put_number(out, "gamma",
             bl_plate_is_custom(sim) || !(g > 0) ? NAN : amplitude * omega * omega / g);
  put(out, ",\"particles\":%zu", bl_particle_count(sim));
  put_species(sim, out);
  put_particles(sim, out);
  put(out, "}\n\n");
}
