fieldcov_module(env
  SOURCES actions.cpp task.cpp knowledge.cpp grid_world.cpp physics_world.cpp realism.cpp
          physics_realism.cpp
  DEPS fieldcov_discretizer fieldcov_physics)
