# strategy_edit/: the formation editor's edits of a strategy file's JSON text
# (docs/formations.md): only the changed values rewritten, undo as the inverse patch.
# Shared by the server (POST /api/strategy/edit) and the terminal editor.
add_library(setplay_strategy_edit STATIC
  src/strategy_edit.cpp)
target_include_directories(setplay_strategy_edit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_strategy_edit PUBLIC setplay_core PRIVATE setplay_team setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(strategy_edit_tests tests/strategy_edit_test.cpp)
  target_link_libraries(strategy_edit_tests PRIVATE setplay_strategy_edit setplay_team GTest::gtest_main
                                            setplay_warnings)
  target_compile_definitions(strategy_edit_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(strategy_edit_tests DISCOVERY_TIMEOUT 60)
endif()
