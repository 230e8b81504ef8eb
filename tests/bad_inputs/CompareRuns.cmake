# Grows one style three times (1 thread, 3 threads, 1 thread again) and checks the strand files
# are byte-identical: growth must not depend on threads or on the run.
#   cmake -DCLI=follicle-cli -DSTYLE=style.json -DOUT=folder -P CompareRuns.cmake
set(files)
foreach(run "1;a" "3;b" "1;c")
  list(GET run 0 threads)
  list(GET run 1 tag)
  set(file ${OUT}/reproducible_${tag}.vtp)
  file(REMOVE ${file})
  execute_process(COMMAND ${CLI} grow --surface torus --style ${STYLE} --threads ${threads}
      --out ${file} --quiet
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
  endif()
  list(APPEND files ${file})
endforeach()
file(SIZE ${OUT}/reproducible_a.vtp size)
if(size LESS 10000)
  message(FATAL_ERROR "the strand file is suspiciously small (${size} bytes)")
endif()
file(SHA256 ${OUT}/reproducible_a.vtp a)
file(SHA256 ${OUT}/reproducible_b.vtp b)
file(SHA256 ${OUT}/reproducible_c.vtp c)
message(STATUS "1 thread ${a}\n3 threads ${b}\nrun 2 ${c}")
if(NOT a STREQUAL b OR NOT a STREQUAL c)
  message(FATAL_ERROR "the strands differ between thread counts or runs")
endif()
