find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module folder, test_<module>, with every tests/<module>/*_test.cpp, its
# tests labelled <module>. Slow tests (over ~5 s in Release) go in files named *_slow_test.cpp:
# they are compiled into a second binary, test_<module>_slow, whose tests are labelled
# "slow;<module>", so `ctest -LE slow` (the sanitizer pass of .ci/run) skips them and
# `ctest -L slow` runs only them.
function(fieldcov_test_binary name module sources)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FIELDCOV_BINARY="$<TARGET_FILE:fieldcov>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

function(fieldcov_test module)
  file(GLOB all CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  set(fast ${all})
  set(slow ${all})
  list(FILTER fast EXCLUDE REGEX "_slow_test\\.cpp$")
  list(FILTER slow INCLUDE REGEX "_slow_test\\.cpp$")
  if(fast)
    fieldcov_test_binary(test_${module} ${module} "${fast}" ${ARGN})
  endif()
  if(slow AND FIELDCOV_SLOW_TESTS)
    fieldcov_test_binary(test_${module}_slow ${module} "${slow}" ${ARGN})
    # gtest_discover_tests flattens a list of labels, so both are set by a script that ctest
    # reads after the discovered tests (test_<module>_slow_TESTS lists them).
    set(script ${CMAKE_CURRENT_BINARY_DIR}/test_${module}_slow_labels.cmake)
    file(WRITE ${script} "if(test_${module}_slow_TESTS)\n  set_tests_properties("
                         "\${test_${module}_slow_TESTS} PROPERTIES LABELS \"slow;${module}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

fieldcov_test(core fieldcov_core)
fieldcov_test(discretizer fieldcov_discretizer)
fieldcov_test(physics fieldcov_physics)
fieldcov_test(env fieldcov_env)
fieldcov_test(learner fieldcov_learner fieldcov_baselines)
fieldcov_test(baselines fieldcov_baselines fieldcov_learner)
fieldcov_test(scenarios fieldcov_baselines fieldcov_learner)
fieldcov_test(study fieldcov_study)
fieldcov_test(render fieldcov_render)
fieldcov_test(app fieldcov_app_lib)

# cmake --install, then a consumer project built against the installed package (slow).
add_subdirectory(package)
