# step(WHAT COMMAND...): runs COMMAND, stops the ctest script with its output unless it
# succeeds, and leaves its stdout in step_output. Shared by the -P test scripts.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
