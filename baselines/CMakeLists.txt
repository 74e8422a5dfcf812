fieldcov_module(baselines
  SOURCES field.cpp mover.cpp frontier.cpp plan.cpp regions.cpp routes.cpp stc.cpp planner.cpp baseline.cpp
  DEPS fieldcov_env)
