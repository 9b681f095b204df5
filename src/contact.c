/* contact.c: forces and torques. Linear spring-dashpot normal force and Cundall-Strack
 * tangential spring with Coulomb slip, for particle pairs from the Verlet list and for
 * particle-plate contacts; gravity.
 *
 * Two velocities meet here, on purpose:
 *  - the dashpot uses the second-order estimate e = v(t) + a(t) dt of v(t + dt), so that the
 *    restitution converges at second order in dt (the half-step velocity gives first order);
 *  - the tangential spring grows by the half-step velocities times dt, which is exactly the
 *    relative displacement of the contact point that the Verlet drift just made.
 *
 * The unclamped dashpot jumps from 0 to gamma xi' when a contact starts and back when it ends,
 * in the middle of a step, and the spring has a kink there. Verlet's force samples then cover
 * the contact from up to half a step too early or late: an O(dt) error in the impulse whose
 * sign depends on the phase of the step, and a systematic energy gain at e_n = 1.
 * edge_correction() adds the missing (or removes the extra) part of that impulse, locating the
 * crossing from the overlap and the normal speed. */
#include "sim_internal.h"

#include <math.h>
#include <string.h>

typedef struct {
  double x, y, z;
} vec3;

static inline vec3 v3(double x, double y, double z) { return (vec3){x, y, z}; }
static inline double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 cross(vec3 a, vec3 b) {
  return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline vec3 scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }

/* Keeps the spring in the current tangent plane (the contact turns), preserving its length. */
static inline vec3 spring_rotate(vec3 zeta, vec3 n) {
  double before = dot(zeta, zeta);
  if (before == 0) return zeta;
  vec3 t = sub(zeta, scale(n, dot(zeta, n)));
  double after = dot(t, t);
  return after > 0 ? scale(t, sqrt(before / after)) : t;
}

/* Adds the tangential displacement du, then caps |F_t| = k_t |zeta| at mu |F_n| by truncating
 * the spring (Coulomb slip). Returns F_t. */
static inline vec3 spring_force(vec3 *zeta, vec3 du, const bl_law *law, double fn) {
  *zeta = add(*zeta, du);
  vec3 ft = scale(*zeta, -law->kt);
  double fmax = law->mu * fabs(fn), f2 = dot(ft, ft);
  if (f2 > fmax * fmax) {
    ft = scale(ft, fmax / sqrt(f2));
    *zeta = scale(ft, -1.0 / law->kt);
  }
  return ft;
}

/* The impulse that Verlet's force samples miss at a contact edge, as a force for this step.
 * Each sample stands for the window of one step around it, so a crossing at a fraction of the
 * step mistimes the edge. With u = (time from the crossing to the in-contact sample) / dt - 1/2:
 * the dashpot's jump gamma xi' gives gamma xi' u, and the spring's kink (k xi grows linearly
 * from zero) gives k |xi'| dt u^2 / 2, both exact for a linear crossing. vn is xi', > 0 when
 * the contact starts and < 0 when it ends. */
static inline double edge_correction(const bl_law *law, double vn, double inside, double dt) {
  double u = inside / dt;
  u = (u < 0 ? 0 : (u > 1 ? 1 : u)) - 0.5;
  return law->gamma_n * vn * u + 0.5 * law->kn * fabs(vn) * dt * u * u;
}

static void gravity(bl_sim *sim) {
  bl_particles *p = &sim->p;
  size_t bytes = p->n * sizeof(double);
  memset(p->fx, 0, bytes), memset(p->fy, 0, bytes), memset(p->fz, 0, bytes);
  memset(p->tx, 0, bytes), memset(p->ty, 0, bytes), memset(p->tz, 0, bytes);
  double g = sim->cfg.gravity;
  for (size_t i = 0; i < p->n; i++) p->fz[i] = -g / p->inv_mass[i];
}

static inline vec3 at(const double *x, const double *y, const double *z, size_t i) {
  return v3(x[i], y[i], z[i]);
}

static inline void accumulate(double *x, double *y, double *z, size_t i, vec3 f) {
  x[i] += f.x, y[i] += f.y, z[i] += f.z;
}

/* The pair kernel: the one long function, kept whole so the compiler keeps it in registers. */
static void pair_forces(bl_sim *sim) {
  bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly, hx = lx / 2, hy = ly / 2, dt = sim->cfg.dt;
  const int dim = sim->laws_dim;
  for (size_t i = 0; i < p->n; i++) {
    const size_t end = nl->first[i + 1];
    for (size_t k = nl->first[i]; k < end; k++) {
      const size_t j = nl->nbr[k];
      double dx = p->x[j] - p->x[i], dy = p->y[j] - p->y[i], dz = p->z[j] - p->z[i];
      dx = dx > hx ? dx - lx : (dx < -hx ? dx + lx : dx);
      dy = dy > hy ? dy - ly : (dy < -hy ? dy + ly : dy);
      const double s = p->radius[i] + p->radius[j], r2 = dx * dx + dy * dy + dz * dz;
      const bl_law *law = &sim->laws[p->species[i] * dim + p->species[j]];
      if (r2 >= s * s) {
        if (!nl->touch[k]) continue;
        nl->touch[k] = 0, nl->zx[k] = nl->zy[k] = nl->zz[k] = 0;
        if (law->clamp) continue; /* the clamped force ends at zero: no jump */
        const double r = sqrt(r2);
        const vec3 n = scale(v3(dx, dy, dz), 1.0 / r);
        const vec3 ve = sub(at(p->ex, p->ey, p->ez, i), at(p->ex, p->ey, p->ez, j));
        const double vn = dot(ve, n); /* < 0: separating */
        if (vn >= 0) continue;
        const double fc = edge_correction(law, vn, dt + (r - s) / vn, dt);
        accumulate(p->fx, p->fy, p->fz, i, scale(n, -fc));
        accumulate(p->fx, p->fy, p->fz, j, scale(n, fc));
        continue;
      }
      const double r = sqrt(r2), xi = s - r;
      const vec3 n = scale(v3(dx, dy, dz), 1.0 / r); /* from i to j */
      const vec3 ve = sub(at(p->ex, p->ey, p->ez, i), at(p->ex, p->ey, p->ez, j));
      const double vn = dot(ve, n); /* the overlap rate xi' */
      double fn = law->kn * xi + law->gamma_n * vn; /* repulsive when > 0 */
      if (law->clamp && fn < 0) fn = 0;
      if (!nl->touch[k] && vn > 0) fn += edge_correction(law, vn, xi / vn, dt);
      vec3 f = scale(n, -fn); /* on i */
      if (law->mu > 0 && law->kt > 0) {
        /* lever arms that split the centre distance, so angular momentum is conserved */
        const double ai = p->radius[i] * r / s, aj = p->radius[j] * r / s;
        const vec3 w = add(scale(at(p->wx, p->wy, p->wz, i), ai),
                           scale(at(p->wx, p->wy, p->wz, j), aj));
        vec3 vc = add(sub(at(p->vx, p->vy, p->vz, i), at(p->vx, p->vy, p->vz, j)), cross(w, n));
        vc = sub(vc, scale(n, dot(vc, n)));
        vec3 zeta = nl->touch[k] ? spring_rotate(v3(nl->zx[k], nl->zy[k], nl->zz[k]), n)
                                 : v3(0, 0, 0);
        const vec3 ft = spring_force(&zeta, scale(vc, dt), law, fn);
        nl->zx[k] = zeta.x, nl->zy[k] = zeta.y, nl->zz[k] = zeta.z;
        const vec3 arm = cross(n, ft);
        accumulate(p->tx, p->ty, p->tz, i, scale(arm, ai));
        accumulate(p->tx, p->ty, p->tz, j, scale(arm, aj));
        f = add(f, ft);
      }
      nl->touch[k] = 1;
      accumulate(p->fx, p->fy, p->fz, i, f);
      accumulate(p->fx, p->fy, p->fz, j, scale(f, -1));
    }
  }
  sim->stats.pair_checks += nl->npairs;
}

/* The plate is the plane z = z_p moving at v_p; its normal (from a particle) is -z. */
static void plate_forces(bl_sim *sim) {
  bl_particles *p = &sim->p;
  const double zp = sim->plate.z, vp = sim->plate.vz, dt = sim->cfg.dt;
  const int dim = sim->laws_dim, plate = dim - 1;
  for (size_t i = 0; i < p->n; i++) {
    const double h = p->z[i] - zp, xi = p->radius[i] - h;
    if (xi <= 0 || p->glued[i]) {
      if (!p->plate_touch[i]) continue;
      p->plate_touch[i] = 0, p->px[i] = p->py[i] = 0;
      const bl_law *law = &sim->laws[p->species[i] * dim + plate];
      const double vn = vp - p->ez[i]; /* < 0: leaving the plate */
      if (!law->clamp && vn < 0 && !p->glued[i])
        p->fz[i] += edge_correction(law, vn, dt - xi / vn, dt);
      continue;
    }
    const bl_law *law = &sim->laws[p->species[i] * dim + plate];
    const double vn = vp - p->ez[i];
    double fn = law->kn * xi + law->gamma_n * vn;
    if (law->clamp && fn < 0) fn = 0;
    if (!p->plate_touch[i] && vn > 0) fn += edge_correction(law, vn, xi / vn, dt);
    p->fz[i] += fn;
    if (law->mu > 0 && law->kt > 0) {
      /* contact point velocity: v + w x (h n), n = -z */
      const vec3 vc = v3(p->vx[i] - h * p->wy[i], p->vy[i] + h * p->wx[i], 0);
      vec3 zeta = p->plate_touch[i] ? v3(p->px[i], p->py[i], 0) : v3(0, 0, 0);
      const vec3 ft = spring_force(&zeta, scale(vc, dt), law, fn);
      p->px[i] = zeta.x, p->py[i] = zeta.y;
      p->fx[i] += ft.x, p->fy[i] += ft.y;
      p->tx[i] += h * ft.y, p->ty[i] -= h * ft.x;
    }
    p->plate_touch[i] = 1;
  }
}

void bl_forces(bl_sim *sim) {
  gravity(sim);
  pair_forces(sim);
  plate_forces(sim);
}

/* Elastic energy of the contacts now: normal springs and tangential springs. */
double bl_contact_elastic_energy(bl_sim *sim, int species) {
  bl_particles *p = &sim->p;
  bl_nlist *nl = &sim->nl;
  const double lx = sim->cfg.lx, ly = sim->cfg.ly;
  const int dim = sim->laws_dim;
  double e = 0;
  for (size_t i = 0; i < p->n && nl->valid; i++)
    for (size_t k = nl->first[i]; k < nl->first[i + 1]; k++) {
      size_t j = nl->nbr[k];
      if (species >= 0 && p->species[i] != species && p->species[j] != species) continue;
      double dx = p->x[j] - p->x[i], dy = p->y[j] - p->y[i], dz = p->z[j] - p->z[i];
      dx -= lx * rint(dx / lx), dy -= ly * rint(dy / ly);
      double s = p->radius[i] + p->radius[j], r = sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= s) continue;
      const bl_law *law = &sim->laws[p->species[i] * dim + p->species[j]];
      double z2 = nl->zx[k] * nl->zx[k] + nl->zy[k] * nl->zy[k] + nl->zz[k] * nl->zz[k];
      e += 0.5 * law->kn * (s - r) * (s - r) + 0.5 * law->kt * z2;
    }
  for (size_t i = 0; i < p->n; i++) {
    double xi = p->radius[i] - (p->z[i] - sim->plate.z);
    if (xi <= 0 || p->glued[i] || (species >= 0 && p->species[i] != species)) continue;
    const bl_law *law = &sim->laws[p->species[i] * dim + dim - 1];
    e += 0.5 * law->kn * xi * xi + 0.5 * law->kt * (p->px[i] * p->px[i] + p->py[i] * p->py[i]);
  }
  return e;
}
