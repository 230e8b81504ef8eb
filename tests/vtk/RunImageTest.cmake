# Runs one image test (see FollicleImageTest.cmake): the command, then the comparison. Expects
# TEST_NAME, TEST_COMMAND, OUTPUT, OUTPUT_DIR, BASELINE, THRESHOLD and COMPARE to be set by the
# generated script that includes this file. Any failure ends in FATAL_ERROR: cmake -P exits
# non-zero and ctest reports the test as failed.
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
# A stale image from an earlier run must not let a broken command pass.
file(REMOVE "${OUTPUT}")

execute_process(COMMAND ${TEST_COMMAND} RESULT_VARIABLE result)
if(NOT result STREQUAL "0")
  list(JOIN TEST_COMMAND " " command_line)
  message(FATAL_ERROR "${TEST_NAME}: the command failed (${result}): ${command_line}")
endif()
if(NOT EXISTS "${OUTPUT}")
  message(FATAL_ERROR "${TEST_NAME}: the command succeeded but wrote no image at ${OUTPUT}")
endif()

execute_process(COMMAND "${COMPARE}" "${OUTPUT}" "${BASELINE}" "${THRESHOLD}" "${OUTPUT_DIR}"
  RESULT_VARIABLE result)
if(NOT result STREQUAL "0")
  message(FATAL_ERROR "${TEST_NAME}: the image does not match ${BASELINE} (${result})")
endif()
