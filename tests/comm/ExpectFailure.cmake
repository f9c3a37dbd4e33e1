# Runs COMMAND (a ;-list) and passes only if it exits non-zero within TIMEOUT seconds with
# stderr matching EXPECT: a failure must be reported, not hidden and not hung.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_VARIABLE output
                TIMEOUT ${TIMEOUT})
message(STATUS "exit status: ${status}\nstderr:\n${errors}")
if(status EQUAL 0)
  message(FATAL_ERROR "the command succeeded; a failure was expected")
endif()
if(status MATCHES "timeout")
  message(FATAL_ERROR "the command hung (no exit within ${TIMEOUT} s)")
endif()
if(NOT errors MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}'")
endif()
