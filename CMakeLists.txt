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
foreach(layer core preview_sim render setplays server tests cli bench web)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
