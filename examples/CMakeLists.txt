# examples/: programs that show how to use the libraries; each is built and run by ctest.
add_executable(example_agent agent/agent.cpp)
target_link_libraries(example_agent PRIVATE setplay_exec setplay_warnings)
if(SETPLAY_BUILD_TESTS)
  add_test(NAME example_agent_runs_the_thesis_corner
           COMMAND example_agent ${SETPLAY_SOURCE_DIR}/setplays/thesis_corner.setplay)
  set_tests_properties(example_agent_runs_the_thesis_corner PROPERTIES
                       TIMEOUT 30)  # exit 0: the setplay finished
endif()
