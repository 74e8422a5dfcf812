cmake_minimum_required(VERSION 3.25)
project(fieldcov VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIELDCOV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FIELDCOV_SLOW_TESTS "Build the slow test binaries (test_<module>_slow) too" ON)
option(FIELDCOV_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(FIELDCOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIELDCOV_WERROR "Treat warnings as errors" OFF)
option(FIELDCOV_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
option(FIELDCOV_PYTHON "Build the Python module in python/ (on when pybind11 and NumPy are found)" ON)
option(FIELDCOV_MPI "Build sweeps over MPI (on when an MPI library is found)" ON)

# Determinism: no fused multiply-add contraction, so results do not depend on the compiler's choice.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(FIELDCOV_WERROR)
  add_compile_options(-Werror)
endif()
if(FIELDCOV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(absl REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

# The optional parts: each file finds what it needs and says whether it is built
# (FIELDCOV_HAVE_PYTHON, FIELDCOV_HAVE_MPI); before the modules, as it may set code generation.
include(cmake/FieldcovPython.cmake)
include(cmake/FieldcovMPI.cmake)

configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

# Installed layout (docs/install.md): headers under include/fieldcov/<module>/, the static
# libraries in lib/, the CMake package in lib/cmake/fieldcov/.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FIELDCOV_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fieldcov)
set(FIELDCOV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fieldcov)

# One library per module; include paths from the repository root (installed: include/fieldcov).
# The library is exported as fieldcov::<name>, with every header of its folder.
function(fieldcov_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(fieldcov_${name} STATIC ${M_SOURCES})
  add_library(fieldcov::${name} ALIAS fieldcov_${name})
  target_include_directories(fieldcov_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${FIELDCOV_INSTALL_INCLUDEDIR}>)
  target_link_libraries(fieldcov_${name} PUBLIC ${M_DEPS})
  set_target_properties(fieldcov_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS fieldcov_${name} EXPORT fieldcovTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH folder ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  install(FILES ${headers} DESTINATION ${FIELDCOV_INSTALL_INCLUDEDIR}/${folder})
endfunction()

add_subdirectory(core)
add_subdirectory(discretizer)
add_subdirectory(physics)
add_subdirectory(env)
add_subdirectory(learner)
add_subdirectory(baselines)
add_subdirectory(study)
add_subdirectory(render)
add_subdirectory(app)

# The package: fieldcov::fieldcov brings every library module (app/ is the command line only).
add_library(fieldcov_all INTERFACE)
add_library(fieldcov::fieldcov ALIAS fieldcov_all)
target_link_libraries(fieldcov_all INTERFACE fieldcov_core fieldcov_discretizer fieldcov_physics
  fieldcov_env fieldcov_learner fieldcov_baselines fieldcov_study fieldcov_render)
set_target_properties(fieldcov_all PROPERTIES EXPORT_NAME fieldcov)
# Consumers compile the header templates (learner/qlearning.h, ...) themselves: the same
# determinism flag as here, and the sanitizer runtime when the libraries carry it.
target_compile_options(fieldcov_core INTERFACE $<INSTALL_INTERFACE:-ffp-contract=off>)
if(FIELDCOV_SANITIZE)
  target_link_options(fieldcov_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
install(TARGETS fieldcov_all EXPORT fieldcovTargets)
install(FILES ${CMAKE_BINARY_DIR}/generated/core/version.h
        DESTINATION ${FIELDCOV_INSTALL_INCLUDEDIR}/core)
install(EXPORT fieldcovTargets NAMESPACE fieldcov:: DESTINATION ${FIELDCOV_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/fieldcovConfig.cmake.in
  ${CMAKE_BINARY_DIR}/package/fieldcovConfig.cmake INSTALL_DESTINATION ${FIELDCOV_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/fieldcovConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/fieldcovConfig.cmake
              ${CMAKE_BINARY_DIR}/package/fieldcovConfigVersion.cmake
        DESTINATION ${FIELDCOV_INSTALL_CMAKEDIR})
if(FIELDCOV_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(examples)

if(FIELDCOV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FIELDCOV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FIELDCOV_FUZZ)
  add_subdirectory(fuzz)
endif()
if(FIELDCOV_HAVE_PYTHON)
  add_subdirectory(python)
endif()
