# Runs one command line and checks its exit status and output.
#   -DCOMMAND=a|b|c          the command, arguments separated by |
#   -DEXPECT_STATUS=N        the exit status it must return
#   -DSTDOUT_MATCH=regex     optional: stdout must match
#   -DSTDERR_MATCH=regex     optional: stderr must match
#   -DSTDOUT_FORBID=regex    optional: stdout must not match (e.g. printed twice under MPI)
#   -DSTDERR_FORBID=regex    optional: stderr must not match
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "command: ${command}\nstatus: ${status}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT status STREQUAL EXPECT_STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}\n${report}")
endif()
foreach(stream stdout stderr)
  if(stream STREQUAL stdout)
    set(text "${out}")
    set(must "${STDOUT_MATCH}")
    set(never "${STDOUT_FORBID}")
  else()
    set(text "${err}")
    set(must "${STDERR_MATCH}")
    set(never "${STDERR_FORBID}")
  endif()
  if(must AND NOT text MATCHES "${must}")
    message(FATAL_ERROR "${stream} does not match '${must}'\n${report}")
  endif()
  if(never AND text MATCHES "${never}")
    message(FATAL_ERROR "${stream} matches the forbidden '${never}'\n${report}")
  endif()
endforeach()
