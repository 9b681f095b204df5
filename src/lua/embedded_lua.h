/* SPDX-License-Identifier: GPL-3.0-or-later */
/* embedded_lua.h: the Lua library of lua/bilayer/, compiled into the binding as text
 * (cmake/embed_lua.cmake writes the table). */
#ifndef BL_EMBEDDED_LUA_H
#define BL_EMBEDDED_LUA_H

#include <stddef.h>

typedef struct {
  const char *name;
  const unsigned char *text;
  size_t len;
} bl_embedded;
/* In file order; ends with a NULL name. */
extern const bl_embedded bl_embedded_lua[];

#endif
