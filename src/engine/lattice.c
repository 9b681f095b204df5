/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lattice.c: initial states: a triangular layer resting on the plate, and a random
 * non-overlapping layer scattered above everything else. */
#include "sim_internal.h"

#include <math.h>
#include <stdlib.h>

double bl_sim_close_packed(const bl_sim *sim, int species) {
  double d = 2 * sim->species[species].radius;
  return sim->cfg.lx * sim->cfg.ly / (sqrt(3.0) / 2 * d * d);
}

/* Height of a particle resting on the plate: R minus the law's static overlap under m g. */
static double resting_height(const bl_sim *sim, int s) {
  double r = sim->species[s].radius, m = sim->species[s].mass;
  double sag = bl_contact_overlap(sim, s, BL_PLATE, m * sim->cfg.gravity);
  return sim->plate.z + r - (sag < 0.5 * r ? sag : 0);
}

bl_status bl_sim_lattice(bl_sim *sim, int species, int nx, int ny, double eta) {
  if (species < 0 || species >= sim->nspecies)
    return bl_fail(sim, BL_EINVAL, "lattice: unknown species");
  if (nx < 1 || ny < 2 || ny % 2)
    return bl_fail(sim, BL_EINVAL,
                   "lattice: nx must be >= 1 and ny even and >= 2 for a periodic triangular "
                   "lattice (got nx = %d, ny = %d)",
                   nx, ny);
  double eta_max = M_PI / (2 * sqrt(3.0));
  if (!(eta > 0 && eta <= eta_max))
    return bl_fail(sim, BL_EINVAL, "lattice: packing must be in (0, %.4f] (got %g)", eta_max, eta);
  double d = 2 * sim->species[species].radius;
  double a = d * sqrt(M_PI / (2 * sqrt(3.0) * eta)), lx = nx * a, ly = ny * a * sqrt(3.0) / 2;
  if (sim->p.n == 0 || !(sim->cfg.lx > 0)) {
    sim->cfg.lx = lx, sim->cfg.ly = ly;
  } else if (fabs(sim->cfg.lx - lx) > 1e-9 * lx || fabs(sim->cfg.ly - ly) > 1e-9 * ly) {
    return bl_fail(sim, BL_EINVAL,
                   "lattice: needs a %g x %g m box but the box is %g x %g m and holds "
                   "particles already",
                   lx, ly, sim->cfg.lx, sim->cfg.ly);
  }
  double z = resting_height(sim, species), zero[3] = {0, 0, 0};
  int others = sim->p.n > 0; /* the lattice cannot overlap itself; check only the others */
  for (int iy = 0; iy < ny; iy++)
    for (int ix = 0; ix < nx; ix++) {
      double r[3] = {(ix + 0.25 + 0.5 * (iy % 2)) * a, (iy + 0.5) * a * sqrt(3.0) / 2, z};
      bl_status st = others ? bl_particle_add(sim, species, r, zero, NULL)
                            : bl_particle_append(sim, species, r, zero, NULL);
      if (st != BL_OK) return st;
    }
  return BL_OK;
}

/* A hash grid over the plane being filled, so each trial checks only its neighbours. */
typedef struct {
  int nx, ny;
  double wx, wy; /* cells tile the box exactly (a cell narrower than d would hide neighbours) */
  long *head, *next;
  double *x, *y;
  long n;
} plane_grid;

static int grid_cell(const plane_grid *g, double x, double y) {
  int cx = (int)(x / g->wx), cy = (int)(y / g->wy);
  return (cy % g->ny) * g->nx + cx % g->nx;
}

static int grid_free(const plane_grid *g, double x, double y, double d, double lx, double ly) {
  int cx = (int)(x / g->wx), cy = (int)(y / g->wy);
  for (int oy = -1; oy <= 1; oy++)
    for (int ox = -1; ox <= 1; ox++) {
      int c = ((cy + oy + g->ny) % g->ny) * g->nx + (cx + ox + g->nx) % g->nx;
      for (long k = g->head[c]; k >= 0; k = g->next[k]) {
        double dx = x - g->x[k], dy = y - g->y[k];
        dx = bl_min_image(dx, lx), dy = bl_min_image(dy, ly);
        if (dx * dx + dy * dy < d * d) return 0;
      }
    }
  return 1;
}

static void grid_insert(plane_grid *g, double x, double y) {
  int c = grid_cell(g, x, y);
  g->x[g->n] = x, g->y[g->n] = y;
  g->next[g->n] = g->head[c];
  g->head[c] = g->n++;
}

static double top_of_everything(const bl_sim *sim) {
  double top = sim->plate.z;
  for (size_t i = 0; i < sim->p.n; i++)
    if (sim->p.z[i] + bl_radius(&sim->p, i) > top) top = sim->p.z[i] + bl_radius(&sim->p, i);
  return top;
}

bl_status bl_sim_scatter(bl_sim *sim, int species, size_t count) {
  if (species < 0 || species >= sim->nspecies)
    return bl_fail(sim, BL_EINVAL, "scatter: unknown species");
  double lx = sim->cfg.lx, ly = sim->cfg.ly, r = sim->species[species].radius, d = 2 * r;
  if (!(lx > 0 && ly > 0))
    return bl_fail(sim, BL_EINVAL, "scatter: the box is not set (create the lattice first)");
  if (count > 100000000)
    return bl_fail(sim, BL_EINVAL, "scatter: %zu particles is more than 1e8", count);
  plane_grid g = {0};
  g.nx = (int)(lx / (d * 1.0001)), g.ny = (int)(ly / (d * 1.0001));
  if (g.nx < 1 || g.ny < 1) return bl_fail(sim, BL_EINVAL, "scatter: the box is too small");
  g.wx = lx / g.nx, g.wy = ly / g.ny;
  size_t ncell = (size_t)g.nx * g.ny;
  g.head = malloc(ncell * sizeof *g.head);
  g.next = malloc((count + 1) * sizeof *g.next);
  g.x = malloc((count + 1) * sizeof *g.x), g.y = malloc((count + 1) * sizeof *g.y);
  bl_status st = BL_OK;
  if (!g.head || !g.next || !g.x || !g.y) st = bl_fail(sim, BL_ENOMEM, "out of memory");
  double z = top_of_everything(sim) + d + r, zero[3] = {0, 0, 0};
  for (size_t c = 0; c < ncell && st == BL_OK; c++) g.head[c] = -1;
  for (size_t placed = 0, misses = 0; st == BL_OK && placed < count;) {
    double x = gsl_rng_uniform(sim->rng) * lx, y = gsl_rng_uniform(sim->rng) * ly;
    if (!grid_free(&g, x, y, d * 1.0001, lx, ly)) {
      if (++misses < 2000) continue;
      z += d * 1.1; /* this plane is full enough: start another above it */
      g.n = 0, misses = 0;
      for (size_t c = 0; c < ncell; c++) g.head[c] = -1;
      continue;
    }
    double pos[3] = {x, y, z};
    st = bl_particle_append(sim, species, pos, zero, NULL); /* above all, apart in-plane */
    grid_insert(&g, x, y);
    placed++, misses = 0;
  }
  free(g.head), free(g.next), free(g.x), free(g.y);
  return st;
}
