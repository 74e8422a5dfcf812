# libFuzzer target for the scenario loader and the MovingAI parser (-DFIELDCOV_FUZZ=ON, clang only).
# Build only this target, e.g.
#   CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DFIELDCOV_FUZZ=ON -DFIELDCOV_BUILD_TESTS=OFF \
#       -DFIELDCOV_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target scenario_fuzz
#   build-fuzz/fuzz/scenario_fuzz -max_total_time=180 -dict=fuzz/scenario.dict fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIELDCOV_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14")
endif()

set(FIELDCOV_FUZZ_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -g)
# The libraries under test get coverage instrumentation; the target links libFuzzer's main.
foreach(lib fieldcov_core fieldcov_discretizer)
  target_compile_options(${lib} PRIVATE ${FIELDCOV_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
endforeach()

add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE fieldcov_discretizer fieldcov_core)
target_compile_options(scenario_fuzz PRIVATE ${FIELDCOV_FUZZ_FLAGS} -fsanitize=fuzzer)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
