# The Python module (python/, docs/python.md): sets FIELDCOV_HAVE_PYTHON.
set(FIELDCOV_HAVE_PYTHON OFF)
