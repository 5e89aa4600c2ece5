#include "registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ptdoe::janssen { sim::EngineInfo engine_info(); }
namespace ptdoe::compaction_mc { sim::EngineInfo engine_info(); }
namespace ptdoe::dem_spreading { sim::EngineInfo engine_info(); }
namespace ptdoe::lattice { sim::EngineInfo engine_info(); }
namespace ptdoe::dem {
sim::EngineInfo bed_engine_info();
sim::EngineInfo repose_engine_info();
sim::EngineInfo drum_engine_info();
}  // namespace ptdoe::dem

namespace ptdoe::engines {

const std::vector<sim::EngineInfo>& all() {
  static const std::vector<sim::EngineInfo> table = [] {
    std::vector<sim::EngineInfo> out;
#define PTDOE_ENGINE(function) out.push_back(function());
#include "engine_table.inc"
#undef PTDOE_ENGINE
    return out;
  }();
  return table;
}

const sim::EngineInfo* find(const std::string& kind) {
  for (const auto& info : all()) {
    if (info.kind == kind) return &info;
  }
  return nullptr;
}

std::vector<std::string> kinds() {
  std::vector<std::string> out;
  for (const auto& info : all()) out.push_back(info.kind);
  return out;
}

std::string unknown_kind(const std::string& kind) {
  return fmt::format("unknown simulator '{}'{}; registered kinds: {}", kind, sim::did_you_mean(kind, kinds()),
                     fmt::join(kinds(), ", "));
}

}  // namespace ptdoe::engines
