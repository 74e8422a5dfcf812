fieldcov_module(discretizer
  SOURCES grid_map.cpp observation.cpp
  DEPS fieldcov_core absl::hash)
