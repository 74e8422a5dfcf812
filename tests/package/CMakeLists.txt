# The installed package, as another project sees it: `cmake --install` this build tree into a
# temporary prefix, build tests/package/consumer against it (find_package(fieldcov)) with the
# same generator and compiler, run it and compare it with the installed `fieldcov train`.
# Labelled slow: it configures and builds a second project.
add_test(NAME package.consumer
  COMMAND ${CMAKE_COMMAND}
    -DFIELDCOV_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DFIELDCOV_CONFIG=$<CONFIG>
    -DFIELDCOV_VERSION=${PROJECT_VERSION}
    -DFIELDCOV_SOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DSCENARIO=${CMAKE_SOURCE_DIR}/scenarios/paper-12x12.toml
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS "slow;package" TIMEOUT 900)
