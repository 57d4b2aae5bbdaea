# preview_sim/: executes a setplay in a Box2D world. Box2D stays private to this folder.
add_library(setplay_preview STATIC
  src/channel.cpp
  src/control.cpp
  src/json_line.cpp
  src/preview.cpp
  src/referee.cpp
  src/scenario.cpp
  src/scenario_edit.cpp
  src/simulation.cpp
  src/skills.cpp
  src/team_executors.cpp
  src/trace.cpp
  src/trace_writer.cpp
  src/world.cpp
  src/world_state.cpp)
target_include_directories(setplay_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_preview PUBLIC setplay_core setplay_exec
                                      PRIVATE box2d::box2d nlohmann_json::nlohmann_json setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(preview_sim_tests
    tests/assignment_test.cpp
    tests/comms_test.cpp
    tests/conditions_test.cpp
    tests/engine_test.cpp
    tests/equivalence_test.cpp
    tests/regression_test.cpp
    tests/scenario_edit_test.cpp
    tests/scenario_test.cpp
    tests/skills_test.cpp
    tests/trace_test.cpp
    tests/world_test.cpp)
  target_include_directories(preview_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(preview_sim_tests PRIVATE setplay_preview box2d::box2d GTest::gtest_main GTest::gmock
                                                  setplay_warnings)
  target_compile_definitions(preview_sim_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(preview_sim_tests DISCOVERY_TIMEOUT 60)
endif()
