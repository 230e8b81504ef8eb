# Grows a style, exports the strands (FORMAT: vtp or hair), reads them back with `stats
# --strands` and checks that the counts and the length summary survive.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DDIR=... -DFORMAT=hair -P CheckStrandRoundTrip.cmake
set(strands "${DIR}/roundtrip.${FORMAT}")
execute_process(COMMAND "${CLI}" stats --mesh "${MESH}" --style "${STYLE}" --json "${DIR}/grown_${FORMAT}.json"
    --csv "${DIR}/grown_${FORMAT}.csv" --export "${strands}" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli stats (grow) failed (${status}): ${err}")
endif()
execute_process(COMMAND "${CLI}" stats --strands "${strands}" --json "${DIR}/read_${FORMAT}.json" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli stats (read) failed (${status}): ${err}")
endif()
file(READ "${DIR}/grown_${FORMAT}.json" grown)
file(READ "${DIR}/read_${FORMAT}.json" read)
foreach(key strands nodes)
  string(JSON a GET "${grown}" ${key})
  string(JSON b GET "${read}" ${key})
  if(NOT a EQUAL b OR a EQUAL 0)
    message(FATAL_ERROR "${key}: grown ${a}, read back ${b}")
  endif()
endforeach()
string(JSON a GET "${grown}" curvature histogram)
string(JSON b GET "${read}" curvature histogram)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "curvature histogram changed: ${a} vs ${b}")
endif()
file(STRINGS "${DIR}/grown_${FORMAT}.csv" rows REGEX "^density,rmse_relative,")
if(NOT rows)
  message(FATAL_ERROR "the CSV has no density RMSE row")
endif()
