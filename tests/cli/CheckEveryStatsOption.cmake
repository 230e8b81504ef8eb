# Every option `follicle-cli stats --help` lists works: two command lines that between them use
# each one (a grown style, and the strands it exported read back) must both succeed and write
# what they ask for. An option added to the help but not to these lines fails the test, so the
# list stays complete.
#   cmake -DCLI=... -DSTYLE=... -DDIR=... -P CheckEveryStatsOption.cmake   (needs a display)
set(out "${DIR}/every_stats_option")
file(REMOVE_RECURSE "${out}")
file(MAKE_DIRECTORY "${out}")
set(grown
  stats --surface sphere --radius 7.5 --style "${STYLE}" --seed 3 --density-mode per_area --max-density 2
  --threads 1 --json "${out}/grown.json" --csv "${out}/grown.csv" --strands-csv "${out}/grown_strands.csv"
  --plots "${out}/plots" --density-heatmap "${out}/density.png" --export "${out}/strands.obj"
  --units cm --up z --width 0.02 --tip-share 0.5 --obj-segments --bins 12 --quiet)
set(read stats --strands "${out}/strands.obj" --json "${out}/read.json" --quiet)
# Options the help lists that these lines leave out on purpose: the other surface sources, and
# the dimensions of the other parametric surfaces (cli.grow_ellipsoid_radii,
# cli.grow_cylinder_dimensions and cli.grow_style_surface_overridden use them).
set(elsewhere --help --mesh --radii --height --major-radius --minor-radius)

execute_process(COMMAND "${CLI}" stats --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "stats --help failed (${status})")
endif()
string(REGEX MATCHALL "  (-h,)?--[a-z-]+" listed "${help}")
foreach(entry ${listed})
  string(REGEX MATCH "--[a-z-]+" option "${entry}")
  list(FIND grown "${option}" a)
  list(FIND read "${option}" b)
  list(FIND elsewhere "${option}" c)
  if(a EQUAL -1 AND b EQUAL -1 AND c EQUAL -1)
    message(FATAL_ERROR "stats --help lists ${option}, which this test does not exercise")
  endif()
endforeach()

foreach(line grown read)
  execute_process(COMMAND "${CLI}" ${${line}} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "follicle-cli ${${line}}\nfailed (${status}): ${err}")
  endif()
endforeach()
foreach(file grown.json grown.csv grown_strands.csv plots/length.png plots/root_angle.png
    plots/curvature.png density.png strands.obj read.json)
  if(NOT EXISTS "${out}/${file}")
    message(FATAL_ERROR "${file} was not written")
  endif()
endforeach()
file(READ "${out}/grown.json" json)
string(JSON bins LENGTH "${json}" length histogram)
if(NOT bins EQUAL 12)
  message(FATAL_ERROR "--bins 12 gave ${bins} bins")
endif()
string(JSON radius GET "${json}" surface radius)
if(NOT radius EQUAL 7.5)
  message(FATAL_ERROR "the statistics do not carry --radius 7.5: ${radius}")
endif()
string(JSON mode GET "${json}" density mode)
if(NOT mode STREQUAL "per_area")
  message(FATAL_ERROR "--density-mode per_area gave ${mode}")
endif()
file(STRINGS "${out}/strands.obj" head LIMIT_COUNT 1)
if(NOT head MATCHES "units cm, up z")
  message(FATAL_ERROR "the OBJ header does not carry --units and --up: ${head}")
endif()
file(STRINGS "${out}/strands.obj" segments REGEX "^l [0-9]+ [0-9]+$" LIMIT_COUNT 3)
list(LENGTH segments count)
if(count LESS 3)
  message(FATAL_ERROR "--obj-segments did not write 2-index lines")
endif()
