# tests/: cross-layer tests and the random setplay generator they share with bench/.
file(GLOB SETPLAY_TEST_GENERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generator/*.cpp)
add_library(setplay_test_generator STATIC ${SETPLAY_TEST_GENERATOR_SOURCES})
target_include_directories(setplay_test_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generator)
target_link_libraries(setplay_test_generator PUBLIC setplay_core)

# One binary per tests/<name>_test.cpp.
file(GLOB SETPLAY_CROSS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${SETPLAY_CROSS_TEST_SOURCES})
  get_filename_component(test_name ${source} NAME_WE)
  add_executable(${test_name} ${source})
  target_link_libraries(${test_name} PRIVATE setplay_test_generator setplay_core GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
endforeach()

# The libFuzzer targets, and the replay of their corpora as tests in every build.
add_subdirectory(fuzz)
