# A beard greying on the growth slider (issue 15's ageing map): renders at growth time 0, half the
# ageing time and the ageing time grow lighter, step by step, by ImageMagick's mean grey (a
# reader that is not ours). The image tests' metric tolerates shifts and small colour changes, so
# it alone could not tell half grey from grey.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DDIR=... -P CheckGreyingOverTime.cmake
include("${CMAKE_CURRENT_LIST_DIR}/MeanGrey.cmake")
set(previous "")
foreach(time 0 0.5 1)
  set(png "${DIR}/greying_${time}.png")
  file(REMOVE "${png}")
  execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --time ${time}
      --render "${png}" --view front --zoom 1.8 --size 200x200 --quiet
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "grow --time ${time} --render failed (${status}): ${err}")
  endif()
  follicle_mean_grey("${png}" mean)
  message(STATUS "time ${time}: mean grey ${mean} / 1000")
  if(NOT previous STREQUAL "")
    math(EXPR step "${mean} - ${previous}")
    if(step LESS 30)
      message(FATAL_ERROR "time ${time}: mean grey ${mean} is not lighter than ${previous} by 0.03")
    endif()
  endif()
  set(previous "${mean}")
endforeach()
