# programs/helios_player: a helios-base player whose set plays run on setplay::exec (docs/rcss.md).
# Built only with SETPLAY_WITH_RCSS, which is ON when librcsc is found in
# SETPLAY_RCSS_PREFIX (what tools/scripts/setup-rcss.sh prints) or the system's paths.
# helios-base's player sources are compiled from its folder (HELIOS_SRC), never copied.

# The on-air encoding has no librcsc in it: always built and tested.
add_library(setplay_helios_air STATIC src/on_air.cpp)
target_include_directories(setplay_helios_air PUBLIC src)
target_link_libraries(setplay_helios_air PUBLIC setplay_exec PRIVATE setplay_warnings)
if(SETPLAY_BUILD_TESTS)
  add_executable(helios_air_tests tests/on_air_test.cpp)
  target_link_libraries(helios_air_tests PRIVATE setplay_helios_air GTest::gtest_main setplay_warnings)
  gtest_discover_tests(helios_air_tests)
endif()

set(SETPLAY_RCSS_PREFIX "$ENV{SETPLAY_RCSS_PREFIX}" CACHE PATH
    "Where tools/scripts/setup-rcss.sh installed rcssserver and librcsc (its rcss.env names helios-base's folder)")
if(SETPLAY_RCSS_PREFIX AND EXISTS "${SETPLAY_RCSS_PREFIX}/rcss.env")
  file(STRINGS "${SETPLAY_RCSS_PREFIX}/rcss.env" _rcss_env)
  foreach(_line IN LISTS _rcss_env)
    if(_line MATCHES "^([A-Z_]+)=(.*)$")
      set(_rcss_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
    endif()
  endforeach()
endif()
set(_rcss_hint ${SETPLAY_RCSS_PREFIX} ${_rcss_RCSS_PREFIX})
find_library(LIBRCSC_LIBRARY NAMES rcsc HINTS ${_rcss_hint} PATH_SUFFIXES lib)
find_path(LIBRCSC_INCLUDE_DIR NAMES rcsc/types.h HINTS ${_rcss_hint} PATH_SUFFIXES include)
set(HELIOS_SRC "${_rcss_HELIOS_SRC}" CACHE PATH "helios-base's source folder (its player sources are built into our player)")
if(LIBRCSC_LIBRARY AND LIBRCSC_INCLUDE_DIR)
  set(_rcss_found ON)
else()
  set(_rcss_found OFF)
endif()
option(SETPLAY_WITH_RCSS "Build the helios-base player (programs/helios_player; needs librcsc and helios-base)" ${_rcss_found})
if(NOT SETPLAY_WITH_RCSS)
  return()
endif()
if(NOT _rcss_found)
  message(FATAL_ERROR "SETPLAY_WITH_RCSS is ON but librcsc was not found (looked in SETPLAY_RCSS_PREFIX="
                      "'${SETPLAY_RCSS_PREFIX}' and the system's paths). Run tools/scripts/setup-rcss.sh and pass "
                      "-DSETPLAY_RCSS_PREFIX=<the prefix it prints>, or turn SETPLAY_WITH_RCSS off.")
endif()
if(NOT EXISTS "${HELIOS_SRC}/src/player/CMakeLists.txt")
  message(FATAL_ERROR "SETPLAY_WITH_RCSS: helios-base's sources not found (HELIOS_SRC='${HELIOS_SRC}'); "
                      "tools/scripts/setup-rcss.sh writes it into ${SETPLAY_RCSS_PREFIX}/rcss.env, or pass -DHELIOS_SRC=DIR")
endif()
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(ZLIB REQUIRED)
message(STATUS "SETPLAY_WITH_RCSS: librcsc ${LIBRCSC_LIBRARY}, helios-base ${HELIOS_SRC}")

# helios-base's player, from its own source list (a wildcard would pick up files its
# build leaves out), less its main.
file(READ "${HELIOS_SRC}/src/player/CMakeLists.txt" _helios_cmake)
string(REGEX MATCH "add_executable\\(sample_player([^)]*)\\)" _helios_match "${_helios_cmake}")
string(REGEX MATCHALL "[A-Za-z0-9_/]+\\.cpp" _helios_files "${CMAKE_MATCH_1}")
list(REMOVE_ITEM _helios_files main_player.cpp)
list(TRANSFORM _helios_files PREPEND "${HELIOS_SRC}/src/player/")
list(LENGTH _helios_files _helios_count)
if(_helios_count LESS 50)
  message(FATAL_ERROR "SETPLAY_WITH_RCSS: could not read helios-base's player source list from "
                      "${HELIOS_SRC}/src/player/CMakeLists.txt (${_helios_count} files)")
endif()
set(helios-base_VERSION "\"2023.03\"")
set(HAVE_LIBZ TRUE)
configure_file("${HELIOS_SRC}/cmake-config.h.in" "${CMAKE_CURRENT_BINARY_DIR}/helios/config.h")
add_library(helios_base_player STATIC ${_helios_files})
# Their code, their standard and warnings (not ours: it is not ours to fix).
set_target_properties(helios_base_player PROPERTIES CXX_STANDARD 17)
target_compile_options(helios_base_player PRIVATE -w)
target_compile_definitions(helios_base_player PUBLIC HAVE_CONFIG_H)
target_include_directories(helios_base_player SYSTEM PUBLIC
  "${HELIOS_SRC}/src" "${HELIOS_SRC}/src/player" "${HELIOS_SRC}/src/player/planner"
  "${HELIOS_SRC}/src/player/setplay" "${CMAKE_CURRENT_BINARY_DIR}/helios" "${LIBRCSC_INCLUDE_DIR}")
target_link_libraries(helios_base_player PUBLIC ${LIBRCSC_LIBRARY} Boost::system ZLIB::ZLIB)

add_executable(setplay-helios-player
  src/main.cpp src/setplay_player.cpp src/rcsc_view.cpp src/skills.cpp)
target_link_libraries(setplay-helios-player PRIVATE
  helios_base_player setplay_helios_air setplay_exec setplay_eval setplay_support nlohmann_json::nlohmann_json
  setplay_warnings)
get_filename_component(_rcsc_libdir "${LIBRCSC_LIBRARY}" DIRECTORY)
set_target_properties(setplay-helios-player PROPERTIES BUILD_RPATH "${_rcsc_libdir}")

# make test-rcss: real trials (label rcss). They start rcssserver and players on loopback.
if(SETPLAY_BUILD_TESTS)
  add_executable(helios_real_trials_tests tests/real_trials_test.cpp)
  target_link_libraries(helios_real_trials_tests PRIVATE setplay_eval nlohmann_json::nlohmann_json GTest::gtest_main
                                                         setplay_warnings)
  target_compile_definitions(helios_real_trials_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  add_dependencies(helios_real_trials_tests setplay-helios-player)
  set(_rcss_test_env "SETPLAY_HELIOS_PLAYER=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/setplay-helios-player"
                     "SETPLAY_RCSS_PREFIX=${SETPLAY_RCSS_PREFIX}")
  gtest_discover_tests(helios_real_trials_tests PROPERTIES LABELS rcss TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "${_rcss_test_env}")
  # One real test: NAME, its timeout in seconds, its command. Each runs alone (a trial
  # keeps both cores busy) and finds the stack through SETPLAY_RCSS_PREFIX.
  function(setplay_rcss_test name timeout)
    add_test(NAME ${name} COMMAND ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS rcss TIMEOUT ${timeout} RUN_SERIAL TRUE
                         ENVIRONMENT "SETPLAY_RCSS_PREFIX=${SETPLAY_RCSS_PREFIX}")
  endfunction()
  set(_setplay ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/setplay)
  set(_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  setplay_rcss_test(real_eval_of_20_thesis_corners_in_two_shards_adds_up 900
                    ${_tests}/real_eval_shards.sh ${_setplay} ${SETPLAY_SOURCE_DIR})
  # A real trial's trace: `preview --engine rcssserver` prints it, `--open-trial` reads the kept folder back.
  setplay_rcss_test(real_trial_trace_from_its_rcg 300 ${_tests}/real_trial_trace.sh ${_setplay} ${SETPLAY_SOURCE_DIR})
  # helios-base's places for the preview, measured on a coarse grid (docs/calibration.md).
  setplay_rcss_test(measure_helios_places_on_a_coarse_grid 300 ${_tests}/measure_places.sh
                    ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/setplay-measure-helios-places)
  # --jobs 2, and Ctrl-C in the middle of real trials: every process stopped, no result.
  setplay_rcss_test(real_eval_on_two_jobs_and_ctrl_c 300
                    ${_tests}/real_eval_jobs_and_interrupt.sh ${_setplay} ${SETPLAY_SOURCE_DIR})
  # tools/scripts/setup-rcss.sh with the user's folders: --installed and --helios-src.
  setplay_rcss_test(setup_rcss_with_installed_prefix_and_source_folder 900
                    ${_tests}/setup_rcss_paths.sh ${SETPLAY_SOURCE_DIR} ${SETPLAY_RCSS_PREFIX})
  # The browser's preview player: a real trial beside the preview of the same trial.
  if(NODE_EXECUTABLE AND TARGET web_bundle)
    setplay_rcss_test(web_real_trial 300 ${NODE_EXECUTABLE} ${SETPLAY_SOURCE_DIR}/programs/web/tests/browser/real_trial.mjs
                      --setplay ${_setplay} --web ${SETPLAY_DATA_DIR}/web)
  endif()
  # Every program the label rcss runs, so that `make test-rcss` builds this one target and
  # a new test cannot find its program missing on a clean clone.
  add_custom_target(rcss_test_programs)
  add_dependencies(rcss_test_programs setplay setplay-helios-player setplay-measure-helios-places
                   helios_real_trials_tests)
  if(TARGET web_bundle)
    add_dependencies(rcss_test_programs web_bundle)
  endif()
endif()
