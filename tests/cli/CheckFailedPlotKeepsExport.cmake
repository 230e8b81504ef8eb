# `stats --plots DIR --export FILE` where DIR cannot be made (a file is in its way): the plots
# fail with an error naming DIR, the JSON and the strands are still written, the exit status is 1.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DDIR=... -P CheckFailedPlotKeepsExport.cmake
set(blocker "${DIR}/plots_blocker")
file(REMOVE_RECURSE "${blocker}")
file(WRITE "${blocker}" "a file where the plots' folder should be")
set(json "${DIR}/failed_plot.json")
set(strands "${DIR}/failed_plot.hair")
file(REMOVE "${json}" "${strands}")
execute_process(COMMAND "${CLI}" stats --mesh "${MESH}" --style "${STYLE}" --json "${json}"
    --plots "${blocker}/plots" --export "${strands}" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 1)
  message(FATAL_ERROR "expected exit status 1, got ${status}: ${err}")
endif()
if(NOT err MATCHES "plots_blocker")
  message(FATAL_ERROR "the error does not name the plots' folder: ${err}")
endif()
foreach(file "${json}" "${strands}")
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "${file} was not written after the failed plot")
  endif()
endforeach()
file(SIZE "${strands}" size)
if(size LESS 1000)
  message(FATAL_ERROR "${strands} is ${size} bytes")
endif()
