# Fuzzing: libFuzzer targets for the readers that take files from users, and a replay test.
#
# - fuzz_style, fuzz_off, fuzz_image, fuzz_strands: libFuzzer programs, built only with
#   -DFOLLICLE_BUILD_FUZZERS=ON and clang (the `fuzz` preset); see doc/FUZZING.md.
# - fuzz.replay_<target>: in every build, the same entry points run over the seed corpus
#   (corpus/<target>/) and every input a fuzzer ever crashed on (regressions/<target>/), with a
#   small driver of our own, so what was found stays fixed.
set(FOLLICLE_FUZZ_TARGETS style off image strands)

foreach(target ${FOLLICLE_FUZZ_TARGETS})
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE Follicle::hair follicle_warnings)
  add_test(NAME fuzz.replay_${target}
    COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
      ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set_tests_properties(fuzz.replay_${target} PROPERTIES LABELS fuzz)
  if(FOLLICLE_BUILD_FUZZERS)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE Follicle::hair)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
