# Unit tests in C (engine internals), physics and scenario tests in Lua, error tests in shell.
# A C unit test: ctest NAME runs tests/unit/EXE.c, linked with the library ring LIB.
function(bl_unit_test name exe lib)
  add_executable(${exe} unit/${exe}.c)
  target_link_libraries(${exe} PRIVATE ${lib})
  add_test(NAME ${name} COMMAND ${exe})
endfunction()
bl_unit_test(unit.neighbours test_neighbours bilayer_engine)
bl_unit_test(unit.layout test_layout bilayer_engine)
bl_unit_test(unit.pair_batch test_pair_batch bilayer_engine)
bl_unit_test(unit.thread_forces test_thread_forces bilayer_engine)
bl_unit_test(unit.list_team test_list_team bilayer_engine)
bl_unit_test(unit.compact test_compact bilayer_engine)
bl_unit_test(unit.candidates test_candidates bilayer_engine)
bl_unit_test(unit.checkpoint_list test_checkpoint_list bilayer_io)
bl_unit_test(unit.storage_order test_order bilayer_engine)
add_test(NAME unit.thread_limit COMMAND test_thread_forces)
set_tests_properties(unit.thread_limit PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1")
if(NOT BILAYER_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release") # (the sanitizers' build is not vectorised)
add_test(NAME kernel.vectorised COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernel/vectorised.sh $<TARGET_FILE:bilayer>)
endif()

# the physics tests run through `bilayer test` (the users' runner), one ctest entry per file
file(GLOB PHYSICS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*_test.lua)
foreach(t ${PHYSICS})
  get_filename_component(name ${t} NAME_WE)
  string(REGEX REPLACE "_test$" "" name ${name})
  add_test(NAME physics.${name} COMMAND bilayer test ${t})
endforeach()
# bilayer test itself: pass, fail, skip, crash, time limit, JUnit XML, parameters
add_test(NAME runner.bilayer_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runner/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/runner)

# the pinned statistics run long (35 s optimised, over 2 minutes under the sanitizers) and take
# no code path the shorter tests do not: the optimised build only
if(NOT BILAYER_SANITIZE)
# the baseline's light-layer F and T_g pinned to the long run of docs/reproduction.md
add_test(NAME regression.baseline_light COMMAND bilayer scenario ${CMAKE_CURRENT_SOURCE_DIR}/regression/baseline_pin.lua)
set_tests_properties(regression.baseline_light PROPERTIES ENVIRONMENT "LUA_PATH=${CMAKE_CURRENT_SOURCE_DIR}/lib/?.lua;;")
# claim 4's glued-lattice F at mu = 0 and 0.5 (4.6 s simulated)
add_test(NAME regression.glued_light COMMAND bilayer scenario ${CMAKE_CURRENT_SOURCE_DIR}/regression/glued_pin.lua)
set_tests_properties(regression.glued_light PROPERTIES ENVIRONMENT "LUA_PATH=${CMAKE_CURRENT_SOURCE_DIR}/lib/?.lua;;")
endif()

# the stress suite's short version (tests/stress/run_full.sh runs it all: docs/stability.md)
add_test(NAME stress.short COMMAND bilayer scenario ${CMAKE_CURRENT_SOURCE_DIR}/stress/stress.lua short=true)
set_tests_properties(stress.short PROPERTIES ENVIRONMENT "LUA_PATH=${CMAKE_CURRENT_SOURCE_DIR}/lib/?.lua\\;${CMAKE_CURRENT_SOURCE_DIR}/physics/?.lua\\;\\;")

# every shipped scenario in a short mode; under the sanitizers without paper/all.lua's 13 (its
# runs are the same calls at more points: 2.5 minutes there, 45 s optimised)
if(BILAYER_SANITIZE)
  add_test(NAME scenarios.short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run_short.sh $<TARGET_FILE:bilayer> ${CMAKE_SOURCE_DIR} nopaper)
else()
  add_test(NAME scenarios.short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run_short.sh $<TARGET_FILE:bilayer> ${CMAKE_SOURCE_DIR})
endif()
add_test(NAME bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/bad)
if(NOT BILAYER_SANITIZE) # stock lua5.4 cannot load an AddressSanitizer-instrumented module
add_test(NAME module.stock_lua COMMAND lua5.4 -e "package.cpath='$<TARGET_FILE_DIR:bilayer_module>/?.so;'..package.cpath; local b = require 'bilayer'; assert(b.version and b.new and b.baseline); print('stock lua5.4 loads bilayer ' .. b.version)")
endif()
bl_unit_test(unit.velocity_observer test_velocity bilayer_observers)
bl_unit_test(unit.first_collision_tail test_first_collision bilayer_observers)
bl_unit_test(unit.correlation_observer test_correlation bilayer_observers)
add_test(NAME checkpoint.resume_bit_identical COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# the short version of the kill -9 stress test (tests/stress/kill9.sh runs 20 rounds by default)
add_test(NAME stress.kill9_short COMMAND ${CMAKE_COMMAND} -E env ROUNDS=3 ${CMAKE_CURRENT_SOURCE_DIR}/stress/kill9.sh ${CMAKE_BINARY_DIR})
# the output file opens at any moment: a run SIGKILLed before and after its first flush
add_test(NAME files.kill_early COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/files/kill_early.sh $<TARGET_FILE:bilayer>)
if(NOT BILAYER_SANITIZE) # pvpython reads what the optimised build wrote: the same file format
# the output's XDMF side files in ParaView (pvpython): points, times, every array against the file
add_test(NAME files.paraview COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run.sh $<TARGET_FILE:bilayer>)
endif()
# bilayer export: ids and species order as the script made them, the columns OVITO maps
add_test(NAME files.export_ovito COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/export)
# bilayer plot: PNG and PDF in the current folder, plot A.h5 A.h5 exits 0
add_test(NAME files.plot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/files/plot.sh $<TARGET_FILE:bilayer>)
# export and plot on checkpoints, other HDF5 files, text, missing files; export --overwrite
add_test(NAME files.commands COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/files/commands.sh $<TARGET_FILE:bilayer>)

# the fuzzers' input languages, replayed on their seeds and on every finding kept as a regression
add_executable(fuzz_replay fuzz/replay.c fuzz/script_gen.c fuzz/options_gen.c fuzz/files_gen.c
  fuzz/crafted.c fuzz/http_gen.c)
target_link_libraries(fuzz_replay PRIVATE bilayer_lua)
file(GLOB FUZZ_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/* ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/*)
add_test(NAME fuzz.replay COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR} $<TARGET_FILE:fuzz_replay> ${FUZZ_INPUTS})
file(GLOB FUZZ_OPTIONS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/options/seeds/* ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/options/regressions/*)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
add_test(NAME fuzz.replay_options COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work $<TARGET_FILE:fuzz_replay> --options ${FUZZ_OPTIONS})
file(GLOB FUZZ_FILES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/files/seeds/* ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/files/regressions/*)
add_test(NAME fuzz.replay_files COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work $<TARGET_FILE:fuzz_replay> --files ${FUZZ_FILES})
file(GLOB FUZZ_HTTP ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/http/seeds/* ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/http/regressions/*)
add_test(NAME fuzz.replay_http COMMAND $<TARGET_FILE:fuzz_replay> --http ${FUZZ_HTTP})
add_test(NAME fuzz.replay_crafted COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work $<TARGET_FILE:fuzz_replay> --crafted ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/files/seeds)
# libhdf5 itself asks for a huge block on one damaged file and leaks on its error paths
# (tests/fuzz/lsan.supp); under the sanitizers that allocation fails instead of aborting
set_tests_properties(fuzz.replay_files fuzz.replay_crafted PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=allocator_may_return_null=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
if(BILAYER_FUZZ)
  foreach(target fuzz_lua_api:script_gen fuzz_options:options_gen fuzz_files:files_gen fuzz_http:http_gen)
    string(REPLACE ":" ";" pair ${target})
    list(GET pair 0 name)
    list(GET pair 1 gen)
    add_executable(${name} fuzz/${name}.c fuzz/${gen}.c)
    target_link_libraries(${name} PRIVATE bilayer_lua)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
# SIGINT and SIGTERM at several moments of a Gamma ramp, then bilayer resume: bit-identical
add_test(NAME checkpoint.interrupt_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/interrupt.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# SIGINT stops a two-thread run with nothing attached (its master runs ahead to the next plate)
add_test(NAME checkpoint.interrupt_threads COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/threads.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
add_test(NAME checkpoint.interrupt_plain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/plain.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# runs ended early (a callback's false, a caught error) are replayed to where they ended
add_test(NAME checkpoint.resume_early_runs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/early.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# a periodic checkpoint at a callback's step: the resume runs that callback (its ramp, its stop)
add_test(NAME checkpoint.resume_callback_step COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/callback_step.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# a refused resume leaves the output as it was; the resume then made right continues it
add_test(NAME checkpoint.resume_refused COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/refused.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/resume)
# the prompt on a pseudo-terminal: values, multi-line, help, Tab, Ctrl-C, post-mortem, history
add_test(NAME prompt.workbench COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/prompt/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR})
# help(), Tab completion and docs/api.md come from lua/bilayer/api.lua: it matches the bindings
add_test(NAME scenarios.api_declarations COMMAND bilayer test ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/api_test.lua root=${CMAKE_SOURCE_DIR})
if(NOT BILAYER_SANITIZE) # 36 s of the baseline at full speed, then its resume
# a kill -9 of a run with the shipped defaults: its output opens, its default checkpoint resumes
add_test(NAME checkpoint.kill9_defaults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume/kill_default.sh $<TARGET_FILE:bilayer>)
endif()
# the README's example of a user's regression test, through the runner over its folder
add_test(NAME examples.user_regression COMMAND bilayer test ${CMAKE_CURRENT_SOURCE_DIR}/examples)
# the rings: includes, exported symbols (nm), the engine's unit test without HDF5 or Lua
add_test(NAME rings.layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rings/run.sh ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR})
# the baseline from C with the engine library alone (examples/baseline.c), short
add_test(NAME examples.engine_only_baseline COMMAND ${CMAKE_BINARY_DIR}/examples/baseline 0.2 0.1)
# the library's files are require-able submodules, each loadable on its own
add_test(NAME scenarios.lua_submodules COMMAND bilayer test ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/modules_test.lua root=${CMAKE_SOURCE_DIR})
# the C code as .clang-format says (clang-format --dry-run --Werror)
add_test(NAME format.clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format/check.sh ${CMAKE_SOURCE_DIR})
# sim:run's checkpoint options (wall=, false, the default next to the output) and its return values
add_test(NAME scenarios.run_checkpoint COMMAND bilayer test ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run_checkpoint_test.lua)
# the live view from outside: frames, malformed/oversized/writing requests refused, watchers
# that come and go, a taken port (tests/view/run.sh); then the page in headless Chromium, which
# must draw every particle (its screenshot is the README's docs/view.png, made by the same script)
add_test(NAME view.protocol COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/view protocol)
if(NOT BILAYER_SANITIZE) # Chromium is the heavy part, and not ours to sanitize
add_test(NAME view.browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/view browser ${CMAKE_CURRENT_BINARY_DIR}/view.png)
endif()

# bilayer sweep: local processes (both builds; the baseline case of issue 15 in the optimised
# one), and the real engines, Slurm (a one-node cluster the test starts and stops) and GNU
# parallel, in the optimised build (about 30 s each)
if(BILAYER_SANITIZE)
  add_test(NAME sweep.local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/local.sh $<TARGET_FILE:bilayer>)
else()
  add_test(NAME sweep.local COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/local.sh $<TARGET_FILE:bilayer> baseline)
  add_test(NAME sweep.slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm.sh $<TARGET_FILE:bilayer>)
  add_test(NAME sweep.parallel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep/parallel.sh $<TARGET_FILE:bilayer>)
  set_tests_properties(sweep.slurm sweep.parallel PROPERTIES TIMEOUT 180)
endif()
