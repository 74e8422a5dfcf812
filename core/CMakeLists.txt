fieldcov_module(core
  SOURCES error.cpp io.cpp rng.cpp geometry.cpp scenario.cpp
  DEPS Eigen3::Eigen tomlplusplus::tomlplusplus)
