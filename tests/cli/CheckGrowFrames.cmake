# Grows a style on the talking head's frames (issue 20) and checks what each frame wrote: one
# strand file and one statistics file a frame, the same strand count in every frame, no node
# inside that frame's head (the exact inside test of `--stats`), a .pvd index naming the .vtp
# frames, and frame 0 (the rest pose) bit for bit the static grow of the same style.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DFRAMES=dir -DOUT=dir -DCOUNT=N -P CheckGrowFrames.cmake
include(${CMAKE_CURRENT_LIST_DIR}/FrameChecks.cmake)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}"
    --frames "${FRAMES}/frame_*.off" --out "${OUT}/strands_%04d.vtp" --stats "${OUT}/stats_%04d.json"
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
string(REGEX MATCHALL "frame [0-9]+/${COUNT} " progress "${err}")
list(LENGTH progress reported)
if(NOT reported EQUAL COUNT)
  message(FATAL_ERROR "expected progress for ${COUNT} frames on stderr, got: ${err}")
endif()
file(READ "${OUT}/strands.pvd" pvd)
set(first "")
math(EXPR last "${COUNT} - 1")
foreach(i RANGE 0 ${last})
  frame_number(${i} number)
  if(NOT EXISTS "${OUT}/strands_${number}.vtp")
    message(FATAL_ERROR "frame ${i}: no strands_${number}.vtp")
  endif()
  if(NOT pvd MATCHES "timestep=\"${i}\"[^>]*file=\"strands_${number}.vtp\"")
    message(FATAL_ERROR "the .pvd does not index frame ${i}: ${pvd}")
  endif()
  check_frame_statistics("${OUT}/stats_${number}.json" ${i} first)
endforeach()
# The rest frame is the static grow.
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --out "${OUT}/static.hair" RESULT_VARIABLE s1)
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --frames "${FRAMES}/frame_0000.off" --out "${OUT}/rest.hair" RESULT_VARIABLE s2)
if(NOT s1 EQUAL 0 OR NOT s2 EQUAL 0)
  message(FATAL_ERROR "growing the rest frame failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/static.hair" "${OUT}/rest.hair"
  RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the rest frame's strands differ from the static grow's")
endif()
message(STATUS "${COUNT} frames of ${first} strands, none inside; the rest frame is the static grow")
