#!/bin/sh
# check.sh SRC_DIR [BUILD_DIR]: the rings of src/ as the build means them. Fails when
#  - hdf5.h is included outside src/io/, or lua.h (lauxlib.h, lualib.h) outside src/lua/ and
#    src/cli/; readline outside src/cli/; omp.h outside src/engine/; microhttpd.h outside
#    src/view/;
#  - a ring includes a header of a ring outside it (engine < observers < io < lua < cli; view
#    beside observers and io: it sees the engine only, and only lua and cli see it);
#  - a prototype of another file is written by hand in a .c file (it belongs in a header);
#  - (with BUILD_DIR) a library exports a symbol without its ring's prefix (nm), or the engine's
#    unit test or the engine-only example (examples/baseline.c) links HDF5 or Lua.
src=$1 build=$2
log=$(mktemp)
bad() { echo "FAIL: $*" | tee -a "$log"; } # also from the subshells of pipes
includes() { grep -Hn '^[[:space:]]*#[[:space:]]*include' "$@" 2>/dev/null; }
# 1. the libraries' headers, each in its ring
for f in $(find "$src" -name '*.[ch]'); do
  ring=$(echo "${f#"$src"/}" | cut -d/ -f1)
  inc=$(includes "$f")
  case $ring in io) ;; *) echo "$inc" | grep -q '<hdf5\.h>' && bad "$f includes hdf5.h outside src/io/" ;; esac
  case $ring in lua|cli) ;; *) echo "$inc" | grep -Eq '<(lua|lauxlib|lualib)\.h>' && bad "$f includes Lua outside src/lua/ and src/cli/" ;; esac
  case $ring in cli) ;; *) echo "$inc" | grep -q '<readline/' && bad "$f includes readline outside src/cli/" ;; esac
  case $ring in engine) ;; *) echo "$inc" | grep -q '<omp\.h>' && bad "$f includes omp.h outside src/engine/" ;; esac
  case $ring in view) ;; *) echo "$inc" | grep -q '<microhttpd\.h>' && bad "$f includes microhttpd.h outside src/view/" ;; esac
done
# 2. no ring includes the headers of an outer one
outer() { # the headers of the rings outside $1
  case $1 in
    engine) ls "$src"/observers/*.h "$src"/io/*.h "$src"/view/*.h "$src"/lua/*.h "$src"/cli/*.h ;;
    observers) ls "$src"/io/*.h "$src"/view/*.h "$src"/lua/*.h "$src"/cli/*.h ;;
    io) ls "$src"/view/*.h "$src"/lua/*.h "$src"/cli/*.h ;;
    view) ls "$src"/observers/*.h "$src"/io/*.h "$src"/lua/*.h "$src"/cli/*.h ;;
    lua) ls "$src"/cli/*.h ;;
  esac 2>/dev/null
}
for ring in engine observers io view lua; do
  for h in $(outer $ring); do
    name=$(basename "$h")
    for f in "$src/$ring"/*.[ch]; do
      includes "$f" | grep -q "\"$name\"" && bad "$f (ring $ring) includes $name of an outer ring"
    done
  done
done
# 3. prototypes of other files belong in headers: no "extern" and no file-scope declaration
#    ending in ");" that this file does not define
for f in "$src"/*/*.c; do
  grep -n '^extern ' "$f" | grep -v 'environ' | while read -r l; do bad "$f: hand-written declaration: $l"; done
  grep -nE '^[a-z][a-z_ ]*[ *]+(bl|l[a-z]+|cli|luaopen)_[a-z_0-9]+\(.*\);$' "$f" | while read -r l; do
    name=$(echo "$l" | sed -E 's/^[0-9]+:[^(]*[ *]((bl|l[a-z]+|cli|luaopen)_[a-z_0-9]+)\(.*/\1/')
    grep -qE "^[a-z].*[ *]$name\(.*\) \{$|^[a-z].*[ *]$name\([^;]*$" "$f" ||
      bad "$f: a prototype of $name written by hand (put it in a header)"
  done
done
# 4. exported symbols carry their ring's prefix; the engine's unit test links neither HDF5 nor Lua
if [ -n "$build" ]; then
  check_nm() { lib=$1 pattern=$2
    [ -f "$lib" ] || { bad "no $lib"; return; }
    nm -g --defined-only "$lib" | awk 'NF == 3 { print $3 }' | grep -v '^__odr_asan\.' | # AddressSanitizer's own markers
      grep -Ev "$pattern" |
      while read -r s; do bad "$(basename "$lib") exports '$s' (wants $pattern)"; done
  }
  check_nm "$build/libbilayer.a" '^bl_'
  check_nm "$build/libbilayer_observers.a" '^bl_'
  check_nm "$build/libbilayer_io.a" '^bl_'
  check_nm "$build/libbilayer_view.a" '^bl_'
  check_nm "$build/libbilayer_lua.a" '^(l(bilayer|sim|species|plate|particle|observer|output|opt|util|handle|result|resume|provenance|process|view|table)_|luaopen_bilayer|bl_embedded_lua$)'
  for t in "$build/tests/test_neighbours" "$build/examples/baseline"; do # engine-only programs
    if [ -f "$t" ]; then
      nm "$t" | grep -Eq ' [TU] (H5|lua_|luaL_)' && bad "$(basename "$t") links HDF5 or Lua"
      readelf -d "$t" 2>/dev/null | grep -Eq 'NEEDED.*(hdf5|lua)' && bad "$(basename "$t") needs libhdf5 or liblua"
    else
      bad "no $t"
    fi
  done
fi
fails=$(wc -l < "$log")
rm -f "$log"
[ "$fails" = 0 ] && echo "ok: the rings hold (includes, prototypes${build:+, exported symbols, the engine's links})"
[ "$fails" = 0 ]
