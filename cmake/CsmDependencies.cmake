# Finds every dependency of the design, from Debian's packages only.
# Each failure names the Debian package that provides the missing piece.
find_package(PkgConfig REQUIRED)

find_package(MPI REQUIRED COMPONENTS C CXX)

pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Parallel HDF5: the openmpi flavour only. A serial HDF5 cannot write the
# collective checkpoint, so it is refused here rather than at run time.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_file(CSM_H5PUBCONF H5pubconf.h PATHS ${HDF5_INCLUDE_DIRS} NO_DEFAULT_PATH REQUIRED)
file(STRINGS ${CSM_H5PUBCONF} CSM_H5_PARALLEL REGEX "^#define H5_HAVE_PARALLEL 1")
if(NOT CSM_H5_PARALLEL)
  message(FATAL_ERROR "The HDF5 found (${CSM_H5PUBCONF}) is serial; csm needs parallel HDF5 "
                      "(Debian package libhdf5-openmpi-dev).")
endif()

find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_library(csm::metis INTERFACE IMPORTED)
target_include_directories(csm::metis INTERFACE ${METIS_INCLUDE_DIR})
target_link_libraries(csm::metis INTERFACE ${METIS_LIBRARY})

# KLU (SuiteSparse, libsuitesparse-dev): the sparse LU of the VEs' grain stiffness, through
# Eigen's KLU; on a 400-grain VE 2.3 times faster than UMFPACK and 3 times faster than Eigen's
# own SparseLU (docs/PERFORMANCE.md), pure C without BLAS, so deterministic.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
add_library(csm::klu INTERFACE IMPORTED)
target_include_directories(csm::klu INTERFACE ${KLU_INCLUDE_DIR})
target_link_libraries(csm::klu INTERFACE ${KLU_LIBRARY})

find_package(Boost 1.74 REQUIRED COMPONENTS serialization)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# Debian's interpreter carries numpy, matplotlib and h5py; the first python3 on PATH may not.
set(CSM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, matplotlib and h5py")
