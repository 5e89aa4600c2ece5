#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/walls.hpp"
#include "ptdoe/dem_spreading/spreading.hpp"

namespace ptdoe::dem_spreading {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

TEST(Blade, ProfileCorners) {
  // Flat-bottomed: a rectangle behind the front face.
  const auto flat = blade_profile(1e-3, 1e-3, 100e-6, 0.0);
  ASSERT_EQ(flat.size(), 4u);
  EXPECT_EQ(flat[3], (std::pair{-1e-3, 0.0}));
  // Relief 10 deg: the rear bottom corner rises by (length - flat) tan(theta).
  const auto relieved = blade_profile(1e-3, 1e-3, 100e-6, 10 * kDeg);
  ASSERT_EQ(relieved.size(), 5u);
  EXPECT_NEAR(relieved[3].second, 900e-6 * std::tan(10 * kDeg), 1e-15);
  EXPECT_EQ(relieved[4], (std::pair{-100e-6, 0.0}));
  EXPECT_THROW(blade_profile(1e-3, 1e-4, 100e-6, 10 * kDeg), std::invalid_argument);  // the face would cut the top
  EXPECT_THROW(blade_profile(1e-3, 1e-3, 2e-3, 0.0), std::invalid_argument);
}

// The blade as the engine sees it: a sphere under the flat strip touches the bottom face; one
// under the relief face touches the inclined plane, at the distance of closed-form geometry; one
// ahead of the front face at mid-height touches the front.
TEST(Blade, WallContactsOfTheBladeFaces) {
  const double h = 100e-6, theta = 10 * kDeg, r = 20e-6;
  const dem::Wall blade = dem::Wall::prism({0.0, 0.0, h}, {1, 0, 0}, {0, 0, 1}, blade_profile(1e-3, 1e-3, 100e-6, theta), -1e-3, 1e-3);
  // Under the strip, 2 um overlap, normal straight down.
  auto hit = blade.touch({-50e-6, 0.0, h - r + 2e-6}, r, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->overlap, 2e-6, 1e-12);
  EXPECT_NEAR(hit->normal.z, -1.0, 1e-12);
  // Under the relief face 400 um behind the front: the face passes z = h + 300 um tan(theta) there.
  const double x = -400e-6, face = h + 300e-6 * std::tan(theta);
  const double z = face - r / std::cos(theta) + 1e-6 / std::cos(theta);  // 1 um into the face, measured along its normal
  hit = blade.touch({x, 0.0, z}, r, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->overlap, 1e-6, 1e-11);
  EXPECT_NEAR(hit->normal.z, -std::cos(theta), 1e-9);
  EXPECT_NEAR(hit->normal.x, -std::sin(theta), 1e-9);
  // Ahead of the front face.
  hit = blade.touch({r - 3e-6, 0.0, h + 500e-6}, r, 0.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->overlap, 3e-6, 1e-12);
  EXPECT_NEAR(hit->normal.x, 1.0, 1e-12);
  // Below the gap ahead of the front: nothing (no contact with the faces' extensions).
  EXPECT_FALSE(blade.touch({30e-6, 0.0, h - 30e-6}, 20e-6, 0.0));
}

// A small periodic strip spread at the fast speed: seconds to run, every mechanism on.
// `extra` (YAML) replaces keys of the base scene.
sim::ParameterSet tiny_scene(const sim::EngineInfo& info, const std::string& extra = "") {
  const std::string base = std::string("fidelity: quick\n"
                                       "u_tr: 0.1\n"
                                       "f_vib: 2000\n"
                                       "A_vib: 5e-6\n"
                                       "theta_rel: 0.0872664626\n"
                                       "sample: {length: 0.3e-3, width: 0.16e-3}\n"
                                       "blade: {length: 0.15e-3}\n"
                                       "powder: {dose: 0.2e-3}\n"
                                       "relax_time: 0.3e-3\n");
  YAML::Node written = YAML::Load(base);
  if (!extra.empty()) {
    for (const auto& item : YAML::Load(extra)) written[item.first.Scalar()] = item.second;
  }
  sim::Diagnostics d;
  const YAML::Node scene = sim::with_preset(info, written, "", d, "scene");
  EXPECT_TRUE(d.empty());
  sim::check_object(info.scene, scene, "scene", d);
  EXPECT_TRUE(d.empty()) << d.format("tiny scene");
  sim::ParameterSet p = sim::resolve_parameters(info.scene, scene);
  info.check(p);
  return p;
}

sim::TrialOutcome run_scene(const sim::ParameterSet& p, std::uint64_t seed) {
  const sim::EngineInfo info = engine_info();
  sim::TrialContext context;
  context.seed = seed;
  return info.make()->run(p, context);
}

// The trial's blade inside the engine, stepped over two vibration periods: a probe sphere under the
// flat strip finds the bottom at h_th + A/2 (1 - cos 2 pi f s) and one ahead of the front face finds
// the face at x_start + u s; the wall's velocity, which enters the contacts, is (u, 0,
// pi A f sin 2 pi f s). A doubled or halved amplitude, a phase that starts the bottom at the
// midpoint or a frequency off by 2 pi moves the bottom by a micrometre or more; the tolerance is
// round-off on micrometre lengths.
TEST(Blade, TheTrialsBladeOscillatesInsideTheEngine) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = tiny_scene(info, "f_vib: 2000\nA_vib: 5e-6\nu_tr: 0.1\n");
  const double h = p.number("h_th"), a = p.number("A_vib"), f = p.number("f_vib"), u = p.number("u_tr");
  const double x_start = -0.5 * p.number("sample.length"), flat = p.number("blade.flat");
  dem::EngineSettings settings;
  settings.gravity = {};
  settings.time_step = 1e-7;
  const dem::Material alumina{3820.0, 2.6e7, 0.3}, steel{8000.0, 193e9, 0.275};
  const dem::Interaction any{0.5, 0.3, 0.0, 0.0};
  dem::Engine engine({alumina, steel}, {{any, any}, {any, any}}, settings);
  engine.add_particle({0.0, 0.0, 1.0e-3}, 20e-6, 0);  // far above everything: the engine needs one to step
  for (long k = 0; k < 300; ++k) engine.step();
  const double start = engine.time();  // the blade starts after the heap's time, as in a trial
  const std::size_t blade = engine.add_wall(trial_blade(p, start));
  double lowest = 1.0, highest = 0.0;
  const long period_steps = std::lround(1.0 / f / settings.time_step);
  for (long k = 0; k <= 2 * period_steps; ++k) {
    if (k % 50 == 0) {
      const double t = engine.time(), s = t - start;
      const dem::Wall& wall = engine.walls()[blade];
      const double front = x_start + u * s;
      const double radius = 50e-6;
      // Under the middle of the flat strip, 40 um below the gap: the bottom is 40-45 um above its centre.
      const dem::Vec3 below{front - 0.5 * flat, 0.0, h - 40e-6};
      const auto bottom = wall.touch(below, radius, t);
      ASSERT_TRUE(bottom) << "step " << k;
      EXPECT_NEAR(bottom->normal.z, -1.0, 1e-12);
      const double z = below.z + radius - bottom->overlap;
      const double expected = h + 0.5 * a * (1.0 - std::cos(2.0 * kPi * f * s));
      EXPECT_NEAR(z, expected, 1e-12) << "s = " << s;
      lowest = std::min(lowest, z);
      highest = std::max(highest, z);
      // Ahead of the front face at mid-height of the blade.
      const dem::Vec3 ahead{front + 30e-6, 0.0, h + 200e-6};
      const auto face = wall.touch(ahead, radius, t);
      ASSERT_TRUE(face);
      EXPECT_NEAR(ahead.x - (radius - face->overlap), front, 1e-12);
      const dem::Vec3 v = wall.motion().speed(t);
      EXPECT_NEAR(v.x, u, 1e-12);
      EXPECT_NEAR(v.y, 0.0, 1e-15);
      EXPECT_NEAR(v.z, kPi * a * f * std::sin(2.0 * kPi * f * s), 1e-9);
    }
    engine.step();
  }
  EXPECT_NEAR(lowest, h, 1e-12);
  EXPECT_NEAR(highest, h + a, 1e-3 * a);  // sampled every 50 steps of 5000 per period: the crest within 1e-3 of A
}

TEST(SpreadingScene, SpreadsALayerUnderTheGap) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = tiny_scene(info);
  const sim::TrialOutcome out = run_scene(p, 1);
  const auto& r = out.responses;
  const auto& d = out.diagnostics;
  // The layer exists and is below the gap on average (the blade leaves nothing higher but what
  // rebounds), covers most of the sample and packs like a loose random packing.
  EXPECT_GT(d.at("particles_in_layer"), 20.0);
  EXPECT_LE(d.at("particles_left"), d.at("particles_in_heap"));
  EXPECT_LE(d.at("particles_in_heap"), d.at("particles_generated"));
  EXPECT_LT(r.at("LTD"), 0.0);
  EXPECT_GT(r.at("LTD"), -100e-6);
  EXPECT_NEAR(r.at("LTD"), r.at("mean_height") - 100e-6, 1e-15);
  EXPECT_GT(r.at("SCR"), 0.4);
  EXPECT_LE(r.at("SCR"), 1.0);
  EXPECT_GT(r.at("PD_tr"), 0.4);
  EXPECT_LT(r.at("PD_tr"), 0.8);
  EXPECT_GT(r.at("Sq"), r.at("Sa"));  // RMS exceeds the mean absolute deviation for any non-flat field
  EXPECT_LT(d.at("max_overlap_ratio"), 0.05);
  // Rebounds and the vibrating blade (A_vib 5 um) leave some tops above h_th + 1 um: in this tiny
  // strip 2 to 23 of 122-133 (up to 18 %) in eight runs with u_tr moved by up to 0.4 %, which
  // changes only the rounding; a blade that missed the powder would leave most of it above.
  EXPECT_LE(d.at("particles_above_gap"), 0.25 * d.at("particles_in_layer"));
  // The store gets the height map (rows along y) and the layer table.
  ASSERT_EQ(out.artifacts.size(), 2u);
  EXPECT_EQ(out.artifacts[0].name, "height_map");
  EXPECT_EQ(out.artifacts[0].shape, (std::vector<std::size_t>{81, 151}));  // 2 um steps over 0.16 x 0.3 mm
  EXPECT_EQ(out.artifacts[1].shape[0], static_cast<std::size_t>(d.at("particles_in_layer")));
}

// A shared heap is a copy of the one the trial would build itself: the same bits either way.
TEST(SpreadingScene, SharedHeapGivesTheSameTrialAsItsOwn) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet shared = tiny_scene(info, "heap: {seed: 7}\n");
  const sim::ParameterSet own = tiny_scene(info, "heap: {seed: 7, share: false}\n");
  const sim::TrialOutcome first = run_scene(shared, 1);
  const sim::TrialOutcome second = run_scene(shared, 2);  // the trial seed does not enter: the heap's does
  const sim::TrialOutcome alone = run_scene(own, 3);
  EXPECT_EQ(second.diagnostics.at("heap_reused"), 1.0);
  for (const auto& [name, value] : first.responses) {
    EXPECT_EQ(value, second.responses.at(name)) << name;
    EXPECT_EQ(value, alone.responses.at(name)) << name;
  }
}

// Vibration-less blades work (the paper's confirmation run), with or without an amplitude.
TEST(SpreadingScene, VibrationLessBlade) {
  const sim::EngineInfo info = engine_info();
  for (const char* blade : {"f_vib: 0\nA_vib: 0\n", "f_vib: 0\nA_vib: 5e-6\n"}) {
    std::string text = blade;
    const sim::TrialOutcome out = run_scene(tiny_scene(info, text), 1);
    EXPECT_LT(out.responses.at("LTD"), 0.0);
    EXPECT_GT(out.responses.at("SCR"), 0.4);
  }
}

// A skipped piece of work must not change the layer beyond what another heap would: over three
// heaps, the mean of LTD, SCR and Sq with and without the skip differ by less than three standard
// errors of that difference (seed-to-seed scatter pooled from both sets). Returns the mean of a
// diagnostic of the runs with the skip.
double expect_within_seed_scatter(const std::string& with_skip, const std::string& without, const std::string& diagnostic) {
  const sim::EngineInfo info = engine_info();
  std::map<std::string, std::vector<double>> on, off;
  double mean_diagnostic = 0.0;
  for (const int seed : {11, 12, 13}) {
    const std::string heap = "heap: {seed: " + std::to_string(seed) + "}\n";
    const sim::TrialOutcome a = run_scene(tiny_scene(info, heap + with_skip), 1);
    const sim::TrialOutcome b = run_scene(tiny_scene(info, heap + without), 1);
    mean_diagnostic += a.diagnostics.at(diagnostic) / 3.0;
    for (const char* name : {"LTD", "SCR", "Sq"}) {
      on[name].push_back(a.responses.at(name));
      off[name].push_back(b.responses.at(name));
    }
  }
  auto mean = [](const std::vector<double>& v) { return (v[0] + v[1] + v[2]) / 3.0; };
  auto var = [&](const std::vector<double>& v) {
    const double m = mean(v);
    return ((v[0] - m) * (v[0] - m) + (v[1] - m) * (v[1] - m) + (v[2] - m) * (v[2] - m)) / 2.0;
  };
  for (const auto& [name, values] : on) {
    const double error = std::sqrt(0.5 * (var(values) + var(off[name])) * 2.0 / 3.0);
    EXPECT_LT(std::abs(mean(values) - mean(off[name])), 3.0 * error) << name << " with " << with_skip;
  }
  return mean_diagnostic;
}

// Resting settled particles far from the blade (the resting distance cut to 60 um so that a good
// part of this short strip does rest).
TEST(SpreadingScene, RestingFarParticlesKeepsTheResponsesWithinTheSeedScatter) {
  const double rested = expect_within_seed_scatter("skip: {freeze: true, freeze_distance: 60e-6}\n", "skip: {freeze: false}\n", "frozen_fraction");
  EXPECT_GT(rested, 0.05);  // the switch did something
}

// Removing what is pushed over the far plate against keeping it on the substrate beyond.
TEST(SpreadingScene, RemovingTheSpillKeepsTheResponsesWithinTheSeedScatter) {
  const double left = expect_within_seed_scatter("skip: {remove_spilled: true}\n", "skip: {remove_spilled: false}\n", "particles_left");
  EXPECT_GT(left, 0.0);
}

// Leaving out the drag of still air (the paper's powder is coarse enough for it not to matter).
TEST(SpreadingScene, LeavingOutAirDragKeepsTheResponsesWithinTheSeedScatter) {
  expect_within_seed_scatter("air_drag: false\n", "air_drag: true\n", "particles_in_layer");
}

}  // namespace
}  // namespace ptdoe::dem_spreading
