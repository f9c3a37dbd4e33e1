# Unit tests (GoogleTest) and MPI integration tests, one folder per layer, all under ctest.
include(GoogleTest)
set(CSM_MPIEXEC ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
foreach(layer config micro macro comm cli tools run band extremes faults tutorial python docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
