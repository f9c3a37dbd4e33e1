# Version facts baked into the executable: project version and git hash.
find_package(Git QUIET)
set(CSM_GIT_HASH "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE CSM_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_rc ERROR_QUIET)
  if(NOT _git_rc EQUAL 0)
    set(CSM_GIT_HASH "unknown")
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/Version.hpp.in ${CMAKE_BINARY_DIR}/generated/csm/Version.hpp @ONLY)
add_library(csm_version INTERFACE)
target_include_directories(csm_version INTERFACE ${CMAKE_BINARY_DIR}/generated)
