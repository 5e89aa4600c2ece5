#include "ptdoe/compaction_mc/engine.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/janssen/janssen.hpp"

namespace ptdoe::compaction_mc {
namespace {

sim::ParameterSet scene(const std::string& yaml) {
  const sim::EngineInfo info = engine_info();
  const YAML::Node node = YAML::Load(yaml);
  sim::Diagnostics diagnostics;
  sim::check_object(info.scene, node, "scene", diagnostics);
  if (!diagnostics.empty()) throw sim::ValidationError("scene.yaml", diagnostics);
  return sim::resolve_parameters(info.scene, node);
}

TEST(McEngine, SchemaValidatesUnitsAndNames) {
  EXPECT_NO_THROW(scene("{height: 5 mm, applied_load: 4 tonf, particles: {d_min: 150 um}}"));
  EXPECT_THROW(scene("{height: 5 kg}"), sim::ValidationError);       // wrong dimension
  EXPECT_THROW(scene("{wall_fricton: 0.2}"), sim::ValidationError);  // typo
  EXPECT_THROW(scene("{voidage: 1.2}"), sim::ValidationError);       // out of range
}

TEST(McEngine, MeasuredCurvesAreCheckedAndUsed) {
  EXPECT_THROW(scene_from(scene("{particles: {feret_size: [100 um, 200 um], feret_cumulative: [0, 0.7]}}")),
               sim::InvalidParameters);
  EXPECT_THROW(scene_from(scene("{particles: {filament_size: [100 um, 200 um, 300 um], filament_cumulative: [0, 1]}}")),
               sim::InvalidParameters);
  const Scene s = scene_from(scene("{particles: {feret_size: [100 um, 300 um], feret_cumulative: [0, 1]}}"));
  EXPECT_NEAR(s.settings.mean_diameter, 200e-6, 1e-15);
  // The default filament curve follows the Feret curve (chords of spheres of those sizes).
  EXPECT_NEAR(s.filament.size.back(), 300e-6, 1e-15);
}

TEST(McEngine, TrialReturnsEveryResponseAndConserves) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = scene("{diameter: 6 mm, height: 2 mm, walks: 3000, wall_friction: 0.3, internal_friction: 0.5}");
  sim::TrialContext context;
  context.seed = 5;
  const sim::TrialOutcome out = info.make()->run(p, context);
  for (const auto& r : info.responses) EXPECT_TRUE(out.responses.count(r.name)) << r.name;
  EXPECT_NEAR(out.responses.at("bottom_fraction") + out.responses.at("friction_loss_fraction"), 1.0, 1e-12);
  EXPECT_LE(out.diagnostics.at("conservation_error"), 1e-12);
  EXPECT_GT(out.responses.at("wall_pressure_upper"), 0.0);
  ASSERT_TRUE(out.diagnostics.count("janssen_bottom_fraction"));
  const double beta = janssen::unckel_stress_ratio(0.3, 0.5);
  EXPECT_NEAR(out.diagnostics.at("janssen_bottom_fraction"), std::exp(-4.0 * 0.3 * beta * 2.0 / 6.0), 1e-12);
  ASSERT_EQ(out.artifacts.size(), 5u);
  EXPECT_EQ(out.artifacts[0].name, "depth_profile");
  EXPECT_EQ(out.artifacts[0].shape[1], 4u);
}

// Asking for a target error runs walks until the batch standard error reaches it.
TEST(McEngine, TargetErrorDecidesTheWalkCount) {
  const Scene s = scene_from(scene(
      "{diameter: 6 mm, height: 1 mm, contact_model: sphere, walks: 2000, target_error: 0.004, max_walks: 400000}"));
  const RunResult r = run_scene(s, 3);
  EXPECT_LE(r.summary.bottom_fraction_error, 0.004);
  EXPECT_GT(r.tally.walks, 2000);
}

}  // namespace
}  // namespace ptdoe::compaction_mc
