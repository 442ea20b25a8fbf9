# What the package checks run with `cmake -P` share (tests/consumer/run.cmake, python/pip_install.cmake).

# run(command...): runs it; a failure stops the check with its output. Sets `out` to its stdout.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${stdout}\n${stderr}")
  endif()
  set(out "${stdout}" PARENT_SCOPE)
endfunction()

# The command's floating-point trace of the default MARIONET-CRANE slice: its arc and end-point
# counts in `arcs` and `ends`, what a check's own trace must find.
function(command_float_trace cli work)
  run(${cli} -q trace marionet-crane --float -o ${work}/float.json)
  file(READ ${work}/float.json doc)
  string(JSON n LENGTH "${doc}" arcs)
  string(JSON m LENGTH "${doc}" end_points)
  set(arcs ${n} PARENT_SCOPE)
  set(ends ${m} PARENT_SCOPE)
endfunction()
