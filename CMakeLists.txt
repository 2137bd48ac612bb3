cmake_minimum_required(VERSION 3.25)
project(openpost
  VERSION 0.1.0
  DESCRIPTION "OpenPOST: an open C++20 implementation of the Program to Optimize Simulated Trajectories"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OPENPOST_BUILD_TESTS "Build the test suite" ON)
option(OPENPOST_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(OPENPOST_REFDATA_DIR "${CMAKE_SOURCE_DIR}/../shared/refdata" CACHE PATH
    "Reference data written by others (NESC check cases, benchmark data); read by validation tests")
set(OPENPOST_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Published reference tables (numerical_data.md and its CSVs) read by the model tests")
option(OPENPOST_REQUIRE_REFDATA "Fail (instead of skipping loudly) when reference data is absent"
       "$ENV{CI}")

# Dependencies: Debian packages only (README lists the apt-get line).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
# User variables' expressions ($VARDEF): muparser compiles them to bytecode.
find_package(muparser 2.3 REQUIRED)
# Geodesics on the ellipsoid (GeographicLib) and the Sun and sidereal time from a date (ERFA).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(Erfa REQUIRED IMPORTED_TARGET erfa)
# Variable-step, variable-order Adams (CVODE).
find_package(SUNDIALS 6 REQUIRED)
# The search's perturbed trajectories run in parallel (GCC's libgomp; clang's libomp-dev).
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The Python package `openpost` (python/, docs/python.md): pybind11 and Debian's own Python (the
# one its python3-numpy, -pandas and -matplotlib serve, not another python3 first on PATH). The
# domain libraries are then compiled position-independent, as the extension module links them
# (cmake/Domains.cmake; the executables stay as they were).
option(OPENPOST_PYTHON "Build the Python package openpost (pybind11)" ON)
if(OPENPOST_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  set(OPENPOST_PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
  set(OPENPOST_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
else()
  set(OPENPOST_PYTHON_EXECUTABLE /usr/bin/python3)  # `openpost plot` etc. still run from the source tree
  set(OPENPOST_PYTHON_BUILD_DIR "")
endif()

include(cmake/Warnings.cmake)
include(cmake/LinkTimeOptimization.cmake)
include(cmake/Domains.cmake)

add_subdirectory(src)

if(OPENPOST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# After enable_testing(): the package's pytest files are tests of the suite.
if(OPENPOST_PYTHON)
  add_subdirectory(python)
endif()

if(OPENPOST_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
