# setplays/: the library of real set plays, and the tests that every one of them parses,
# validates, prints canonically and finishes in its scenario in the preview engine.
# The build tree's share/setplay/setplays is a link to this folder (the editor edits the
# repository's files); an install copies the set plays and their scenarios.
file(MAKE_DIRECTORY ${SETPLAY_DATA_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${SETPLAY_DATA_DIR}/setplays SYMBOLIC)
install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_DATADIR}/setplay/setplays
        FILES_MATCHING PATTERN "*.setplay" PATTERN "*.json" PATTERN "*.md" PATTERN "*.txt"
        PATTERN tests EXCLUDE PATTERN CMakeLists.txt EXCLUDE)

if(SETPLAY_BUILD_TESTS)
  add_executable(library_tests tests/library_test.cpp)
  target_link_libraries(library_tests PRIVATE setplay_core setplay_preview GTest::gtest_main setplay_warnings)
  target_compile_definitions(library_tests PRIVATE SETPLAY_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(library_tests DISCOVERY_TIMEOUT 60)
endif()
