# The Python module (python/, docs/python.md): sets FIELDCOV_HAVE_PYTHON.
#
# With FIELDCOV_PYTHON on (the default) and Python 3 (interpreter and development headers),
# NumPy and pybind11 (Debian: python3-dev, python3-numpy, pybind11-dev) found, the module is
# built: FIELDCOV_HAVE_PYTHON is set ON, every library is compiled as position-independent code
# (the static libraries are linked into the extension module), and the top level adds python/.
# Otherwise one STATUS line says why it is not built.
#
# Which interpreter: -DPython3_EXECUTABLE=... when given; else the first `python3` on PATH that
# imports NumPy (a pyenv or virtualenv interpreter without NumPy ahead of the system one is
# skipped rather than ending the search).
#
# Installed: the package `fieldcov` (the extension module _fieldcov and the Python files) into
# FIELDCOV_PYTHON_INSTALL_DIR, by default the interpreter's platform site folder taken relative
# to its prefix (e.g. lib/python3/dist-packages under CMAKE_INSTALL_PREFIX on Debian).
set(FIELDCOV_HAVE_PYTHON OFF)

if(NOT FIELDCOV_PYTHON)
  message(STATUS "fieldcov: Python module not built (FIELDCOV_PYTHON is OFF)")
  return()
endif()
if(FIELDCOV_SANITIZE)
  # An extension module with the sanitizer runtime cannot be loaded by a plain interpreter.
  message(STATUS "fieldcov: Python module not built (FIELDCOV_SANITIZE is ON; configure with -DFIELDCOV_PYTHON=OFF)")
  return()
endif()

# The first python3 on PATH that imports NumPy, unless the user named one.
if(NOT Python3_EXECUTABLE AND NOT DEFINED CACHE{Python3_EXECUTABLE})
  if(CMAKE_HOST_WIN32)
    set(_fc_path_sep ";")
  else()
    set(_fc_path_sep ":")
  endif()
  string(REPLACE "${_fc_path_sep}" ";" _fc_path "$ENV{PATH}")
  foreach(_fc_dir IN LISTS _fc_path)
    if(EXISTS "${_fc_dir}/python3" AND NOT IS_DIRECTORY "${_fc_dir}/python3")
      execute_process(COMMAND "${_fc_dir}/python3" -c "import numpy"
                      RESULT_VARIABLE _fc_rc OUTPUT_QUIET ERROR_QUIET)
      if(_fc_rc EQUAL 0)
        set(Python3_EXECUTABLE "${_fc_dir}/python3" CACHE FILEPATH "Python interpreter of the fieldcov module")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "fieldcov: Python module not built (no Python 3 interpreter found; Debian: python3)")
  return()
endif()
if(NOT Python3_Development.Module_FOUND)
  message(STATUS "fieldcov: Python module not built (no Python headers for ${Python3_EXECUTABLE}; Debian: python3-dev)")
  return()
endif()
if(NOT Python3_NumPy_FOUND)
  message(STATUS "fieldcov: Python module not built (NumPy not found for ${Python3_EXECUTABLE}; Debian: python3-numpy)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "fieldcov: Python module not built (pybind11 not found; Debian: pybind11-dev)")
  return()
endif()

set(FIELDCOV_HAVE_PYTHON ON)
message(STATUS "fieldcov: Python module built for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
# The static libraries go into a shared object: position-independent code. Without semantic
# interposition GCC keeps inlining and direct calls across a library's own functions as it does
# without -fPIC, so the C++ hot loops keep their speed (docs/python.md, the bench figures).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition FIELDCOV_HAVE_NO_SEMANTIC_INTERPOSITION)
if(FIELDCOV_HAVE_NO_SEMANTIC_INTERPOSITION)
  add_compile_options(-fno-semantic-interposition)
endif()

# Where `cmake --install` puts the package: the interpreter's default site folder when it lies
# under CMAKE_INSTALL_PREFIX (Debian, prefix /usr/local: lib/python3.X/dist-packages, on the
# interpreter's path), else the platform site folder relative to the interpreter's prefix
# (lib/python3/dist-packages on Debian; add PREFIX/that to PYTHONPATH).
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c
          "import os, sys, sysconfig; p = os.path.realpath(sys.argv[1]); s = os.path.realpath(sysconfig.get_path('platlib')); print(os.path.relpath(s, p) if s.startswith(p + os.sep) else os.path.relpath(os.path.realpath(sys.argv[2]), os.path.realpath(sys.prefix)))"
          "${CMAKE_INSTALL_PREFIX}" "${Python3_SITEARCH}"
  OUTPUT_VARIABLE _fc_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _fc_rc)
if(NOT _fc_rc EQUAL 0 OR _fc_site STREQUAL "" OR IS_ABSOLUTE "${_fc_site}" OR _fc_site MATCHES "^\\.\\.")
  set(_fc_site "lib/python3/dist-packages")
endif()
set(FIELDCOV_PYTHON_INSTALL_DIR "${_fc_site}" CACHE STRING
    "Install folder of the Python package fieldcov, relative to CMAKE_INSTALL_PREFIX (or absolute)")
