# cmake -P driver of the package.consumer test (tests/package/CMakeLists.txt passes the -D values).
# 1. cmake --install the build tree into WORK_DIR/prefix and check what is installed;
# 2. configure and build tests/package/consumer with CMAKE_PREFIX_PATH=WORK_DIR/prefix;
# 3. run it on SCENARIO and the installed bin/fieldcov train on the same, and compare.
cmake_minimum_required(VERSION 3.25)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect_match what regex text)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected to match '${regex}', got:\n${text}")
  endif()
  set(CMAKE_MATCH_1 "${CMAKE_MATCH_1}" PARENT_SCOPE)
  set(CMAKE_MATCH_2 "${CMAKE_MATCH_2}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

# 1. The install.
set(config_args)
if(FIELDCOV_CONFIG)
  set(config_args --config ${FIELDCOV_CONFIG})
endif()
run("cmake --install" ${CMAKE_COMMAND} --install ${FIELDCOV_BUILD_DIR} --prefix ${prefix}
    ${config_args})
file(GLOB_RECURSE package_files RELATIVE ${prefix} ${prefix}/*/cmake/fieldcov/fieldcovConfig.cmake)
list(LENGTH package_files n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one fieldcovConfig.cmake under ${prefix}, found: ${package_files}")
endif()
get_filename_component(package_dir ${prefix}/${package_files} DIRECTORY)
get_filename_component(libdir ${package_dir}/../.. ABSOLUTE)
foreach(f bin/fieldcov include/fieldcov/core/version.h include/fieldcov/env/grid_world.h
          include/fieldcov/learner/qlearning.h include/fieldcov/learner/runner.h
          include/fieldcov/render/renderer.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
foreach(m core discretizer physics env learner baselines study render)
  if(NOT EXISTS ${libdir}/libfieldcov_${m}.a)
    message(FATAL_ERROR "not installed: ${libdir}/libfieldcov_${m}.a")
  endif()
endforeach()
foreach(f fieldcovConfigVersion.cmake fieldcovTargets.cmake)
  if(NOT EXISTS ${package_dir}/${f})
    message(FATAL_ERROR "not installed: ${package_dir}/${f}")
  endif()
endforeach()
# The command line's own library and the tests are not part of the package.
if(EXISTS ${libdir}/libfieldcov_app_lib.a OR EXISTS ${prefix}/include/fieldcov/app)
  message(FATAL_ERROR "app/ was installed")
endif()
# The installed package must stand alone: no path into the source or build tree.
file(GLOB package_cmake ${package_dir}/*.cmake)
foreach(f ${package_cmake})
  file(READ ${f} text)
  foreach(tree ${FIELDCOV_SOURCE_DIR} ${FIELDCOV_BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} refers to ${tree}")
    endif()
  endforeach()
endforeach()
# Every header is installed with the headers it includes (#include "module/x.h").
file(GLOB_RECURSE installed_headers ${prefix}/include/fieldcov/*.h)
foreach(h ${installed_headers})
  file(STRINGS ${h} includes REGEX "^#include \"")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
    if(NOT EXISTS ${prefix}/include/fieldcov/${included})
      message(FATAL_ERROR "${h} includes ${included}, which is not installed")
    endif()
  endforeach()
endforeach()
file(READ ${prefix}/include/fieldcov/core/version.h version_h)
expect_match("installed core/version.h" "kVersion = \"${FIELDCOV_VERSION}\"" "${version_h}")

# 2. The consumer, configured and built against the prefix alone.
set(launcher)
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
set(build_type)
if(FIELDCOV_CONFIG)
  set(build_type -DCMAKE_BUILD_TYPE=${FIELDCOV_CONFIG})
endif()
run("consumer configure" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build}
    -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher} ${build_type}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
expect_match("consumer configure" "fieldcov ${FIELDCOV_VERSION} found in ${package_dir}" "${out}")
run("consumer build" ${CMAKE_COMMAND} --build ${consumer_build} ${config_args})
find_program(consumer_exe consumer PATHS ${consumer_build} ${consumer_build}/${FIELDCOV_CONFIG}
             NO_DEFAULT_PATH REQUIRED)

# 3. The consumer's run equals the installed binary's on the same scenario and seed.
run("consumer ${SCENARIO}" ${consumer_exe} ${SCENARIO})
message(STATUS "consumer:\n${out}")
expect_match("consumer output" "^fieldcov ${FIELDCOV_VERSION}: paper-12x12, 3 robots, delta 2, " "${out}")
expect_match("consumer output" "steps max ([0-9]+) min ([0-9]+)\n" "${out}")
set(consumer_max ${CMAKE_MATCH_1})
set(consumer_min ${CMAKE_MATCH_2})
expect_match("consumer output" "greedy steps ([0-9]+) completed\n" "${out}")
set(consumer_greedy ${CMAKE_MATCH_1})

run("installed fieldcov train" ${prefix}/bin/fieldcov train ${SCENARIO} --seed 1 --quiet
    --out ${WORK_DIR}/run)
file(READ ${WORK_DIR}/run/summary.json summary)
foreach(pair "steps_max;${consumer_max}" "steps_min;${consumer_min}"
             "final_greedy_steps;${consumer_greedy}")
  list(GET pair 0 key)
  list(GET pair 1 mine)
  string(JSON theirs GET "${summary}" ${key})
  if(NOT theirs EQUAL mine)
    message(FATAL_ERROR "${key}: consumer ${mine}, installed fieldcov train ${theirs}")
  endif()
endforeach()
message(STATUS "package.consumer: installed package and binary agree "
               "(max ${consumer_max}, min ${consumer_min}, greedy ${consumer_greedy})")
