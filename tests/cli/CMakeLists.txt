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
expect_exit(unknown_surface 2 "teapot.*sphere" grow --surface teapot --style ${DEFAULT_STYLE})
expect_exit(unknown_option 2 "--frobnicate" grow --frobnicate)
expect_exit(missing_style 2 "--style" grow --mesh ${HEAD})
expect_exit(bad_threads 2 "--threads" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --threads many)
expect_exit(bad_shading 2 "--shading" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --shading phong)
expect_exit(unknown_command 2 "unknown command" braid)
expect_exit(unknown_option_before_missing_style 2 "unknown option.*--frobnicate" grow --mesh ${HEAD} --frobnicate)
expect_exit(bad_size 2 "--size.*WxH" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --size 3x3)
expect_exit(bad_background 2 "--background" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --background 1,2)
expect_exit(iso_without_volume 2 "--iso.*--volume" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --iso 0.5)
expect_exit(bad_light_elevation 2 "--light-elevation" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --light-elevation 95)

# Every command has its own --help (exit 0, its options listed) and the tool a --version.
foreach(command grow render distortion stats iso)
  add_test(NAME cli.help_${command} COMMAND ${CLI} ${command} --help)
  set_tests_properties(cli.help_${command} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "follicle-cli ${command} \\[OPTIONS\\].*--quiet")
endforeach()
add_test(NAME cli.help_topic COMMAND ${CLI} help grow)
set_tests_properties(cli.help_topic PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "follicle-cli grow \\[OPTIONS\\].*--style")
# --max-density is an option of stats (it was listed in its help but refused before CLI11).
add_test(NAME cli.stats_max_density
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake --
    ${CLI} stats --surface sphere --style ${PROJECT_SOURCE_DIR}/data/styles/sphere-hair/style.json
    --max-density 0.5 --json ${TMP}/stats_max_density.json --quiet)
set_tests_properties(cli.stats_max_density PROPERTIES LABELS cli)
add_test(NAME cli.version COMMAND ${CLI} --version)
set_tests_properties(cli.version PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "^follicle-cli ${PROJECT_VERSION}\n$")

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

# The swept beard seen from the right (issue 12): surface collision keeps the combed strands out
# of the cheek, which is covered (without it a quarter of the nodes were inside the face and the
# cheek showed bald skin).
follicle_add_image_test(NAME cli_swept_beard_right
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/swept-beard/style.json
    --render @OUTPUT@ --view right --size 400x400 --quiet
  THRESHOLD 0.15 LABELS cli)

# Curly scalp hair (issue 15's curl map) seen from the right: helices with frizz around the
# stiff, lightly combed centre lines, lit; and its statistics: no node inside the head (the exact
# inside test) or the bounding volume, 61 nodes a strand.
follicle_add_image_test(NAME cli_curly_scalp_right
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/curly-scalp/style.json
    --render @OUTPUT@ --view right --size 400x400 --quiet
  THRESHOLD 0.15 LABELS cli)
add_test(NAME cli.grow_head_curly_scalp
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/curly-scalp/style.json
    -DOUT=${TMP}/head_curly_scalp_stats.json -DNODES=61 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowStats.cmake)
set_tests_properties(cli.grow_head_curly_scalp PROPERTIES LABELS cli)
# Clumped fur on the Stanford bunny (issue 15's clump map): pointed locks, each gathered to its
# clump's centre strand, lit; its statistics: hundreds of clumps, tips closer than roots, no node
# inside the bunny.
follicle_add_image_test(NAME cli_clumped_bunny_fur
  COMMAND follicle-cli grow --mesh ${FOLLICLE_MESH_DIR}/bunny00.off
    --style ${PROJECT_SOURCE_DIR}/data/styles/clumped-bunny-fur/style.json
    --render @OUTPUT@ --zoom 2.5 --shading kajiya-kay --size 400x400 --quiet
  THRESHOLD 0.15 LABELS cli)
add_test(NAME cli.grow_bunny_clumped_fur
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${FOLLICLE_MESH_DIR}/bunny00.off
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/clumped-bunny-fur/style.json
    -DOUT=${TMP}/bunny_clumped_stats.json -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckClumpStats.cmake)
set_tests_properties(cli.grow_bunny_clumped_fur PROPERTIES LABELS cli)
# The talking head (issue 20): frames of head.off made at test time by
# follicle-make-talking-head (the jaw opens and shuts, the head turns), grown from the same pores.
set(TALKING_HEAD ${TMP}/talking_head)
add_test(NAME cli.make_talking_head
  COMMAND follicle-make-talking-head ${HEAD} ${TALKING_HEAD} 6)
set_tests_properties(cli.make_talking_head PROPERTIES LABELS cli FIXTURES_SETUP talking_head)
add_test(NAME cli.grow_talking_head_frames
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json -DFRAMES=${TALKING_HEAD}
    -DOUT=${TMP}/talking_head_out -DCOUNT=6 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowFrames.cmake)
set_tests_properties(cli.grow_talking_head_frames PROPERTIES LABELS cli
  FIXTURES_REQUIRED talking_head)
add_test(NAME cli.grow_talking_head_pvd
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json -DFRAMES=${TALKING_HEAD}
    -DOUT=${TMP}/talking_head_pvd -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPvdFrames.cmake)
set_tests_properties(cli.grow_talking_head_pvd PROPERTIES LABELS cli FIXTURES_REQUIRED talking_head)
add_test(NAME cli.grow_blend_shapes
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json -DFRAMES=${TALKING_HEAD}
    -DOUT=${TMP}/blend_shapes -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBlendShapes.cmake)
set_tests_properties(cli.grow_blend_shapes PROPERTIES LABELS cli FIXTURES_REQUIRED talking_head)
# A blend shape of another topology, or a frame naming no shape: refused, naming the file.
file(WRITE ${TMP}/blend_other_topology.json "{ \"rest\": \"${HEAD}\",
  \"shapes\": { \"bunny\": \"${FOLLICLE_MESH_DIR}/bunny00.off\" }, \"frames\": [ {} ] }")
expect_exit(grow_blend_shape_of_another_topology 1 "bunny00.off .shape .bunny. of .*not the same topology"
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --frames ${TMP}/blend_other_topology.json --quiet)
file(WRITE ${TMP}/blend_unknown_shape.json "{ \"rest\": \"${HEAD}\", \"shapes\": {},
  \"frames\": [ { \"smile\": 1 } ] }")
expect_exit(grow_blend_unknown_shape 1 "blend_unknown_shape.json: frame 0: no shape .smile."
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --frames ${TMP}/blend_unknown_shape.json --quiet)
add_test(NAME cli.grow_talking_head_usda_time_samples
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/eyebrows/style.json -DFRAMES=${TALKING_HEAD}
    -DOUT=${TMP}/talking_head_usda -DCOUNT=6 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckUsdaFrames.cmake)
set_tests_properties(cli.grow_talking_head_usda_time_samples PROPERTIES LABELS cli
  FIXTURES_REQUIRED talking_head)
# A frame of another topology is refused, naming it; so is a pattern that matches nothing.
expect_exit(grow_frame_of_another_topology 1 "bunny00.off.*not the same topology"
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --frames ${FOLLICLE_MESH_DIR}/bunny00.off
  --out ${TMP}/never_%d.hair --quiet)
expect_exit(grow_frames_none_match 1 "no_such_frame_[*][.]off: no frame file matches"
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --frames "${TMP}/no_such_frame_*.off" --quiet)
expect_exit(grow_frames_out_without_number 2 "--out .*needs a frame number"
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --frames "${FOLLICLE_MESH_DIR}/*.off"
  --out ${TMP}/never.hair --quiet)
# Three frames of the talking head with its full beard: the rest pose, then the jaw open by 10.5°
# with the head turned 22° one way, and the other way (frames 1 and 4 of 6).
foreach(frame 0000 0001 0004)
  follicle_add_image_test(NAME cli_talking_head_frame_${frame}
    COMMAND follicle-cli grow --mesh ${HEAD}
      --style ${PROJECT_SOURCE_DIR}/data/styles/full-beard/style.json
      --frames ${TALKING_HEAD}/frame_${frame}.off --render @OUTPUT@ --view front --size 300x300
      --quiet
    THRESHOLD 0.15 LABELS cli)
  set_tests_properties(cli_talking_head_frame_${frame} PROPERTIES FIXTURES_REQUIRED talking_head)
endforeach()
# A beard greying on the growth slider (issue 15's ageing map) at three times: the colour map's
# browns at 0, half way to the ageing map's salt-and-pepper greys at half its ageing_time, grey
# at it; the strands themselves do not change.
foreach(time 0 0.5 1)
  string(REPLACE "." "" tag "${time}")
  follicle_add_image_test(NAME cli_greying_beard_t${tag}
    COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/greying-beard/style.json
      --time ${time} --render @OUTPUT@ --view front --zoom 1.8 --size 300x300 --quiet
    THRESHOLD 0.15 LABELS cli)
endforeach()
# A mohawk held up by the stiffness map ("gel") in a style soft enough to flop, seen from the
# right; and its statistics (no node inside the head or the volume).
follicle_add_image_test(NAME cli_gel_mohawk_right
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/gel-mohawk/style.json
    --render @OUTPUT@ --view right --size 300x300 --quiet
  THRESHOLD 0.15 LABELS cli)
add_test(NAME cli.grow_head_gel_mohawk
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/gel-mohawk/style.json
    -DOUT=${TMP}/head_gel_mohawk_stats.json -DNODES=16 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowStats.cmake)
set_tests_properties(cli.grow_head_gel_mohawk PROPERTIES LABELS cli)
add_test(NAME cli.greying_beard_lightens_over_time
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/greying-beard/style.json -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGreyingOverTime.cmake)
set_tests_properties(cli.greying_beard_lightens_over_time PROPERTIES LABELS cli)
add_test(NAME cli.tapered_hairs_cover_less
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE_DIR=${PROJECT_SOURCE_DIR}/data/styles/tapered-goatee -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTaperedWidths.cmake)
set_tests_properties(cli.tapered_hairs_cover_less PROPERTIES LABELS cli)
# The same in VTK's line renderer: each node drawn as wide as the thickness map asks.
add_test(NAME cli.tapered_hairs_cover_less_vtk
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD}
    -DSTYLE_DIR=${PROJECT_SOURCE_DIR}/data/styles/tapered-goatee -DDIR=${TMP} -DRENDERER=vtk
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTaperedWidths.cmake)
set_tests_properties(cli.tapered_hairs_cover_less_vtk PROPERTIES LABELS cli)
# A close-up of tapered hairs (issue 15's thickness map), path-traced: each node as wide as the
# map asks (roots wider at the chin, tips a tenth of the root).
follicle_add_image_test(NAME cli_tapered_goatee_path
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/tapered-goatee/style.json
    --render @OUTPUT@ --renderer path --spp 8 --view front --zoom 3 --size 200x200 --quiet
  THRESHOLD 0.15 LABELS cli)
# The same close-up in VTK's line renderer: camera-facing ribbons, each node as wide as its
# strand's taper asks (world units), wide roots narrowing to fine tips.
follicle_add_image_test(NAME cli_tapered_goatee_vtk
  COMMAND follicle-cli grow --mesh ${HEAD} --style ${PROJECT_SOURCE_DIR}/data/styles/tapered-goatee/style.json
    --render @OUTPUT@ --view front --zoom 8 --size 240x240 --quiet
  THRESHOLD 0.15 LABELS cli)

# The path tracer through the command line (issue 18): `render --renderer path`, and grow's
# --render with it; the same --sampler-seed gives the same image on 1 and 2 threads.
follicle_add_image_test(NAME cli_path_sphere_hair
  COMMAND follicle-cli render --surface sphere
    --style ${PROJECT_SOURCE_DIR}/data/styles/sphere-hair/style.json --renderer path --spp 8
    --size 128x128 --out @OUTPUT@ --quiet
  THRESHOLD 0.15 LABELS cli)
add_test(NAME cli.path_same_image_any_threads
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DOUT=${TMP}/path_threads
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/sphere-hair/style.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckPathThreads.cmake)
set_tests_properties(cli.path_same_image_any_threads PROPERTIES LABELS cli)
expect_exit(render_needs_out 2 "--out is required" render --mesh ${HEAD} --style ${DEFAULT_STYLE})
expect_exit(bad_renderer 2 "--renderer" render --mesh ${HEAD} --style ${DEFAULT_STYLE}
  --out ${TMP}/x.png --renderer raytracer)
expect_exit(bad_spp 2 "--spp" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --render ${TMP}/x.png
  --renderer path --spp 0)

# Isosurfaces (issue 7): volumes made at test time by follicle_make_volume, never committed.
add_executable(follicle_make_volume make_volume.cxx)
target_link_libraries(follicle_make_volume PRIVATE Follicle::vtkHairWidgets VTK::IOXML follicle_warnings
  follicle_test_support)
vtk_module_autoinit(TARGETS follicle_make_volume MODULES ${VTK_LIBRARIES})
set(VOLUMES ${TMP}/volumes)
file(MAKE_DIRECTORY ${VOLUMES})
set(FE_VOLUMES "")
foreach(volume triquadratic.vtu mixed.vtu two-arrays.vtu cell-data.vtu bad-cell.vtu
    degenerate.vtu heart-healthy.vtu heart-infarct.vtu lagrange-tet.vtk huge-vtu.vtu huge-vtk.vtk
    huge-vti.vti huge-mha.mha)
  string(REGEX REPLACE "\\.[a-z]+$" "" kind ${volume})
  string(APPEND FE_VOLUMES " && $<TARGET_FILE:follicle_make_volume> ${kind} ${volume}")
endforeach()
add_test(NAME cli.make_volumes COMMAND ${CMAKE_COMMAND} -E chdir ${VOLUMES} sh -c
  "$<TARGET_FILE:follicle_make_volume> blobs blobs.vti && $<TARGET_FILE:follicle_make_volume> blobs blobs.mha && $<TARGET_FILE:follicle_make_volume> ventricle ventricle.vts && $<TARGET_FILE:follicle_make_volume> flat flat.vti${FE_VOLUMES}")
set_tests_properties(cli.make_volumes PROPERTIES FIXTURES_SETUP iso_volumes LABELS cli)
function(expect_iso_exit name status regex)
  expect_exit(${name} ${status} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED iso_volumes)
endfunction()
expect_iso_exit(iso_blobs_mha_ply 0 "1 components, Euler characteristic 2, 0 boundary edges"
  iso --volume ${VOLUMES}/blobs.mha --iso 0.5 --out ${TMP}/blobs_iso.ply)
expect_iso_exit(iso_ventricle_vts 0 "1 components, Euler characteristic 2, 0 boundary edges"
  iso --volume ${VOLUMES}/ventricle.vts --iso 0.5 --out ${TMP}/ventricle_iso.vtp)
expect_iso_exit(iso_missing_volume 1 "no_such_volume\\.vti: no such file"
  iso --volume ${TMP}/no_such_volume.vti --iso 0.5 --out ${TMP}/x.obj)
expect_iso_exit(iso_outside_range 1 "blobs\\.vti: isovalue 7 is outside the field's range"
  iso --volume ${VOLUMES}/blobs.vti --iso 7 --out ${TMP}/x.obj)
expect_iso_exit(iso_flat_volume 1 "flat\\.vti: is 16 x 16 x 1 points, not a 3D volume"
  iso --volume ${VOLUMES}/flat.vti --iso 0.5 --out ${TMP}/x.obj)
expect_iso_exit(grow_volume_outside_range 1 "blobs\\.vti: isovalue -3 is outside"
  grow --volume ${VOLUMES}/blobs.vti --iso -3 --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json)
expect_iso_exit(grow_volume_without_iso 2 "--iso"
  grow --volume ${VOLUMES}/blobs.vti --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json)

# Finite elements (issue 19): .vtu and legacy .vtk, higher-order and mixed cells, closed.
foreach(volume triquadratic.vtu mixed.vtu lagrange-tet.vtk)
  string(REGEX REPLACE "[.-]" "_" name ${volume})
  expect_iso_exit(iso_${name} 0 "1 components, Euler characteristic 2, 0 boundary edges"
    iso --volume ${VOLUMES}/${volume} --iso 0 --out ${TMP}/${name}_iso.ply)
endforeach()
# --array NAME picks the field (two-arrays.vtu: "values", a sphere, and "pressure", constant
# 0.5, neither marked as the scalars); a missing array names the file and lists the arrays;
# cell data is refused.
expect_iso_exit(iso_named_array 0 "two-arrays\\.vtu at 0\\.2: .* 1 components, Euler characteristic 2, 0 boundary edges"
  iso --volume ${VOLUMES}/two-arrays.vtu --array values --iso 0.2 --out ${TMP}/named_array.obj)
expect_iso_exit(iso_other_named_array 1 "two-arrays\\.vtu: isovalue 0\\.2 is outside the field's range \\(0\\.5"
  iso --volume ${VOLUMES}/two-arrays.vtu --array pressure --iso 0.2 --out ${TMP}/x.obj)
expect_iso_exit(iso_array_not_named 1 "two-arrays\\.vtu: 2 point arrays \\(values, pressure\\).*--array NAME"
  iso --volume ${VOLUMES}/two-arrays.vtu --iso 0.2 --out ${TMP}/x.obj)
expect_iso_exit(iso_missing_array 1 "two-arrays\\.vtu: has no point array 'strain' \\(its point arrays: values, pressure\\)"
  iso --volume ${VOLUMES}/two-arrays.vtu --array strain --iso 0.2 --out ${TMP}/x.obj)
expect_iso_exit(iso_cell_data_array 1 "cell-data\\.vtu: 'cell_strain' is cell data"
  iso --volume ${VOLUMES}/cell-data.vtu --array cell_strain --iso 0.2 --out ${TMP}/x.obj)
expect_iso_exit(iso_cell_data_only 1 "cell-data\\.vtu: has cell data only \\(cell_strain\\)"
  iso --volume ${VOLUMES}/cell-data.vtu --iso 0.2 --out ${TMP}/x.obj)
expect_iso_exit(grow_volume_named_array 0 "prepared isosurface 0\\.2.* of .*two-arrays\\.vtu"
  grow --volume ${VOLUMES}/two-arrays.vtu --array values --iso 0.2 --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json)
expect_iso_exit(grow_volume_missing_array 1 "two-arrays\\.vtu: has no point array 'strain' \\(its point arrays: values, pressure\\)"
  grow --volume ${VOLUMES}/two-arrays.vtu --array strain --iso 0.2 --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json)
expect_iso_exit(grow_volume_cell_data 1 "cell-data\\.vtu: 'cell_strain' is cell data"
  grow --volume ${VOLUMES}/cell-data.vtu --array cell_strain --iso 0.2 --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json)
expect_exit(grow_array_without_volume 2 "--array requires --volume"
  grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --array values)
# Bad cells and volumes whose headers claim more than they hold.
expect_iso_exit(iso_bad_cell 1 "bad-cell\\.vtu: cell 8 is a cell of VTK type 26"
  iso --volume ${VOLUMES}/bad-cell.vtu --iso 0 --out ${TMP}/x.obj)
expect_iso_exit(iso_degenerate_cell 1 "degenerate\\.vtu: cell [0-9]+ \\(hexahedron\\) is degenerate"
  iso --volume ${VOLUMES}/degenerate.vtu --iso 0 --out ${TMP}/x.obj)
foreach(volume huge-mha.mha huge-vti.vti huge-vtu.vtu huge-vtk.vtk)
  string(REGEX REPLACE "[.-]" "_" name ${volume})
  string(REPLACE "." "\\." pattern ${volume})
  expect_iso_exit(iso_${name} 1 "${pattern}: its .* header claims"
    iso --volume ${VOLUMES}/${volume} --iso 0 --out ${TMP}/x.obj)
endforeach()
# The left ventricle: strain surfaces of both hearts, coloured by another array; E_cc = 0
# (stretched tissue) only in the infarct.
expect_iso_exit(iso_heart_infarct_strain 0 "heart-infarct\\.vtu at -0\\.2: .* 1 components, Euler characteristic -1"
  iso --volume ${VOLUMES}/heart-infarct.vtu --iso -0.2 --color-by radial_strain --out ${TMP}/heart_infarct_iso.vtp)
expect_iso_exit(iso_heart_healthy_strain 0 "heart-healthy\\.vtu at -0\\.2: .* 1 components, Euler characteristic 0"
  iso --volume ${VOLUMES}/heart-healthy.vtu --array circumferential_strain --iso -0.2 --color-by radial_strain --out ${TMP}/heart_healthy_iso.vtp)
expect_iso_exit(iso_heart_healthy_not_stretched 1 "heart-healthy\\.vtu: isovalue 0 is outside the field's range"
  iso --volume ${VOLUMES}/heart-healthy.vtu --iso 0 --out ${TMP}/x.vtp)
expect_iso_exit(iso_color_by_missing 1 "heart-healthy\\.vtu: has no point array 'stress'"
  iso --volume ${VOLUMES}/heart-healthy.vtu --iso -0.2 --color-by stress --out ${TMP}/x.vtp)
# The infarcted heart's strain surface E_cc = -0.1 (a ring around the infarct, the background
# seen through it), coloured by radial strain, against its baseline (the healthy heart's
# surface has no ring: error 1444 against it).
follicle_add_image_test(NAME cli_heart_infarct_strain
  COMMAND follicle-cli iso --volume ${VOLUMES}/heart-infarct.vtu --iso -0.1
    --color-by radial_strain --color-range -0.05,0.35 --out ${TMP}/heart_infarct_render.vtp
    --render @OUTPUT@ --size 320x320 --view left --quiet
  THRESHOLD 0.15 LABELS cli)
set_tests_properties(cli_heart_infarct_strain PROPERTIES FIXTURES_REQUIRED iso_volumes)

# Fur grown on the isosurface of the metaballs, end to end, against its baseline.
follicle_add_image_test(NAME cli_isosurface_blobs_fur
  COMMAND follicle-cli grow --volume ${VOLUMES}/blobs.vti --iso 0.5
    --style ${PROJECT_SOURCE_DIR}/data/styles/bunny-fur/style.json --render @OUTPUT@
    --size 400x400 --view front --quiet
  THRESHOLD 0.15 LABELS cli)
set_tests_properties(cli_isosurface_blobs_fur PROPERTIES FIXTURES_REQUIRED iso_volumes)

# Mapping distortion (issue 5): the comparison table's invariants, and answers to bad input.
set(BUNNY ${FOLLICLE_MESH_DIR}/bunny00.off)
add_test(NAME cli.distortion_compare
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH_DIR=${FOLLICLE_MESH_DIR} -DOUT_DIR=${TMP}/distortion_compare
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckDistortionTable.cmake)
set_tests_properties(cli.distortion_compare PROPERTIES LABELS cli TIMEOUT 300)
expect_exit(distortion_unknown_mapping 1 "unknown mapping 'teapot'" distortion --surface torus --mapping teapot)
expect_exit(distortion_missing_mesh 1 "no_such_mesh\\.off" distortion --mesh ${TMP}/no_such_mesh.off --mapping lscm)
expect_exit(distortion_parametric_needs_surface 1 "needs --surface" distortion --mesh ${HEAD} --mapping parametric)
expect_exit(distortion_uv_needs_uvs 1 "texture coordinates" distortion --mesh ${HEAD} --mapping uv)
expect_exit(distortion_atlas 0 "atlas of [0-9]+ charts, [0-9]+ seam edges.*charting [0-9]+, flattening [0-9]+, packing [0-9]+"
  distortion --mesh ${HEAD} --mapping atlas)
expect_exit(distortion_missing_mapping 2 "--mapping" distortion --surface torus)
expect_exit(distortion_bad_metric 2 "--metric" distortion --surface torus --mapping parametric --heatmap ${TMP}/x.png --metric colour)
expect_exit(distortion_unwritable_report 1 "no_such_dir" distortion --surface torus --mapping parametric
  --report ${TMP}/no_such_dir/report.json --quiet)
# doc/DISTORTION.md's per-area density row from a checked-in style (issue 16: no density ceiling).
add_test(NAME cli.distortion_doc_per_area_row
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${BUNNY} -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/bunny-per-area/style.json
    -DDOC=${PROJECT_SOURCE_DIR}/doc/DISTORTION.md -DOUT=${TMP}/bunny_per_area_stats.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckDensityRow.cmake)
set_tests_properties(cli.distortion_doc_per_area_row PROPERTIES LABELS cli)

# Parametric surfaces with dimensions (issue 16): tori of three aspect ratios, and bad dimensions.
add_test(NAME cli.distortion_torus_ratios
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DDIR=${TMP} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTorusRatios.cmake)
set_tests_properties(cli.distortion_torus_ratios PROPERTIES LABELS cli)
expect_exit(distortion_dimension_of_another_kind 2 "--surface torus has no --height.*--major-radius"
  distortion --surface torus --height 3 --mapping parametric)
expect_exit(distortion_dimension_without_surface 2 "need --surface" distortion --mesh ${HEAD}
  --radius 3 --mapping cylindrical)
expect_exit(grow_torus_tube_crosses_axis 1 "minor_radius 4 must be below major_radius 3"
  grow --surface torus --major-radius 3 --minor-radius 4 --style ${DEFAULT_STYLE})
expect_exit(grow_bad_radii 2 "--radii.*three" grow --surface ellipsoid --radii 1,2 --style ${DEFAULT_STYLE})
expect_exit(grow_negative_radius 2 "--radius" grow --surface sphere --radius -1 --style ${DEFAULT_STYLE})
expect_exit(grow_dimension_without_surface 2 "--major-radius.*--surface NAME"
  grow --mesh ${HEAD} --major-radius 3 --style ${DEFAULT_STYLE})
# A style's "surface" gives the torus its dimensions; the command line's override them.
file(WRITE ${TMP}/thin_torus_style.json
  "{ \"follicle_style\": 1, \"surface\": { \"kind\": \"torus\", \"major_radius\": 4, \"minor_radius\": 3 } }")
expect_exit(grow_style_surface 0 "prepared parametric torus \\(major_radius 4, minor_radius 3\\)"
  grow --surface torus --style ${TMP}/thin_torus_style.json)
expect_exit(grow_style_surface_overridden 0 "prepared parametric torus \\(major_radius 4, minor_radius 1\\)"
  grow --surface torus --minor-radius 1 --style ${TMP}/thin_torus_style.json)
expect_exit(grow_style_surface_other_kind 0 "prepared parametric sphere \\(radius 8\\)"
  grow --surface sphere --style ${TMP}/thin_torus_style.json)
expect_exit(grow_ellipsoid_radii 0 "prepared parametric ellipsoid \\(radii 2, 3, 4.5\\)"
  grow --surface ellipsoid --radii 2,3,4.5 --style ${TMP}/thin_torus_style.json)
expect_exit(grow_cylinder_dimensions 0 "prepared parametric cylinder \\(radius 2, height 5\\)"
  grow --surface cylinder --radius 2 --height 5 --style ${TMP}/thin_torus_style.json)
expect_exit(stats_sphere_radius 0 "grew 0 strands on parametric sphere \\(radius 3\\)"
  stats --surface sphere --radius 3 --style ${TMP}/thin_torus_style.json --json ${TMP}/sphere_radius.json)
expect_exit(grow_style_bad_surface 1 "surface\\.minor_radius: 9 must be below major_radius 4"
  grow --surface torus --style ${TMP}/bad_torus_style.json)
file(WRITE ${TMP}/bad_torus_style.json
  "{ \"follicle_style\": 1, \"surface\": { \"kind\": \"torus\", \"major_radius\": 4, \"minor_radius\": 9 } }")
# The torus's default view (issue 16): no --view, so the surface's own ("oblique"): the ring seen
# from above the front, not edge-on.
follicle_add_image_test(NAME cli_torus_default_view
  COMMAND follicle-cli render --surface torus --style ${PROJECT_SOURCE_DIR}/data/styles/torus-fur/style.json
    --out @OUTPUT@ --size 320x320 --quiet
  THRESHOLD 0.15 LABELS cli)
follicle_add_image_test(NAME cli_distortion_heatmap_torus
  COMMAND follicle-cli distortion --surface torus --mapping cylindrical --heatmap @OUTPUT@ --size 400x300
    --metric area --view top --quiet
  THRESHOLD 0.15 LABELS cli)

# Strand statistics and interchange: export, read back, compare; bad input.
foreach(format hair vtp obj usda)
  add_test(NAME cli.stats_roundtrip_${format}
    COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${DEFAULT_STYLE} -DDIR=${TMP} -DFORMAT=${format}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckStrandRoundTrip.cmake)
  set_tests_properties(cli.stats_roundtrip_${format} PROPERTIES LABELS cli)
endforeach()
expect_exit(stats_missing_strands 1 "no_such\\.hair" stats --strands ${TMP}/no_such.hair)
# An unknown extension for --out is refused before any work: nothing is read, prepared or grown.
add_test(NAME cli.grow_unknown_out_format
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_STDERR=x\\.xyz.*known: \\.vtp \\.hair \\.obj \\.usda"
    "-DFORBID_STDERR=prepared|grew" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake --
    ${CLI} grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --out ${TMP}/x.xyz)
set_tests_properties(cli.grow_unknown_out_format PROPERTIES LABELS cli)
# grow --out writes every format, with the units and up axis asked for.
add_test(NAME cli.grow_out_usda_units
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${DEFAULT_STYLE} -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowOutUnits.cmake)
set_tests_properties(cli.grow_out_usda_units PROPERTIES LABELS cli)
# Every option in `stats --help` works (plots and the heat map render: an X server of its own).
add_test(NAME cli.stats_every_option
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DCLI=${CLI}
    -DSTYLE=${PROJECT_SOURCE_DIR}/data/styles/sphere-hair/style.json -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckEveryStatsOption.cmake)
set_tests_properties(cli.stats_every_option PROPERTIES LABELS cli)
# A failed plot never stops the other outputs: the export is written, the status says it failed.
add_test(NAME cli.stats_failed_plot_keeps_export
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${DEFAULT_STYLE} -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckFailedPlotKeepsExport.cmake)
set_tests_properties(cli.stats_failed_plot_keeps_export PROPERTIES LABELS cli)
expect_exit(stats_unknown_strand_format 1 "\\.abc" stats --strands ${TMP}/strands.abc)
expect_exit(stats_unknown_export_format 1 "\\.abc" stats --mesh ${HEAD} --style ${DEFAULT_STYLE} --export ${TMP}/strands.abc --quiet)
expect_exit(stats_bad_density_mode 2 "--density-mode" stats --mesh ${HEAD} --style ${DEFAULT_STYLE} --density-mode lots)
expect_exit(stats_two_sources 2 "exactly one" stats --mesh ${HEAD} --strands ${TMP}/x.hair)
# The plots are rendered (VTK charts): on an X server of its own, like every rendering test.
add_test(NAME cli.stats_plots
  COMMAND ${FOLLICLE_RUN_WITH_XVFB} ${CMAKE_COMMAND} -DEXPECT_EXIT=0
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake --
    ${CLI} stats --mesh ${HEAD} --style ${DEFAULT_STYLE} --json ${TMP}/plots_stats.json --plots ${TMP} --quiet)
set_tests_properties(cli.stats_plots PROPERTIES LABELS cli)

# Automatic UVs saved with the mesh (OBJ) and grown on with the explicit-UV mapping.
file(COPY ${PROJECT_SOURCE_DIR}/data/styles/full-beard/ DESTINATION ${TMP}/uv_style)
file(READ ${DEFAULT_STYLE} _uv_style)
string(REPLACE "\"kind\": \"cylindrical\"" "\"kind\": \"uv\"" _uv_style "${_uv_style}")
file(WRITE ${TMP}/uv_style/style.json "${_uv_style}")
add_test(NAME cli.auto_uv_saved_and_grown
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${TMP}/uv_style/style.json -DDIR=${TMP}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckAutoUvGrowth.cmake)
set_tests_properties(cli.auto_uv_saved_and_grown PROPERTIES LABELS cli)
add_test(NAME cli.atlas_saved_and_grown
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${TMP}/uv_style/style.json -DDIR=${TMP}
    -DMAPPING=atlas -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckAutoUvGrowth.cmake)
set_tests_properties(cli.atlas_saved_and_grown PROPERTIES LABELS cli)

# Atlases (issue 17): grow --mapping atlas, answers to bad input, and even fur on the bunny's
# atlas from four sides (short, on a light background, so that a seam growing too few or too many
# strands would show as a line).
add_test(NAME cli.grow_head_atlas
  COMMAND ${CMAKE_COMMAND} -DCLI=${CLI} -DMESH=${HEAD} -DSTYLE=${DEFAULT_STYLE}
    -DOUT=${TMP}/head_atlas_stats.json -DNODES=16 "-DEXTRA=--mapping;atlas"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGrowStats.cmake)
set_tests_properties(cli.grow_head_atlas PROPERTIES LABELS cli)
expect_exit(grow_unknown_mapping 2 "--mapping: conical not in" grow --mesh ${HEAD} --style ${DEFAULT_STYLE} --mapping conical)
file(MAKE_DIRECTORY ${TMP}/atlas_stubble)
file(COPY ${PROJECT_SOURCE_DIR}/data/styles/bunny-atlas-fur/ DESTINATION ${TMP}/atlas_stubble)
file(READ ${PROJECT_SOURCE_DIR}/data/styles/bunny-atlas-fur/style.json _atlas_style)
string(REPLACE "\"max_length\": 0.06" "\"max_length\": 0.012" _atlas_style "${_atlas_style}")
file(WRITE ${TMP}/atlas_stubble/style.json "${_atlas_style}")
foreach(view front back left right)
  follicle_add_image_test(NAME cli_atlas_bunny_${view}
    COMMAND follicle-cli grow --mesh ${FOLLICLE_MESH_DIR}/bunny00.off --style ${TMP}/atlas_stubble/style.json
      --render @OUTPUT@ --size 400x400 --view ${view} --zoom 1.3 --background 0.9,0.9,0.9 --quiet
    THRESHOLD 0.15 LABELS cli)
endforeach()

# follicle-cli starts without OpenImageIO (only the follicle_oiio module links it).
add_test(NAME cli.no_openimageio_at_startup
  COMMAND ${CMAKE_COMMAND} -DEXE=${CLI} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckNoOpenImageIO.cmake)
set_tests_properties(cli.no_openimageio_at_startup PROPERTIES LABELS cli)
