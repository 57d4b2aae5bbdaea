# libs/exec/: setplay::exec, one step machine per robot (docs/engine.md). Depends on core only:
# no Box2D, no I/O, so that a team can put it into its own agent.
add_library(setplay_exec STATIC
  src/assignment.cpp
  src/executor.cpp
  src/messages.cpp
  src/participants.cpp
  src/semantics.cpp
  src/situation.cpp)
add_library(setplay::exec ALIAS setplay_exec)
target_include_directories(setplay_exec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(setplay_exec PUBLIC setplay_core PRIVATE setplay_warnings)

if(SETPLAY_BUILD_TESTS)
  add_executable(exec_tests tests/executor_test.cpp tests/semantics_test.cpp)
  target_link_libraries(exec_tests PRIVATE setplay_exec GTest::gtest_main GTest::gmock setplay_warnings)
  target_compile_definitions(exec_tests PRIVATE SETPLAY_SOURCE_DIR="${SETPLAY_SOURCE_DIR}")
  gtest_discover_tests(exec_tests DISCOVERY_TIMEOUT 60)
endif()
