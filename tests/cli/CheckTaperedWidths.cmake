# Tapered hairs (issue 15's thickness map) in the path tracer (RENDERER path, the default) or
# VTK's line renderer (RENDERER vtk, needs an X display): the same goatee without its thickness
# map, drawn at the style's widest root width, covers more of the lighter skin with its dark
# hair than with the map (roots narrower at the sides, tips a tenth of the root). Measured by
# ImageMagick's mean grey.
#   cmake -DCLI=... -DMESH=... -DSTYLE_DIR=... -DDIR=... [-DRENDERER=vtk] -P CheckTaperedWidths.cmake
include("${CMAKE_CURRENT_LIST_DIR}/MeanGrey.cmake")
if(NOT DEFINED RENDERER)
  set(RENDERER path)
endif()
set(copy "${DIR}/tapered_goatee_copy_${RENDERER}")
file(REMOVE_RECURSE "${copy}")
file(COPY "${STYLE_DIR}/" DESTINATION "${copy}")
file(READ "${copy}/style.json" style)
string(REGEX REPLACE ",[ \n]*\"thickness\": \"thickness.png\"" "" plain "${style}")
if(plain STREQUAL style)
  message(FATAL_ERROR "${STYLE_DIR}/style.json names no thickness map")
endif()
file(WRITE "${copy}/plain.json" "${plain}")
string(JSON width GET "${style}" growth max_width)
if(RENDERER STREQUAL "path")
  set(renderer_args --renderer path --spp 4 --zoom 3)
else()
  # Closer: VTK draws the strands' widths only down to a pixel.
  set(renderer_args --renderer vtk --zoom 6)
endif()
foreach(variant style plain)
  set(png "${DIR}/tapered_${RENDERER}_${variant}.png")
  file(REMOVE "${png}")
  execute_process(COMMAND "${CLI}" grow --mesh "${MESH}" --style "${copy}/${variant}.json"
      --render "${png}" ${renderer_args} --view front --size 128x128
      --world-width ${width} --quiet
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "grow --render (${variant}) failed (${status}): ${err}")
  endif()
  follicle_mean_grey("${png}" mean_${variant})
endforeach()
message(STATUS "${RENDERER}: mean grey: thickness map ${mean_style}, one width ${mean_plain} (/ 1000)")
math(EXPR lighter "${mean_style} - ${mean_plain}")
if(lighter LESS 10)
  message(FATAL_ERROR "the thickness map's tapered hairs cover as much as uniform ones "
    "(${mean_style} vs ${mean_plain} / 1000)")
endif()
