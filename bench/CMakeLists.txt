find_package(benchmark REQUIRED)
# The scenes are app/bench_scenes.h's (in fieldcov_app_lib), shared with `fieldcov bench`.
add_executable(bench_grid bench_grid.cpp)
target_link_libraries(bench_grid PRIVATE fieldcov_app_lib benchmark::benchmark)
target_compile_definitions(bench_grid PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE fieldcov_app_lib benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_physics bench_physics.cpp)
target_link_libraries(bench_physics PRIVATE fieldcov_app_lib benchmark::benchmark)
target_compile_definitions(bench_physics PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The reference implementation of the baselines ("before" rows) lives with the tests.
add_executable(bench_baselines bench_baselines.cpp)
target_link_libraries(bench_baselines PRIVATE fieldcov_baselines benchmark::benchmark)
target_include_directories(bench_baselines PRIVATE ${CMAKE_SOURCE_DIR}/tests)

add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE fieldcov_baselines benchmark::benchmark)

# Growth with field size and robot count: the scale scenes of app/bench_scenes.h.
add_executable(bench_scale bench_scale.cpp)
target_link_libraries(bench_scale PRIVATE fieldcov_app_lib benchmark::benchmark)

# The physics soak (docs/soak.md): random primitives on every library and generated field, robots
# checked after every joint step. A plain program (bench/physics_soak.h is shared with the test).
add_executable(physics_soak physics_soak.cpp)
target_link_libraries(physics_soak PRIVATE fieldcov_env)
target_compile_definitions(physics_soak PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Issue 15: the communication model's and study metrics' cost per joint step with 64 robots.
add_executable(bench_realism bench_realism.cpp)
target_link_libraries(bench_realism PRIVATE fieldcov_env benchmark::benchmark)
target_compile_definitions(bench_realism PRIVATE FIELDCOV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
