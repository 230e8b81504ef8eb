# Grows a clumped style with follicle-cli and checks what its statistics say of the clumps: many
# clumps, tips gathered closer than roots,
# no node inside the surface (the exact inside test).
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DOUT=stats.json -P CheckClumpStats.cmake
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --stats "${OUT}" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
file(READ "${OUT}" json)
string(JSON clumps GET "${json}" clumps)
string(JSON members GET "${json}" clump_members mean)
string(JSON root GET "${json}" clump_root_radius mean)
string(JSON tip GET "${json}" clump_tip_radius mean)
string(JSON penetrating GET "${json}" penetrating_nodes)
message(STATUS "clumps ${clumps}, members ${members}, radius root ${root} tip ${tip}")
if(clumps LESS 200)
  message(FATAL_ERROR "expected hundreds of clumps, got ${clumps}")
endif()
# if() compares numbers as doubles; the ratio itself is a unit test's (ShapeStatistics).
if(NOT tip LESS root)
  message(FATAL_ERROR "clump tips (${tip}) are not closer together than roots (${root})")
endif()
if(NOT penetrating EQUAL 0)
  message(FATAL_ERROR "${penetrating} nodes penetrate the surface")
endif()
