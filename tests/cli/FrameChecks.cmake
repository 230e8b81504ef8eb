# What the frame checks (CheckGrowFrames, CheckBlendShapes, CheckUsdaFrames) share.

# frame_number(I OUT): I with four digits, as strands_%04d names it.
function(frame_number i out)
  string(LENGTH "000${i}" length)
  math(EXPR start "${length} - 4")
  string(SUBSTRING "000${i}" ${start} 4 number)
  set(${out} ${number} PARENT_SCOPE)
endfunction()

# check_frame_statistics(FILE I COUNT_VAR): frame I's `--stats` FILE has as many strands as frame
# 0 (COUNT_VAR names the caller's variable for frame 0's count, set here on frame 0) and no node
# inside its surface or the volume (the exact inside test of the statistics).
function(check_frame_statistics file i count_var)
  file(READ "${file}" json)
  string(JSON strands GET "${json}" strands)
  string(JSON inside GET "${json}" penetrating_nodes)
  if("${${count_var}}" STREQUAL "")
    set(${count_var} ${strands} PARENT_SCOPE)
  elseif(NOT strands EQUAL ${${count_var}})
    message(FATAL_ERROR "frame ${i} has ${strands} strands, frame 0 ${${count_var}}")
  endif()
  if(NOT inside EQUAL 0)
    message(FATAL_ERROR "frame ${i}: ${inside} nodes inside its surface or the volume")
  endif()
endfunction()
