# doc/DISTORTION.md's per-area density row, reproduced from the checked-in style
# data/styles/bunny-per-area (follicle-make-styles): `follicle-cli grow` of it on the bunny grows
# the strand count the doc states, within the stochastic slack of the doc's own method
# (distortion --compare's uniformFurDensity). Each (texel, face) draws floor(e) + Bernoulli(e -
# floor(e)) strands, whose variance is at most e; so the total's standard deviation is at most
# sqrt(N): the count must lie within 3 sqrt(N) of the doc's (the same seed gives the same count).
# The doc's RMSE (three decimals) is checked too.
#   cmake -DCLI=... -DMESH=bunny00.off -DSTYLE=... -DDOC=doc/DISTORTION.md -DOUT=stats.json
#     -P CheckDensityRow.cmake
file(READ "${DOC}" doc)
if(NOT doc MATCHES "\n\\| per_area \\(cylindrical\\) \\| ([0-9]+) \\| ([0-9]+) \\| ([0-9.]+) \\|")
  message(FATAL_ERROR "${DOC} has no per_area (cylindrical) density row")
endif()
set(documented ${CMAKE_MATCH_1})
set(documentedRmse ${CMAKE_MATCH_3})
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --stats "${OUT}" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
file(READ "${OUT}" json)
string(JSON strands GET "${json}" strands)
string(JSON mode GET "${json}" density mode)
string(JSON rmse GET "${json}" density rmse_relative)
message(STATUS "grew ${strands} strands (${mode}), RMSE ${rmse}; the doc: ${documented}, ${documentedRmse}")
if(NOT mode STREQUAL "per_area")
  message(FATAL_ERROR "the style grows in ${mode} mode, not per_area")
endif()
math(EXPR diff "${strands} - ${documented}")
if(diff LESS 0)
  math(EXPR diff "-${diff}")
endif()
math(EXPR lhs "${diff} * ${diff}")
math(EXPR rhs "9 * ${documented}")
if(lhs GREATER rhs)
  message(FATAL_ERROR "${strands} strands, not within 3 sqrt(N) of the documented ${documented}")
endif()
# The RMSE to the doc's three decimals: 0.0395 <= rmse < 0.0405 for 0.040.
string(REGEX MATCH "^0\\.([0-9][0-9][0-9][0-9])" digits "${rmse}")
if(NOT digits)
  message(FATAL_ERROR "RMSE ${rmse} is not a number below 1")
endif()
math(EXPR tenThousandths "1${CMAKE_MATCH_1} - 10000")
string(REGEX REPLACE "^0\\." "" docDigits "${documentedRmse}")
math(EXPR low "1${docDigits} * 10 - 10005")
math(EXPR high "1${docDigits} * 10 - 9995")
if(tenThousandths LESS low OR tenThousandths GREATER high)
  message(FATAL_ERROR "RMSE ${rmse} does not round to the documented ${documentedRmse}")
endif()
