# Grows a style on a blend-shape animation of the head (issue 20): two of the talking head's
# frames as shapes (the jaw open, the head turned), four frames of weights. Checks that each
# frame wrote its strands and statistics, the same strand count in each, no node inside that
# frame's surface (the exact inside test of `--stats`), the frame of zero weights equal to the
# static grow bit for bit, and a weighted frame unlike it. Then the same shapes as displacement
# arrays (follicle-make-talking-head's shapes.vtp): the same strands, frame by frame, bit for bit.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DFRAMES=dir -DOUT=dir -P CheckBlendShapes.cmake
include(${CMAKE_CURRENT_LIST_DIR}/FrameChecks.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(WRITE "${OUT}/blend.json" "{ \"rest\": \"${MESH}\",
  \"shapes\": { \"jaw\": \"${FRAMES}/frame_0001.off\", \"turn\": \"${FRAMES}/frame_0004.off\" },
  \"frames\": [ {}, { \"jaw\": 1 }, { \"jaw\": 0.5, \"turn\": 0.5 }, { \"turn\": 1.0 } ] }\n")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}"
    --frames "${OUT}/blend.json" --out "${OUT}/strands_%04d.hair" --stats "${OUT}/stats_%04d.json"
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
string(REGEX MATCHALL "frame [0-9]/4 \\(blend.json frame [0-9]\\)" progress "${err}")
list(LENGTH progress reported)
if(NOT reported EQUAL 4)
  message(FATAL_ERROR "expected progress for 4 blended frames on stderr, got: ${err}")
endif()
set(first "")
foreach(i RANGE 0 3)
  check_frame_statistics("${OUT}/stats_000${i}.json" ${i} first)
endforeach()
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --out "${OUT}/static.hair" RESULT_VARIABLE s1)
if(NOT s1 EQUAL 0)
  message(FATAL_ERROR "the static grow failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/static.hair"
  "${OUT}/strands_0000.hair" RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the frame of zero weights differs from the static grow")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/static.hair"
  "${OUT}/strands_0002.hair" RESULT_VARIABLE moved)
if(moved EQUAL 0)
  message(FATAL_ERROR "the blended frame is the rest pose: the shapes did nothing")
endif()
file(WRITE "${OUT}/arrays.json" "{ \"rest\": \"${MESH}\",
  \"shapes\": { \"jaw\": { \"displacement\": \"frame_0001\", \"file\": \"${FRAMES}/shapes.vtp\" },
    \"turn\": { \"displacement\": \"frame_0004\", \"file\": \"${FRAMES}/shapes.vtp\" } },
  \"frames\": [ {}, { \"jaw\": 1 }, { \"jaw\": 0.5, \"turn\": 0.5 }, { \"turn\": 1.0 } ] }\n")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --frames "${OUT}/arrays.json" --out "${OUT}/arrays_%04d.hair"
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed on the displacement arrays (${status}): ${err}")
endif()
foreach(i RANGE 0 3)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/strands_000${i}.hair"
    "${OUT}/arrays_000${i}.hair" RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "frame ${i}: the displacement arrays grew other strands than the targets")
  endif()
endforeach()
message(STATUS "4 blended frames of ${first} strands, none inside; zero weights give the static grow; displacement arrays give the targets' strands")
