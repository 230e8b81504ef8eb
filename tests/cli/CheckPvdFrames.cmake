# `grow --frames COLLECTION.pvd` (issue 20: a VTK time series of surfaces) follows the
# collection's time steps, not the order its data sets are written in: the collection written
# here names frame 2 at time 0 and the rest frame at time 1, in the opposite order, so output 1
# must be the static grow byte for byte and output 0 must not.
#   cmake -DCLI=... -DMESH=... -DSTYLE=... -DFRAMES=dir -DOUT=dir -P CheckPvdFrames.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(COPY "${FRAMES}/frame_0000.off" "${FRAMES}/frame_0002.off" DESTINATION "${OUT}/surfaces")
file(WRITE "${OUT}/head.pvd" "<?xml version=\"1.0\"?>
<VTKFile type=\"Collection\" version=\"0.1\">
  <Collection>
    <DataSet timestep=\"1\" part=\"0\" file=\"surfaces/frame_0000.off\"/>
    <DataSet timestep=\"0\" part=\"0\" file=\"surfaces/frame_0002.off\"/>
  </Collection>
</VTKFile>
")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --frames "${OUT}/head.pvd" --out "${OUT}/pvd_%d.hair" RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
endif()
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --out "${OUT}/static.hair" RESULT_VARIABLE status)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/static.hair" "${OUT}/pvd_1.hair"
  RESULT_VARIABLE restDiffers)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/static.hair" "${OUT}/pvd_0.hair"
  RESULT_VARIABLE posedDiffers)
if(NOT restDiffers EQUAL 0)
  message(FATAL_ERROR "time step 1 (the rest frame) is not the static grow")
endif()
if(posedDiffers EQUAL 0)
  message(FATAL_ERROR "time step 0 (frame 2, posed) equals the static grow: the order was not followed")
endif()
# A collection naming a file that is not there is refused, naming both.
file(WRITE "${OUT}/broken.pvd" "<VTKFile type=\"Collection\"><Collection>
<DataSet timestep=\"0\" file=\"surfaces/missing.off\"/></Collection></VTKFile>\n")
execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${STYLE}" --quiet
    --frames "${OUT}/broken.pvd" --out "${OUT}/never_%d.hair" RESULT_VARIABLE status ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT err MATCHES "broken.pvd: names surfaces/missing.off, which does not exist")
  message(FATAL_ERROR "a collection naming a missing file was not refused as it should be: ${err}")
endif()
