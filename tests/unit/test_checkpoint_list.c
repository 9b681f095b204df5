/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_checkpoint_list.c: a checkpoint whose neighbour list is not one the build makes is
 * refused as damaged, not run: a glued particle that owns pairs (the candidate test, which runs
 * over the mobile particles, would read flags never written), a pair owned by its mobile
 * partner of higher index (a threaded run would lose its force) and touch states the kernels
 * never write (the batched kernel and the pair-by-pair one would disagree), and more threads
 * than a run has room for (bl_sim_set_threads refuses them; a run would write past its
 * per-thread table), a storage order that is not a permutation (two slots of one id) and a
 * glue byte other than 0 and 1 (the sort would lose the particle). The
 * undamaged file, its storage sorted, restores to the same particles by index, and runs. */
#include "bilayer_io.h"
#include "test_bilayer.h"

#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int fails;

static void check(int ok, const char *what) {
  printf("%s: %s\n", what, ok ? "ok" : "FAILED");
  fails += !ok;
}

/* Rewrites dataset `name` of the file (n values of the given type) through edit(values). */
static int damage(const char *path, const char *name, hid_t type, size_t size, size_t n,
                  void (*edit)(void *values, const bl_sim *sim), const bl_sim *sim) {
  void *v = calloc(n, size);
  hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT),
        d = f >= 0 ? H5Dopen2(f, name, H5P_DEFAULT) : -1;
  int ok = v && d >= 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0;
  if (ok) edit(v, sim);
  ok = ok && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0;
  if (d >= 0) H5Dclose(d);
  if (f >= 0) H5Fclose(f);
  free(v);
  return ok;
}

static void glue_owners(void *v, const bl_sim *sim) { /* particles 0-9 glued, rows kept */
  (void)sim;
  for (int i = 0; i < 10; i++) ((unsigned char *)v)[i] = 1;
}
static void touch_eight(void *v, const bl_sim *sim) { /* every touching pair's state 8 */
  for (size_t k = 0; k < sim->nl.npairs; k++)
    if (((unsigned char *)v)[k]) ((unsigned char *)v)[k] = 8;
}
static void plate_three(void *v, const bl_sim *sim) { ((unsigned char *)v)[sim->p.n - 1] = 3; }
static void threads_300(void *v, const bl_sim *sim) { /* more threads than a run can hold */
  (void)sim;
  ((double *)v)[6] = 300;
}
/* The first slot after 0 whose row has pairs (the storage is sorted: not always slot 1). */
static size_t row_with_pairs(const bl_sim *sim) {
  size_t r = 1;
  while (r < sim->p.n && sim->nl.first[r] == sim->nl.first[r + 1]) r++;
  return r;
}
static void lower_partner(void *v, const bl_sim *sim) { /* a pair of that row -> slot 0 */
  ((uint32_t *)v)[sim->nl.first[row_with_pairs(sim)]] = 0;
}
static void glued_two(void *v, const bl_sim *sim) { /* a glue byte neither 0 nor 1 */
  ((unsigned char *)v)[sim->p.n - 1] = 2;
}
static void id_twice(void *v, const bl_sim *sim) { /* slot 1 holds slot 0's id too */
  (void)sim;
  ((uint32_t *)v)[1] = ((uint32_t *)v)[0];
}

/* Whether every particle of b, by index, has a's position, velocity and spin to the bit. */
static int same_particles(const bl_sim *a, const bl_sim *b) {
  if (bl_particle_count(a) != bl_particle_count(b)) return 0;
  for (size_t q = 0; q < bl_particle_count(a); q++) {
    double u[9], w[9];
    bl_particle_get(a, q, u, u + 3, u + 6), bl_particle_get(b, q, w, w + 3, w + 6);
    if (memcmp(u, w, sizeof u)) return 0;
  }
  return 1;
}

int main(void) {
  char err[512], path[64], what[160];
  bl_sim *sim = test_bilayer(60, 0, 0);
  if (!sim || bl_sim_run(sim, 3000, NULL) != BL_OK)
    return fprintf(stderr, "%s\n", sim ? sim->err : "no bilayer"), 1;
  if (row_with_pairs(sim) >= sim->p.n || sim->nl.first[10] == 0)
    return fprintf(stderr, "no pairs to damage\n"), 1;
  size_t moved = 0; /* slots whose particle is not the one of their index */
  for (size_t s = 0; s < sim->p.n; s++) moved += sim->p.id[s] != s;
  snprintf(path, sizeof path, "/tmp/test_checkpoint_list_%d.h5", (int)getpid());
  struct {
    const char *name, *what;
    hid_t type;
    size_t size, n;
    void (*edit)(void *, const bl_sim *);
  } cases[] = {
      {"particles/glued", "glued particles that own pairs", H5T_NATIVE_UCHAR, 1, sim->p.n,
       glue_owners},
      {"neighbours/touch", "touch state 8", H5T_NATIVE_UCHAR, 1, sim->nl.npairs, touch_eight},
      {"particles/plate_touch", "plate touch state 3", H5T_NATIVE_UCHAR, 1, sim->p.n, plate_three},
      {"neighbours/nbr", "a pair owned by its partner of higher index", H5T_NATIVE_UINT32, 4,
       sim->nl.npairs, lower_partner},
      {"simulation/config", "300 threads (a run holds 256)", H5T_NATIVE_DOUBLE, 8, 8, threads_300},
      {"particles/id", "two slots of one id", H5T_NATIVE_UINT32, 4, sim->p.n, id_twice},
      {"particles/glued", "a glue byte of 2 (the sort groups by 0 and 1)", H5T_NATIVE_UCHAR, 1,
       sim->p.n, glued_two},
  };
  for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
    bl_sim *back = NULL;
    const int written =
        bl_sim_checkpoint(sim, path) == BL_OK &&
        damage(path, cases[c].name, cases[c].type, cases[c].size, cases[c].n, cases[c].edit, sim);
    const bl_status st = written ? bl_sim_restore(path, &back, err, sizeof err) : BL_OK;
    snprintf(what, sizeof what, "%s: refused (%s)", cases[c].what, st != BL_OK ? err : "restored");
    check(written && st == BL_EIO && strstr(err, "damaged"), what);
    bl_sim_free(back);
  }
  bl_sim *back = NULL;
  const int ok = bl_sim_checkpoint(sim, path) == BL_OK &&
                 bl_sim_restore(path, &back, err, sizeof err) == BL_OK &&
                 same_particles(sim, back) && bl_sim_run(back, 100, NULL) == BL_OK;
  snprintf(what, sizeof what,
           "the undamaged checkpoint (%llu sorts, %zu of %zu particles stored elsewhere than "
           "their index) restores the same particles by index and runs",
           (unsigned long long)sim->stats.sorts, moved, sim->p.n);
  check(ok && sim->stats.sorts > 0 && moved > sim->p.n / 2, what);
  bl_sim_free(back), bl_sim_free(sim);
  remove(path);
  return fails != 0;
}
