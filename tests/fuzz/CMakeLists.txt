# libFuzzer targets, one per reader of users' files (scripts/fuzz.sh builds and runs them; each has
# its seed corpus in corpus/NAME). Every target treats the reader's own documented error as the
# expected outcome of bad input; anything else (a crash, a sanitizer report, another exception, a
# leak, a hang) is a finding.
foreach(name plan scene csv layer dump store)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ptdoe::doe ptdoe::dem)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
