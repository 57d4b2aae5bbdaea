# programs/tui/: `setplay tui`, the full-screen terminal editor. The editor and its screen are
# pure (a character grid, tested without a terminal); src/terminal.cpp alone knows curses.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NCURSESW REQUIRED IMPORTED_TARGET ncursesw)

add_library(setplay_tui STATIC src/grid.cpp src/field_view.cpp src/editor.cpp src/editor_commands.cpp
                               src/editor_files.cpp src/editor_input.cpp src/editor_preview.cpp
                               src/screen.cpp src/preview_player.cpp src/line_diff.cpp src/terminal.cpp
                               src/formation_editor.cpp src/keys.cpp src/disk_file.cpp)
target_include_directories(setplay_tui PUBLIC include)
target_link_libraries(setplay_tui PUBLIC setplay_core setplay_preview setplay_eval setplay_render setplay_team
                                  PRIVATE nlohmann_json::nlohmann_json PkgConfig::NCURSESW)
target_link_libraries(setplay_tui PRIVATE setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(tui_tests tests/editor_test.cpp tests/formation_test.cpp tests/grid_test.cpp tests/keys_test.cpp)
  target_link_libraries(tui_tests PRIVATE setplay_tui GTest::gtest_main setplay_warnings)
  target_compile_definitions(tui_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  target_include_directories(tui_tests PRIVATE ${SETPLAY_SOURCE_DIR}/tests/support)  # repository_files.hpp
  gtest_discover_tests(tui_tests DISCOVERY_TIMEOUT 60)
endif()

# End to end in real tmux (node drives tmux; both installed by tools/scripts/setup.sh).
find_program(TMUX_EXECUTABLE tmux)
find_program(NODE_FOR_TUI_TESTS node)
if(SETPLAY_BUILD_TESTS AND TMUX_EXECUTABLE AND NODE_FOR_TUI_TESTS)
  add_test(NAME tui_tmux COMMAND ${NODE_FOR_TUI_TESTS} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/tmux/)
  set_tests_properties(tui_tmux PROPERTIES
    ENVIRONMENT "SETPLAY_BIN=$<TARGET_FILE:setplay>;SETPLAY_SOURCE_DIR=${SETPLAY_SOURCE_DIR}"
    TIMEOUT 180 RESOURCE_LOCK tmux)
endif()
