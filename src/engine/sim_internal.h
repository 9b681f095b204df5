/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sim_internal.h: the engine's private types, shared by its modules and nothing else. */
#ifndef BL_SIM_INTERNAL_H
#define BL_SIM_INTERNAL_H

#include "bilayer.h"
#include "law.h"
#include <gsl/gsl_rng.h>
#include <limits.h>
#include <math.h>

#define BL_NAME_MAX 32
#define BL_ERR_MAX 1536    /* (a message may name a path of 1024 bytes) */
#define BL_MAX_THREADS 256 /* a run's threads (bl_sim_set_threads, checkpoints, sim.c's table) */

typedef struct {
  char name[BL_NAME_MAX];
  double mass, radius, inertia;
  double inv_mass, inv_inertia; /* 1 / mass, 1 / inertia: the kicks (integrate.c) */
} bl_species;

/* Particles as structure of arrays, stored in an order that follows space: every sort_every
 * list rebuilds the storage is sorted by cell (order.c), so that neighbours lie near in memory
 * and each thread's share is a compact slab. A particle's index as Lua, the observers, the
 * outputs and the events see it (its id: creation order, stable for the life of the
 * simulation) is id[s] for the particle stored at slot s, and slot[id] where it is stored; the
 * engine's loops and the list work in slots. Slots [0, n) hold ids [0, n) in some order, and the
 * particles added since the last build occupy their own ids' slots (appends never move). */
typedef struct {
  size_t n, cap;
  uint32_t *id, *slot; /* (indices below BL_NLIST_MAX: 32 bits) */
  unsigned order_age;  /* list rebuilds since the last sort; BL_ORDER_NEVER: none yet */
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz;
  double *fx, *fy, *fz, *tx, *ty, *tz; /* force and torque at the last evaluation */
  double *ex, *ey, *ez;                /* second-order estimate of v(t + dt) for the dashpot */
  /* (the radii: in xyzr; the masses and inertias: the species') */
  int *species;
  unsigned char *glued;
  double *glue_dz;      /* height above the plate while glued */
  double *x0, *y0, *z0; /* positions at the last list build */
  double *px, *py;      /* plate-contact tangential spring (plate normal is z) */
  /* x, y, z and the radius of each particle side by side, 32-byte aligned (particle i at 4 i):
   * what the candidate test reads, one vector load a particle (pair_kernel.c). The radius lives
   * here only (bl_radius); the positions are copies of x, y, z, kept equal wherever a force
   * evaluation reads them: bl_xyzr_sync after each change of position (the first half's drift,
   * the glued ones' ride, the list build's wrap) and of the whole state (bl_sim_prepare, a
   * restore); checked at each evaluation in the sanitizers' build. */
  double *xyzr;
  unsigned char *plate_touch;
  void *doubles; /* the block that holds every double array above (particles.c) */
  /* contiguous index ranges [run[2k], run[2k+1]) of mobile and of glued particles, so that the
   * loops over either kind run without a branch (and vectorise) */
  size_t *mobile_runs, *glued_runs, nmobile_runs, nglued_runs, runs_cap;
  int runs_valid;
} bl_particles;

/* The double arrays of bl_particles, listed once so that growing, freeing and the layout test
 * (tests/unit/test_layout.c) cannot miss one; a list of names: clang-format 14 would wrap it
 * anew on every run */
// clang-format off
#define BL_DOUBLE_FIELDS(X) \
  X(x) X(y) X(z) X(vx) X(vy) X(vz) X(wx) X(wy) X(wz) X(fx) X(fy) X(fz) X(tx) X(ty) X(tz) X(ex) \
  X(ey) X(ez) X(glue_dz) X(x0) X(y0) X(z0) X(px) X(py)
// clang-format on

/* Particles from which the pair kernel's gather prefetches its partners' lines (pair_kernel.c):
 * where the state outgrows the last-level cache (between 9.4e4 and 3.4e5 on the machine
 * measured, docs/benchmarks.md). */
#define BL_PREFETCH_MIN 131072

/* Verlet list in CSR form: pairs (i, nbr[k]) for k in [first[i], first[i+1]), owned by the
 * mobile partner of lower index (own[k] = i, so that the candidate test runs over the flat list
 * and vectorises); zeta is the Cundall-Strack spring of that pair. Indices are 32-bit (the
 * build refuses more than BL_NLIST_MAX particles) and the periodic image is one byte: the list
 * is most of the memory of a large system. */
#define BL_NLIST_MAX INT32_MAX /* (the vector candidate test gathers with signed 32-bit indices) */
#define BL_IMAGE(ix, iy) ((unsigned char)((ix) + 1 + 3 * ((iy) + 1))) /* ix, iy in {-1, 0, 1} */
/* A thread's rows in a build shared by a run's threads (bl_nlist_build_rows), in arrays of its
 * own until the list's size is known; base: where they go in the list. */
typedef struct {
  uint32_t *nbr;
  unsigned char *image;
  size_t n, cap, base;
  int failed; /* out of memory */
} bl_list_part;
typedef struct {
  size_t *first; /* n + 1 */
  uint32_t *nbr, *own;
  double *zx, *zy, *zz;
  unsigned char *image; /* BL_IMAGE: x[nbr[k]] + ix lx is the image of nbr[k] seen from i */
  unsigned char *touch;
  size_t npairs, cap, first_cap, shift_cap;
  /* cell grid over xy */
  int ncx, ncy;
  double cw_x, cw_y;
  uint32_t *cell_start, *cell_items; /* (indices below BL_NLIST_MAX) */
  size_t cells_cap, items_cap;
  /* scratch for carrying spring history across a rebuild */
  uint32_t *hist_first; /* the touching pairs' springs, by particle (CSR offsets) */
  size_t hist_cap, hist_first_cap;
  uint32_t *hist_nbr;
  double *hist_z; /* zx, zy, zz of each */
  unsigned char
      *hist_touch;     /* and its touch state (contact_terms.h: sticking, slipping, pulling) */
  double cutoff;       /* max(R_i + R_j) + skin */
  double plate_z0;     /* plate height at the last build */
  bl_list_part *parts; /* one per thread of a shared build (none for a build on one thread); kept
                        * from build to build, about 5 bytes a pair (threaded runs only) */
  int parts_cap;
  int had_old;      /* the build in progress carries the springs of a list of old_n particles */
  int hist_pending; /* a build failed after keeping them: the next one carries those */
  int failed;       /* the build on one thread ran out of memory (a shared one: its parts say) */
  size_t old_n;
  size_t built_n; /* particles at the last build */
  int valid;
} bl_nlist;

typedef struct {
  /* sinusoid: z = amp sin(phase); amp and freq move linearly to their targets */
  double amp, freq, amp_target, freq_target;
  double amp_rate, freq_rate; /* per second, toward the targets */
  double phase;
  double z, vz; /* at the current time */
  bl_motion_fn custom;
  void *custom_user;
} bl_plate;

struct bl_observer;

#define BL_META_MAX 8
#define BL_BOX_MAX 1e3 /* m: a bound that keeps the cell grid's size finite */

/* A thread's sums for the partners beyond its pair share (pair_kernel.c): six a particle at
 * sums[6 j] (force and torque side by side: one or two cache lines a partner where six arrays
 * took six), and the partners written since the last reduce, each listed once (mark[j]), so
 * that the reduce reads those alone where it had added the whole buffers (a few hundred
 * partners of 3000 particles on the baseline). Aligned to a cache line: each thread writes its
 * own count. */
typedef struct {
  _Alignas(64) double *sums;
  uint32_t *list;
  unsigned char *mark;
  size_t count;
} bl_far;

struct bl_sim {
  bl_config cfg;
  double time;
  uint64_t step;
  bl_species *species;
  int nspecies, species_cap;
  bl_law *laws; /* (nspecies + 1)^2, index nspecies is the plate */
  int laws_dim;
  bl_particles p;
  bl_nlist nl;
  bl_plate plate;
  gsl_rng *rng;
  int forces_valid;    /* forces match the current state */
  int rotation;        /* some law has friction: spins are integrated */
  int laws_linear;     /* every law is linear: the pair kernel without calls */
  int pair_by_pair;    /* tests only: the pair-by-pair kernel even where the laws are linear */
  int threads;         /* OpenMP threads of the force loop and the integrator */
  long thread_min;     /* mobile particles per thread below which a run takes one thread */
  size_t prefetch_min; /* particles from which the pair kernel prefetches (BL_PREFETCH_MIN; the
                        * tests lower it to run that path) */
  int sort_every;      /* list rebuilds between sorts of the storage order (0: never; order.c) */
  bl_far *far;         /* per thread: the sums for the partners beyond its pair share */
  size_t far_n;        /* the particles and threads they are sized for (threads.c) */
  int far_threads;
  bl_stats stats;
  struct bl_observer **observers;
  int nobservers, observers_cap;
  int want_events;           /* observers that need contact events */
  int observer_failed;       /* set by a function observer */
  struct bl_event_s *events; /* contact starts and ends of the current step */
  size_t nevents, events_cap;
  bl_hook hooks[BL_HOOKS_MAX]; /* installed by the caller: output frames, live views */
  int nhooks;
  bl_guards guards;
  char *meta_key[BL_META_MAX], *meta_value[BL_META_MAX]; /* saved in checkpoints (resume) */
  char err[BL_ERR_MAX];
};

/* The minimum image of a separation d in a periodic length l. */
static inline double bl_min_image(double d, double l) { return d - l * rint(d / l); }

/* error buffer */
bl_status bl_fail(bl_sim *sim, bl_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* species.c */
double bl_max_radius(const bl_sim *sim);

/* law.c (the law types: law.h) */
bl_law *bl_law_at(bl_sim *sim, int a, int b);
const bl_law *bl_law_at_const(const bl_sim *sim, int a, int b);
bl_status bl_laws_grow(bl_sim *sim, int nspecies);
bl_status bl_laws_check(bl_sim *sim);

/* particles.c */
bl_status bl_particles_reserve(bl_particles *p, size_t cap);
void bl_particles_free(bl_particles *p);
/* Asks the kernel for huge pages under an array of `bytes` (4 MB or more: memory.c). */
void bl_advise_huge(void *p, size_t bytes);
/* Recomputes the mobile and glued runs if a particle was added or glued since. */
bl_status bl_particles_runs(bl_particles *p);
/* Loops over the mobile (or glued) particles: for each i in the runs. */
#define BL_FOR_RUNS(runs, nruns, i)                                                                \
  for (size_t run_ = 0; run_ < (nruns); run_++)                                                    \
    for (size_t i = (runs)[2 * run_], end_##i = (runs)[2 * run_ + 1]; i < end_##i; i++)
/* Mobile run r clipped to a thread's share [lo, hi): [*a, *b), empty when *a >= *b. */
static inline void bl_run_clip(const bl_particles *p, size_t r, size_t lo, size_t hi, size_t *a,
                               size_t *b) {
  *a = p->mobile_runs[2 * r] > lo ? p->mobile_runs[2 * r] : lo;
  *b = p->mobile_runs[2 * r + 1] < hi ? p->mobile_runs[2 * r + 1] : hi;
}
/* Where particle id q is stored, and the id of the particle stored at slot s. */
static inline size_t bl_slot(const bl_particles *p, size_t q) { return p->slot[q]; }
static inline size_t bl_id(const bl_particles *p, size_t s) { return p->id[s]; }
/* Loops over the particles in id order (the order of Lua, the observers' tables and the
 * outputs): q the id, i its slot. */
#define BL_FOR_IDS(p, q, i) for (size_t q = 0, i = 0; q < (p)->n && ((i = (p)->slot[q]), 1); q++)
/* Particle i's radius. */
static inline double bl_radius(const bl_particles *p, size_t i) { return p->xyzr[4 * i + 3]; }
/* Copies the positions of the particles [a, b) into xyzr. */
static inline void bl_xyzr_sync(bl_particles *p, size_t a, size_t b) {
  for (size_t i = a; i < b; i++) {
    double *h = p->xyzr + 4 * i;
    h[0] = p->x[i], h[1] = p->y[i], h[2] = p->z[i];
  }
}
/* The index of the first particle whose xyzr position differs from x, y, z (n where none). */
size_t bl_xyzr_stale(const bl_particles *p);
/* Appends without the overlap check, for generators that guarantee it. */
bl_status bl_particle_append(bl_sim *sim, int species, const double r[3], const double v[3],
                             size_t *index);

#define BL_ORDER_NEVER UINT_MAX
/* order.c: the storage sorted by the list's cells (cell_items), the glued particles first,
 * each group in cell order; called by the list build where a sort is due, after the springs
 * are kept (by id) and before the rows are built. The positions at the last build (x0, y0,
 * z0) are its scratch, left for the build's last part to note anew. */
int bl_order_due(const bl_sim *sim);
void bl_order_sort(bl_sim *sim);

/* cells.c */
void bl_nlist_free(bl_nlist *nl);
/* Whether the pair (i, j) belongs in i's list: i mobile, and j glued or a mobile of higher
 * index (so that each pair is listed once, by a particle whose forces are integrated). */
static inline int bl_nlist_owns(const bl_particles *p, size_t i, size_t j) {
  return i != j && !p->glued[i] && (p->glued[j] || j > i);
}
bl_status bl_nlist_build(bl_sim *sim);
/* The same build in four parts, so that the nt threads of a run share it, between barriers:
 * begin (one thread: the checks, the springs kept, the cells), rows (each thread t its own
 * particles', bl_thread_range), join (one thread: the list's size and offsets), finish (each
 * thread its rows into the list, and their springs carried over). bl_nlist_build is the four on
 * one thread; either way the list is the same, entry for entry. */
bl_status bl_nlist_build_begin(bl_sim *sim, int nt);
void bl_nlist_build_rows(bl_sim *sim, int t, int nt);
bl_status bl_nlist_build_join(bl_sim *sim, int nt);
void bl_nlist_build_finish(bl_sim *sim, int t, int nt);
/* What the rebuild criterion reads of the list, taken before the step's first barrier so that
 * every thread decides alike while the master may already be rebuilding: whether the list is
 * valid, and how far the plate moved since it was built. */
typedef struct {
  int valid;
  double plate_dp;
  int glued; /* some particle is glued (read here: a sort in the serial middle recounts the runs) */
} bl_rebuild_inputs;
bl_rebuild_inputs bl_nlist_rebuild_inputs(const bl_sim *sim);
/* Whether some pair may have come within range: half the skin moved (the glued ones: plus the
 * plate's displacement). */
int bl_nlist_needs_rebuild(const bl_sim *sim, double max_disp2, bl_rebuild_inputs in);
/* Pair k's image shift as lengths (x[nbr[k]] + ox is the image seen from own[k]). */
void bl_nlist_shift(const bl_sim *sim, size_t k, double *ox, double *oy);
/* A list read back from a checkpoint (first, nbr, springs, npairs set): fills the owners and the
 * image bytes from the shifts ox, oy; 0 when a shift is not -1, 0 or 1 box length, or memory
 * runs out. */
int bl_nlist_adopt(bl_sim *sim, const double *ox, const double *oy);

/* guards.c */
bl_status bl_guards_check(bl_sim *sim);

/* threads.c */
int bl_thread_id(void);
int bl_thread_team(void); /* the threads of the enclosing parallel region (1 outside one) */
bl_status bl_threads_prepare(bl_sim *sim);
void bl_threads_free(bl_sim *sim);

/* pair_kernel.c */
void bl_pair_forces(bl_sim *sim, int t, int nt);
/* The candidate test over the list entries [k0, k1): the entries k where the pair overlaps
 * (r2 < s^2, the kernel's expression) or touch[k] is set, in order, into out (room for k1 - k0
 * entries; it holds the flags meanwhile); returns their number (the pair kernel's first step,
 * for the tests). */
size_t bl_pair_candidates(const bl_sim *sim, size_t k0, size_t k1, uint32_t *out);
void bl_pair_reduce(bl_sim *sim, int t, int nt);

/* compact.c: the entries k0 + e of the nonzero flags[e], e < len, in order, into out; returns
 * their number. out must hold len entries whatever the number (entries past it are written,
 * with other values); flags may be the last len bytes of out's 4 len bytes (the candidate
 * test's layout). */
size_t bl_compact_flags(uint32_t *out, const unsigned char *flags, size_t k0, size_t len);

/* contact.c */
void bl_forces(bl_sim *sim);
void bl_plate_forces_range(bl_sim *sim, size_t a, size_t b, double zp, double vp);
/* Whether t is a contact's touch state as the kernels write it (a checkpoint's are checked). */
int bl_touch_valid(unsigned char t);
double bl_contact_elastic_energy(bl_sim *sim, int species);

/* integrate.c: thread t of nt does its share (t = 0, nt = 1: everything) */
double bl_integrate_first_half(bl_sim *sim, int t, int nt);
void bl_thread_range(const bl_sim *sim, int t, int nt, size_t *lo, size_t *hi);
/* plate forces, second half kick and (next) the next step's first half, in one pass */
double bl_integrate_step_end(bl_sim *sim, int t, int nt, double zp, double vp, int next);
void bl_forces_reset(bl_sim *sim);
void bl_glued_follow_plate(bl_sim *sim);
int bl_state_finite(const bl_sim *sim);

/* plate.c */
bl_status bl_plate_advance(bl_sim *sim, double dt);
bl_status bl_plate_evaluate(bl_sim *sim);

/* observer.c (the rest of its interface is observer_type.h) */
bl_status bl_observers_sample(bl_sim *sim);
void bl_observers_free(bl_sim *sim);
void bl_event_push(bl_sim *sim, int start, size_t i, size_t j);

#endif
