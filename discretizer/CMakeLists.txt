fieldcov_module(discretizer
  SOURCES grid_map.cpp cspace.cpp observation.cpp
  DEPS fieldcov_core absl::hash)
