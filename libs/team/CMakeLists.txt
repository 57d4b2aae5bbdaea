# libs/team/: the rest of the team (docs/formations.md): the strategy file, positioning targets,
# the coach's priority assignment, and the formation editors' edits of a strategy file's
# text (strategy_edit.hpp: only the changed values rewritten, undo as the inverse patch;
# shared by the server and the terminal editor). Pure functions: support's Result and
# text-patch kit and nlohmann only, no core, no Box2D, no I/O.
add_library(setplay_team STATIC
  src/roles.cpp
  src/strategy.cpp
  src/strategy_edit.cpp)
target_include_directories(setplay_team PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_team PUBLIC setplay_result setplay_text
                                   PRIVATE nlohmann_json::nlohmann_json setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(team_tests
    tests/assignment_test.cpp
    tests/roles_test.cpp
    tests/strategy_edit_test.cpp
    tests/strategy_test.cpp)
  target_link_libraries(team_tests PRIVATE setplay_team GTest::gtest_main setplay_warnings)
  target_compile_definitions(team_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(team_tests DISCOVERY_TIMEOUT 60)
endif()
