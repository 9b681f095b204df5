/* SPDX-License-Identifier: GPL-3.0-or-later */
/* law_linear.h: the linear law's force, inlined into the pair and plate kernels (pair_kernel.c, contact.c);
 * its type object, parameters and inverse questions are in law_linear.c. */
#ifndef BL_LAW_LINEAR_H
#define BL_LAW_LINEAR_H

#include "law.h"

#include <math.h>

/* The spring-dashpot normal force k_n xi + gamma_n xi' (repulsive when > 0, unclamped). */
static inline double bl_linear_normal(const bl_law *law, double xi, double vn) {
  return law->kn * xi + law->gamma_n * vn;
}

/* The impulse that Verlet's force samples miss at a contact edge, as a force for this step.
 * Each sample stands for the window of one step around it, so a crossing at a fraction of the
 * step mistimes the edge. With u = (time from the crossing to the in-contact sample) / dt - 1/2:
 * the dashpot's jump gamma xi' gives gamma xi' u, and the spring's kink (k xi grows linearly
 * from zero) gives k |xi'| dt u^2 / 2, both exact for a linear crossing. vn is xi', > 0 when
 * the contact starts and < 0 when it ends. */
static inline double bl_linear_edge(const bl_law *law, double vn, double inside, double dt) {
  double u = inside / dt;
  u = (u < 0 ? 0 : (u > 1 ? 1 : u)) - 0.5;
  return law->gamma_n * vn * u + 0.5 * law->kn * fabs(vn) * dt * u * u;
}

/* The normal force at the previous sample, rebuilt from this one: with vh the half-step overlap
 * rate (the drift's) and vn the estimate of the rate now, the overlap then was xi - vh dt and
 * its rate 2 vh - vn (velocity Verlet: v(t+dt/2) is the mean of v(t) and v(t) + a(t) dt). */
static inline double bl_linear_previous(const bl_law *law, double xi, double vh, double vn,
                                        double dt) {
  return bl_linear_normal(law, xi - vh * dt, 2 * vh - vn);
}

#endif
