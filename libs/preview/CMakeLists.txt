# libs/preview/: executes a setplay in a Box2D world. Box2D stays private to this folder.
# The profiles' default strategies are compiled in (an installed program reads no data
# file for them): generated into the build tree from setplays/.
set(SETPLAY_STRATEGY_FILES ${CMAKE_SOURCE_DIR}/setplays/cambada_2008.strategy.json
                           ${CMAKE_SOURCE_DIR}/setplays/rcss2d_442.strategy.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SETPLAY_STRATEGY_FILES})
file(READ ${CMAKE_SOURCE_DIR}/setplays/cambada_2008.strategy.json SETPLAY_MSL_STRATEGY)
file(READ ${CMAKE_SOURCE_DIR}/setplays/rcss2d_442.strategy.json SETPLAY_RCSS2D_STRATEGY)
configure_file(src/default_strategies.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_strategies.cpp @ONLY)
# Where helios-base stands (docs/calibration.md), compiled in the same way.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/helios_places.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/helios_places.json SETPLAY_HELIOS_PLACES)
configure_file(src/helios_places_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/helios_places_data.cpp @ONLY)

add_library(setplay_preview STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/default_strategies.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/helios_places_data.cpp
  src/helios_places.cpp
  src/formation_players.cpp
  src/channel.cpp
  src/control.cpp
  src/json_line.cpp
  src/measures.cpp
  src/preview.cpp
  src/referee.cpp
  src/scenario.cpp
  src/scenario_edit.cpp
  src/simulation.cpp
  src/skills.cpp
  src/strategy_file.cpp
  src/team_executors.cpp
  src/trace.cpp
  src/trace_writer.cpp
  src/world.cpp
  src/world_state.cpp)
target_include_directories(setplay_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_preview PUBLIC setplay_core setplay_exec setplay_team
                                      PRIVATE setplay_support box2d::box2d nlohmann_json::nlohmann_json setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(preview_tests
    tests/assignment_test.cpp
    tests/comms_test.cpp
    tests/conditions_test.cpp
    tests/engine_test.cpp
    tests/equivalence_test.cpp
    tests/formation_test.cpp
    tests/regression_test.cpp
    tests/scenario_edit_test.cpp
    tests/scenario_test.cpp
    tests/semantics_test.cpp
    tests/shot_test.cpp
    tests/skills_test.cpp
    tests/trace_test.cpp
    tests/world_test.cpp)
  target_include_directories(preview_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(preview_tests PRIVATE setplay_preview box2d::box2d GTest::gtest_main GTest::gmock
                                                  setplay_warnings)
  target_compile_definitions(preview_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(preview_tests DISCOVERY_TIMEOUT 60)
endif()
