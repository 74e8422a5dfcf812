# libFuzzer targets (-DFIELDCOV_FUZZ=ON, clang only), one per parser of user input:
#   scenario_fuzz  core::load_scenario_string     (scenario TOML)
#   movingai_fuzz  core::parse_movingai           (MovingAI .map)
#   qtable_fuzz    learner::load_qtable_bytes     (qtable.bin)
#   sweep_fuzz     study::parse_sweep_string      (sweep file)
#   actions_fuzz   app::parse_action_csv          (`fieldcov replay --actions` CSV)
# Build only these targets and run them with fuzz/run.sh (docs/fuzzing.md):
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DFIELDCOV_FUZZ=ON \
#       -DFIELDCOV_BUILD_TESTS=OFF -DFIELDCOV_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_targets
#   fuzz/run.sh 60
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIELDCOV_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++")
endif()

# The sanitizers the targets run under: ASan + UBSan by default (CI). Long runs may trade ASan for
# speed (-DFIELDCOV_FUZZ_SANITIZERS=undefined, about twice the executions per second) and replay
# the corpus they grew through the default build afterwards (docs/fuzzing.md).
set(FIELDCOV_FUZZ_SANITIZERS "address,undefined" CACHE STRING "-fsanitize= list of the fuzz build")
set(FIELDCOV_FUZZ_FLAGS -fsanitize=${FIELDCOV_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
# The libraries under test get coverage instrumentation and the sanitizers; each target links
# libFuzzer's main.
foreach(lib fieldcov_core fieldcov_discretizer fieldcov_env)
  target_compile_options(${lib} PRIVATE ${FIELDCOV_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
endforeach()

# A target compiles the module sources it tests itself (instrumented, as in their library) and
# links only the libraries below core and discretizer that those sources need, so a fuzz build
# does not compile the learner's training loops, the baselines, the renderer or the study runner.
function(fieldcov_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} fieldcov_discretizer fieldcov_core)
  target_compile_options(${name} PRIVATE ${FIELDCOV_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${FIELDCOV_FUZZ_SANITIZERS})
  target_compile_definitions(${name} PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  list(APPEND FIELDCOV_FUZZ_TARGETS ${name})
  set(FIELDCOV_FUZZ_TARGETS ${FIELDCOV_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

fieldcov_fuzz_target(scenario_fuzz)
fieldcov_fuzz_target(movingai_fuzz)
fieldcov_fuzz_target(qtable_fuzz
  SOURCES ${CMAKE_SOURCE_DIR}/learner/qtable.cpp
  LIBS absl::flat_hash_map absl::hash ZLIB::ZLIB)
fieldcov_fuzz_target(sweep_fuzz
  SOURCES ${CMAKE_SOURCE_DIR}/study/sweep_file.cpp ${CMAKE_SOURCE_DIR}/learner/options.cpp
  LIBS absl::flat_hash_map absl::hash tomlplusplus::tomlplusplus)
fieldcov_fuzz_target(actions_fuzz
  SOURCES ${CMAKE_SOURCE_DIR}/app/replay.cpp
  LIBS fieldcov_env)

# All of them: cmake --build build-fuzz --target fuzz_targets
add_custom_target(fuzz_targets DEPENDS ${FIELDCOV_FUZZ_TARGETS})
