# `grow --out x.usda --units cm --up z`: the layer claims centimetres and Z up, and its widths
# are a share of the model's size (not a constant); without --units it makes no claim at all.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DDIR=... -P CheckGrowOutUnits.cmake
set(out "${DIR}/grow_units.usda")
file(REMOVE "${out}")
# --max-strands keeps the layer small enough to read here.
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --out "${out}"
    --units cm --up z --max-strands 2000 --quiet RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "grow --out failed (${status}): ${err}")
endif()
file(READ "${out}" text)
foreach(pattern "metersPerUnit = 0\\.01\n" "upAxis = \"Z\"" "float3\\[\\] extent = \\[" "texCoord2f\\[\\] primvars:st")
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "${out} lacks ${pattern}")
  endif()
endforeach()
string(REGEX MATCH "float\\[\\] widths = \\[([0-9.e-]+)" _ "${text}")
set(width "${CMAKE_MATCH_1}")
# head.off is about 17 units tall: 1/5000 of its diagonal is a few thousandths, not 0.01.
if(width STREQUAL "" OR width STREQUAL "0.01" OR width GREATER 0.01 OR NOT width GREATER 0.001)
  message(FATAL_ERROR "root width ${width}: not a share of the head's size")
endif()
set(plain "${DIR}/grow_no_units.usda")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --out "${plain}"
    --max-strands 2000 --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "grow --out failed (${status}): ${err}")
endif()
file(READ "${plain}" text LIMIT 4096)
if(text MATCHES "metersPerUnit")
  message(FATAL_ERROR "${plain} claims a unit it was never given")
endif()
if(NOT text MATCHES "upAxis = \"Y\"")
  message(FATAL_ERROR "${plain}: not Y up")
endif()
