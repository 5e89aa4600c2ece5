// The plan reader: any bytes either parse into a plan or give a located ValidationError.

#include <cstdint>
#include <string>

#include "expected.hpp"
#include "ptdoe/doe/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ptdoe::doe::Plan plan = ptdoe::doe::parse_plan(text, "fuzz.yaml");
    // A plan that parses must expand, and its stored form must parse back to the same trials.
    const auto trials = plan.trials();
    const ptdoe::doe::Plan again = ptdoe::doe::parse_plan(plan.resolved_text, "fuzz.yaml:/plan");
    if (again.hash != plan.hash || again.trials().size() != trials.size()) std::abort();
  } catch (const ptdoe::sim::ValidationError&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
