fieldcov_module(learner
  SOURCES options.cpp qtable.cpp runner.cpp
  DEPS fieldcov_env absl::flat_hash_map ZLIB::ZLIB)
