# Runs COMMAND with ARGS ('|'-separated) and checks its exit status and that its standard error
# contains EXPECT_STDERR: a test of what a user sees, not just "it failed somehow".
string(REPLACE "|" ";" arguments "${ARGS}")
execute_process(COMMAND ${COMMAND} ${arguments} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}\nstderr: ${err}")
endif()
string(FIND "${err}" "${EXPECT_STDERR}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "stderr does not contain '${EXPECT_STDERR}':\n${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "expected nothing on standard output, found:\n${out}")
endif()
