# csm check SCENE prints the resolved scene; that output, fed back to csm check, is accepted and
# prints identically.
#   -DCSM=path/to/csm -DSCENE=scene.yaml -DWORK=folder for the resolved copy
get_filename_component(stem "${SCENE}" NAME_WE)
set(resolved "${WORK}/${stem}.resolved.yaml")
execute_process(COMMAND "${CSM}" check "${SCENE}" RESULT_VARIABLE first_status
                OUTPUT_VARIABLE first ERROR_VARIABLE first_err)
if(NOT first_status EQUAL 0 OR first STREQUAL "")
  message(FATAL_ERROR "csm check ${SCENE}: status ${first_status}\n${first_err}")
endif()
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${resolved}" "${first}")
execute_process(COMMAND "${CSM}" check "${resolved}" RESULT_VARIABLE second_status
                OUTPUT_VARIABLE second ERROR_VARIABLE second_err)
if(NOT second_status EQUAL 0)
  message(FATAL_ERROR "csm check ${resolved}: status ${second_status}\n${second_err}")
endif()
if(NOT first STREQUAL second)
  message(FATAL_ERROR "the resolved scene changed on the second check:\n${first}\n---\n${second}")
endif()
