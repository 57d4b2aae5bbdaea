# libs/core/: the language. Depends on Boost (Spirit X3, private) and nlohmann-json (json.cpp
# only; the users of setplay/core/json.hpp link it themselves).
add_library(setplay_core STATIC
  src/agent_checks.cpp
  src/arrows.cpp
  src/check_stream.cpp
  src/diagnostics.cpp
  src/edit.cpp
  src/edit_fragments.cpp
  src/edit_geometry.cpp
  src/edit_players.cpp
  src/edit_splice.cpp
  src/edit_steps.cpp
  src/geometry.cpp
  src/json_encode.cpp
  src/json_decode.cpp
  src/json_text.cpp
  src/new_node.cpp
  src/parser.cpp
  src/parser_builder.cpp
  src/parser_lexer.cpp
  src/print_check.cpp
  src/printer.cpp
  src/profile_inference.cpp
  src/resolve.cpp
  src/target.cpp
  src/validator.cpp
  src/validator_suggest.cpp
  src/vocabulary.cpp)
target_include_directories(setplay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_core PUBLIC setplay_result setplay_text
                                   PRIVATE nlohmann_json::nlohmann_json Boost::headers setplay_warnings)

if(NOT SETPLAY_BUILD_TESTS)
  return()
endif()
# One test binary per area (libs/core/tests/<area>_*_test.cpp), so areas build and fail apart.
set(core_edit_tests_sources edit_engine_test.cpp new_node_test.cpp)
set(core_json_tests_sources json_docs_example_test.cpp json_errors_test.cpp json_limits_test.cpp
    json_nodes_test.cpp)
set(core_parser_tests_sources parser_constructs_test.cpp parser_errors_test.cpp
    parser_round_trip_guards_test.cpp parser_source_map_test.cpp parser_spans_test.cpp)
set(core_printer_tests_sources printer_fragments_test.cpp printer_numbers_test.cpp
    printer_setplay_test.cpp)
set(core_resolve_tests_sources resolve_strict_test.cpp)
set(core_target_tests_sources target_fcportugal_test.cpp)
set(core_validator_tests_sources validator_docs_test.cpp validator_model_test.cpp
    validator_robustness_test.cpp validator_suggest_test.cpp validator_text_test.cpp)
set(core_vocabulary_tests_sources vocabulary_condition_shapes_test.cpp vocabulary_inference_test.cpp
    vocabulary_profiles_test.cpp
    vocabulary_tables_test.cpp)
foreach(area edit json parser printer resolve target validator vocabulary)
  set(test_binary core_${area}_tests)
  list(TRANSFORM ${test_binary}_sources PREPEND tests/)
  add_executable(${test_binary} ${${test_binary}_sources})
  target_link_libraries(${test_binary} PRIVATE setplay_core nlohmann_json::nlohmann_json
                                              GTest::gtest_main GTest::gmock setplay_warnings)
  target_compile_definitions(${test_binary} PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  target_include_directories(${test_binary} PRIVATE ${SETPLAY_SOURCE_DIR}/tests/support)  # repository_files.hpp
  gtest_discover_tests(${test_binary} DISCOVERY_TIMEOUT 60)
endforeach()
target_include_directories(core_validator_tests PRIVATE ${SETPLAY_SOURCE_DIR}/tests/generator)  # hostile_text.hpp
