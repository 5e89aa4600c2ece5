#pragma once
// `doe sim` on a scene, for the end-to-end tests: its responses and diagnostics as JSON, the
// scene's file and the JSON in a unique temporary folder.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "process.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace ptdoe::testing {

// `doe sim SCENE --json`; a failing run is a test failure (its output shown).
inline nlohmann::json simulate(const std::filesystem::path& scene) {
  const TempDir temp("ptdoe_sim");
  const std::filesystem::path json = temp / "out.json";
  const ProcessResult r = run_doe({"sim", scene.string(), "--json", json.string()});
  EXPECT_EQ(r.status, 0) << r.output;
  return nlohmann::json::parse(read_text(json));
}

// A scene given as text, written to a file first.
inline nlohmann::json run_scene(const std::string& text) {
  const TempDir temp("ptdoe_scene");
  const std::filesystem::path scene = temp / "scene.yaml";
  std::ofstream(scene) << text;
  return simulate(scene);
}

}  // namespace ptdoe::testing
