# Computes automatic UVs (LSCM) for the head, saves them as OBJ, and grows a style with the
# explicit-UV mapping on the saved mesh: the UVs survive the file and hair grows on them.
#   cmake -DCLI=... -DMESH=... -DSTYLE=uv_style.json -DDIR=... -P CheckAutoUvGrowth.cmake
set(obj "${DIR}/head_lscm.obj")
file(REMOVE "${obj}")
execute_process(COMMAND "${CLI}" distortion --mesh "${MESH}" --mapping lscm --save-mesh "${obj}"
    --report "${DIR}/head_lscm.json" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli distortion failed (${status}): ${err}")
endif()
file(STRINGS "${obj}" vt REGEX "^vt ")
list(LENGTH vt uvs)
if(uvs LESS 1000)
  message(FATAL_ERROR "${obj} has ${uvs} texture coordinates")
endif()
execute_process(COMMAND "${CLI}" grow --mesh "${obj}" --style "${STYLE}" --stats "${DIR}/head_lscm_stats.json" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli grow on the saved UVs failed (${status}): ${err}")
endif()
file(READ "${DIR}/head_lscm_stats.json" json)
string(JSON strands GET "${json}" strands)
string(JSON expected GET "${json}" expected_strands)
message(STATUS "${uvs} UVs; grew ${strands} strands (expected ${expected})")
if(strands LESS 1000)
  message(FATAL_ERROR "only ${strands} strands grew on the automatic UVs")
endif()
