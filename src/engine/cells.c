/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cells.c: the neighbour search. A cell grid over xy (the layers are thin, so columns suffice)
 * builds a Verlet list with a skin; it is rebuilt only when a particle has moved half the skin.
 * Spring histories are carried across rebuilds. A brute-force search is the reference. */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void bl_nlist_free(bl_nlist *nl) {
  free(nl->first), free(nl->nbr), free(nl->zx), free(nl->zy), free(nl->zz), free(nl->touch);
  free(nl->own), free(nl->image);
  free(nl->cell_start), free(nl->cell_items);
  free(nl->hist_first), free(nl->hist_nbr), free(nl->hist_z), free(nl->hist_touch);
  for (int t = 0; t < nl->parts_cap; t++) free(nl->parts[t].nbr), free(nl->parts[t].image);
  free(nl->parts);
  memset(nl, 0, sizeof *nl);
}

static int resize(void **p, size_t n, size_t size) {
  void *q = realloc(*p, n ? n * size : size);
  if (!q) return 0;
  *p = q;
  return 1;
}

static int pairs_reserve(bl_nlist *nl, size_t cap) {
  if (cap <= nl->cap) return 1;
  cap = cap < 2 * nl->cap ? 2 * nl->cap : cap;
  int ok = resize((void **)&nl->nbr, cap, sizeof(uint32_t)) &&
           resize((void **)&nl->zx, cap, sizeof(double)) &&
           resize((void **)&nl->zy, cap, sizeof(double)) &&
           resize((void **)&nl->zz, cap, sizeof(double)) && resize((void **)&nl->touch, cap, 1);
  if (ok) nl->cap = cap;
  return ok;
}

static double wrap(double x, double l) {
  if (x >= 0 && x < l) return x; /* (fmod's result then, without its cost) */
  x = fmod(x, l);
  return x < 0 ? x + l : (x >= l ? 0 : x);
}

static int near(const bl_sim *sim, size_t i, size_t j, double margin) {
  const bl_particles *p = &sim->p;
  double dx = bl_min_image(p->x[j] - p->x[i], sim->cfg.lx);
  double dy = bl_min_image(p->y[j] - p->y[i], sim->cfg.ly);
  double dz = p->z[j] - p->z[i], s = bl_radius(p, i) + bl_radius(p, j) + margin;
  return dx * dx + dy * dy + dz * dz < s * s;
}

/* The arrays of the current list only (not carried across a rebuild): owners and images. */
static int shift_reserve(bl_nlist *nl, size_t cap) {
  if (cap <= nl->shift_cap) return 1;
  if (!resize((void **)&nl->own, cap, sizeof(uint32_t)) || !resize((void **)&nl->image, cap, 1))
    return 0;
  nl->shift_cap = cap;
  return 1;
}

/* Appends j to the list with the image shift (ix, iy) that makes x[j] + ix lx - x[i] the
 * minimum image (positions are wrapped into the box at the build, so the shift is -1, 0 or 1
 * box length). */
static int push(bl_sim *sim, size_t i, size_t j, int ix, int iy) {
  bl_nlist *nl = &sim->nl;
  if (nl->npairs == nl->cap && !pairs_reserve(nl, nl->cap ? 2 * nl->cap : 1024)) return 0;
  if (nl->npairs >= nl->shift_cap &&
      !shift_reserve(nl, nl->cap > nl->shift_cap ? nl->cap : 2 * nl->shift_cap + 1024))
    return 0;
  nl->image[nl->npairs] = BL_IMAGE(ix, iy);
  nl->own[nl->npairs] = (uint32_t)i;
  nl->nbr[nl->npairs] = (uint32_t)j;
  nl->zx[nl->npairs] = nl->zy[nl->npairs] = nl->zz[nl->npairs] = 0;
  nl->touch[nl->npairs] = 0;
  nl->npairs++;
  return 1;
}

/* Appends j to a thread's rows (a shared build): owners, springs and touch states are set when
 * the rows are copied into the list. */
static int part_push(bl_list_part *part, size_t j, int ix, int iy) {
  if (part->n == part->cap) {
    const size_t cap = part->cap ? 2 * part->cap : 1024;
    if (!resize((void **)&part->nbr, cap, sizeof(uint32_t)) ||
        !resize((void **)&part->image, cap, 1))
      return part->failed = 1, 0;
    part->cap = cap;
  }
  part->nbr[part->n] = (uint32_t)j, part->image[part->n] = BL_IMAGE(ix, iy);
  part->n++;
  return 1;
}

/* Appends pair (i, j) to the list, or to a thread's rows when part is set. */
static int list_push(bl_sim *sim, bl_list_part *part, size_t i, size_t j, int ix, int iy) {
  return part ? part_push(part, j, ix, iy) : push(sim, i, j, ix, iy);
}

/* The cell index along one axis, clamped to [0, n); a NaN coordinate gives 0 (see push). */
static int cell_index(double u, int n) { return u >= 1 ? (u < n ? (int)u : n - 1) : 0; }

static int cell_of(const bl_nlist *nl, double x, double y) {
  return cell_index(y / nl->cw_y, nl->ncy) * nl->ncx + cell_index(x / nl->cw_x, nl->ncx);
}

/* Counting sort of particles into cells: cell c holds cell_items[cell_start[c] ..
 * cell_start[c+1]), in increasing particle index (filled from the back). */
static int bin_particles(bl_sim *sim) {
  bl_nlist *nl = &sim->nl;
  const bl_particles *p = &sim->p;
  size_t ncell = (size_t)nl->ncx * nl->ncy;
  if (ncell + 1 > nl->cells_cap) {
    if (!resize((void **)&nl->cell_start, ncell + 1, sizeof(uint32_t))) return 0;
    nl->cells_cap = ncell + 1;
  }
  if (p->n > nl->items_cap) {
    if (!resize((void **)&nl->cell_items, p->n, sizeof(uint32_t))) return 0;
    nl->items_cap = p->n;
  }
  memset(nl->cell_start, 0, (ncell + 1) * sizeof(uint32_t));
  for (size_t i = 0; i < p->n; i++) nl->cell_start[cell_of(nl, p->x[i], p->y[i]) + 1]++;
  for (size_t c = 0; c < ncell; c++) nl->cell_start[c + 1] += nl->cell_start[c];
  for (size_t i = p->n; i-- > 0;) /* cell_start[c+1] walks down from the end of cell c */
    nl->cell_items[--nl->cell_start[cell_of(nl, p->x[i], p->y[i]) + 1]] = (uint32_t)i;
  for (size_t c = 0; c < ncell; c++) nl->cell_start[c] = nl->cell_start[c + 1];
  nl->cell_start[ncell] = (uint32_t)p->n;
  return 1;
}

/* The neighbour cell c + o along an axis of n cells (o in {-1, 0, 1}, n >= 3), wrapped, and in
 * *r the boxes that separate a particle there from cell c (+1: the cell left of the first is
 * the last, a box to the right): the r of the minimum image d - l rint(d / l) of every pair
 * within range (a cell is at least the range wide, so |d / l - r| < 1/3 for those, and
 * rint(d / l) = r). */
static int neighbour_cell(int c, int o, int n, int *r) {
  const int m = c + o;
  *r = m < 0 ? 1 : (m >= n ? -1 : 0);
  return m < 0 ? m + n : (m >= n ? m - n : m);
}

/* i's list from the 3 x 3 cells around it. The test is near()'s, d - l rint(d / l) with the
 * cell's r for rint(d / l) (the same rounding, so the same list), without its divisions. */
static int list_cells(bl_sim *sim, bl_list_part *part, size_t i) {
  bl_nlist *nl = &sim->nl;
  const bl_particles *p = &sim->p;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly, xi = p->x[i], yi = p->y[i], zi = p->z[i];
  const double ri = bl_radius(p, i), skin = sim->cfg.skin;
  const int cx = cell_index(xi / nl->cw_x, nl->ncx), cy = cell_index(yi / nl->cw_y, nl->ncy);
  for (int oy = -1; oy <= 1; oy++) {
    int ry;
    const int row = neighbour_cell(cy, oy, nl->ncy, &ry) * nl->ncx;
    for (int ox = -1; ox <= 1; ox++) {
      int rx;
      const int c = row + neighbour_cell(cx, ox, nl->ncx, &rx);
      for (size_t k = nl->cell_start[c]; k < nl->cell_start[c + 1]; k++) {
        const size_t j = nl->cell_items[k];
        if (!bl_nlist_owns(p, i, j)) continue;
        const double dx = (p->x[j] - xi) - lx * rx, dy = (p->y[j] - yi) - ly * ry;
        const double dz = p->z[j] - zi, s = ri + bl_radius(p, j) + skin;
        if (dx * dx + dy * dy + dz * dz < s * s && !list_push(sim, part, i, j, -rx, -ry)) return 0;
      }
    }
  }
  return 1;
}

static int list_brute(bl_sim *sim, bl_list_part *part, size_t i) {
  const bl_particles *p = &sim->p;
  for (size_t j = 0; j < p->n; j++) {
    if (!bl_nlist_owns(p, i, j) || !near(sim, i, j, sim->cfg.skin)) continue;
    /* -1, 0 or 1 boxes (positions are wrapped); by sign, so that a non-finite position, which
     * the state check stops within 64 steps, never reaches an int conversion (undefined for
     * NaN) */
    const double rx = rint((p->x[j] - p->x[i]) / sim->cfg.lx),
                 ry = rint((p->y[j] - p->y[i]) / sim->cfg.ly);
    if (!list_push(sim, part, i, j, rx > 0 ? -1 : rx < 0 ? 1 : 0, ry > 0 ? -1 : ry < 0 ? 1 : 0))
      return 0;
  }
  return 1;
}

/* Keeps the springs of the touching pairs of the current list, the only history a rebuild
 * carries over, in CSR form by first particle (hist_first over the old_n + 1 particles of the
 * last build): a few entries per particle where a copy of the whole old list would be about
 * three times more memory. By id, both the rows and the partners, so that a sort of the storage
 * between this and the new list's rows leaves them meaningful (the particles of the last build
 * are ids [0, old_n), in slots [0, old_n)). */
static int keep_history(bl_nlist *nl, const bl_particles *p, size_t old_n) {
  size_t m = 0; /* (counted over the rows it copies below) */
  for (size_t i = 0; i < old_n; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) m += nl->touch[k] != 0;
  /* 32-bit offsets: 4e9 touching pairs would need some 1e9 particles (400 GB) */
  if (m > UINT32_MAX) return 0;
  if (old_n + 1 > nl->hist_first_cap) {
    if (!resize((void **)&nl->hist_first, old_n + 1, sizeof(uint32_t))) return 0;
    nl->hist_first_cap = old_n + 1;
  }
  if (m > nl->hist_cap) {
    size_t cap = m + m / 2 + 64;
    if (!resize((void **)&nl->hist_nbr, cap, sizeof(uint32_t)) ||
        !resize((void **)&nl->hist_z, 3 * cap, sizeof(double)) ||
        !resize((void **)&nl->hist_touch, cap, 1))
      return 0;
    nl->hist_cap = cap;
  }
  m = 0;
  for (size_t q = 0; q < old_n; q++) {
    const size_t i = bl_slot(p, q);
    nl->hist_first[q] = (uint32_t)m;
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++)
      if (nl->touch[k]) {
        nl->hist_nbr[m] = (uint32_t)bl_id(p, nl->nbr[k]);
        nl->hist_z[3 * m] = nl->zx[k], nl->hist_z[3 * m + 1] = nl->zy[k];
        nl->hist_z[3 * m + 2] = nl->zz[k];
        nl->hist_touch[m] = nl->touch[k];
        m++;
      }
  }
  nl->hist_first[old_n] = (uint32_t)m;
  return 1;
}

/* Finds the kept spring of pair (a, b) (ids) among a's; returns its entry or SIZE_MAX. */
static size_t old_slot(const bl_nlist *nl, size_t old_n, size_t a, size_t b) {
  if (a >= old_n) return SIZE_MAX;
  for (size_t k = nl->hist_first[a]; k < nl->hist_first[a + 1]; k++)
    if (nl->hist_nbr[k] == b) return k;
  return SIZE_MAX;
}

/* The kept springs back on particle i's pairs (i a slot), list entries [k0, k1). */
static void carry_history(bl_nlist *nl, const bl_particles *p, size_t i, size_t k0, size_t k1,
                          size_t old_n) {
  const size_t a = bl_id(p, i);
  for (size_t k = k0; k < k1; k++) {
    size_t b = bl_id(p, nl->nbr[k]), s = old_slot(nl, old_n, a, b);
    int flip = 0;
    if (s == SIZE_MAX) s = old_slot(nl, old_n, b, a), flip = 1;
    if (s == SIZE_MAX) continue;
    /* the pair may come back the other way round (a particle glued or unglued, or a sort,
     * changes which one owns it): the spring is j's displacement relative to i, so it changes
     * sign */
    const double sgn = flip ? -1.0 : 1.0;
    nl->zx[k] = sgn * nl->hist_z[3 * s], nl->zy[k] = sgn * nl->hist_z[3 * s + 1];
    nl->zz[k] = sgn * nl->hist_z[3 * s + 2];
    nl->touch[k] = nl->hist_touch[s]; /* touching, and sticking or slipping (contact_terms.h) */
  }
}

static bl_status list_oom(bl_sim *sim) {
  return bl_fail(sim, BL_ENOMEM, "out of memory building the neighbour list");
}

/* A build that failed once the old list was no longer meaningful (its rows half rewritten, or
 * by the slots before a sort): an empty, consistent list instead, invalid, and the springs kept
 * (by id) for the next build, which begins without keeping them from this one. */
static bl_status list_failed(bl_sim *sim) {
  bl_nlist *nl = &sim->nl;
  const size_t n = sim->p.n;
  memset(nl->first, 0, (n + 1) * sizeof *nl->first);
  nl->npairs = 0, nl->valid = 0, nl->built_n = n;
  nl->hist_pending = nl->had_old;
  sim->forces_valid = 0;
  return list_oom(sim);
}

bl_status bl_nlist_build_begin(bl_sim *sim, int nt) {
  bl_nlist *nl = &sim->nl;
  bl_particles *p = &sim->p;
  double lx = sim->cfg.lx, ly = sim->cfg.ly;
  nl->cutoff = 2 * bl_max_radius(sim) + sim->cfg.skin;
  if (p->n > BL_NLIST_MAX)
    return bl_fail(sim, BL_EINVAL, "the neighbour list holds at most %lu particles (got %zu)",
                   (unsigned long)BL_NLIST_MAX, p->n);
  if (p->n && (lx < 2 * nl->cutoff || ly < 2 * nl->cutoff))
    return bl_fail(sim, BL_EINVAL,
                   "the box (%g x %g m) must be at least twice the interaction range %g m", lx, ly,
                   nl->cutoff);
  for (size_t i = 0; i < p->n; i++) p->x[i] = wrap(p->x[i], lx), p->y[i] = wrap(p->y[i], ly);
  bl_xyzr_sync(p, 0, p->n);
  if (!nl->hist_pending) { /* (else a build that failed after keeping them left them kept) */
    nl->had_old = nl->first != NULL; /* ids are stable, so an old list stays meaningful */
    nl->old_n = nl->had_old ? nl->built_n : 0;
    if (nl->had_old && !keep_history(nl, p, nl->old_n)) goto oom;
  }
  if (p->n + 1 > nl->first_cap) {
    if (!resize((void **)&nl->first, p->n + 1, sizeof(size_t))) goto oom;
    nl->first_cap = p->n + 1;
  }
  if (nt > 1 && nt > nl->parts_cap) {
    bl_list_part *parts = realloc(nl->parts, (size_t)nt * sizeof *parts);
    if (!parts) goto oom;
    memset(parts + nl->parts_cap, 0, (size_t)(nt - nl->parts_cap) * sizeof *parts);
    nl->parts = parts, nl->parts_cap = nt;
  }
  /* one thread writes its rows straight into the list (its room taken before a sort: every
   * failure until then leaves the old list as it was, by the slots it was built with) */
  if (nt <= 1 && (!pairs_reserve(nl, 8 * p->n + 16) || !shift_reserve(nl, nl->cap))) goto oom;
  /* cells at least one interaction range wide, and not more of them than about 4 per particle
   * (a huge sparse box would otherwise allocate a huge grid; larger cells stay correct) */
  double fx = lx / nl->cutoff, fy = ly / nl->cutoff, most = 4.0 * (double)p->n + 64;
  /* a vanishing range (no particles, a skin of 5e-324) makes fx infinite, and inf * 0 below a NaN */
  if (!(fx <= most)) fx = most;
  if (!(fy <= most)) fy = most;
  if (fx * fy > most) {
    double shrink = sqrt(most / (fx * fy));
    fx *= shrink, fy *= shrink;
  }
  nl->ncx = (int)fx, nl->ncy = (int)fy;
  if (nl->ncx >= 3 && nl->ncy >= 3) {
    nl->cw_x = lx / nl->ncx, nl->cw_y = ly / nl->ncy;
    if (!bin_particles(sim)) goto oom;
    /* the storage in the cells' order where a sort is due (the springs are kept by id), and the
     * cells binned anew with the new slots */
    if (bl_order_due(sim)) {
      /* (the runs' room first, while a failure still leaves the old list meaningful; after the
       * sort neither the runs nor the bins need more memory than they have now) */
      if (bl_particles_runs(p) != BL_OK) goto oom;
      bl_order_sort(sim);
      if (bl_particles_runs(p) != BL_OK || !bin_particles(sim)) goto oom_sorted;
    } else if (p->order_age != BL_ORDER_NEVER) {
      p->order_age++;
    }
  }
  nl->npairs = 0, nl->failed = 0;
  return BL_OK;
oom_sorted: /* the old list's rows are by the slots before the sort */
  return list_failed(sim);
oom: /* before the sort: the old list and its rows untouched */
  return list_oom(sim);
}

/* Thread t's rows: first[i] for each of its particles i (an offset within its part where
 * threads share the build) and the pairs. */
void bl_nlist_build_rows(bl_sim *sim, int t, int nt) {
  bl_nlist *nl = &sim->nl;
  const bl_particles *p = &sim->p;
  const int cells = nl->ncx >= 3 && nl->ncy >= 3;
  /* a thread's part in a local copy while it grows: the parts of the threads lie side by side,
   * in the same cache lines */
  bl_list_part local = nt > 1 ? nl->parts[t] : (bl_list_part){0};
  bl_list_part *part = nt > 1 ? &local : NULL;
  size_t lo, hi;
  bl_thread_range(sim, t, nt, &lo, &hi);
  local.n = 0, local.failed = 0;
  for (size_t i = lo; i < hi; i++) {
    nl->first[i] = part ? part->n : nl->npairs;
    if (!p->glued[i] && !(cells ? list_cells(sim, part, i) : list_brute(sim, part, i))) {
      if (part) /* (join reports it) */
        local.failed = 1;
      else
        nl->failed = 1;
      break;
    }
  }
  if (part) nl->parts[t] = local;
}

bl_status bl_nlist_build_join(bl_sim *sim, int nt) {
  bl_nlist *nl = &sim->nl;
  bl_particles *p = &sim->p;
  if (nt > 1) {
    size_t total = 0;
    for (int t = 0; t < nt; t++) {
      if (nl->parts[t].failed) goto oom;
      nl->parts[t].base = total;
      total += nl->parts[t].n;
    }
    if (!pairs_reserve(nl, total) || !shift_reserve(nl, nl->cap)) goto oom;
    nl->npairs = total;
  } else if (nl->failed) {
    goto oom;
  }
  nl->first[p->n] = nl->npairs;
  nl->plate_z0 = sim->plate.z;
  nl->built_n = p->n;
  nl->valid = 1;
  nl->hist_pending = 0;
  sim->stats.rebuilds++;
  return BL_OK;
oom: /* the rows written so far are neither the old list nor the new one */
  return list_failed(sim);
}

/* Thread t's rows into the list (where they were apart), their springs carried over, and the
 * positions of its particles noted for the rebuild criterion. */
void bl_nlist_build_finish(bl_sim *sim, int t, int nt) {
  bl_nlist *nl = &sim->nl;
  bl_particles *p = &sim->p;
  size_t lo, hi;
  bl_thread_range(sim, t, nt, &lo, &hi);
  const int carry = nl->had_old;
  if (nt > 1) {
    const bl_list_part *part = &nl->parts[t];
    const size_t b = part->base;
    if (part->n) { /* (a part that never grew has no arrays: no copies from NULL) */
      memcpy(nl->nbr + b, part->nbr, part->n * sizeof *nl->nbr);
      memcpy(nl->image + b, part->image, part->n);
      memset(nl->zx + b, 0, part->n * sizeof *nl->zx);
      memset(nl->zy + b, 0, part->n * sizeof *nl->zy);
      memset(nl->zz + b, 0, part->n * sizeof *nl->zz);
      memset(nl->touch + b, 0, part->n);
    }
    for (size_t i = lo; i < hi; i++) {
      /* (first[hi] is the next thread's, which may be adding its base to it now) */
      const size_t end = b + (i + 1 < hi ? nl->first[i + 1] : part->n); /* (offsets in the part) */
      nl->first[i] += b;
      for (size_t k = nl->first[i]; k < end; k++) nl->own[k] = (uint32_t)i;
      if (carry) carry_history(nl, p, i, nl->first[i], end, nl->old_n);
    }
  } else if (carry) {
    for (size_t i = lo; i < hi; i++)
      carry_history(nl, p, i, nl->first[i], nl->first[i + 1], nl->old_n);
  }
  if (hi > lo) { /* (no particles: perhaps no arrays) */
    memcpy(p->x0 + lo, p->x + lo, (hi - lo) * sizeof(double));
    memcpy(p->y0 + lo, p->y + lo, (hi - lo) * sizeof(double));
    memcpy(p->z0 + lo, p->z + lo, (hi - lo) * sizeof(double));
  }
}

bl_status bl_nlist_build(bl_sim *sim) {
  bl_status st = bl_nlist_build_begin(sim, 1);
  if (st != BL_OK) return st;
  bl_nlist_build_rows(sim, 0, 1);
  if ((st = bl_nlist_build_join(sim, 1)) != BL_OK) return st;
  bl_nlist_build_finish(sim, 0, 1);
  return BL_OK;
}

void bl_nlist_shift(const bl_sim *sim, size_t k, double *ox, double *oy) {
  const int c = sim->nl.image[k];
  *ox = (c % 3 - 1) * sim->cfg.lx, *oy = (c / 3 - 1) * sim->cfg.ly;
}

int bl_nlist_adopt(bl_sim *sim, const double *ox, const double *oy) {
  bl_nlist *nl = &sim->nl;
  const size_t n = sim->p.n;
  if (!shift_reserve(nl, nl->cap)) return 0;
  for (size_t i = 0; i < n; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) nl->own[k] = (uint32_t)i;
  for (size_t k = 0; k < nl->npairs; k++) {
    const double ix = rint(ox[k] / sim->cfg.lx), iy = rint(oy[k] / sim->cfg.ly);
    if (!(fabs(ix) <= 1 && fabs(iy) <= 1)) return 0;
    nl->image[k] = BL_IMAGE((int)ix, (int)iy);
  }
  return 1;
}

bl_rebuild_inputs bl_nlist_rebuild_inputs(const bl_sim *sim) {
  return (bl_rebuild_inputs){sim->nl.valid, fabs(sim->plate.z - sim->nl.plate_z0),
                             sim->p.nglued_runs > 0};
}

int bl_nlist_needs_rebuild(const bl_sim *sim, double max_disp2, bl_rebuild_inputs in) {
  if (!in.valid) return 1;
  double d = sqrt(max_disp2), half = 0.5 * sim->cfg.skin;
  if (d > half) return 1;
  /* glued particles all move with the plate: a mobile-glued pair closes by at most d + dp */
  return in.plate_dp > 0 && d + in.plate_dp > sim->cfg.skin && in.glued;
}

static int cmp_pair(const void *a, const void *b) {
  const size_t *x = a, *y = b;
  if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
  return x[1] < y[1] ? -1 : (x[1] > y[1]);
}

static size_t pair_out(size_t *pairs, size_t cap, size_t k, size_t i, size_t j) {
  if (k < cap) {
    pairs[2 * k] = i < j ? i : j;
    pairs[2 * k + 1] = i < j ? j : i;
  }
  return k + 1;
}

/* Whether list entry k is within margin, through the image stored with it (as the force loop
 * sees it), not the minimum image: the comparison with the brute force checks the images too. */
static int near_listed(const bl_sim *sim, size_t k, double margin) {
  const bl_particles *p = &sim->p;
  const size_t i = sim->nl.own[k], j = sim->nl.nbr[k];
  double ox, oy;
  bl_nlist_shift(sim, k, &ox, &oy);
  double dx = p->x[j] + ox - p->x[i], dy = p->y[j] + oy - p->y[i], dz = p->z[j] - p->z[i];
  double s = bl_radius(p, i) + bl_radius(p, j) + margin;
  return dx * dx + dy * dy + dz * dz < s * s;
}

size_t bl_sim_pairs_list(bl_sim *sim, double margin, size_t *pairs, size_t cap) {
  if (bl_nlist_build(sim) != BL_OK) return 0;
  size_t k = 0;
  for (size_t i = 0; i < sim->p.n; i++)
    for (size_t s = sim->nl.first[i]; s < sim->nl.first[i + 1]; s++)
      if (sim->nl.own[s] == i && near_listed(sim, s, margin))
        k = pair_out(pairs, cap, k, bl_id(&sim->p, i), bl_id(&sim->p, sim->nl.nbr[s]));
  qsort(pairs, k < cap ? k : cap, 2 * sizeof(size_t), cmp_pair);
  return k;
}

size_t bl_sim_pairs_brute(bl_sim *sim, double margin, size_t *pairs, size_t cap) {
  size_t k = 0;
  for (size_t i = 0; i < sim->p.n; i++)
    for (size_t j = i + 1; j < sim->p.n; j++)
      if ((!sim->p.glued[i] || !sim->p.glued[j]) && near(sim, i, j, margin))
        k = pair_out(pairs, cap, k, bl_id(&sim->p, i), bl_id(&sim->p, j));
  qsort(pairs, k < cap ? k : cap, 2 * sizeof(size_t), cmp_pair);
  return k;
}
