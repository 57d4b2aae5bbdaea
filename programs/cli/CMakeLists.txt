# programs/cli/: the `setplay` command (each cmd_*.cpp registers one subcommand) and setplay-serve,
# the server program `setplay serve` executes: the command itself never loads httplib.
add_executable(setplay
  main.cpp
  io.cpp
  install_layout.cpp
  source_file.cpp
  cmd_check.cpp
  cmd_fmt.cpp
  cmd_convert.cpp
  cmd_export.cpp
  cmd_preview.cpp
  cmd_eval.cpp
  cmd_select.cpp
  eval_inputs.cpp
  eval_rcss.cpp
  cmd_render.cpp
  cmd_serve.cpp
  cmd_tui.cpp)
target_compile_definitions(setplay PRIVATE SETPLAY_VERSION="${PROJECT_VERSION}")
target_link_libraries(setplay PRIVATE setplay_core setplay_support setplay_preview setplay_eval setplay_render setplay_tui
                                      CLI11::CLI11 nlohmann_json::nlohmann_json setplay_warnings)

add_executable(setplay-serve serve/serve_main.cpp)
target_link_libraries(setplay-serve PRIVATE setplay_server CLI11::CLI11 setplay_warnings)
add_dependencies(setplay setplay-serve)  # `setplay serve` needs it beside itself

install(TARGETS setplay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS setplay-serve RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/setplay)

if(SETPLAY_BUILD_TESTS)
  add_executable(cli_tests tests/cli_test.cpp)
  target_link_libraries(cli_tests PRIVATE GTest::gtest_main setplay_warnings)
  target_include_directories(cli_tests PRIVATE ${SETPLAY_SOURCE_DIR}/tests/generator)  # hostile_text.hpp
  target_compile_definitions(cli_tests PRIVATE SETPLAY_BIN="$<TARGET_FILE:setplay>"
                                               SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  add_dependencies(cli_tests setplay)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
endif()
