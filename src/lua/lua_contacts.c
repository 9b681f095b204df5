/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lua_contacts.c: the contacts now seen from Lua: sim:contacts() (the list), sim:power() (the
 * plate's force and power, dissipation by contact type), sim:coordination() (plate.force and
 * plate.power are lua_plate.c's). The engine
 * re-evaluates them from the state when asked (src/engine/contacts.c). */
#include "lua_util.h"

#include <stdlib.h>

static void set_number(lua_State *L, const char *key, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, key);
}

static void set_vec3(lua_State *L, const char *key, const double v[3]) {
  lutil_push_vec3(L, v);
  lua_setfield(L, -2, key);
}

/* One contact as a table, appended to the list on top of the stack. */
static void push_contact(void *user, const bl_contact *c) {
  lua_State *L = user;
  const int plate = c->j == BL_CONTACT_PLATE;
  lua_createtable(L, 0, 12);
  lua_pushinteger(L, (lua_Integer)c->i + 1);
  lua_setfield(L, -2, "i");
  if (!plate) {
    lua_pushinteger(L, (lua_Integer)c->j + 1);
    lua_setfield(L, -2, "j");
  }
  lua_pushboolean(L, plate);
  lua_setfield(L, -2, "plate");
  set_number(L, "overlap", c->overlap);
  set_number(L, "fn", c->fn);
  set_vec3(L, "normal", c->normal);
  set_vec3(L, "ft", c->ft);
  const double f[3] = {c->ft[0] - c->fn * c->normal[0], c->ft[1] - c->fn * c->normal[1],
                       c->ft[2] - c->fn * c->normal[2]};
  set_vec3(L, "force", f);
  set_number(L, "dashpot", c->dashpot);
  set_number(L, "friction", c->friction);
  set_number(L, "injected", c->injected);
  lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
}

/* sim:contacts() -> a list of contacts (pairs, then plate contacts) */
int lsim_contacts(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  lua_settop(L, 1);
  lua_newtable(L);
  if (bl_sim_contacts(sim, push_contact, L, NULL) != BL_OK) return lsim_fail(L, sim);
  return 1;
}

/* The sums with every array, the arrays in a userdata left on the stack (Lua frees it). */
static void sums_now(lua_State *L, bl_sim *sim, bl_contact_sums *s) {
  const size_t types = (size_t)bl_contact_types(sim), ns = (size_t)bl_species_count(sim);
  double *d = lua_newuserdatauv(L, (4 * types + ns + 1) * sizeof(double), 0);
  *s = (bl_contact_sums){.dashpot = d, .friction = d + types, .normal_force = d + 2 * types};
  s->count = (size_t *)(void *)(d + 3 * types); /* sizeof(size_t) <= sizeof(double) */
  s->coordination = d + 4 * types;
  if (bl_sim_contact_sums(sim, s) != BL_OK) lsim_fail(L, sim);
}

static const char *type_name(lua_State *L, bl_sim *sim, int a, int b) {
  return lua_pushfstring(L, "%s-%s", bl_species_name(sim, a),
                         b == BL_PLATE ? "plate" : bl_species_name(sim, b));
}

/* sim:power() -> {injected, dashpot, friction, dissipated, plate_force, types = {["a-b"] =
 * {dashpot, friction, count, normal_force}}} */
int lsim_power(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  lua_settop(L, 1);
  bl_contact_sums sums, *s = &sums;
  sums_now(L, sim, s);
  const int ns = bl_species_count(sim);
  double dashpot = 0, friction = 0;
  lua_createtable(L, 0, 8);
  lua_newtable(L);
  for (int a = 0; a < ns; a++)
    for (int b = a; b <= ns; b++) {
      const int bb = b == ns ? BL_PLATE : b, k = bl_contact_type(sim, a, bb);
      type_name(L, sim, a, bb);
      lua_createtable(L, 0, 4);
      set_number(L, "dashpot", s->dashpot[k]);
      set_number(L, "friction", s->friction[k]);
      set_number(L, "normal_force", s->normal_force[k]);
      lua_pushinteger(L, (lua_Integer)s->count[k]);
      lua_setfield(L, -2, "count");
      lua_settable(L, -3);
      dashpot += s->dashpot[k], friction += s->friction[k];
    }
  lua_setfield(L, -2, "types");
  set_number(L, "injected", s->injected);
  set_number(L, "dashpot", dashpot);
  set_number(L, "friction", friction);
  set_number(L, "dissipated", dashpot + friction);
  set_vec3(L, "plate_force", s->plate_force);
  lua_pushinteger(L, (lua_Integer)s->contacts);
  lua_setfield(L, -2, "contacts");
  lua_pushinteger(L, (lua_Integer)s->plate_contacts);
  lua_setfield(L, -2, "plate_contacts");
  return 1;
}

/* sim:coordination() -> {[species name] = particle contacts per mobile particle} */
int lsim_coordination(lua_State *L) {
  bl_sim *sim = lsim_sim(L, 1);
  lua_settop(L, 1);
  bl_contact_sums s;
  sums_now(L, sim, &s);
  lua_newtable(L);
  for (int a = 0; a < bl_species_count(sim); a++)
    set_number(L, bl_species_name(sim, a), s.coordination[a]);
  return 1;
}
