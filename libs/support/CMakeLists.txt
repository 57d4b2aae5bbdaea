# libs/support/: the lowest layer, below core: process and file services (atomic writes,
# memory policy) shared by programs/cli/ and programs/server/. libs/core/ uses only its result type (no I/O).
add_library(setplay_support STATIC
  src/files.cpp
  src/memory.cpp
  src/memory_budget.cpp)
target_include_directories(setplay_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_support PUBLIC setplay_result PRIVATE setplay_warnings)

# The header-only result type and enum name tables (setplay/support/result.hpp,
# enum_names.hpp), the one layer below core that core uses: failures that are not
# diagnostics share one shape in every layer, and an enum's names one table.
add_library(setplay_result INTERFACE)
target_include_directories(setplay_result INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The text-patch kit (setplay/support/text_patch.hpp: patch, inverse, splice, merge), the
# JSON span reader the JSON-file edits splice with, print_number and the seeded Random:
# pure text and numbers, no I/O, so that core and team edit text with one kit.
add_library(setplay_text STATIC
  src/json_spans.cpp
  src/number_text.cpp
  src/text_patch.cpp)
target_include_directories(setplay_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_text PRIVATE setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(support_tests tests/enum_names_test.cpp tests/files_test.cpp tests/text_patch_test.cpp)
  target_link_libraries(support_tests PRIVATE setplay_support setplay_text GTest::gtest_main setplay_warnings)
  gtest_discover_tests(support_tests DISCOVERY_TIMEOUT 60)
endif()
