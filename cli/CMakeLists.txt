# cli/: the `setplay` command. Each cmd_*.cpp registers one subcommand.
file(GLOB SETPLAY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(setplay ${SETPLAY_CLI_SOURCES})
target_compile_definitions(setplay PRIVATE SETPLAY_VERSION="${PROJECT_VERSION}"
                                           SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
target_link_libraries(setplay PRIVATE setplay_core CLI11::CLI11)
foreach(optional_layer setplay_preview setplay_render setplay_server setplay_tui)
  if(TARGET ${optional_layer})
    target_link_libraries(setplay PRIVATE ${optional_layer})
  endif()
endforeach()

file(GLOB SETPLAY_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(SETPLAY_CLI_TEST_SOURCES)
  add_executable(cli_tests ${SETPLAY_CLI_TEST_SOURCES})
  target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
  target_compile_definitions(cli_tests PRIVATE SETPLAY_BIN="$<TARGET_FILE:setplay>"
                                               SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  add_dependencies(cli_tests setplay)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
endif()
