fieldcov_module(baselines
  SOURCES field.cpp mover.cpp frontier.cpp plan.cpp planner.cpp baseline.cpp
  DEPS fieldcov_env)
