# follicle_mean_grey(PNG VARIABLE): the image's mean grey in thousandths, by ImageMagick (a reader
# that is not ours), for checks the image metric cannot make.
function(follicle_mean_grey png variable)
  execute_process(COMMAND convert "${png}" -colorspace Gray -format "%[fx:mean*1000]" info:
    OUTPUT_VARIABLE mean RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ImageMagick could not read ${png}")
  endif()
  string(REGEX REPLACE "\\..*" "" mean "${mean}")
  set(${variable} "${mean}" PARENT_SCOPE)
endfunction()
