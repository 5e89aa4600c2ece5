#pragma once
// The registry of engine kinds, built from engine_table.inc.

#include <string>
#include <vector>

#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::engines {

const std::vector<sim::EngineInfo>& all();
const sim::EngineInfo* find(const std::string& kind);
std::vector<std::string> kinds();
// "unknown simulator 'KIND' (did you mean ...?); registered kinds: ..."
std::string unknown_kind(const std::string& kind);

}  // namespace ptdoe::engines
