find_package(Threads REQUIRED)
fieldcov_module(study
  SOURCES sweep_file.cpp trial.cpp table.cpp sweep_engine.cpp sweep.cpp shard.cpp status.cpp
          mpi_sweep.cpp
  DEPS fieldcov_baselines fieldcov_learner fieldcov_render fieldcov_core
       nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus Threads::Threads)
# Sweeps over MPI (study/mpi_sweep.h; cmake/FieldcovMPI.cmake): in the build tree only, so the
# installed package does not ask its consumers for MPI.
if(FIELDCOV_HAVE_MPI)
  target_link_libraries(fieldcov_study PRIVATE $<BUILD_INTERFACE:fieldcov_mpi>)
endif()
