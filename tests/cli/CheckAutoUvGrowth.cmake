# Computes automatic UVs (LSCM, or MAPPING: arap, atlas) for the head, saves them as OBJ, and
# grows a style with the explicit-UV mapping on the saved mesh: the UVs survive the file and hair
# grows on them.
#   cmake -DCLI=... -DMESH=... -DSTYLE=uv_style.json -DDIR=... [-DMAPPING=atlas]
#     -P CheckAutoUvGrowth.cmake
if(NOT MAPPING)
  set(MAPPING lscm)
endif()
set(obj "${DIR}/head_${MAPPING}.obj")
file(REMOVE "${obj}")
execute_process(COMMAND "${CLI}" distortion --mesh "${MESH}" --mapping ${MAPPING} --save-mesh "${obj}"
    --report "${DIR}/head_${MAPPING}.json" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli distortion failed (${status}): ${err}")
endif()
file(STRINGS "${obj}" vt REGEX "^vt ")
list(LENGTH vt uvs)
if(uvs LESS 1000)
  message(FATAL_ERROR "${obj} has ${uvs} texture coordinates")
endif()
if(MAPPING STREQUAL "atlas")
  # The atlas's report: no folds, no overlaps.
  file(READ "${DIR}/head_${MAPPING}.json" report)
  string(JSON flipped GET "${report}" flipped_faces)
  string(JSON overlapping GET "${report}" overlapping_faces)
  if(NOT flipped EQUAL 0 OR NOT overlapping EQUAL 0)
    message(FATAL_ERROR "atlas: ${flipped} flipped and ${overlapping} overlapping faces")
  endif()
endif()
execute_process(COMMAND "${CLI}" grow --mesh "${obj}" --style "${STYLE}" --stats "${DIR}/head_${MAPPING}_stats.json" --quiet
  RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli grow on the saved UVs failed (${status}): ${err}")
endif()
file(READ "${DIR}/head_${MAPPING}_stats.json" json)
string(JSON strands GET "${json}" strands)
string(JSON expected GET "${json}" expected_strands)
message(STATUS "${uvs} UVs; grew ${strands} strands (expected ${expected})")
if(strands LESS 1000)
  message(FATAL_ERROR "only ${strands} strands grew on the automatic UVs")
endif()
