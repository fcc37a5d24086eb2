# Installs the build tree into a scratch prefix, builds examples/embed with
# find_package(HapticEngine), and runs it on the installed flat-wall scene.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
run_step(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
run_step(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/embed" -B "${WORK_DIR}/build"
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build "${WORK_DIR}/build" -j2)
run_step("${WORK_DIR}/build/embed" "${prefix}/share/haptic/scenes/flat_wall.json" 1500 damping)
message(STATUS "${step_output}")
# The constant 1 N push settles on the 0.8 N/mm floor: ~1.25 mm, ~1 N.
if(NOT step_output MATCHES "penetration: last 1\\.2[0-9]+ mm")
  message(FATAL_ERROR "unexpected penetration in:\n${step_output}")
endif()
if(NOT step_output MATCHES "force: last (0\\.9[0-9]+|1\\.0[0-9]+) N")
  message(FATAL_ERROR "unexpected force in:\n${step_output}")
endif()
# The swap halfway went through the servo channel.
if(NOT step_output MATCHES "with damping")
  message(FATAL_ERROR "the stabilizer was not swapped to damping:\n${step_output}")
endif()
