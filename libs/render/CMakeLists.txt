# libs/render/: playbook figures (SVG) of setplays and preview traces. Pixels live here, never in core.
add_library(setplay_render STATIC
  src/layout.cpp
  src/svg_render.cpp
  src/svg_writer.cpp
  src/trace.cpp)
target_include_directories(setplay_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The trace is read through the preview engine's typed decoder (no Box2D in its header).
target_link_libraries(setplay_render PUBLIC setplay_core PRIVATE setplay_preview nlohmann_json::nlohmann_json setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(render_tests tests/library_render_test.cpp tests/svg_render_test.cpp)
  target_link_libraries(render_tests PRIVATE setplay_render GTest::gtest_main setplay_warnings)
  target_compile_definitions(render_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
endif()
