fieldcov_module(learner
  SOURCES checkpoint.cpp options.cpp qtable.cpp runner.cpp runner_train_grid.cpp runner_train_physics.cpp
    runner_eval_grid.cpp runner_eval_physics.cpp
  DEPS fieldcov_env absl::flat_hash_map ZLIB::ZLIB)
