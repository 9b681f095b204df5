/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_plate.c: the plate seen from Lua: sim:plate{...} and a plate object whose gamma,
 * frequency, amplitude and motion can be changed while running (changes ramp smoothly). */
#include "lua_util.h"

#include <math.h>
#include <string.h>

/* Calls the scripted motion z, v = f(t) under lua_pcall; v may be omitted. */
static int motion_eval(lsim *s, double t, double *z, double *vz) {
  lua_State *L = s->L;
  lua_rawgeti(L, LUA_REGISTRYINDEX, s->motion_ref);
  lua_pushnumber(L, t);
  if (lua_pcall(L, 1, 2, 0) != LUA_OK) {
    snprintf(s->motion_err, sizeof s->motion_err, "plate motion: %s", lua_tostring(L, -1));
    s->motion_err_placed = 0;
    lua_pop(L, 1);
    return 1;
  }
  int ok = lua_isnumber(L, -2);
  *z = lua_tonumber(L, -2);
  *vz = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
  lua_pop(L, 2);
  if (!ok) {
    snprintf(s->motion_err, sizeof s->motion_err,
             "plate motion: the function must return the height z (a number) at t = %g", t);
    s->motion_err_placed = 0;
    return 1;
  }
  return 0;
}

static int motion_trampoline(void *user, double t, double *z, double *vz) {
  lsim *s = user;
  if (!s->L || motion_eval(s, t, z, vz)) return 1;
  if (isnan(*vz)) { /* no velocity returned: a central difference, error ~ h^2 z''' */
    double h = 1e-7, zp, zm, dummy;
    if (motion_eval(s, t + h, &zp, &dummy) || motion_eval(s, t - h, &zm, &dummy)) return 1;
    *vz = (zp - zm) / (2 * h);
  }
  return 0;
}

static void set_motion(lua_State *L, lsim *s, int idx) {
  if (s->motion_ref != LUA_NOREF) luaL_unref(L, LUA_REGISTRYINDEX, s->motion_ref);
  s->motion_ref = LUA_NOREF;
  if (lua_isnil(L, idx)) {
    bl_plate_custom(s->sim, NULL, NULL);
    return;
  }
  luaL_checktype(L, idx, LUA_TFUNCTION);
  lua_pushvalue(L, idx);
  s->motion_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  s->L = L;
  bl_plate_custom(s->sim, motion_trampoline, s);
}

static double ramp_of(lsim *s) {
  if (s->ramp_time >= 0) return s->ramp_time;
  double f = bl_plate_frequency(s->sim);
  return f > 0 ? 1.0 / f : 0; /* default: one plate period */
}

/* Applies gamma / amplitude / frequency from the table at idx, ramping over `ramp` s. */
static void apply_sine(lua_State *L, lsim *s, int idx, double ramp) {
  bl_sim *sim = s->sim;
  double f = lopt_number(L, idx, "frequency", bl_plate_frequency(sim));
  bl_status st;
  if (lopt_has(L, idx, "gamma") && lopt_has(L, idx, "amplitude"))
    luaL_error(L, "plate: give gamma or amplitude, not both");
  if (lopt_has(L, idx, "gamma")) {
    st = bl_plate_gamma(sim, lopt_number(L, idx, "gamma", 0), f, ramp);
  } else {
    double a = lopt_number(L, idx, "amplitude", bl_plate_amplitude(sim));
    st = bl_plate_sine(sim, a, f, ramp);
  }
  if (st != BL_OK) lsim_fail(L, sim);
}

int lsim_plate(lua_State *L) {
  lsim *s = lsim_check(L, 1);
  if (lua_isnoneornil(L, 2)) lua_newtable(L), lua_replace(L, 2);
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"gamma", "frequency", "amplitude", "motion", "ramp", NULL};
  lopt_only(L, 2, "sim:plate", keys);
  if (lopt_has(L, 2, "ramp")) s->ramp_time = lopt_number(L, 2, "ramp", 0);
  if (lua_getfield(L, 2, "motion") != LUA_TNIL) {
    if (lopt_has(L, 2, "gamma") || lopt_has(L, 2, "amplitude") || lopt_has(L, 2, "frequency"))
      return luaL_error(L, "sim:plate: give motion= or a sinusoid, not both");
    set_motion(L, s, lua_gettop(L));
  } else {
    if ((lopt_has(L, 2, "gamma") || lopt_has(L, 2, "amplitude")) && !lopt_has(L, 2, "frequency"))
      return luaL_error(L, "sim:plate: option 'frequency' is required with gamma or amplitude");
    set_motion(L, s, lua_gettop(L)); /* nil: back to a sinusoid (or a fixed plate) */
    apply_sine(L, s, 2, 0);
  }
  lua_pop(L, 1);
  return lplate_push(L, 1);
}

int lplate_push(lua_State *L, int sim_idx) {
  lhandle_new(L, sim_idx, 0, BL_PLATE_MT);
  return 1;
}

static lsim *plate_owner(lua_State *L) {
  lhandle *h = luaL_checkudata(L, 1, BL_PLATE_MT);
  if (!h->owner->sim) luaL_error(L, "the simulation has been closed");
  return h->owner;
}

/* Gamma = A (2 pi f)^2 / g of the target sinusoid. */
static double plate_gamma_now(lsim *s) {
  double w = 2 * M_PI * bl_plate_frequency(s->sim), g = bl_sim_gravity(s->sim);
  return g > 0 ? bl_plate_amplitude(s->sim) * w * w / g : 0;
}

static int lplate_ramp(lua_State *L) {
  lsim *s = plate_owner(L);
  luaL_checktype(L, 2, LUA_TTABLE);
  static const char *const keys[] = {"gamma", "frequency", "amplitude", "time", NULL};
  lopt_only(L, 2, "plate:ramp", keys);
  double t = lopt_required(L, 2, "time", "plate:ramp");
  if (!(t >= 0)) return luaL_error(L, "plate:ramp: time must be >= 0");
  if (bl_plate_is_custom(s->sim)) return luaL_error(L, "plate:ramp: the plate has a motion=");
  apply_sine(L, s, 2, t);
  return 0;
}

/* plate.force and plate.power: what the plate (with the particles glued to it) exerts on the
 * mobile particles now, and the power it injects (src/engine/contacts.c). */
static int plate_push_contacts(lua_State *L, bl_sim *sim, int power) {
  bl_contact_sums sums = {0};
  if (bl_sim_contact_sums(sim, &sums) != BL_OK) return lsim_fail(L, sim);
  if (power)
    lua_pushnumber(L, sums.injected);
  else
    lutil_push_vec3(L, sums.plate_force);
  return 1;
}

static int lplate_index(lua_State *L) {
  lsim *s = plate_owner(L);
  bl_sim *sim = s->sim;
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "gamma") == 0)
    lua_pushnumber(L, plate_gamma_now(s));
  else if (strcmp(key, "gamma_now") == 0 || strcmp(key, "frequency_now") == 0) {
    double a, f, g = bl_sim_gravity(sim), w;
    bl_plate_now(sim, &a, &f);
    w = 2 * M_PI * f;
    lua_pushnumber(L, key[0] == 'f' ? f : (g > 0 ? a * w * w / g : 0));
  } else if (strcmp(key, "frequency") == 0)
    lua_pushnumber(L, bl_plate_frequency(sim));
  else if (strcmp(key, "amplitude") == 0)
    lua_pushnumber(L, bl_plate_amplitude(sim));
  else if (strcmp(key, "height") == 0)
    lua_pushnumber(L, bl_plate_height(sim));
  else if (strcmp(key, "velocity") == 0)
    lua_pushnumber(L, bl_plate_velocity(sim));
  else if (strcmp(key, "phase") == 0)
    lua_pushnumber(L, bl_plate_phase(sim));
  else if (strcmp(key, "ramp_time") == 0)
    lua_pushnumber(L, ramp_of(s));
  else if (strcmp(key, "force") == 0 || strcmp(key, "power") == 0)
    return plate_push_contacts(L, sim, key[0] == 'p');
  else if (strcmp(key, "ramp") == 0)
    lua_pushcfunction(L, lplate_ramp);
  else
    return luaL_error(L, "plate has no field '%s'", key);
  return 1;
}

static int lplate_newindex(lua_State *L) {
  lsim *s = plate_owner(L);
  const char *key = luaL_checkstring(L, 2);
  if (strcmp(key, "motion") == 0) {
    set_motion(L, s, 3);
    return 0;
  }
  if (strcmp(key, "ramp_time") == 0) {
    s->ramp_time = luaL_checknumber(L, 3);
    return 0;
  }
  if (strcmp(key, "gamma") && strcmp(key, "frequency") && strcmp(key, "amplitude"))
    return luaL_error(L,
                      "plate field '%s' cannot be set (gamma, frequency, amplitude, motion, "
                      "ramp_time can)",
                      key);
  if (bl_plate_is_custom(s->sim))
    return luaL_error(L, "plate.%s: the plate follows a motion= function", key);
  luaL_checknumber(L, 3);
  lua_createtable(L, 0, 1);
  lua_pushvalue(L, 3);
  lua_setfield(L, -2, key);
  if (strcmp(key, "frequency") == 0 && bl_sim_gravity(s->sim) > 0) {
    /* keep Gamma when only the frequency changes */
    lua_pushnumber(L, plate_gamma_now(s));
    lua_setfield(L, -2, "gamma");
  }
  apply_sine(L, s, lua_gettop(L), ramp_of(s));
  return 0;
}

void lplate_register(lua_State *L) {
  static const luaL_Reg meta[] = {
      {"__index", lplate_index}, {"__newindex", lplate_newindex}, {NULL, NULL}};
  luaL_newmetatable(L, BL_PLATE_MT);
  luaL_setfuncs(L, meta, 0);
  lua_pop(L, 1);
}
