fieldcov_module(core
  SOURCES error.cpp io.cpp rng.cpp geometry.cpp layout.cpp movingai.cpp scenario.cpp
  DEPS Eigen3::Eigen tomlplusplus::tomlplusplus)
