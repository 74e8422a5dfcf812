find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module folder; every file in tests/<module>/ is compiled into it.
function(fieldcov_test module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${module} PRIVATE
    FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    FIELDCOV_BINARY="$<TARGET_FILE:fieldcov>")
  gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

fieldcov_test(core fieldcov_core)
fieldcov_test(discretizer fieldcov_discretizer)
fieldcov_test(physics fieldcov_physics)
fieldcov_test(env fieldcov_env)
fieldcov_test(learner fieldcov_learner)
fieldcov_test(baselines fieldcov_baselines)
fieldcov_test(scenarios fieldcov_baselines fieldcov_learner)
fieldcov_test(study fieldcov_study)
fieldcov_test(render fieldcov_render)
fieldcov_test(app fieldcov_app_lib)

# cmake --install, then a consumer project built against the installed package (slow).
add_subdirectory(package)
