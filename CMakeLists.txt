# csm — cross-scale FEM×DEM solver for cemented granular materials.
# Libraries per layer (one-way dependencies):
#   csm_config  scene files (yaml-cpp)
#   csm_micro   DEM volume element (Eigen, KLU, Boost.Serialization only)
#   csm_macro   plane-strain Q8 FEM (Eigen, PETSc)
#   csm_comm    MPI farm, HDF5 checkpoint, the csm executable (everything)
#   _csm        the Python module csm (pybind11), over the same libraries
cmake_minimum_required(VERSION 3.25)
project(csm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CSM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSM_BUILD_TESTS "Build the unit and MPI tests" ON)
option(CSM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CSM_BUILD_PYTHON "Build the Python module csm (python/) where pybind11 is found" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CSM_BUILD_PYTHON)
  # The module links the layers' static libraries into a shared object. Without semantic
  # interposition -fPIC code inlines and calls as the executable's -fPIE code does.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
# The sanitized build (tools/sanitizers/options.sh: its run-time options and configuration).
# GCC's "undefined" leaves out float-cast-overflow (a NaN or huge double converted to an
# integer, as a count read from a hostile file can be); no report is recovered from.
# CSM_SANITIZE_SKIP: checks left out (-fno-sanitize=), CI's quicker build.
set(CSM_SANITIZE_SKIP "" CACHE STRING "Sanitizer checks CSM_SANITIZE leaves out, e.g. alignment,null")
if(CSM_SANITIZE)
  set(sanitizers address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${sanitizers})
  if(CSM_SANITIZE_SKIP)
    add_compile_options(-fno-sanitize=${CSM_SANITIZE_SKIP})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CsmDependencies)
include(CsmVersion)

add_subdirectory(config)
add_subdirectory(micro)
add_subdirectory(macro)
add_subdirectory(comm)
if(CSM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(CSM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
