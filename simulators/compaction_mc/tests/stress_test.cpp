// Stress tests of the stable scheme: extreme proportions, frictions and grids, and 1e7 walks.
#include <cmath>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/compaction_mc/engine.hpp"

namespace ptdoe::compaction_mc {
namespace {

WalkSettings die(double height_to_diameter, double mu) {
  WalkSettings s;
  s.diameter = 2e-3;  // small, so that the deep frictionless dies stay affordable
  s.height = height_to_diameter * s.diameter;
  s.wall_friction = mu;
  s.model = ContactModel::Sphere;
  s.tensile = TensileContacts::Resample;
  s.surface_spacing = surface_spacing(250e-6, 0.5);
  s.profile_slices = 20;
  s.grid_dr = 0.2e-3;
  s.grid_dz = 0.5e-3;
  s.max_steps = 2000000;
  return s;
}

void expect_sound(const Summary& m, const Tally& t, const std::string& label) {
  EXPECT_EQ(t.abandoned, 0) << label;
  EXPECT_LE(m.conservation_error, 1e-12) << label;
  EXPECT_LE(m.subsystem_balance_error, 1e-12) << label;
  EXPECT_GE(m.bottom_fraction, 0.0) << label;
  EXPECT_LE(m.bottom_fraction, 1.0) << label;
  for (double v : m.profile.transmitted) EXPECT_TRUE(std::isfinite(v)) << label;
  for (double v : m.profile.wall_pressure) EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << label;
  for (double v : t.vertical_z) EXPECT_TRUE(std::isfinite(v)) << label;
}

// H/D from 0.1 to 20 and wall friction from 0 to 0.9: every quantum ends at a boundary, the load
// balances exactly at every depth, a frictionless die passes everything, and within one friction
// a taller die never passes more (beyond 4 standard errors).
TEST(Stress, ProportionsAndFrictions) {
  for (double mu : {0.0, 0.3, 0.9}) {
    double previous = 1.0, previous_error = 0.0;
    for (double hd : {0.1, 1.0, 5.0, 20.0}) {
      const WalkSettings s = die(hd, mu);
      const long walks = mu == 0.0 && hd > 1.0 ? 40 : 400;
      const Tally t = run_walks(s, nullptr, 31, 0, walks, 2);
      const Summary m = summarise(t, s);
      const std::string label = "H/D " + std::to_string(hd) + " mu " + std::to_string(mu);
      expect_sound(m, t, label);
      if (mu == 0.0) { EXPECT_DOUBLE_EQ(m.bottom_fraction, 1.0) << label; }
      EXPECT_LE(m.bottom_fraction, previous + 4.0 * std::hypot(m.bottom_fraction_error, previous_error) + 1e-12) << label;
      previous = m.bottom_fraction;
      previous_error = std::isfinite(m.bottom_fraction_error) ? m.bottom_fraction_error : 0.0;
    }
  }
}

// A grid finer than a particle (1 um) and one cell over the whole die give the same walks and
// the same boundary results: the diagram only records, it never steers.
TEST(Stress, VeryFineAndVeryCoarseGrids) {
  WalkSettings fine = die(0.2, 0.3);
  fine.grid_dr = fine.grid_dz = 1e-6;
  WalkSettings coarse = die(0.2, 0.3);
  coarse.grid_dr = coarse.diameter;
  coarse.grid_dz = coarse.height;
  const Tally a = run_walks(fine, nullptr, 8, 0, 500, 2);
  const Tally b = run_walks(coarse, nullptr, 8, 0, 500, 2);
  expect_sound(summarise(a, fine), a, "fine");
  expect_sound(summarise(b, coarse), b, "coarse");
  EXPECT_EQ(a.bottom, b.bottom);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.vertical_r.size(), static_cast<std::size_t>((1000 + 1) * (400 + 1)));
}

TEST(Stress, EngineRefusesAGridTooFineToHold) {
  const sim::EngineInfo info = engine_info();
  const YAML::Node node = YAML::Load("{grid: {dr: 0.1 um, dz: 0.1 um}}");
  EXPECT_THROW(scene_from(sim::resolve_parameters(info.scene, node)), sim::InvalidParameters);
}

// Ten million walks through a shallow die: counts and sums stay exact (no lost quanta, the
// balance holds to round-off) and the batch error is the binomial one (within 40 %).
TEST(Stress, TenMillionWalks) {
  WalkSettings s = die(0.05, 0.5);
  const long walks = 10000000;
  const Tally t = run_walks(s, nullptr, 99, 0, walks, 2);
  const Summary m = summarise(t, s);
  EXPECT_EQ(t.walks, walks);
  EXPECT_EQ(t.bottom + t.wall, walks);
  expect_sound(m, t, "1e7");
  const double binomial = std::sqrt(m.bottom_fraction * (1.0 - m.bottom_fraction) / static_cast<double>(walks));
  EXPECT_NEAR(m.bottom_fraction_error, binomial, 0.4 * binomial);
}

}  // namespace
}  // namespace ptdoe::compaction_mc
