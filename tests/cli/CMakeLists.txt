# Command-line tests: follicle-cli on the real head, and its answers to bad input.
set(CLI $<TARGET_FILE:follicle-cli>)
set(HEAD ${FOLLICLE_MESH_DIR}/head.off)
set(DEFAULT_STYLE ${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json)
set(TMP ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME cli.grow_head_default_style
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${DEFAULT_STYLE}
    -DOUT=${TMP}/head_default_stats.json -DNODES=16 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowStats.cmake)

# expect_exit(NAME STATUS STDERR_REGEX ARGS...)
function(expect_exit name status regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=${status} "-DEXPECT_STDERR=${regex}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake -- ${CLI} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

file(WRITE ${TMP}/not_a_mesh.off "OFF\n3 1 0\n0 0 0\n1 0 0\n")
file(WRITE ${TMP}/nan_mesh.off "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")
file(WRITE ${TMP}/bad_index.off "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
file(WRITE ${TMP}/broken.json "{ \"follicle_style\": 1, \"growth\": { \"max_length\": }")
file(WRITE ${TMP}/future.json "{ \"follicle_style\": 99 }")

expect_exit(missing_mesh 1 "no_such_mesh\\.off" grow --mesh ${TMP}/no_such_mesh.off --style ${DEFAULT_STYLE})
expect_exit(truncated_mesh 1 "not_a_mesh\\.off" grow --mesh ${TMP}/not_a_mesh.off --style ${DEFAULT_STYLE})
expect_exit(nan_mesh 1 "nan_mesh\\.off.*(finite|NaN|nan)" grow --mesh ${TMP}/nan_mesh.off --style ${DEFAULT_STYLE})
expect_exit(index_out_of_range 1 "bad_index\\.off.*vertex 7" grow --mesh ${TMP}/bad_index.off --style ${DEFAULT_STYLE})
expect_exit(invalid_style_json 1 "broken\\.json" grow --mesh ${HEAD} --style ${TMP}/broken.json)
expect_exit(future_style_version 1 "future\\.json.*newer" grow --mesh ${HEAD} --style ${TMP}/future.json)
expect_exit(unknown_surface 1 "sphere" grow --surface teapot --style ${DEFAULT_STYLE})
expect_exit(unknown_option 2 "--frobnicate" grow --frobnicate)
expect_exit(missing_style 2 "--style" grow --mesh ${HEAD})
expect_exit(bad_threads 2 "--threads" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --threads many)
expect_exit(bad_shading 2 "--shading" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --shading phong)
expect_exit(unknown_command 2 "unknown command" braid)

# Styles that lie: a corrupt map, a map outside the style's folder, a map that is not there.
file(MAKE_DIRECTORY ${TMP}/corrupt_map)
file(WRITE ${TMP}/corrupt_map/placement.png "PNG? this is not an image")
file(WRITE ${TMP}/corrupt_map/style.json
  "{ \"follicle_style\": 1, \"maps\": { \"placement\": \"placement.png\" } }")
file(WRITE ${TMP}/escaping.json
  "{ \"follicle_style\": 1, \"maps\": { \"placement\": \"../../etc/passwd.png\" } }")
file(WRITE ${TMP}/missing_map.json
  "{ \"follicle_style\": 1, \"maps\": { \"colour\": \"nowhere.png\" } }")
expect_exit(corrupt_map 1 "placement\\.png" grow --mesh ${HEAD} --style ${TMP}/corrupt_map/style.json)
expect_exit(map_escapes_style_folder 1 "escaping\\.json" grow --mesh ${HEAD} --style ${TMP}/escaping.json)
expect_exit(missing_map 1 "nowhere\\.png" grow --mesh ${HEAD} --style ${TMP}/missing_map.json)
expect_exit(unwritable_output 1 "no_such_dir" grow --mesh ${HEAD} --style ${DEFAULT_STYLE}
  --stats ${TMP}/no_such_dir/stats.json --quiet)

# The default groom on the default head, rendered, against its baseline.
follicle_add_image_test(NAME cli_head_full_beard
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --render @OUTPUT@ --size 400x400
    --quiet
  THRESHOLD 0.15 LABELS cli)
