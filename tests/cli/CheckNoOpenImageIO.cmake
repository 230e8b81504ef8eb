# Checks that an executable does not load OpenImageIO at start-up: its dynamic section (readelf
# -d) has NEEDED entries (so the check reads something), none of them OpenImageIO, and neither
# does any library it needs (ldd, which lists the whole closure). OpenImageIO's 260 libraries
# took half a second of every start; it is reached only through the follicle_oiio module.
# -DEXE=<executable>
execute_process(COMMAND readelf -d ${EXE} OUTPUT_VARIABLE dynamic RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "readelf -d ${EXE} failed (${status})")
endif()
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${dynamic}")
list(LENGTH needed count)
if(count EQUAL 0)
  message(FATAL_ERROR "${EXE}: readelf shows no NEEDED entries; the check would prove nothing")
endif()
string(REGEX MATCH "[^\n]*OpenImageIO[^\n]*" direct "${needed}")
if(direct)
  message(FATAL_ERROR "${EXE} needs OpenImageIO directly: ${direct}")
endif()
execute_process(COMMAND ldd ${EXE} OUTPUT_VARIABLE closure RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "ldd ${EXE} failed (${status})")
endif()
string(REGEX MATCH "[^\n]*libOpenImageIO[^\n]*" indirect "${closure}")
if(indirect)
  message(FATAL_ERROR "${EXE} loads OpenImageIO through a library it needs: ${indirect}")
endif()
message(STATUS "${EXE}: ${count} NEEDED entries, no OpenImageIO")
