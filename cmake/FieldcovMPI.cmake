# Sweeps over MPI (study/, docs/cluster.md): sets FIELDCOV_HAVE_MPI.
set(FIELDCOV_HAVE_MPI OFF)
