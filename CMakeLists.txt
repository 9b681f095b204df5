cmake_minimum_required(VERSION 3.20)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON) # for clang-tidy and editors
project(bilayer VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(BILAYER_ARCH "native" CACHE STRING "-march= of the build (x86-64-v3 for valgrind, which lacks AVX-512)")
set(CMAKE_C_FLAGS_RELEASE "-O3 -march=${BILAYER_ARCH} -DNDEBUG")
find_package(OpenMP REQUIRED)
option(BILAYER_WERROR "warnings are errors" OFF)
option(BILAYER_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-format-truncation) # names are cut on purpose
endif()
add_compile_definitions(_XOPEN_SOURCE=700)
if(BILAYER_WERROR)
  add_compile_options(-Werror)
endif()
option(BILAYER_FUZZ "build the libFuzzer target tests/fuzz (clang; implies the sanitizers)" OFF)
# The fast fuzzing build (tests/fuzz/run.sh with FAST=1): UndefinedBehaviorSanitizer only, for
# throughput; its corpus is then replayed under AddressSanitizer (docs/fuzzing.md).
option(BILAYER_FUZZ_ASAN "with BILAYER_FUZZ: AddressSanitizer as well as UBSan (OFF: UBSan only)" ON)
set(BILAYER_UBSAN_ONLY OFF)
if(BILAYER_FUZZ)
  if(BILAYER_FUZZ_ASAN)
    set(BILAYER_SANITIZE ON)
  else()
    set(BILAYER_UBSAN_ONLY ON)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignore.txt)
endif()
# BL_CHECKS: invariants checked at run time in the sanitizers' build (the candidate test's copy
# of the positions, at every force evaluation: pair_kernel.c)
if(BILAYER_SANITIZE)
  add_compile_definitions(BL_CHECKS=1)
else()
  add_compile_definitions(BL_CHECKS=0)
endif()
if(BILAYER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(BILAYER_UBSAN_ONLY)
  # and no comparison tracing: the generators map bytes to choices, so libFuzzer's use of the
  # compared values guides little, and the tracing in the list and restore loops cost a fifth
  add_compile_options(-fsanitize=undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    -fno-sanitize-coverage=trace-cmp)
  add_link_options(-fsanitize=undefined)
endif()
# The candidate test of the pair loop with AVX2 gathers from the particle arrays (pair_kernel.c),
# off by default: they measured slower than the scalar row loop on both machines they were timed
# on (AMD EPYC with AVX2: 1.30e7 against 1.43e7 particle-steps/s, medians of 7 alternated runs;
# Zen 5 with AVX-512: no difference resolved; docs/benchmarks.md). OFF: with AVX2, four pairs at
# a time from the packed positions (no gathers; the eighth round), without it the row loop.
# tests/unit/test_candidates.c and tests/physics/many_pairs_test.lua check every path.
set(BILAYER_SIMD_DEFAULT OFF)
option(BILAYER_SIMD "the pair loop's candidate test with AVX2 gathers (OFF: from packed positions with AVX2, else the row loop)" ${BILAYER_SIMD_DEFAULT})
if(BILAYER_SIMD)
  add_compile_definitions(BL_SIMD=1)
else()
  add_compile_definitions(BL_SIMD=0)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
find_package(Threads REQUIRED)
# three.js as Debian's libjs-three installs it: the live view serves it from there (docs/view.md)
find_path(BILAYER_THREE_DIR build/three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT BILAYER_THREE_DIR)
  message(FATAL_ERROR "three.js not found in /usr/share/javascript/three (apt-get install libjs-three)")
endif()
find_library(READLINE readline REQUIRED)

# The rings, inner to outer; each is a folder and a target, and links only inward
# (tests/rings/check.sh checks the includes and the exported symbols).
# The engine: particles, contacts, the step, the observers' scheduling. GSL and OpenMP only.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/engine/*.c)
add_library(bilayer_engine STATIC ${ENGINE_SOURCES})
target_include_directories(bilayer_engine PUBLIC src/engine)
target_link_libraries(bilayer_engine PUBLIC PkgConfig::GSL OpenMP::OpenMP_C m)
set_target_properties(bilayer_engine PROPERTIES OUTPUT_NAME bilayer)
# The kernels never read errno nor trap on floating-point exceptions: without either a square
# root is one instruction and a division may run for a lane that discards it, so that a loop
# with selects vectorises (pair_kernel.c's batched kernel); the IEEE results are the same. No
# contraction of a * b + c into one rounding (gcc's default in ISO C mode, not clang's): the
# batched kernel gives the pair-by-pair kernel's results bit for bit only if neither contracts.
target_compile_options(bilayer_engine PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)

# The observers: one file per type, listed in registry.c.
file(GLOB OBSERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/observers/*.c)
add_library(bilayer_observers STATIC ${OBSERVER_SOURCES})
target_include_directories(bilayer_observers PUBLIC src/observers)
target_link_libraries(bilayer_observers PUBLIC bilayer_engine)

# I/O: H5MD output, export, checkpoints; the only ring with hdf5.h.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/io/*.c)
add_library(bilayer_io STATIC ${IO_SOURCES})
target_include_directories(bilayer_io PUBLIC src/io)
target_link_libraries(bilayer_io PUBLIC bilayer_observers PkgConfig::HDF5)

# The live view, beside I/O: an HTTP server on 127.0.0.1 fed by a step hook; the only ring with
# microhttpd.h. It needs the engine alone.
set(VIEW_PAGE ${CMAKE_BINARY_DIR}/view_page.c)
add_custom_command(OUTPUT ${VIEW_PAGE}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/src/view/page.html -DOUT=${VIEW_PAGE}
          -DNAME=bl_view_page -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  VERBATIM DEPENDS ${CMAKE_SOURCE_DIR}/src/view/page.html ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake)
file(GLOB VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/view/*.c)
add_library(bilayer_view STATIC ${VIEW_SOURCES} ${VIEW_PAGE})
target_include_directories(bilayer_view PUBLIC src/view)
target_compile_definitions(bilayer_view PRIVATE BL_THREE_DIR="${BILAYER_THREE_DIR}")
target_link_libraries(bilayer_view PUBLIC bilayer_engine PRIVATE PkgConfig::MHD Threads::Threads)

# The Lua library of lua/bilayer/, compiled into the binding.
file(GLOB LUA_LIBRARY CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lua/bilayer/*.lua)
list(SORT LUA_LIBRARY)
string(REPLACE ";" "|" LUA_LIBRARY_ARG "${LUA_LIBRARY}")
set(EMBEDDED ${CMAKE_BINARY_DIR}/embedded_lua.c)
add_custom_command(OUTPUT ${EMBEDDED}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${LUA_LIBRARY_ARG}" -DOUT=${EMBEDDED}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_lua.cmake
  VERBATIM DEPENDS ${LUA_LIBRARY} ${CMAKE_SOURCE_DIR}/cmake/embed_lua.cmake)

# The Lua binding: the only ring with lua.h, besides the command.
file(GLOB LUA_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/lua/*.c)
set(BINDING_SOURCES ${LUA_SOURCES} ${EMBEDDED})
add_library(bilayer_lua STATIC ${BINDING_SOURCES})
target_include_directories(bilayer_lua PUBLIC src/lua)
target_link_libraries(bilayer_lua PUBLIC bilayer_io bilayer_view PkgConfig::LUA)

# The command: scenario, prompt, resume, export, plot, test.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.c)
add_executable(bilayer ${CLI_SOURCES})
target_compile_definitions(bilayer PRIVATE BL_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/scenarios")
target_link_libraries(bilayer PRIVATE bilayer_lua ${READLINE})

# `require "bilayer"` from stock lua5.4: LUA_CPATH=build/?.so
add_library(bilayer_module MODULE ${BINDING_SOURCES})
target_include_directories(bilayer_module PRIVATE src/lua ${LUA_INCLUDE_DIRS})
target_link_libraries(bilayer_module PRIVATE bilayer_io bilayer_view)
set_target_properties(bilayer_module PROPERTIES OUTPUT_NAME bilayer PREFIX "")
target_compile_definitions(bilayer_module PRIVATE BL_BINARY="${CMAKE_BINARY_DIR}/bilayer")

enable_testing()
add_subdirectory(tests)

# A C program running the baseline with the engine library alone (no Lua, no HDF5 linked).
add_executable(example_baseline examples/baseline.c)
target_link_libraries(example_baseline PRIVATE bilayer_engine)
set_target_properties(example_baseline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples OUTPUT_NAME baseline)
