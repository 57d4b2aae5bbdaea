cmake_minimum_required(VERSION 3.25)
project(setplay_editor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(GNUInstallDirs)

option(SETPLAY_BUILD_TESTS "Build the tests (needs GTest)" ON)
option(SETPLAY_BUILD_BENCHMARKS "Build the benchmarks of make bench (needs Google Benchmark)" ON)
# Warnings are errors in CI (.ci/run sets CI=true), so that none enters main.
if(DEFINED ENV{CI})
  set(SETPLAY_WERROR_DEFAULT ON)
else()
  set(SETPLAY_WERROR_DEFAULT OFF)
endif()
option(SETPLAY_WERROR "Treat compiler warnings as errors" ${SETPLAY_WERROR_DEFAULT})
# Not in the sanitizer builds (SETPLAY_SANITIZE and SETPLAY_FUZZ come with -D, so they
# are known here): at their -O1, GCC 12 reports -Wmaybe-uninitialized and -Wnonnull
# inside libstdc++ (std::regex, std::function) that the Release build does not. The
# Release build of `make test` is the one that keeps warnings out of main.
if(SETPLAY_SANITIZE OR SETPLAY_FUZZ)
  set(SETPLAY_WERROR OFF)
endif()

# Deterministic floating point: no FMA contraction, no -march=native (see docs/architecture.md).
add_compile_options(-ffp-contract=off)

# The warnings every target of ours links (PRIVATE, so they do not leak into users'
# flags). setplay_warnings_basic is for code not yet clean under -Wshadow -Wconversion.
add_library(setplay_warnings_basic INTERFACE)
target_compile_options(setplay_warnings_basic INTERFACE -Wall -Wextra $<$<BOOL:${SETPLAY_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict inside libstdc++'s own string concatenation at -O2 (GCC bug
# 105651, fixed in GCC 13): shown, never an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(setplay_warnings_basic INTERFACE -Wno-error=restrict)
endif()
add_library(setplay_warnings INTERFACE)
target_compile_options(setplay_warnings INTERFACE -Wshadow -Wconversion)
target_link_libraries(setplay_warnings INTERFACE setplay_warnings_basic)

# Sanitizer builds, each in its own build folder (docs/testing.md): SETPLAY_SANITIZE for
# `make test-asan`, SETPLAY_FUZZ (clang) for the libFuzzer targets of `make fuzz`.
# No recovery: the first report fails the test or the fuzzer run.
option(SETPLAY_SANITIZE "Build everything with ASan + UBSan" OFF)
option(SETPLAY_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
set(SETPLAY_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(SETPLAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SETPLAY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link ${SETPLAY_SANITIZER_FLAGS})
  add_link_options(${SETPLAY_SANITIZER_FLAGS})
elseif(SETPLAY_SANITIZE)
  # Build type Asan: -O1 -g1 compiles faster than -O2 -g and still gives line numbers;
  # asserts and libstdc++'s bounds checks stay on.
  set(CMAKE_CXX_FLAGS_ASAN "-O1 -g1 -D_GLIBCXX_ASSERTIONS")
  add_compile_options(${SETPLAY_SANITIZER_FLAGS})
  add_link_options(${SETPLAY_SANITIZER_FLAGS})
endif()

# The build tree has the install layout: bin/, share/setplay/{web,setplays}, so that the
# program finds its data beside itself in both (programs/cli/install_layout.hpp). Nothing is
# written into the source tree: a read-only checkout builds (tests/source_tree_test.sh).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(SETPLAY_DATA_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/setplay)
# For tests and benchmarks only (fixtures); never compiled into the programs.
set(SETPLAY_SOURCE_DIR ${CMAKE_SOURCE_DIR})

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
if(SETPLAY_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(SETPLAY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

if(SETPLAY_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

# Layers, lowest first; each folder owns its CMakeLists.txt and its tests.
add_subdirectory(libs/support)
add_subdirectory(libs/team)
add_subdirectory(libs/core)
add_subdirectory(libs/exec)
add_subdirectory(libs/preview)
add_subdirectory(libs/eval)
add_subdirectory(libs/render)
add_subdirectory(programs/server)
add_subdirectory(programs/tui)
add_subdirectory(programs/cli)
add_subdirectory(setplays)
add_subdirectory(programs/web)
add_subdirectory(examples)
add_subdirectory(programs/helios_player)
if(SETPLAY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Figures, not tests: not worth a sanitizer build's time.
if(SETPLAY_BUILD_BENCHMARKS AND NOT (SETPLAY_SANITIZE OR SETPLAY_FUZZ))
  add_subdirectory(tools/bench)
endif()

# The docs beside the program: PREFIX/share/doc/setplay.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/setplay)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/setplay)
