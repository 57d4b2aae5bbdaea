# setplays/: the library of real set plays, and the tests that every one of them parses,
# validates, prints canonically and finishes in its scenario in the preview engine.
file(GLOB SETPLAY_LIBRARY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(SETPLAY_LIBRARY_TEST_SOURCES AND TARGET setplay_preview)
  add_executable(library_tests ${SETPLAY_LIBRARY_TEST_SOURCES})
  target_link_libraries(library_tests PRIVATE setplay_core setplay_preview GTest::gtest_main)
  target_compile_definitions(library_tests PRIVATE SETPLAY_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(library_tests DISCOVERY_TIMEOUT 60)
endif()
