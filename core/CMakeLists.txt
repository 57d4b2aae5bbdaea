# core/: the language. Depends on Boost (Spirit X3, private) and nlohmann-json (json.cpp only).
file(GLOB SETPLAY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(setplay_core STATIC ${SETPLAY_CORE_SOURCES})
target_include_directories(setplay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_core PUBLIC nlohmann_json::nlohmann_json PRIVATE Boost::headers)

# One test binary per area (core/tests/<area>_*.cpp), so areas build and fail apart.
file(GLOB SETPLAY_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
set(core_test_areas "")
foreach(source ${SETPLAY_CORE_TEST_SOURCES})
  get_filename_component(file_name ${source} NAME)
  string(REGEX REPLACE "_.*" "" area ${file_name})
  list(APPEND core_test_areas ${area})
endforeach()
list(REMOVE_DUPLICATES core_test_areas)
foreach(area ${core_test_areas})
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}_*.cpp)
  add_executable(core_${area}_tests ${area_sources})
  target_link_libraries(core_${area}_tests PRIVATE setplay_core GTest::gtest_main GTest::gmock)
  target_compile_definitions(core_${area}_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(core_${area}_tests DISCOVERY_TIMEOUT 60)
endforeach()
