# libs/eval/: Monte Carlo evaluation of setplays on the preview engine (docs/eval.md).
add_library(setplay_eval STATIC
  src/variations.cpp
  src/eval.cpp
  src/report.cpp
  src/cases.cpp
  src/select.cpp
  src/rcss_engine.cpp     # --engine rcssserver (docs/rcss.md): processes and UDP, no librcsc
  src/rcss_process.cpp
  src/rcss_trainer.cpp    # the trainer: see_global, the referee, on 127.0.0.1
  src/rcss_places.cpp     # where helios-base stands, for the preview (docs/calibration.md)
  src/rcss_trace.cpp)     # a real trial's .rcg and logs as the preview's trace
target_include_directories(setplay_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_eval PUBLIC setplay_preview setplay_exec setplay_core PRIVATE setplay_support nlohmann_json::nlohmann_json setplay_warnings)
find_package(Threads REQUIRED)
target_link_libraries(setplay_eval PRIVATE Threads::Threads)

if(SETPLAY_BUILD_TESTS)
  add_executable(eval_tests tests/eval_test.cpp tests/rcss_trace_test.cpp tests/calibration_test.cpp)
  target_link_libraries(eval_tests PRIVATE setplay_eval nlohmann_json::nlohmann_json GTest::gtest_main setplay_warnings)
  target_compile_definitions(eval_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60)
endif()

# Measures helios-base's places for the preview (tools/scripts/record-calibration.sh --places).
add_executable(setplay-measure-helios-places tools/measure_helios_places.cpp)
target_link_libraries(setplay-measure-helios-places PRIVATE setplay_eval nlohmann_json::nlohmann_json setplay_warnings)
