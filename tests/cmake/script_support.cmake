# Helpers the cmake -P test drivers share.

# Runs a command; a failure ends the test with its output. Its stdout is left in `out`.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Ends the test unless `text` contains `want`; `what` names the text in the message.
function(expect text want what)
  string(FIND "${text}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what} does not contain '${want}':\n${text}")
  endif()
endfunction()
