cmake_minimum_required(VERSION 3.25)
project(setplay_editor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Deterministic floating point: no FMA contraction, no -march=native (see docs/architecture.md).
add_compile_options(-Wall -Wextra -ffp-contract=off)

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

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(SETPLAY_SOURCE_DIR ${CMAKE_SOURCE_DIR})

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark REQUIRED)
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

enable_testing()
include(GoogleTest)

# Layers, lowest first; each folder owns its CMakeLists.txt and its tests.
foreach(layer core exec preview_sim render setplays server tests cli examples bench web)
  if(layer STREQUAL bench AND (SETPLAY_SANITIZE OR SETPLAY_FUZZ))
    continue()  # figures, not tests: not worth a sanitizer build's time
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
