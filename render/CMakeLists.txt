# render/: playbook figures (SVG) of setplays and preview traces. Pixels live here, never in core.
file(GLOB SETPLAY_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(setplay_render STATIC ${SETPLAY_RENDER_SOURCES})
target_include_directories(setplay_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The trace is read through the preview engine's typed decoder (no Box2D in its header).
target_link_libraries(setplay_render PUBLIC setplay_core PRIVATE setplay_preview)

file(GLOB SETPLAY_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(SETPLAY_RENDER_TEST_SOURCES)
  add_executable(render_tests ${SETPLAY_RENDER_TEST_SOURCES})
  target_link_libraries(render_tests PRIVATE setplay_render GTest::gtest_main)
  target_compile_definitions(render_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
endif()
