add_executable(hello_coverage hello_coverage.cpp)
target_link_libraries(hello_coverage PRIVATE fieldcov_learner)
if(FIELDCOV_BUILD_TESTS)
  add_test(NAME example.hello_coverage
           COMMAND hello_coverage ${CMAKE_SOURCE_DIR}/scenarios/paper-12x12.toml
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(example.hello_coverage PROPERTIES
                       PASS_REGULAR_EXPRESSION "policy written to hello-qtable.bin" LABELS example)
endif()
