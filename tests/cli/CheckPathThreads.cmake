# The path tracer's image does not depend on the thread count: `grow --render --renderer path`
# on 1 and on 2 threads must write the same PNG, byte for byte; another --sampler-seed must not.
# Expects CLI, STYLE and OUT (a folder).
file(MAKE_DIRECTORY "${OUT}")
foreach(run IN ITEMS "1;1" "2;1" "2;7")
  list(GET run 0 threads)
  list(GET run 1 seed)
  execute_process(COMMAND "${CLI}" grow --surface sphere --style "${STYLE}" --renderer path
      --spp 2 --size 64x64 --threads ${threads} --sampler-seed ${seed}
      --render "${OUT}/t${threads}_s${seed}.png" --quiet
    RESULT_VARIABLE result)
  if(NOT result STREQUAL "0")
    message(FATAL_ERROR "follicle-cli failed (${result}) on ${threads} threads")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/t1_s1.png" "${OUT}/t2_s1.png"
  RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "1 and 2 threads gave different images")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/t2_s1.png" "${OUT}/t2_s7.png"
  RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "sampler seeds 1 and 7 gave the same image")
endif()
