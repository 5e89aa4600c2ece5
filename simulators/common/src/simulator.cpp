#include "ptdoe/sim/simulator.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace ptdoe::sim {
namespace {

// `written` with every key of `defaults` it lacks (or leaves null) added; maps present in both are
// merged. The written keys and values are the parsed nodes themselves, not copies: a copy loses
// where it stood in the file, and a mistake in it would then be reported at line 1. Only the maps
// merged here are new (the caller's nodes are not changed).
YAML::Node merged_with(const YAML::Node& written, const YAML::Node& defaults) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& item : written) {
    const YAML::Node fallback = defaults[item.first.Scalar()];
    const YAML::Node& value = item.second;
    // Chosen, not assigned: assigning to a yaml-cpp node rewrites the node it refers to.
    if (fallback.IsDefined() && value.IsNull()) out.force_insert(item.first, YAML::Clone(fallback));
    else if (fallback.IsDefined() && value.IsMap() && fallback.IsMap()) out.force_insert(item.first, merged_with(value, fallback));
    else out.force_insert(item.first, value);
  }
  for (const auto& item : defaults) {
    if (!written[item.first.Scalar()].IsDefined()) out[item.first.Scalar()] = YAML::Clone(item.second);
  }
  return out;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

YAML::Node with_preset(const EngineInfo& engine, const YAML::Node& scene, const std::string& override_name, Diagnostics& d,
                       const std::string& path) {
  if (engine.presets.empty()) {
    // A preset asked for where there are none is a mistake, not a no-op: the user expects it to act.
    if (!override_name.empty()) {
      d.add(SourceMark{}, "--fidelity", fmt::format("'{}': {} has no fidelity presets", override_name, engine.kind));
    }
    return scene;
  }
  YAML::Node out = scene.IsMap() ? merged_with(scene, YAML::Node(YAML::NodeType::Map)) : YAML::Node(YAML::NodeType::Map);
  if (!override_name.empty()) {
    out.remove("fidelity");  // not assigned over: the value node is the caller's
    out["fidelity"] = override_name;
  }
  std::string name;
  if (out["fidelity"].IsDefined() && out["fidelity"].IsScalar()) {
    name = out["fidelity"].Scalar();
  } else if (const Field* field = engine.scene.member("fidelity"); field != nullptr && field->default_text) {
    name = *field->default_text;
  }
  std::vector<std::string> names;
  for (const auto& preset : engine.presets) {
    names.push_back(preset.name);
    if (preset.name != name) continue;
    return merged_with(out, YAML::Load(preset.yaml));
  }
  std::string message = fmt::format("unknown fidelity '{}'{}; {} offers:", name, did_you_mean(name, names), engine.kind);
  for (const auto& n : names) message += " " + n;
  const YAML::Node written = scene["fidelity"];
  d.add(override_name.empty() && written.IsDefined() ? written : scene, path + ".fidelity", message);
  return out;
}

std::uint64_t trial_seed(std::uint64_t plan_seed, int trial) {
  return splitmix64(splitmix64(plan_seed) ^ static_cast<std::uint64_t>(trial));
}

std::uint64_t replicate_seed(std::uint64_t plan_seed, int replicate) {
  const std::uint64_t s = splitmix64(splitmix64(plan_seed ^ 0x5245504c49434154ULL) ^ static_cast<std::uint64_t>(replicate));
  return s != 0 ? s : 1;
}

}  // namespace ptdoe::sim
