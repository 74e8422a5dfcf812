# The Python module (docs/python.md): the extension fieldcov._fieldcov, linked against the
# libraries (no copy of the simulator), and the pure-Python package fieldcov around it. Both are
# put in <build>/python/fieldcov, so PYTHONPATH=<build>/python imports the built tree.
set(FIELDCOV_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)

# No link-time optimisation: pybind11_add_module adds -flto unless CMAKE_INTERPROCEDURAL_OPTIMIZATION
# is defined, and the LTO link of a module over every library is a long serial step of each build
# (the module's calls go into the libraries, compiled without LTO, so it gained nothing).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_fieldcov MODULE src/module.cpp src/env_core.cpp src/extras.cpp)
target_link_libraries(_fieldcov PRIVATE fieldcov_app_lib fieldcov_study fieldcov_env fieldcov_learner
  fieldcov_baselines fieldcov_render)
target_include_directories(_fieldcov PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(_fieldcov PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${FIELDCOV_PYTHON_BUILD_DIR}/fieldcov)

# The package's Python files, copied next to the extension (re-copied when they change).
file(GLOB FIELDCOV_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fieldcov/*.py)
foreach(f IN LISTS FIELDCOV_PY_FILES)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${FIELDCOV_PYTHON_BUILD_DIR}/fieldcov/${name} COPYONLY)
endforeach()

install(TARGETS _fieldcov LIBRARY DESTINATION ${FIELDCOV_PYTHON_INSTALL_DIR}/fieldcov)
install(FILES ${FIELDCOV_PY_FILES} DESTINATION ${FIELDCOV_PYTHON_INSTALL_DIR}/fieldcov)

if(FIELDCOV_BUILD_TESTS)
  # pytest (Debian python3-pytest) on the built tree; the replay tests run the built fieldcov.
  set(FIELDCOV_PYTEST_ENV
    "PYTHONPATH=${FIELDCOV_PYTHON_BUILD_DIR}"
    "FIELDCOV_BIN=$<TARGET_FILE:fieldcov>"
    "FIELDCOV_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python_api
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m "not slow"
            ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_api PROPERTIES ENVIRONMENT "${FIELDCOV_PYTEST_ENV}" LABELS python)
  # The slow ones (the DQN example's short budget when torch imports): label slow.
  add_test(NAME python_slow
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -m slow
            ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_slow PROPERTIES ENVIRONMENT "${FIELDCOV_PYTEST_ENV}"
                       LABELS "python;slow" SKIP_RETURN_CODE 5)
endif()
