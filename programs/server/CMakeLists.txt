# programs/server/: the editor's HTTP API (cpp-httplib), the library on disk, previews as SSE.
# httplib.h costs ~1.5 s per TU: only src/routes.cpp and src/editor_server.cpp include it.
add_library(setplay_server STATIC
  src/connection_guard.cpp
  src/edit_api.cpp
  src/editor_server.cpp
  src/eval_api.cpp
  src/figure_api.cpp
  src/geometry_api.cpp
  src/language_api.cpp
  src/live_api.cpp
  src/library_store.cpp
  src/preview_registry.cpp
  src/real_trial_api.cpp
  src/request_guard.cpp
  src/routes.cpp
  src/scenario_api.cpp
  src/static_files.cpp
  src/strategy_api.cpp)
target_include_directories(setplay_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(setplay_server PUBLIC setplay_core Threads::Threads
                                     PRIVATE setplay_eval setplay_preview setplay_render setplay_team
                                             setplay_support PkgConfig::HTTPLIB
                                             nlohmann_json::nlohmann_json setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(server_tests
    tests/edit_test.cpp
    tests/eval_test.cpp
    tests/export_test.cpp
    tests/figure_test.cpp
    tests/geometry_test.cpp
    tests/hostile_input_test.cpp
    tests/library_links_test.cpp
    tests/library_test.cpp
    tests/load_limits_test.cpp
    tests/live_test.cpp
    tests/routes_test.cpp
    tests/security_test.cpp
    tests/streams_test.cpp
    tests/strategy_test.cpp
    tests/token_test.cpp)
  target_include_directories(server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                  ${SETPLAY_SOURCE_DIR}/tests/generator)  # hostile_text.hpp
  target_link_libraries(server_tests PRIVATE setplay_server setplay_exec setplay_team PkgConfig::HTTPLIB
                                     nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock
                                     setplay_warnings)
  target_compile_definitions(server_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}"
                                                  SETPLAY_BIN="$<TARGET_FILE:setplay>")
  add_dependencies(server_tests setplay)
  gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()

if(SETPLAY_BUILD_BENCHMARKS)
  # Latency figures of /api/parse under 50 concurrent clients (a program, not a test).
  # Lives here, not in tools/bench/, because it links the server.
  add_executable(server_bench bench/server_bench.cpp)
  target_link_libraries(server_bench PRIVATE setplay_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
                                     setplay_warnings)
  target_compile_definitions(server_bench PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")

  # A bounded mixed load against a real `setplay serve` child on loopback, with the server's
  # RSS and p50/p99 latencies (issue 12). Not named *_bench: tools/scripts/bench.sh runs it with
  # its own duration (LOAD_SECONDS, default 300).
  add_executable(server_load bench/server_load.cpp)
  target_link_libraries(server_load PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads
                                    setplay_warnings)
  target_compile_definitions(server_load PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}"
                                                 SETPLAY_BIN="$<TARGET_FILE:setplay>"
                                                 SETPLAY_WEB_DIR="${SETPLAY_DATA_DIR}/web")
  add_dependencies(server_load setplay)

  # Issue 23's figures: RSS under 100 slow readers and 600 streams, /api/parse with the
  # token, beside an earlier build (--before PREFIX) in the same run.
  add_executable(security_bench bench/security_bench.cpp)
  target_include_directories(security_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)  # raw_socket.hpp
  target_link_libraries(security_bench PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads
                                       setplay_warnings)
  target_compile_definitions(security_bench PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}"
                                                    SETPLAY_BIN="$<TARGET_FILE:setplay>"
                                                    SETPLAY_WEB_DIR="${SETPLAY_DATA_DIR}/web")
  add_dependencies(security_bench setplay)
endif()
