// The CSV reader and the analysis of a table against a plan (doe analyze --csv): any table is
// analysed or refused with a CsvError naming file, line and column; the analysis itself never
// throws and never writes NaN into its JSON.

#include <cstdint>
#include <string>

#include "expected.hpp"
#include "ptdoe/doe/analysis_input.hpp"
#include "ptdoe/doe/plan.hpp"
#include "ptdoe/stats/analysis.hpp"
#include "ptdoe/stats/csv.hpp"

namespace {

const ptdoe::doe::Plan& plan() {
  static const ptdoe::doe::Plan p = ptdoe::doe::parse_plan(R"(simulator: compaction.janssen
array: L9
factors:
  - {name: wall_friction, levels: [0.05, 0.10, 0.15]}
  - {name: internal_friction, levels: [0.25, 0.35, 0.45]}
  - {name: height, unit: mm, levels: [5, 10, 20]}
  - {name: diameter, unit: mm, levels: [10, 20, 30]}
responses:
  - {name: bottom_fraction, goal: larger}
  - {name: friction_loss_fraction, goal: smaller}
  - {name: ratio, expr: bottom_fraction / friction_loss_fraction, goal: nominal}
analysis:
  pool: [internal_friction]
  weighted_mean: {criteria: [bottom_fraction, 1 - friction_loss_fraction], against: [ratio]}
)", "fuzz_plan.yaml");
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const ptdoe::stats::CsvTable table = ptdoe::stats::parse_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    const ptdoe::stats::Analysis analysis = ptdoe::stats::analyse(ptdoe::doe::analysis_input(plan(), table));
    const std::string json = ptdoe::stats::to_json(analysis).dump();
    if (json.find("NaN") != std::string::npos) std::abort();
  } catch (const ptdoe::stats::CsvError&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
