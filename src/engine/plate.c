/* SPDX-License-Identifier: GPL-3.0-or-later */
/* plate.c: the plate's prescribed vertical motion. The sinusoid accumulates its phase and moves
 * amplitude and frequency linearly toward their targets, so a ramp never makes the plate jump. */
#include "sim_internal.h"

#include <math.h>

static void sine_state(bl_plate *pl) {
  double w = 2 * M_PI * pl->freq, s = sin(pl->phase), c = cos(pl->phase);
  double amp_dot = pl->amp != pl->amp_target ? pl->amp_rate : 0;
  pl->z = pl->amp * s;
  pl->vz = amp_dot * s + pl->amp * w * c;
}

/* Moves value toward target at |rate| per second for dt; returns the new value. */
static double approach(double value, double target, double rate, double dt) {
  double step = rate * dt;
  if ((step >= 0 && value + step >= target) || (step < 0 && value + step <= target)) return target;
  return value + step;
}

bl_status bl_plate_evaluate(bl_sim *sim) {
  bl_plate *pl = &sim->plate;
  if (!pl->custom) {
    sine_state(pl);
    return BL_OK;
  }
  double z = 0, vz = 0;
  if (pl->custom(pl->custom_user, sim->time, &z, &vz) != 0 || !isfinite(z) || !isfinite(vz))
    return bl_fail(sim, BL_EMOTION, "the plate motion failed at t = %.6g s", sim->time);
  pl->z = z, pl->vz = vz;
  return BL_OK;
}

bl_status bl_plate_advance(bl_sim *sim, double dt) {
  bl_plate *pl = &sim->plate;
  if (!pl->custom) {
    double f0 = pl->freq;
    pl->freq = approach(pl->freq, pl->freq_target, pl->freq_rate, dt);
    pl->phase += M_PI * (f0 + pl->freq) * dt; /* trapezoid: exact for a linear ramp */
    if (pl->phase > 2 * M_PI * 1e6) pl->phase = fmod(pl->phase, 2 * M_PI);
    pl->amp = approach(pl->amp, pl->amp_target, pl->amp_rate, dt);
  }
  return bl_plate_evaluate(sim);
}

bl_status bl_plate_sine(bl_sim *sim, double amplitude, double frequency, double ramp) {
  if (!(amplitude >= 0) || !isfinite(amplitude))
    return bl_fail(sim, BL_EINVAL, "plate: amplitude must be >= 0 (got %g)", amplitude);
  if (!(frequency >= 0) || !isfinite(frequency))
    return bl_fail(sim, BL_EINVAL, "plate: frequency must be >= 0 (got %g)", frequency);
  if (!(ramp >= 0) || !isfinite(ramp))
    return bl_fail(sim, BL_EINVAL, "plate: ramp time must be >= 0 (got %g)", ramp);
  /* the step must follow the plate (two steps a period at least) and its acceleration be a
   * number: 1e308 Hz once gave a zero amplitude times an infinite velocity, a NaN plate */
  if (frequency * sim->cfg.dt > 0.5)
    return bl_fail(sim, BL_EINVAL,
                   "plate: frequency %g Hz is above half the step rate, 1 / (2 dt) = %g Hz: "
                   "the time step cannot follow the plate",
                   frequency, 0.5 / sim->cfg.dt);
  const double w = 2 * M_PI * frequency;
  if (!isfinite(amplitude * w * w))
    return bl_fail(sim, BL_EINVAL, "plate: amplitude %g m at %g Hz has no finite acceleration",
                   amplitude, frequency);
  bl_plate *pl = &sim->plate;
  if (pl->custom) { /* switching from a custom motion: start the sine at phase 0 */
    pl->custom = NULL;
    pl->phase = 0;
    pl->amp = pl->freq = 0;
  }
  pl->amp_target = amplitude;
  pl->freq_target = frequency;
  if (ramp == 0 || sim->step == 0) {
    pl->amp = amplitude;
    pl->freq = frequency;
    pl->amp_rate = pl->freq_rate = 0;
  } else {
    pl->amp_rate = (amplitude - pl->amp) / ramp;
    pl->freq_rate = (frequency - pl->freq) / ramp;
  }
  sine_state(pl);
  return BL_OK;
}

bl_status bl_plate_gamma(bl_sim *sim, double gamma, double frequency, double ramp) {
  if (!(gamma >= 0) || !isfinite(gamma))
    return bl_fail(sim, BL_EINVAL, "plate: gamma must be >= 0 (got %g)", gamma);
  if (!(frequency > 0) || !isfinite(frequency))
    return bl_fail(sim, BL_EINVAL, "plate: frequency must be positive (got %g)", frequency);
  if (gamma > 0 && !(sim->cfg.gravity > 0))
    return bl_fail(sim, BL_EINVAL, "plate: gamma needs gravity > 0; give amplitude instead");
  double w = 2 * M_PI * frequency;
  return bl_plate_sine(sim, gamma * sim->cfg.gravity / (w * w), frequency, ramp);
}

void bl_plate_custom(bl_sim *sim, bl_motion_fn fn, void *user) {
  sim->plate.custom = fn;
  sim->plate.custom_user = user;
  if (!fn) {
    sim->plate.amp = sim->plate.amp_target = 0;
    sim->plate.freq = sim->plate.freq_target = 0;
  }
  sim->forces_valid = 0;
}

double bl_plate_height(const bl_sim *sim) { return sim->plate.z; }
double bl_plate_velocity(const bl_sim *sim) { return sim->plate.vz; }
double bl_plate_amplitude(const bl_sim *sim) { return sim->plate.amp_target; }
double bl_plate_frequency(const bl_sim *sim) { return sim->plate.freq_target; }
double bl_plate_phase(const bl_sim *sim) { return sim->plate.phase; }
void bl_plate_now(const bl_sim *sim, double *amplitude, double *frequency) {
  *amplitude = sim->plate.amp;
  *frequency = sim->plate.freq;
}
int bl_plate_is_custom(const bl_sim *sim) { return sim->plate.custom != NULL; }
