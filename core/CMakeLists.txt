fieldcov_module(core
  SOURCES error.cpp io.cpp rng.cpp geometry.cpp layout.cpp field_kinds.cpp movingai.cpp scenario.cpp
          toml_diagnostics.cpp run_dir.cpp
  DEPS Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
