#pragma once
// What a fuzz target treats as a finding: any exception other than the reader's own documented
// error is reported and aborts (libFuzzer then keeps the input as a crash).

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>

namespace ptdoe::fuzz {

[[noreturn]] inline void unexpected(const std::exception& error) {
  std::fprintf(stderr, "unexpected %s: %s\n", typeid(error).name(), error.what());
  std::abort();
}

}  // namespace ptdoe::fuzz
