# Runs `cubsim COMMAND FILE` and passes when it exits non-zero (not by a signal) and prints the
# message that the file's first line promises: <!-- expect: ... -->.
# Usage: cmake -DCUBSIM=... -DCOMMAND=check|describe -DFILE=... -P expect_failure.cmake
file(STRINGS "${FILE}" first_line LIMIT_COUNT 1)
if(NOT first_line MATCHES "<!-- expect: (.*) -->")
  message(FATAL_ERROR "${FILE}: line 1 must be <!-- expect: MESSAGE -->")
endif()
set(expected "${CMAKE_MATCH_1}")
execute_process(COMMAND "${CUBSIM}" ${COMMAND} "${FILE}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")
if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "cubsim ${COMMAND} crashed (${status}) on ${FILE}:\n${output}")
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "cubsim ${COMMAND} exited 0 on broken file ${FILE}:\n${output}")
endif()
string(FIND "${output}" "${expected}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "expected: ${expected}\nactual (exit ${status}):\n${output}")
endif()
