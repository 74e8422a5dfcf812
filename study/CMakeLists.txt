find_package(Threads REQUIRED)
fieldcov_module(study
  SOURCES sweep_file.cpp trial.cpp table.cpp sweep.cpp
  DEPS fieldcov_baselines fieldcov_learner fieldcov_core nlohmann_json::nlohmann_json
       tomlplusplus::tomlplusplus Threads::Threads)
