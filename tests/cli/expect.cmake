# cmake -DCOMMAND=<program;args...> -DEXIT=<code> -DEXPECT=<regex> [-DOUT=<folder to clear>] -P expect.cmake
# Runs COMMAND and fails unless it exits with EXIT and
#  - EXIT 0: stderr (warnings) followed by stdout matches EXPECT;
#  - otherwise: stderr is exactly one line "mowersim: error: <EXPECT>" and stdout is empty (the
#    command failed before doing any work and said why in one line, as docs/cli.md promises).
if(OUT)
  file(REMOVE_RECURSE ${OUT})
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL EXIT)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXIT}\nstdout: ${out}\nstderr: ${err}")
endif()
if(EXIT EQUAL 0)
  if(NOT "${err}${out}" MATCHES "${EXPECT}")
    message(FATAL_ERROR "output does not match '${EXPECT}'\nstdout: ${out}\nstderr: ${err}")
  endif()
else()
  if(NOT err MATCHES "^mowersim: error: ${EXPECT}[^\n]*\n$")
    message(FATAL_ERROR "stderr is not one line 'mowersim: error: ${EXPECT}...'\nstderr: ${err}")
  endif()
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "the failing command printed on stdout (did work before failing): ${out}")
  endif()
endif()
message(STATUS "exit ${rc} as expected: ${err}")
