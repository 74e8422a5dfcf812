# Sweeps over MPI (study/mpi_sweep.cpp, docs/cluster.md): sets FIELDCOV_HAVE_MPI.
#
# With FIELDCOV_MPI on (the default) and an MPI library found (Debian: libopenmpi-dev,
# openmpi-bin), FIELDCOV_HAVE_MPI is set ON and the target fieldcov_mpi is made: an interface
# library with MPI::MPI_CXX (the C API) and the compile definition FIELDCOV_WITH_MPI, which
# study/ links privately, in the build tree only (the installed package does not ask its
# consumers for MPI; one that calls study::run_sweep_mpi links MPI itself). Otherwise one STATUS
# line says why, and `fieldcov sweep` runs on one machine's threads only (started by mpirun,
# every process then runs the whole sweep on its own, as before).
# The sanitizer pass of .ci/run configures with -DFIELDCOV_MPI=OFF.
set(FIELDCOV_HAVE_MPI OFF)

if(NOT FIELDCOV_MPI)
  message(STATUS "fieldcov: sweeps over MPI not built (FIELDCOV_MPI is OFF)")
  return()
endif()

# The project is C++ only: MPI's C API through the CXX component, without the deprecated C++
# bindings (MPI_CXX_SKIP_MPICXX defines OMPI_SKIP_MPICXX and its kind).
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "fieldcov uses MPI's C API only")
find_package(MPI COMPONENTS CXX QUIET)
if(NOT MPI_CXX_FOUND)
  message(STATUS "fieldcov: sweeps over MPI not built (no MPI library with C bindings found; "
                 "Debian: libopenmpi-dev openmpi-bin)")
  return()
endif()

set(FIELDCOV_HAVE_MPI ON)
add_library(fieldcov_mpi INTERFACE)
target_link_libraries(fieldcov_mpi INTERFACE MPI::MPI_CXX)
target_compile_definitions(fieldcov_mpi INTERFACE FIELDCOV_WITH_MPI)
message(STATUS "fieldcov: sweeps over MPI built (MPI ${MPI_CXX_VERSION}: ${MPI_CXX_LIB_NAMES})")
