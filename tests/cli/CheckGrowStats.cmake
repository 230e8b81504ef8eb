# Grows a style with follicle-cli and checks the statistics it reports against each other:
# the strand count matches the count the maps ask for (Poisson tolerance), no node penetrates
# the bounding volume, and every strand has the style's node count.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DOUT=stats.json -DNODES=16 [-DEXTRA=arg;arg...]
#     -P CheckGrowStats.cmake
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --stats "${OUT}" --quiet
    ${EXTRA}
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
file(READ "${OUT}" json)
string(JSON strands GET "${json}" strands)
string(JSON nodes GET "${json}" nodes)
string(JSON expected GET "${json}" expected_strands)
string(JSON penetrating GET "${json}" penetrating_nodes)
string(JSON lengthMin GET "${json}" length min)
string(JSON lengthMax GET "${json}" length max)
message(STATUS "strands ${strands} (expected ${expected}), nodes ${nodes}, penetrating ${penetrating}")
if(strands LESS 10000)
  message(FATAL_ERROR "the default style should grow a full beard, got ${strands} strands")
endif()
math(EXPR perStrand "${nodes} / ${strands}")
math(EXPR remainder "${nodes} % ${strands}")
if(NOT perStrand EQUAL NODES OR NOT remainder EQUAL 0)
  message(FATAL_ERROR "expected ${NODES} nodes per strand, got ${nodes} nodes for ${strands} strands")
endif()
# |strands - expected| <= 5 sqrt(expected); CMake's math is integer, so compare squares.
string(REGEX REPLACE "\\..*" "" expectedInt "${expected}")
math(EXPR diff "${strands} - ${expectedInt}")
if(diff LESS 0)
  math(EXPR diff "-${diff}")
endif()
math(EXPR lhs "${diff} * ${diff}")
math(EXPR rhs "25 * ${expectedInt} + 25")
if(lhs GREATER rhs)
  message(FATAL_ERROR "strand count ${strands} is not within 5 sigma of the expected ${expected}")
endif()
if(NOT penetrating EQUAL 0)
  message(FATAL_ERROR "${penetrating} nodes penetrate the surface or the bounding volume")
endif()
if(lengthMin LESS_EQUAL 0 OR lengthMax LESS lengthMin)
  message(FATAL_ERROR "implausible lengths ${lengthMin}..${lengthMax}")
endif()
