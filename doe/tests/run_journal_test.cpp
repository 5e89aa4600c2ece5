// The calibration journal's run keys: what decides a run is in the key, what the engine declares
// result-neutral (threads) is not, and the keys of journals written before that (every parameter)
// are still found, checked against the powder calibration's own journal in plans/reference-runs.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../src/command_support.hpp"
#include "../src/run_journal.hpp"
#include "ptdoe/doe/commands.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using ptdoe::doe::RunJournal;

// The answer line of a calibration's output ("wall_friction = ...").
std::string answer_of(const std::string& output) {
  const std::size_t at = output.rfind("\nwall_friction = ");
  return at == std::string::npos ? std::string() : output.substr(at + 1, output.find('\n', at + 1) - at - 1);
}

ptdoe::doe::LoadedScene scene(const std::string& file) { return ptdoe::doe::load_scene((fs::path(PTDOE_SOURCE_DIR) / file).string(), ""); }

TEST(RunJournal, ThreadsLeaveTheKeyWhereTheEngineSaysTheyChangeNothing) {
  const auto loaded = scene("scenes/repose_large.yaml");
  ASSERT_TRUE(loaded.parameters.has("threads"));
  ptdoe::sim::ParameterSet two = loaded.parameters;
  two.set_number("threads", 2);
  const auto* schema = &loaded.engine->scene;
  EXPECT_EQ(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema), RunJournal::key_of(loaded.kind, two, 1, schema));
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema, true), RunJournal::key_of(loaded.kind, two, 1, schema, true))
      << "the old key holds threads";
  // What decides a run still does: a seed, a number's last bit.
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema), RunJournal::key_of(loaded.kind, loaded.parameters, 2, schema));
  ptdoe::sim::ParameterSet nudged = loaded.parameters;
  const double gamma = nudged.number("contact.work_of_adhesion");
  nudged.set_number("contact.work_of_adhesion", std::nextafter(gamma, 1.0));
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema), RunJournal::key_of(loaded.kind, nudged, 1, schema));
  // A key added later (air_drag) is in the key only away from its default, which reproduces the
  // engine before it: there it keeps the runs' older keys (OldKeysOfThePowderJournalAreFound).
  ASSERT_TRUE(loaded.parameters.has("air_drag"));
  ptdoe::sim::ParameterSet dragged = loaded.parameters;
  dragged.set_number("air_drag", 1.0);
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema), RunJournal::key_of(loaded.kind, dragged, 1, schema));
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema, true), RunJournal::key_of(loaded.kind, dragged, 1, schema, true));
  // So is a choice added later (a JKR contact's jkr_stiffness): its default is not in the key
  // (the powder journal's keys, below, are found), EDEM's overlap is.
  ASSERT_EQ(loaded.parameters.text("contact.jkr_stiffness"), "contact_radius");
  ptdoe::sim::ParameterSet edem = loaded.parameters;
  edem.set_text("contact.jkr_stiffness", "overlap");
  EXPECT_NE(RunJournal::key_of(loaded.kind, loaded.parameters, 1, schema), RunJournal::key_of(loaded.kind, edem, 1, schema));
}

// Every run of the powder's journal (written with the old key, threads in it, and before the
// scenes had air_drag) is found by the old key of its scene file at its values and seed: a
// resumed calibration reruns none of them.
TEST(RunJournal, OldKeysOfThePowderJournalAreFound) {
  const fs::path path = fs::path(PTDOE_SOURCE_DIR) / "plans/reference-runs/powder_calibration.jsonl";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  const auto heap = scene("scenes/repose_large.yaml"), drum = scene("scenes/drum_powder_wide.yaml");
  int found = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const nlohmann::json run = nlohmann::json::parse(line);
    const std::string name = run["scene"].get<std::string>();
    // (runs made from copies of the two scene files: repose.yaml, drum_wide.yaml)
    const bool is_heap = name.find("repose") != std::string::npos;
    const bool is_drum = name.find("drum_wide") != std::string::npos || name.find("drum_powder_wide") != std::string::npos;
    if (!is_heap && !is_drum) continue;  // (the short slice's runs of an earlier start)
    const auto& loaded = is_heap ? heap : drum;
    ptdoe::sim::ParameterSet parameters = loaded.parameters;
    for (const auto& [key, value] : run["values"].items()) parameters.set_number(key, value.get<double>());
    const std::string key = run["key"].get<std::string>();
    const std::uint64_t seed = run["seed"].get<std::uint64_t>();
    const bool old_key = RunJournal::key_of(loaded.kind, parameters, seed, &loaded.engine->scene, true) == key;
    const bool new_key = RunJournal::key_of(loaded.kind, parameters, seed, &loaded.engine->scene) == key;
    EXPECT_TRUE(old_key || new_key) << "not found: " << line.substr(0, 200);
    found += old_key || new_key;
  }
  EXPECT_GE(found, 20);
}

// A journal written before threads left the key (each line's key the old one, threads in it) is
// read by a calibration now as it was then: every run taken from it, none run again.
TEST(RunJournal, ACalibrationResumesFromAJournalOfOldKeys) {
  const ptdoe::testing::TempDir dir("ptdoe_old_keys");
  const fs::path scene_path = dir / "mc.yaml";
  std::ofstream(scene_path) << "simulator: compaction.mc\nseed: 5\nscene:\n  height: 5 mm\n  walks: 500\n  particle_pool: 20000\n";
  ptdoe::doe::CalibrateOptions options;
  options.scene_paths = {scene_path.string()};
  options.parameters = {"wall_friction"};
  options.lows = {"0.05"};
  options.highs = {"0.6"};
  options.responses = {"bottom_fraction"};
  options.targets = {"0.6"};
  options.seeds = 2;
  options.max_runs = 3;
  options.jobs = 1;
  options.journal_path = (dir / "journal.jsonl").string();
  const std::atomic<bool> stop{false};
  std::ostringstream first;
  ASSERT_EQ(ptdoe::doe::command_calibrate(options, stop, first), 0) << first.str();
  // The same runs under their old keys.
  const auto loaded = ptdoe::doe::load_scene(scene_path.string(), "");
  std::vector<std::string> lines;
  {
    std::ifstream in(options.journal_path);
    for (std::string line; std::getline(in, line);) {
      nlohmann::json run = nlohmann::json::parse(line);
      ptdoe::sim::ParameterSet parameters = loaded.parameters;
      for (const auto& [key, value] : run["values"].items()) parameters.set_number(key, value.get<double>());
      const std::string old_key = RunJournal::key_of(loaded.kind, parameters, run["seed"].get<std::uint64_t>(), &loaded.engine->scene, true);
      ASSERT_NE(old_key, run["key"].get<std::string>()) << "the new key leaves threads out";
      run["key"] = old_key;
      lines.push_back(run.dump());
    }
  }
  ASSERT_EQ(lines.size(), 6u);  // three points, two seeds each
  {
    std::ofstream out(options.journal_path, std::ios::trunc);
    for (const auto& line : lines) out << line << '\n';
  }
  std::ostringstream again;
  ASSERT_EQ(ptdoe::doe::command_calibrate(options, stop, again), 0) << again.str();
  std::ifstream in(options.journal_path);
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);) ++count;
  EXPECT_EQ(count, lines.size()) << "nothing ran again: " << again.str();
  EXPECT_NE(again.str().find("(from the journal)"), std::string::npos) << again.str();
  EXPECT_FALSE(answer_of(first.str()).empty()) << first.str();
  EXPECT_EQ(answer_of(first.str()), answer_of(again.str()));
}

}  // namespace
