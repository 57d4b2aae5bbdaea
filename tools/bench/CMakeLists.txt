# tools/bench/: Google Benchmark programs and the whole-process benchmark's helpers. Figures,
# never tests (tools/scripts/bench.sh runs them all: `make bench`).
set(SETPLAY_BENCHMARKS core_bench preview_bench edit_bench tui_bench eval_bench)
foreach(bench_name ${SETPLAY_BENCHMARKS})
  if((bench_name STREQUAL preview_bench AND NOT TARGET setplay_preview) OR
     (bench_name STREQUAL eval_bench AND NOT TARGET setplay_eval) OR
     (bench_name STREQUAL tui_bench AND NOT TARGET setplay_tui))
    continue()
  endif()
  add_executable(${bench_name} ${bench_name}.cpp)
  target_link_libraries(${bench_name} PRIVATE setplay_core benchmark::benchmark nlohmann_json::nlohmann_json
                                              setplay_warnings)
  foreach(optional_layer setplay_preview setplay_eval setplay_test_generator setplay_tui)
    if(TARGET ${optional_layer})
      target_link_libraries(${bench_name} PRIVATE ${optional_layer})
    endif()
  endforeach()
  target_compile_definitions(${bench_name} PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
endforeach()
if(TARGET tui_bench)
  target_include_directories(tui_bench PRIVATE ${SETPLAY_SOURCE_DIR}/programs/tui/tests)  # memory_host.hpp, the test double
endif()

# tools/bench/check_process.sh: its inputs, and nlohmann's JSON parse as a process of its own.
if(TARGET setplay_test_generator)
  add_executable(make_bench_inputs process/make_inputs.cpp)
  target_link_libraries(make_bench_inputs PRIVATE setplay_core setplay_test_generator nlohmann_json::nlohmann_json
                                          setplay_warnings)
endif()
add_executable(json_parse_process process/json_parse.cpp)
target_link_libraries(json_parse_process PRIVATE nlohmann_json::nlohmann_json setplay_warnings)
