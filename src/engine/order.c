/* SPDX-License-Identifier: GPL-3.0-or-later */
/* order.c: the storage order of the particles, which follows space. Particles are created in
 * the order a scene adds them (a lattice row by row, then a scattered layer at random places),
 * and they move: two neighbours may lie thousands of slots apart, so that the pair forces of one
 * thread's share read and write the other's particles (docs/benchmarks.md, ninth round). Every
 * sort_every list rebuilds the storage is sorted by the list's cells, rows of cells along y, so
 * that a thread's share of slots is a slab of the box. Behind it the ids (bl_particles.id,
 * .slot) keep every index the API, the observers, the outputs and the events give. */
#include "sim_internal.h"

#include <string.h>

bl_status bl_sim_set_sort_every(bl_sim *sim, long rebuilds) {
  if (rebuilds < 0 || rebuilds > 1000000)
    return bl_fail(sim, BL_EINVAL, "sort_every must be in [0, 1000000] list rebuilds (got %ld)",
                   rebuilds);
  sim->sort_every = (int)rebuilds;
  return BL_OK;
}

long bl_sim_sort_every(const bl_sim *sim) { return sim->sort_every; }

/* Due at the first build (the creation order: a scattered layer lies at random over the
 * slots), then at every sort_every-th. */
int bl_order_due(const bl_sim *sim) {
  return sim->sort_every > 0 &&
         (sim->p.order_age == BL_ORDER_NEVER || sim->p.order_age + 1 >= (unsigned)sim->sort_every);
}

/* Moves the n elements of size `size` at base, `stride` bytes apart, so that element s comes
 * from element order[s], through tmp (n elements of `size`). */
static void permute(void *base, size_t stride, size_t size, size_t n, const uint32_t *order,
                    void *tmp) {
  char *b = base, *t = tmp;
  for (size_t s = 0; s < n; s++) memcpy(t + s * size, b + (size_t)order[s] * stride, size);
  for (size_t s = 0; s < n; s++) memcpy(b + s * stride, t + s * size, size);
}

/* (Called between the list build's first part and its rows: the positions at the last build,
 * x0, y0, z0, have served the rebuild criterion and are noted anew by the build's last part,
 * bl_nlist_build_finish, so x0 is the scratch of the moves and none of the three is moved:
 * a sort costs no memory, which is what bounds a large system.) */
void bl_order_sort(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const bl_nlist *nl = &sim->nl;
  const size_t n = p->n;
  double *tmp = p->x0;
  /* the new order, new slot -> old slot, in slot[] while it is rebuilt from id[] below: the
   * glued particles, then the mobile ones, each in the cells' order (cell_items: by cell, in
   * increasing slot within a cell), so that the runs of either kind stay few */
  uint32_t *order = p->slot;
  size_t s = 0;
  for (int glued = 1; glued >= 0; glued--)
    for (size_t k = 0; k < n; k++)
      if (p->glued[nl->cell_items[k]] == glued) order[s++] = nl->cell_items[k];
#define PERMUTE(f)                                                                                 \
  if (p->f != p->x0 && p->f != p->y0 && p->f != p->z0)                                             \
    permute(p->f, sizeof(double), sizeof(double), n, order, tmp);
  BL_DOUBLE_FIELDS(PERMUTE)
#undef PERMUTE
  for (int c = 0; c < 4; c++)
    permute(p->xyzr + c, 4 * sizeof(double), sizeof(double), n, order, tmp);
  permute(p->species, sizeof *p->species, sizeof *p->species, n, order, tmp);
  permute(p->glued, 1, 1, n, order, tmp);
  permute(p->plate_touch, 1, 1, n, order, tmp);
  permute(p->id, sizeof *p->id, sizeof *p->id, n, order, tmp);
  for (size_t k = 0; k < n; k++) p->slot[p->id[k]] = (uint32_t)k;
  p->runs_valid = 0;
  p->order_age = 0;
  sim->stats.sorts++;
}
