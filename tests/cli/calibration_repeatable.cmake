# cmake -DMOWERSIM=<mowersim> -DSYSTEM=<system.ssd> -DTARGETS=<csv> -DOUT=<folder> -P calibration_repeatable.cmake
# Calibrates the tire stiffness (one value for the four tires) of the example to a target heave twice,
# from the same first guess: the fit must be exact (one equation, one unknown: rms log
# error below 1e-6) and the two calibrated .ssv files byte-for-byte the same.
file(REMOVE_RECURSE ${OUT})
foreach(run a b)
  execute_process(COMMAND ${MOWERSIM} calibrate ${SYSTEM} --targets ${TARGETS}
                          --parameters tire_*.radial_stiffness=100000
                          --fmax 20 --out ${OUT}/${run}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mowersim calibrate failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a/calibrated.ssv ${OUT}/b/calibrated.ssv RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "calibrated.ssv differs between two identical calibrations")
endif()
file(READ ${OUT}/a/calibration.json json)
string(JSON rms GET "${json}" rms_log_error)
if(rms GREATER 1e-6)
  message(FATAL_ERROR "the fit is not exact: rms log error ${rms}")
endif()
message(STATUS "calibration repeatable, rms log error ${rms}")
