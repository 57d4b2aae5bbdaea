# preview_sim/: executes a setplay in a Box2D world. Box2D stays private to this folder.
file(GLOB SETPLAY_PREVIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(setplay_preview STATIC ${SETPLAY_PREVIEW_SOURCES})
target_include_directories(setplay_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_preview PUBLIC setplay_core setplay_exec PRIVATE box2d::box2d nlohmann_json::nlohmann_json)

file(GLOB SETPLAY_PREVIEW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(SETPLAY_BUILD_TESTS AND SETPLAY_PREVIEW_TEST_SOURCES)
  add_executable(preview_sim_tests ${SETPLAY_PREVIEW_TEST_SOURCES})
  target_include_directories(preview_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(preview_sim_tests PRIVATE setplay_preview box2d::box2d GTest::gtest_main GTest::gmock)
  target_compile_definitions(preview_sim_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(preview_sim_tests DISCOVERY_TIMEOUT 60)
endif()

# Sources are globbed and -Wshadow -Wconversion are off here until issue 10's rewrite of
# this folder is merged; then the lead lists the sources and links setplay_warnings.
target_link_libraries(setplay_preview PRIVATE setplay_warnings_basic)
if(TARGET preview_sim_tests)
  target_link_libraries(preview_sim_tests PRIVATE setplay_warnings_basic)
endif()
