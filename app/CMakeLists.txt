add_library(fieldcov_app_lib STATIC
  bench.cpp bench_scale.cpp bench_scenes.cpp commands.cpp field_render.cpp grid_scene.cpp layouts.cpp layouts_train_grid.cpp layouts_train_physics.cpp
  observed_episode_grid.cpp observed_episode_physics.cpp paper.cpp paper_trial.cpp
  physics_scene.cpp progress.cpp recording.cpp replay.cpp report.cpp resume.cpp run_files.cpp summary.cpp sweep_cli.cpp
  train_figures.cpp)
target_include_directories(fieldcov_app_lib PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(fieldcov_app_lib PUBLIC fieldcov_learner fieldcov_baselines fieldcov_render nlohmann_json::nlohmann_json)

add_executable(fieldcov main.cpp)
target_link_libraries(fieldcov PRIVATE fieldcov_app_lib fieldcov_study CLI11::CLI11)
set_target_properties(fieldcov PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

install(TARGETS fieldcov RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
