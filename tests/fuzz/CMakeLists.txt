# Fuzz targets, one per reader of users' files; each has its seed corpus (and past findings) in
# corpus/NAME. Every target treats the reader's own documented error as the expected outcome of
# bad input; anything else (a crash, a sanitizer report, another exception, a leak, a hang) is a
# finding. With PTDOE_FUZZ (clang) they are libFuzzer programs (scripts/fuzz.sh runs them);
# otherwise each replays its corpus once as a test of the ordinary suite.
set(fuzz_targets plan scene csv layer dump store)
foreach(name ${fuzz_targets})
  if(PTDOE_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${name} PRIVATE PTDOE_LIBFUZZER)
  elseif(PTDOE_BUILD_TESTS)
    add_executable(fuzz_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME FuzzCorpus.${name} COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  else()
    continue()
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ptdoe::doe ptdoe::dem ptdoe::dem_spreading)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endforeach()
