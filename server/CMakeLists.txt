# server/: the editor's HTTP API (cpp-httplib), the library on disk, previews as SSE.
# httplib.h costs ~1.5 s per TU: only src/routes.cpp and src/editor_server.cpp include it.
file(GLOB SETPLAY_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(setplay_server STATIC ${SETPLAY_SERVER_SOURCES})
target_include_directories(setplay_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_server PUBLIC setplay_core PRIVATE setplay_render PkgConfig::HTTPLIB
                                     nlohmann_json::nlohmann_json)
if(TARGET setplay_preview)
  target_link_libraries(setplay_server PRIVATE setplay_preview)
  target_compile_definitions(setplay_server PRIVATE SETPLAY_HAVE_PREVIEW=1)
endif()
find_package(Threads REQUIRED)
target_link_libraries(setplay_server PUBLIC Threads::Threads)

file(GLOB SETPLAY_SERVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
if(SETPLAY_SERVER_TEST_SOURCES)
  add_executable(server_tests ${SETPLAY_SERVER_TEST_SOURCES})
  target_include_directories(server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(server_tests PRIVATE setplay_server PkgConfig::HTTPLIB
                                     nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
  target_compile_definitions(server_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}"
                                                  SETPLAY_BIN="${CMAKE_BINARY_DIR}/bin/setplay")
  gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()

# Latency figures of /api/parse under 50 concurrent clients (a program, not a test).
# Lives here, not in bench/, because bench/ links every *_bench.cpp without the server.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/server_bench.cpp)
  add_executable(server_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/server_bench.cpp)
  target_link_libraries(server_bench PRIVATE setplay_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
  target_compile_definitions(server_bench PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
endif()

# A bounded mixed load against a real `setplay serve` child on loopback, with the server's
# RSS and p50/p99 latencies (issue 12). Not named *_bench: scripts/bench.sh runs it with
# its own duration (LOAD_SECONDS, default 300).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/server_load.cpp)
  add_executable(server_load ${CMAKE_CURRENT_SOURCE_DIR}/bench/server_load.cpp)
  target_link_libraries(server_load PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(server_load PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}"
                                                 SETPLAY_BIN="$<TARGET_FILE:setplay>")
  add_dependencies(server_load setplay)
endif()
