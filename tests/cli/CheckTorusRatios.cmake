# Tori of three aspect ratios through `follicle-cli distortion --surface torus --major-radius R
# --minor-radius r --mapping parametric`: the measured area max/min within 0.1 % of
# (R + r)/(R - r) (worked out here, not read from the report), and each report (JSON, CSV,
# markdown) carrying the torus's dimensions and that analytic ratio.
#   cmake -DCLI=... -DDIR=... -P CheckTorusRatios.cmake

# "2.2000038" as an integer in millionths (CMake's math is integer only).
function(micro text out)
  if(NOT text MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "not a plain positive number: '${text}'")
  endif()
  set(whole "${CMAKE_MATCH_1}")
  string(SUBSTRING "${CMAKE_MATCH_3}000000" 0 6 fraction)
  string(REGEX REPLACE "^0+([0-9])" "\\1" fraction "${fraction}")
  math(EXPR value "${whole} * 1000000 + ${fraction}")
  set(${out} ${value} PARENT_SCOPE)
endfunction()

foreach(pair "8;3" "8;1" "4;3")
  list(GET pair 0 R)
  list(GET pair 1 r)
  set(json "${DIR}/torus_${R}_${r}.json")
  execute_process(COMMAND "${CLI}" distortion --surface torus --major-radius ${R} --minor-radius ${r}
      --mapping parametric --report "${json}" --quiet
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
  endif()
  file(READ "${json}" report)
  string(JSON kind GET "${report}" surface_parameters kind)
  string(JSON major GET "${report}" surface_parameters major_radius)
  string(JSON minor GET "${report}" surface_parameters minor_radius)
  if(NOT kind STREQUAL "torus" OR NOT major EQUAL R OR NOT minor EQUAL r)
    message(FATAL_ERROR "R ${R}, r ${r}: the report's surface is ${kind} (${major}, ${minor})")
  endif()
  string(JSON measured GET "${report}" area_ratio_max_over_min)
  string(JSON analytic GET "${report}" analytic_area_ratio_max_over_min)
  micro("${measured}" measuredMicro)
  micro("${analytic}" analyticMicro)
  # |measured (R - r) - (R + r)| <= 0.001 (R + r), in millionths.
  math(EXPR lhs "${measuredMicro} * (${R} - ${r}) - (${R} + ${r}) * 1000000")
  if(lhs LESS 0)
    math(EXPR lhs "-${lhs}")
  endif()
  math(EXPR rhs "(${R} + ${r}) * 1000")
  message(STATUS "R ${R}, r ${r}: area max/min ${measured}, analytic ${analytic}")
  if(lhs GREATER rhs)
    message(FATAL_ERROR "R ${R}, r ${r}: area max/min ${measured} is not within 0.1 % of (R + r)/(R - r)")
  endif()
  math(EXPR lhs "${analyticMicro} * (${R} - ${r}) - (${R} + ${r}) * 1000000")
  if(lhs LESS -10 OR lhs GREATER 10)
    message(FATAL_ERROR "R ${R}, r ${r}: the report's analytic ratio ${analytic} is not (R + r)/(R - r)")
  endif()
  # The same summary as CSV and as a markdown table.
  foreach(format csv md)
    set(file "${DIR}/torus_${R}_${r}.${format}")
    execute_process(COMMAND "${CLI}" distortion --surface torus --major-radius ${R} --minor-radius ${r}
        --mapping parametric --report "${file}" --quiet
      RESULT_VARIABLE status ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "follicle-cli failed (${status}): ${err}")
    endif()
    file(READ "${file}" text)
    if(format STREQUAL "csv")
      set(patterns "\nmajor_radius,${R}\n" "\nminor_radius,${r}\n"
        "\nanalytic_area_ratio_max_over_min,([0-9.]+)\n")
    else()
      set(patterns "\n\\| major_radius \\| ${R} \\|\n" "\n\\| minor_radius \\| ${r} \\|\n"
        "\n\\| analytic_area_ratio_max_over_min \\| ([0-9.]+) \\|\n")
    endif()
    foreach(pattern IN LISTS patterns)
      if(NOT text MATCHES "${pattern}")
        message(FATAL_ERROR "${file} has no line matching '${pattern}':\n${text}")
      endif()
    endforeach()
    # The last pattern caught the analytic ratio: the JSON's, to 9 digits.
    micro("${CMAKE_MATCH_1}" written)
    math(EXPR difference "${written} - ${analyticMicro}")
    if(difference LESS -1 OR difference GREATER 1)
      message(FATAL_ERROR "${file}: analytic ratio ${CMAKE_MATCH_1}, the JSON's ${analytic}")
    endif()
  endforeach()
endforeach()
