/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bilayer.h: the one public header of the bilayer DEM engine (libbilayer).
 *
 * Units are SI throughout: metres, kilograms, seconds, radians. z points up; the plate is the
 * plane z = z_p(t); x and y are periodic with box lengths lx, ly; the top is open.
 *
 * Every function that can fail returns a bl_status and leaves one sentence in the simulation's
 * error buffer (bl_sim_error). The engine never exits, aborts or calls Lua; callers decide. */
#ifndef BILAYER_H
#define BILAYER_H

#include <stddef.h>
#include <stdint.h>

#define BL_VERSION "0.1.0"
#define BL_PLATE (-1) /* the plate, where a species index is expected */

typedef enum {
  BL_OK = 0,
  BL_EINVAL,     /* a bad argument: the message says which */
  BL_ENOMEM,     /* out of memory */
  BL_EOVERLAP,   /* a placement overlaps an existing particle */
  BL_ENOCONTACT, /* a pair of species that can touch has no contact law */
  BL_EDT,        /* dt too large for a contact law */
  BL_ENONFINITE, /* a position or velocity became NaN or infinite */
  BL_EMOTION,    /* a custom plate motion failed */
  BL_EOBSERVER,  /* an observer failed (a scripted one raised an error) */
  BL_EIO,        /* an output file could not be written */
  BL_EGUARD,     /* a guard stopped the run (bl_guards) */
  BL_INTERRUPTED /* bl_interrupt() was called (SIGINT); the state is consistent */
} bl_status;

typedef struct bl_sim bl_sim;

/* ---- simulation ---- */
typedef struct {
  double lx, ly;      /* periodic box; 0 means "not yet set" (bl_sim_lattice sets it) */
  double dt;          /* time step */
  double gravity;     /* magnitude, along -z */
  unsigned long seed; /* GSL mt19937 seed; 0 is rejected (GSL maps it to 4357) */
  double skin;        /* Verlet-list skin; 0 picks the default */
} bl_config;

bl_status bl_sim_new(const bl_config *cfg, bl_sim **out, char *err, size_t errlen);
void bl_sim_free(bl_sim *sim);
const char *bl_sim_error(const bl_sim *sim);

double bl_sim_time(const bl_sim *sim);
uint64_t bl_sim_step(const bl_sim *sim);
double bl_sim_dt(const bl_sim *sim);
double bl_sim_gravity(const bl_sim *sim);
void bl_sim_box(const bl_sim *sim, double *lx, double *ly);
bl_status bl_sim_set_box(bl_sim *sim, double lx, double ly);
double bl_sim_skin(const bl_sim *sim);

/* Advances nsteps velocity-Verlet steps, stopping early (BL_INTERRUPTED) if bl_interrupt was
 * called. Observers are sampled inside. *done receives the steps taken (may be NULL). */
bl_status bl_sim_run(bl_sim *sim, uint64_t nsteps, uint64_t *done);

/* OpenMP threads for the force loop and the integrator (default 1). Results are deterministic
 * for a given count; different counts sum forces in another order (round-off differences). */
bl_status bl_sim_set_threads(bl_sim *sim, int threads);
int bl_sim_threads(const bl_sim *sim);
/* A run takes its threads only when each gets at least `per_thread` mobile particles (default
 * BL_THREAD_MIN; 0: always): below, two barriers a step cost more than the second thread saves
 * (docs/benchmarks.md), and the run takes one thread, with one thread's bits. */
#define BL_THREAD_MIN 1000
bl_status bl_sim_set_thread_min(bl_sim *sim, long per_thread);
long bl_sim_thread_min(const bl_sim *sim);
/* The storage follows space: every `rebuilds` list rebuilds (default BL_SORT_EVERY; 0: never)
 * the particles are stored anew in the order of the list's cells, so that neighbours lie near
 * in memory and each thread's share is a compact slab (docs/benchmarks.md). Indices as the API
 * gives them never change; a sort changes the order of the force sums (round-off), the same
 * for a given setting, seed and thread count. */
#define BL_SORT_EVERY 10
bl_status bl_sim_set_sort_every(bl_sim *sim, long rebuilds);
long bl_sim_sort_every(const bl_sim *sim);
/* The threads a run started now takes: 1, or bl_sim_threads. */
int bl_sim_threads_used(bl_sim *sim);
int bl_threads_available(void);

/* Async-signal-safe: asks the running bl_sim_run to stop after the current step. */
void bl_interrupt(void);
void bl_interrupt_clear(void);
int bl_interrupt_pending(void);

/* ---- species ---- */
bl_status bl_species_add(bl_sim *sim, const char *name, double mass, double radius, int *index);
int bl_species_count(const bl_sim *sim);
int bl_species_find(const bl_sim *sim, const char *name); /* -1 if unknown */
const char *bl_species_name(const bl_sim *sim, int s);
double bl_species_mass(const bl_sim *sim, int s);
double bl_species_radius(const bl_sim *sim, int s);

/* ---- contact laws (a, b species indices; b may be BL_PLATE) ---- */
typedef struct {
  double kn, gamma_n; /* normal spring (N/m) and dashpot (kg/s) */
  double kt;          /* tangential spring (N/m) */
  double mu;          /* Coulomb friction coefficient */
  int clamp;          /* 1: F_n = max(0, k xi + gamma xi'), else unclamped (the paper's) */
} bl_contact_law;

/* From restitution e_n in (0, 1], duration t_n and the pair's reduced mass (docs/model.md). */
bl_status bl_contact_from_restitution(bl_sim *sim, int a, int b, double e_n, double t_n, double mu,
                                      double kt_kn, int clamp);
bl_status bl_contact_set(bl_sim *sim, int a, int b, const bl_contact_law *law);
int bl_contact_get(const bl_sim *sim, int a, int b,
                   bl_contact_law *law); /* 0 if unset or not linear */

/* Any law by its model's name: "linear" (the above; options e, tn, mu, kt_kn, kn, gamma, kt,
 * clamp) or "hertz" (Hertz-Mindlin from Young's modulus and Poisson's ratio: E, nu, e, mu,
 * clamp), from the user's options as name-value pairs (booleans as 0 or 1). */
typedef struct {
  const char *name;
  double value;
} bl_law_option;
#define BL_LAW_OPTIONS_MAX 16 /* options (and fields) of a model, at most */
bl_status bl_contact_model(bl_sim *sim, int a, int b, const char *model, const bl_law_option *opts,
                           int nopts);
const char *const *bl_contact_model_options(const char *model); /* NULL-terminated; NULL: unknown */
/* The pair's model name and stored fields (names[k], values[k] for k < cap); returns the number
 * of fields, 0 if unset. */
int bl_contact_fields(const bl_sim *sim, int a, int b, const char **model, const char **names,
                      double *values, int cap);
/* A head-on binary collision of the pair (a, b) at impact speed v (the linear law's answers do
 * not depend on it): its duration (0 if it does not rebound) and restitution. */
double bl_contact_duration(const bl_sim *sim, int a, int b, double v);
double bl_contact_restitution(const bl_sim *sim, int a, int b, double v);
/* The static overlap of the pair under a load force (N). */
double bl_contact_overlap(const bl_sim *sim, int a, int b, double force);

/* ---- the plate ---- */
typedef int (*bl_motion_fn)(void *user, double t, double *z, double *vz);
/* Sinusoid z = A(t) sin(phi(t)), phi' = 2 pi f. Changing A or f ramps linearly over `ramp`
 * seconds (0: at once, which may make the plate jump), so position stays continuous. */
bl_status bl_plate_sine(bl_sim *sim, double amplitude, double frequency, double ramp);
bl_status bl_plate_gamma(bl_sim *sim, double gamma, double frequency, double ramp);
void bl_plate_custom(bl_sim *sim, bl_motion_fn fn, void *user); /* fn NULL: a fixed plate */
double bl_plate_height(const bl_sim *sim);
double bl_plate_velocity(const bl_sim *sim);
double bl_plate_amplitude(const bl_sim *sim); /* the target amplitude */
double bl_plate_frequency(const bl_sim *sim); /* the target frequency */
double bl_plate_phase(const bl_sim *sim);
/* The amplitude and frequency in effect now (they differ from the targets during a ramp). */
void bl_plate_now(const bl_sim *sim, double *amplitude, double *frequency);
int bl_plate_is_custom(const bl_sim *sim);

/* ---- particles (indices 0 .. n-1, stable for the life of the simulation) ---- */
size_t bl_particle_count(const bl_sim *sim);
bl_status bl_particle_add(bl_sim *sim, int species, const double r[3], const double v[3],
                          size_t *index);
void bl_particle_get(const bl_sim *sim, size_t i, double r[3], double v[3], double w[3]);
bl_status bl_particle_set_position(bl_sim *sim, size_t i, const double r[3]);
bl_status bl_particle_set_velocity(bl_sim *sim, size_t i, const double v[3]);
bl_status bl_particle_set_spin(bl_sim *sim, size_t i, const double w[3]);
int bl_particle_species(const bl_sim *sim, size_t i);
int bl_particle_glued(const bl_sim *sim, size_t i);
/* A glued particle moves rigidly with the plate; it is not integrated and glued pairs are
 * never examined. */
bl_status bl_particle_glue(bl_sim *sim, size_t i, int glued);
bl_status bl_species_glue(bl_sim *sim, int s, int glued);
/* Checks a placement: BL_EOVERLAP if a sphere of radius R at r overlaps a particle. */
bl_status bl_particle_check_free(bl_sim *sim, const double r[3], double radius);

/* ---- initial states ---- */
/* Triangular lattice of nx x ny (ny even) at 2D packing fraction eta, resting on the plate.
 * Sets the box to nx a by ny a sqrt(3)/2 when it is unset or no particle exists yet. */
bl_status bl_sim_lattice(bl_sim *sim, int species, int nx, int ny, double eta);
/* count particles at random non-overlapping positions, one diameter above the highest
 * particle top (or the plate), in as many planes as needed. */
bl_status bl_sim_scatter(bl_sim *sim, int species, size_t count);
/* Close-packed count of a species over the box: lx ly / (sqrt(3)/2 d^2). */
double bl_sim_close_packed(const bl_sim *sim, int species);

/* ---- energies ---- */
typedef struct {
  double kinetic, rotational, potential, elastic;
} bl_energy;
/* Energies of the mobile particles (glued ones move with the plate, an external body);
 * elastic counts every contact, potential is m g z. species < 0: all. */
void bl_sim_energy(bl_sim *sim, int species, bl_energy *e);

/* ---- the contacts now (contacts.c): re-evaluated from the state when asked, never in a step ----
 * A contact's forces are those of the last force evaluation (the edge impulse the kernel adds in
 * the step a contact starts or ends is left out). Its powers split the work of its force
 * exactly, with the velocities now: on a mobile particle, force . v + torque . w =
 * injected - dashpot - d/dt(elastic normal energy) - friction. These functions first bring the
 * forces up to date with the state, as a run does before its first step. */
#define BL_CONTACT_PLATE ((size_t)-1) /* j of a contact with the plate */
typedef struct {
  size_t i, j;              /* particle indices (j: BL_CONTACT_PLATE for the plate) */
  int species_i, species_j; /* species_j: BL_PLATE for the plate */
  double overlap;           /* m */
  double normal[3];         /* unit vector from i toward j (the plate: -z) */
  double fn;                /* normal force, repulsive when > 0 (N); on i it is -fn normal */
  double ft[3];             /* tangential force on i (N) */
  double dashpot;  /* W: the power the normal force's non-elastic part takes from the motion */
  double friction; /* W: the power the tangential force takes from the contact point's motion */
  double injected; /* W: the force on the mobile particle times the driving body's velocity
                    * (the plate's, or a glued partner's); 0 between two mobile particles */
} bl_contact;
typedef void (*bl_contact_fn)(void *user, const bl_contact *c);
/* Calls fn for each contact now: overlapping pairs, then mobile particles on the plate. */
bl_status bl_sim_contacts(bl_sim *sim, bl_contact_fn fn, void *user, size_t *count);
/* Contact types: the pairs (a, b) of species, b = BL_PLATE included, as one index (a, b in
 * either order) in [0, bl_contact_types). */
int bl_contact_types(const bl_sim *sim);
int bl_contact_type(const bl_sim *sim, int a, int b);
/* The sums over the contacts now; the per-type and per-species arrays are the caller's (NULL:
 * not wanted), with bl_contact_types and bl_species_count entries. */
typedef struct {
  size_t contacts, plate_contacts; /* particle pairs, mobile particles on the plate */
  double injected;                 /* W: the sum of the contacts' */
  double plate_force[3];      /* N: the force the plate (and the particles glued to it) exerts on
                          * the mobile particles */
  double *dashpot, *friction; /* W, per type */
  double *normal_force;       /* N, per type: the sum of fn */
  size_t *count;              /* contacts per type */
  double *coordination; /* per species: particle contacts per mobile particle (plate excluded) */
} bl_contact_sums;
bl_status bl_sim_contact_sums(bl_sim *sim, bl_contact_sums *s);
/* The force (gravity included) and torque on particle i at the last force evaluation: those
 * the integrator uses; NaN for a glued particle (it rides the plate). */
bl_status bl_particle_force(bl_sim *sim, size_t i, double f[3], double t[3]);
/* Brings the forces up to date with the state (what a run does before its first step). */
bl_status bl_sim_prepare(bl_sim *sim);

/* ---- neighbour search, exposed for tests ---- */
/* Pairs (i < j) with |r_i - r_j| < R_i + R_j + margin by the Verlet list (rebuilt now) and by
 * brute force; both sorted; returns the count written to pairs[2k], pairs[2k+1]. */
size_t bl_sim_pairs_list(bl_sim *sim, double margin, size_t *pairs, size_t cap);
size_t bl_sim_pairs_brute(bl_sim *sim, double margin, size_t *pairs, size_t cap);

/* ---- statistics of the run ---- */
typedef struct {
  uint64_t rebuilds;       /* Verlet-list rebuilds */
  uint64_t pair_checks;    /* candidate pairs visited in force loops */
  size_t list_pairs;       /* pairs in the current list */
  uint64_t sorts;          /* sorts of the storage order (bl_sim_set_sort_every) */
  uint64_t threaded_steps; /* steps run by a team of more than one thread */
} bl_stats;
void bl_sim_stats(const bl_sim *sim, bl_stats *st);

/* The thermo line of sim:run{thermo=}: energies of the mobile particles (kinetic includes
 * rotation), per species (the first BL_THERMO_SPECIES) T_g = <m (vx^2 + vy^2) / 2> and the mean
 * height of the centres, contacts now and list rebuilds so far. */
#define BL_THERMO_SPECIES 8
typedef struct {
  double time, kinetic, elastic;
  int nspecies;
  size_t count[BL_THERMO_SPECIES];
  double temperature[BL_THERMO_SPECIES], height[BL_THERMO_SPECIES];
  size_t contacts, plate_contacts;
  uint64_t rebuilds;
} bl_thermo;
void bl_sim_thermo(bl_sim *sim, bl_thermo *t);

/* ---- hooks: what the caller runs after each step (output frames, a live view) ---- */
/* The engine never calls I/O itself: a caller installs a hook, whose after_step runs on the
 * master thread after every step and once before the first step of each run, on the state the
 * run starts from (the hook decides whether anything is due then); a status other than BL_OK
 * stops the run, the error set with bl_fail-like text through bl_sim_set_error. Its close runs
 * when it is removed or the simulation is freed. At most BL_HOOKS_MAX. */
#define BL_HOOKS_MAX 8
typedef struct {
  bl_status (*after_step)(void *user, bl_sim *sim);
  void (*close)(void *user);
  void *user;
} bl_hook;
bl_status bl_sim_add_hook(bl_sim *sim, bl_hook hook);
/* Removes the hook with this after_step and user (close not called); 0 if none was there. */
int bl_sim_remove_hook(bl_sim *sim, bl_status (*after_step)(void *, bl_sim *), void *user);
/* The user pointer of the first hook with this after_step (NULL if none). */
void *bl_sim_hook_user(const bl_sim *sim, bl_status (*after_step)(void *, bl_sim *));
/* Sets the simulation's error message (for hooks), returns st. */
bl_status bl_sim_set_error(bl_sim *sim, bl_status st, const char *message);

/* ---- observers ---- */
typedef struct bl_observer bl_observer;
/* An observer's options: interval and start for every type; the type's own options by name,
 * as its declarations list them (bl_option_decl); a list of particles for those that follow
 * some. Set with bl_observer_opts_set; the engine checks them against the type at attach. */
#define BL_OPTION_VALUES_MAX 16
typedef struct {
  const char *name;
  double value;
} bl_option_value;
typedef struct {
  double interval; /* seconds between samples; 0: the observer's default */
  double start;    /* nothing is recorded before this time */
  bl_option_value values[BL_OPTION_VALUES_MAX];
  int nvalues;
  const size_t *particles; /* the "particles" option (0-based), when the type has one */
  size_t nparticles;
} bl_observer_opts;
/* Sets option name (kept as given: a string that outlives the attach); BL_EINVAL when more than
 * BL_OPTION_VALUES_MAX are set. */
bl_status bl_observer_opts_set(bl_observer_opts *o, const char *name, double value);

/* How an observer type declares one of its options: the binding, the error messages and the
 * docs table are made from these. */
typedef enum {
  BL_OPT_NUMBER,   /* a number in [min, max] */
  BL_OPT_INTEGER,  /* an integer in [min, max] */
  BL_OPT_SPECIES,  /* a species (its index); default -1: the type's choice */
  BL_OPT_PARTICLES /* a list of particle indices (opts.particles) */
} bl_option_kind;
typedef struct {
  const char *name;
  bl_option_kind kind;
  double dflt, min, max;
  const char *doc;
} bl_option_decl;
void bl_observer_opts_default(bl_observer_opts *o);

/* The observer types live in the observers ring (bilayer_observers.h: bl_observe by name). */
typedef int (*bl_observer_fn)(void *user, bl_sim *sim);
const char *bl_observer_name(const bl_observer *o);
int bl_observer_count(const bl_sim *sim);
bl_observer *bl_observer_at(const bl_sim *sim, int k);

/* A result: named arrays and numbers and string attributes, valid until the next step; the
 * lists grow as needed (bl_result_free releases them; a failed allocation sets failed). */
typedef struct {
  const char *name;
  const double *data;
  size_t len;
  const char *group; /* NULL, or "histograms" / "events": a subgroup in the output file */
} bl_array;
typedef struct {
  const char *name;
  double value;
} bl_scalar;
typedef struct {
  const char *name, *value;
} bl_attr;
typedef struct {
  bl_array *arrays;
  int narrays, arrays_cap;
  bl_scalar *scalars;
  int nscalars, scalars_cap;
  bl_attr *attrs;
  int nattrs, attrs_cap;
  const char *group; /* the subgroup of the arrays being added */
  int failed;        /* out of memory: some entries are missing */
} bl_result;
void bl_result_free(bl_result *r);
void bl_observer_result(bl_observer *o, bl_result *r);

/* ---- guards, checked every 64 steps (0 turns one off) ---- */
typedef struct {
  double overlap;       /* largest overlap, a fraction of the smaller radius (default 0.5) */
  double speed;         /* m/s (default 10) */
  double height;        /* m above the plate (default 1) */
  int warn;             /* 1: count and remember, do not stop */
  char checkpoint[512]; /* written when a guard stops the run ("": none) */
  unsigned long warnings;
  char message[320]; /* the last warning */
} bl_guards;
void bl_guards_default(bl_guards *g);
bl_guards *bl_sim_guards(bl_sim *sim);

/* ---- what checkpoints carry besides the state (src/io/ writes them: bilayer_io.h) ---- */
/* Text saved with every checkpoint (the scenario, its file and parameters, for resuming). */
bl_status bl_sim_set_meta(bl_sim *sim, const char *key, const char *value);
const char *bl_sim_meta(const bl_sim *sim, const char *key); /* NULL where none */
/* Moves the clock to a later step without integrating (replaying a scenario up to a checkpoint). */
void bl_sim_skip_to(bl_sim *sim, uint64_t step);

#endif
