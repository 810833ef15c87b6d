# cmake -DMOWERSIM=<mowersim> -DSYSTEM=<system.ssd> -DOUT=<folder> -P analyze_progress.cmake
# Starts analyze with a transient far longer than the time it is given (10000 s of simulated time,
# about 12 minutes of strong coupling on an idle machine) and stops it after 12 s: the statics and
# the modes must already be on stdout and in summary.txt, marked as not complete (they take
# under 1 s, also in the sanitizer build; 12 s leaves room for a loaded machine).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${MOWERSIM} analyze ${SYSTEM} --out ${OUT} --stop-time 10000 --coupling strong
                TIMEOUT 12 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc MATCHES "timeout")
  message(FATAL_ERROR "analyze was to be stopped during the transient, but ended (${rc}): ${err}")
endif()
foreach(part "Static equilibrium \\([0-9]+ Newton iterations" "Modes at the static equilibrium:\n +mode +frequency_Hz")
  if(NOT out MATCHES "${part}")
    message(FATAL_ERROR "stdout lacks '${part}' after 12 s:\n${out}\n${err}")
  endif()
endforeach()
file(READ ${OUT}/summary.txt summary)
foreach(part "Static equilibrium" "Modes at the static equilibrium" "Transient: running")
  if(NOT summary MATCHES "${part}")
    message(FATAL_ERROR "summary.txt lacks '${part}' during the transient:\n${summary}")
  endif()
endforeach()
message(STATUS "statics and modes printed and in summary.txt while the transient ran")
