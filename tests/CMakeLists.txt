# Unit tests in C (engine internals), physics and scenario tests in Lua, error tests in shell.
add_executable(test_neighbours unit/test_neighbours.c)
target_link_libraries(test_neighbours PRIVATE bilayer_engine)
add_test(NAME unit.neighbours COMMAND test_neighbours)

file(GLOB PHYSICS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.lua)
foreach(t ${PHYSICS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME physics.${name} COMMAND bilayer scenario ${t})
  set_tests_properties(physics.${name} PROPERTIES ENVIRONMENT "LUA_PATH=${CMAKE_CURRENT_SOURCE_DIR}/lib/?.lua;;")
endforeach()

add_test(NAME scenarios.short COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run_short.sh $<TARGET_FILE:bilayer> ${CMAKE_SOURCE_DIR})
add_test(NAME errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/errors/run.sh $<TARGET_FILE:bilayer> ${CMAKE_CURRENT_SOURCE_DIR}/errors)
if(NOT BILAYER_SANITIZE) # stock lua5.4 cannot load an AddressSanitizer-instrumented module
add_test(NAME module.stock_lua COMMAND lua5.4 -e "package.cpath='$<TARGET_FILE_DIR:bilayer_module>/?.so;'..package.cpath; local b = require 'bilayer'; assert(b.version and b.new and b.baseline); print('stock lua5.4 loads bilayer ' .. b.version)")
endif()
add_executable(test_velocity unit/test_velocity.c)
target_link_libraries(test_velocity PRIVATE bilayer_engine)
add_test(NAME unit.velocity_observer COMMAND test_velocity)
add_executable(test_first_collision unit/test_first_collision.c)
target_link_libraries(test_first_collision PRIVATE bilayer_engine)
add_test(NAME unit.first_collision_tail COMMAND test_first_collision)
