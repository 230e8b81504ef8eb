# The bad-input catalogue (README.md here) through follicle-cli: each refused input gives exit
# status 1 and one line on stderr naming the file and the problem, never a signal; each
# accepted one grows. The library side of the same files is tests/unit/io/test_bad_inputs.cpp.
set(CLI $<TARGET_FILE:follicle-cli>)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR})
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/ExpectExit.cmake)
set(NO_HAIR ${BAD}/styles/minimal_defaults.json)
set(UNIFORM ${BAD}/maps/uniform/style.json)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# refused(NAME FILE REGEX ARGS...): exit 1, one line naming FILE and matching REGEX.
function(refused name file regex)
  add_test(NAME bad_input.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_STDERR=${regex}" "-DEXPECT_FILE=${file}"
      -P ${EXPECT} -- ${CLI} grow ${ARGN})
  set_tests_properties(bad_input.${name} PROPERTIES LABELS "cli;bad_input")
endfunction()
# accepted(NAME REGEX ARGS...): exit 0, stderr matching REGEX (the progress and warnings).
function(accepted name regex)
  add_test(NAME bad_input.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDERR=${regex}"
      -P ${EXPECT} -- ${CLI} grow ${ARGN})
  set_tests_properties(bad_input.${name} PROPERTIES LABELS "cli;bad_input")
endfunction()

# Images, as the maps of a style: refused naming the style and the map.
foreach(case truncated_png corrupt_png empty_png not_an_image huge_header implausible_size
    one_channel two_channels)
  refused(map_${case} ${BAD}/maps/${case}/style.json "maps\\.placement: .*placement\\.png"
    --surface sphere --style ${BAD}/maps/${case}/style.json)
endforeach()
refused(map_truncated_exr ${BAD}/maps/truncated_exr/style.json "maps\\.colour: .*colour\\.exr"
  --surface sphere --style ${BAD}/maps/truncated_exr/style.json)
refused(map_nan_tif ${BAD}/maps/nan_tif/style.json "maps\\.comb: .*non-finite value"
  --surface sphere --style ${BAD}/maps/nan_tif/style.json)
set_tests_properties(bad_input.map_huge_header PROPERTIES
  PASS_REGULAR_EXPRESSION "claims 100000x100000 pixels; the limit is 16384 per side")
accepted(map_16bit_float_mixed_sizes "grew [1-9][0-9]* strands"
  --surface sphere --style ${BAD}/maps/mixed_depths_and_sizes/style.json)

# Meshes.
set(meshes ${BAD}/meshes)
refused(mesh_empty ${meshes}/empty.off "line 1: empty file" --mesh ${meshes}/empty.off --style ${NO_HAIR})
refused(mesh_no_faces ${meshes}/no_faces.off "no (faces|vertices)" --mesh ${meshes}/no_faces.off --style ${NO_HAIR})
refused(mesh_truncated ${meshes}/truncated.off "end of file at face 0" --mesh ${meshes}/truncated.off --style ${NO_HAIR})
refused(mesh_nan ${meshes}/nan.off "non-finite value 'nan'" --mesh ${meshes}/nan.off --style ${NO_HAIR})
refused(mesh_inf ${meshes}/inf.off "non-finite value 'inf'" --mesh ${meshes}/inf.off --style ${NO_HAIR})
refused(mesh_float_overflow ${meshes}/float_overflow.off "not finite|non-finite" --mesh ${meshes}/float_overflow.off --style ${NO_HAIR})
refused(mesh_index_out_of_range ${meshes}/index_out_of_range.off "vertex 7" --mesh ${meshes}/index_out_of_range.off --style ${NO_HAIR})
refused(mesh_negative_index ${meshes}/negative_index.off "vertex index -1" --mesh ${meshes}/negative_index.off --style ${NO_HAIR})
refused(mesh_two_corner_face ${meshes}/two_corner_face.off "at least 3 needed" --mesh ${meshes}/two_corner_face.off --style ${NO_HAIR})
refused(mesh_huge_counts ${meshes}/huge_counts.off "announces 99999999 vertices" --mesh ${meshes}/huge_counts.off --style ${NO_HAIR})
refused(mesh_all_degenerate ${meshes}/all_degenerate.off "all 2 are degenerate" --mesh ${meshes}/all_degenerate.off --style ${NO_HAIR})
refused(mesh_truncated_ply ${meshes}/truncated.ply "ends inside" --mesh ${meshes}/truncated.ply --style ${NO_HAIR})
refused(mesh_bad_number_obj ${meshes}/bad_number.obj "line 2" --mesh ${meshes}/bad_number.obj --style ${NO_HAIR})
refused(mesh_unknown_format ${meshes}/unknown_extension.xyz "unknown mesh format" --mesh ${meshes}/unknown_extension.xyz --style ${NO_HAIR})
accepted(mesh_quads_and_degenerate "warning: dropped 1 degenerate face.*grew [1-9][0-9]* strands"
  --mesh ${meshes}/quads_and_degenerate.off --style ${UNIFORM})
accepted(mesh_non_manifold_components_open "warning: the mesh is not manifold.*grew [1-9][0-9]* strands"
  --mesh ${meshes}/non_manifold_components_open.off --style ${UNIFORM})

# Styles.
set(styles ${BAD}/styles)
foreach(case invalid_json empty not_an_object no_version future_version wrong_type_string
    wrong_type_fraction wrong_vector_size wrong_type_maps negative_length huge_density
    huge_segments zero_stiffness float_overflow missing_map escaping_map absolute_map
    duplicate_key deep_nesting)
  refused(style_${case} ${styles}/${case}.json "." --surface sphere --style ${styles}/${case}.json)
endforeach()
set_tests_properties(bad_input.style_future_version PROPERTIES
  PASS_REGULAR_EXPRESSION "written by a newer Follicle \\(version 2\\)")
set_tests_properties(bad_input.style_escaping_map PROPERTIES
  PASS_REGULAR_EXPRESSION "leaves the style's folder")
set_tests_properties(bad_input.style_huge_density PROPERTIES
  PASS_REGULAR_EXPRESSION "growth\\.max_density: number 1e39 is out of range")
refused(style_missing_file ${styles}/no_such_style.json "no such file"
  --surface sphere --style ${styles}/no_such_style.json)
accepted(style_minimal_defaults "grew 0 strands" --surface sphere --style ${NO_HAIR})
# Atlases: the style's atlas mesh broken, without uvs, bad parameters; made for another surface.
refused(style_atlas_corrupt ${styles}/atlas_corrupt/style.json
  "mapping\\.atlas\\.file: .*atlas\\.off: line 5" --surface sphere --style ${styles}/atlas_corrupt/style.json)
refused(style_atlas_without_uvs ${styles}/atlas_without_uvs/style.json "has no texture coordinates"
  --surface sphere --style ${styles}/atlas_without_uvs/style.json)
refused(style_atlas_bad_gutter ${styles}/atlas_bad_gutter.json "mapping\\.atlas\\.gutter: 0 is outside"
  --surface sphere --style ${styles}/atlas_bad_gutter.json)
accepted(style_atlas_other_surface
  "warning: .*its atlas \\(atlas\\.off\\) was made for another surface.*grew [1-9][0-9]* strands"
  --surface sphere --style ${BAD}/maps/atlas_other_surface/style.json)

# Limits: more strands than --max-strands are thinned with a warning (even with --quiet);
# a growth that cannot fit in memory is refused before anything is grown.
accepted(limit_strand_cap "warning: .*cap of 100 per style"
  --surface sphere --style ${UNIFORM} --max-strands 100 --quiet)
refused(limit_memory ${UNIFORM} "needs about .* GiB.*the growth memory limit is 0\\.0 GiB"
  --surface sphere --style ${UNIFORM} --max-memory 0.00001 --quiet)

# The same strands on 1 and 3 threads and on a second run, byte for byte in the VTP file.
add_test(NAME bad_input.reproducible_runs
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DSTYLE=${UNIFORM} -DOUT=${OUT}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareRuns.cmake)
set_tests_properties(bad_input.reproducible_runs PROPERTIES LABELS "cli;bad_input")
