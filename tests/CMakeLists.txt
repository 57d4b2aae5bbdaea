# tests/: cross-layer tests and the random setplay generator they share with tools/bench/.
add_library(setplay_test_generator STATIC generator/setplay_generator.cpp generator/valid_setplay.cpp)
target_include_directories(setplay_test_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generator)
target_link_libraries(setplay_test_generator PUBLIC setplay_core PRIVATE setplay_warnings)

# One binary per test file.
set(SETPLAY_CROSS_TESTS check_stream_property_test edit_property_test export_property_test generator_coverage_test json_schema_test
    printer_library_test roundtrip_property_test)
foreach(test_name ${SETPLAY_CROSS_TESTS})
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE setplay_test_generator setplay_core nlohmann_json::nlohmann_json
                                             GTest::gtest_main setplay_warnings)
  target_compile_definitions(${test_name} PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# The build keeps to its tree, and the install is relocatable: both as the user does it.
add_test(NAME source_tree_stays_clean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/source_tree_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# Last, so that it sees what the other tests wrote (DEPENDS orders, it does not require).
set_tests_properties(source_tree_stays_clean PROPERTIES TIMEOUT 60 LABELS build
                     DEPENDS "web_browser;web_drag;install_runs_anywhere")
add_test(NAME install_runs_anywhere
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND})
set_tests_properties(install_runs_anywhere PROPERTIES TIMEOUT 120 LABELS build)
if(SETPLAY_SANITIZE OR SETPLAY_FUZZ)
  set_tests_properties(install_runs_anywhere PROPERTIES ENVIRONMENT SETPLAY_SANITIZER_BUILD=1)
endif()

# The libFuzzer targets, and the replay of their corpora as tests in every build.
add_subdirectory(fuzz)
