fieldcov_module(env
  SOURCES actions.cpp grid_world.cpp physics_world.cpp
  DEPS fieldcov_discretizer fieldcov_physics)
