#include <cmath>
#include <map>
#include <numbers>
#include <set>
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

// The trials of this file share heaps as the trials of one run do (the tests' own cache).
sim::SharedCache& test_cache() {
  static sim::SharedCache cache;
  return cache;
}

sim::TrialOutcome run_scene(const sim::ParameterSet& p, std::uint64_t seed, std::uint64_t shared_seed = 0) {
  const sim::EngineInfo info = engine_info();
  sim::TrialContext context;
  context.seed = seed;
  context.shared_seed = shared_seed;
  context.cache = &test_cache();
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

// With `blade.ramp` the blade speeds up from rest at a constant acceleration: over 20 um at 0.1 m/s
// it takes T = 2 x 20 um / 0.1 m/s = 0.4 ms, its front at u s^2 / 2T before and u (s - T/2) after,
// its speed u s / T then u. Checked on the front face's position, as a particle ahead of it sees it.
TEST(Blade, RampsUpFromRestOverItsDistance) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = tiny_scene(info, "u_tr: 0.1\nblade: {length: 0.15e-3, ramp: 20e-6}\n");
  const double u = 0.1, ramp_time = 0.4e-3, x_start = -0.5 * p.number("sample.length"), h = p.number("h_th");
  const double start = 2e-3;
  const dem::Wall wall = trial_blade(p, start);
  for (const double s : {0.0, 0.1e-3, 0.2e-3, 0.4e-3, 0.7e-3, 2e-3}) {
    const double moved = s < ramp_time ? 0.5 * u * s * s / ramp_time : u * (s - 0.5 * ramp_time);
    const double front = x_start + moved, radius = 50e-6;
    const dem::Vec3 ahead{front + 30e-6, 0.0, h + 200e-6};
    const auto face = wall.touch(ahead, radius, start + s);
    ASSERT_TRUE(face) << "s = " << s;
    EXPECT_NEAR(ahead.x - (radius - face->overlap), front, 1e-12) << "s = " << s;
    EXPECT_NEAR(wall.motion().speed(start + s).x, u * std::min(1.0, s / ramp_time), 1e-12) << "s = " << s;
  }
  EXPECT_NEAR(wall.motion().offset(start + ramp_time).x, 20e-6, 1e-15);  // the ramp's distance, covered in T
  // Without a ramp the blade is at u_tr from the start, to the bit as before the ramp existed.
  const dem::Wall sudden = trial_blade(tiny_scene(info, "u_tr: 0.1\n"), start);
  EXPECT_EQ(sudden.motion().speed(start).x, u);
  const double later = start + 1e-4;
  EXPECT_EQ(sudden.motion().offset(later).x, u * (later - start));
}

// Where the powder is generated, by hand, on the tiny scene's 0.3 x 0.16 mm sample (h_th 100 um;
// the quick preset's 0.6 mm factory): by default over the whole sample from the end plates' top to
// 0.6 mm above it; with footprint 0.5 over its first half along x only (the start end, -0.15 to 0
// mm), the width whole; the compact build as tall as 1e-12 m3 of solid at fill 0.3 needs over
// that half: 1e-12 / (0.3 x 0.15 mm x 0.16 mm) = 0.1389 mm.
TEST(SpreadingScene, GenerationBoxCoversTheFootprintFromTheStartEnd) {
  const sim::EngineInfo info = engine_info();
  const GenerationBox whole = generation_box(tiny_scene(info), 1e-12);
  EXPECT_DOUBLE_EQ(whole.low.x, -0.15e-3);
  EXPECT_DOUBLE_EQ(whole.high.x, 0.15e-3);
  EXPECT_DOUBLE_EQ(whole.low.y, -0.08e-3);
  EXPECT_DOUBLE_EQ(whole.high.y, 0.08e-3);
  EXPECT_DOUBLE_EQ(whole.low.z, 100e-6);
  EXPECT_DOUBLE_EQ(whole.high.z, 100e-6 + 0.6e-3);
  const GenerationBox half = generation_box(tiny_scene(info, "heap: {footprint: 0.5}\n"), 1e-12);
  EXPECT_DOUBLE_EQ(half.low.x, -0.15e-3);
  EXPECT_NEAR(half.high.x, 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(half.high.y, 0.08e-3);
  EXPECT_DOUBLE_EQ(half.high.z, 100e-6 + 0.6e-3);
  const GenerationBox compact = generation_box(tiny_scene(info, "heap: {build: compact, footprint: 0.5}\n"), 1e-12);
  EXPECT_EQ(compact.low.z, 0.0);
  EXPECT_NEAR(compact.high.z, 1e-12 / (0.3 * 0.15e-3 * 0.16e-3), 1e-12 * compact.high.z);
}

TEST(SpreadingScene, SpreadsALayerUnderTheGap) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = tiny_scene(info);
  const sim::TrialOutcome out = run_scene(p, 1);
  const auto& r = out.responses;
  const auto& d = out.diagnostics;
  // The blade scrapes at h_th and above: the layer cannot average above the gap, and a blade that
  // missed the powder would leave the whole heap (hundreds of um). Particles are conserved.
  EXPECT_LT(r.at("LTD"), 0.0);
  EXPECT_NEAR(r.at("LTD"), r.at("mean_height") - 100e-6, 1e-15);
  EXPECT_LE(d.at("particles_left"), d.at("particles_in_heap"));
  EXPECT_LE(d.at("particles_in_heap"), d.at("particles_generated"));
  EXPECT_GT(r.at("Sq"), r.at("Sa"));  // RMS exceeds the mean absolute deviation for any non-flat field
  EXPECT_LT(d.at("max_overlap_ratio"), 0.05);
  // The responses against what the trial stored, worked out here independently: the layer table
  // holds exactly the particles whose centres lie over the sample (0.3 x 0.16 mm), their solid
  // volume over the sample's area times h_th is PD_th, over the area times the mean height PD_tr;
  // the stored 2 um height map gives the mean height, Sq and SCR again on a grid twice as coarse as
  // the metrics' 1 um one (rims sampled more coarsely: 2 % on heights, 0.02 on coverage).
  ASSERT_EQ(out.artifacts.size(), 2u);
  const auto& table = out.artifacts[1];
  ASSERT_EQ(table.shape.size(), 2u);
  ASSERT_EQ(table.shape[1], 5u);
  EXPECT_EQ(table.shape[0], static_cast<std::size_t>(d.at("particles_in_layer")));
  EXPECT_GT(table.shape[0], 20u);
  const double length = 0.3e-3, width = 0.16e-3, area = length * width;
  double volume = 0.0;
  for (std::size_t k = 0; k < table.shape[0]; ++k) {
    const double diameter = table.values[5 * k + 1], x = table.values[5 * k + 2], y = table.values[5 * k + 3], z = table.values[5 * k + 4];
    EXPECT_LE(std::abs(x), 0.5 * length);
    EXPECT_LE(std::abs(y), 0.5 * width);
    EXPECT_GT(z, 0.0);
    volume += kPi / 6.0 * diameter * diameter * diameter;
  }
  EXPECT_NEAR(r.at("PD_th"), volume / (area * 100e-6), 1e-9 * r.at("PD_th"));
  EXPECT_NEAR(r.at("PD_tr"), volume / (area * r.at("mean_height")), 1e-9 * r.at("PD_tr"));
  const auto& map = out.artifacts[0];
  ASSERT_EQ(map.shape, (std::vector<std::size_t>{81, 151}));  // 2 um steps over 0.16 x 0.3 mm
  double sum = 0.0, sum2 = 0.0, covered = 0.0, weights = 0.0;
  for (std::size_t j = 0; j < map.shape[0]; ++j) {
    for (std::size_t i = 0; i < map.shape[1]; ++i) {
      const double w = (i == 0 || i + 1 == map.shape[1] ? 0.5 : 1.0) * (j == 0 || j + 1 == map.shape[0] ? 0.5 : 1.0);
      const double h = map.values[j * map.shape[1] + i];
      sum += w * h;
      sum2 += w * h * h;
      weights += w;
      covered += h > 0.0;
    }
  }
  const double mean = sum / weights;
  EXPECT_NEAR(mean, r.at("mean_height"), 0.02 * r.at("mean_height"));
  EXPECT_NEAR(std::sqrt(sum2 / weights - mean * mean), r.at("Sq"), 0.02 * r.at("Sq"));
  EXPECT_NEAR(covered / static_cast<double>(map.values.size()), r.at("SCR"), 0.02);
  // Rebounds and the vibrating blade (A_vib 5 um) leave some tops above h_th + 1 um: in this tiny
  // strip 2 to 23 of 122-133 (up to 18 %) in eight runs with u_tr moved by up to 0.4 %, which
  // changes only the rounding; a blade that missed the powder would leave most of it above.
  EXPECT_LE(d.at("particles_above_gap"), 0.25 * d.at("particles_in_layer"));
  EXPECT_EQ(out.artifacts[0].name, "height_map");
  // The bed's bottom: a share, and a median slide no longer than the sample (a grain cannot slide
  // past the far end and stay, and one removed counts as reaching it).
  EXPECT_GE(d.at("substrate_slid_fraction"), 0.0);
  EXPECT_LE(d.at("substrate_slid_fraction"), 1.0);
  EXPECT_LE(std::abs(d.at("substrate_slide")), length);
}

// The slide of the bed's bottom, by hand: five grains at x = 0..4 um; after the pass grain 1
// stayed, grain 2 moved back 1 um, grain 3 forward 30 um, grain 4 forward 10 um and grain 5 was
// removed (counted as reaching the far end at 50 um, 46 um from where it lay). Sorted displacements
// -1, 0, 10, 30, 46: the median 10 um; over a 20 um threshold the third and the fifth slid (2 of
// 5). One grain fewer gives an even count, whose median is the middle pair's mean. A grain beyond
// the far end when the pass starts cannot move back to it by being removed (0, not negative).
TEST(SubstrateSlide, MedianAndSlidShareOfTheBottomGrains) {
  const std::vector<SubstrateGrain> before = {{11, 0.0}, {12, 1e-6}, {13, 2e-6}, {14, 3e-6}, {15, 4e-6}};
  const std::vector<SubstrateGrain> after = {{14, 13e-6}, {99, 0.0}, {12, 0.0}, {11, 0.0}, {13, 32e-6}};  // any order, others among them
  const SubstrateSlide s = substrate_slide(before, after, 50e-6, 20e-6);
  EXPECT_EQ(s.grains, 5u);
  EXPECT_NEAR(s.median, 10e-6, 1e-18);
  EXPECT_DOUBLE_EQ(s.slid_fraction, 0.4);
  const SubstrateSlide even = substrate_slide({before.begin(), before.end() - 1}, after, 50e-6, 20e-6);  // -1, 0, 10, 30
  EXPECT_NEAR(even.median, 5e-6, 1e-18);
  EXPECT_DOUBLE_EQ(even.slid_fraction, 0.25);
  const SubstrateSlide beyond = substrate_slide({{7, 60e-6}}, {}, 50e-6, 20e-6);
  EXPECT_EQ(beyond.median, 0.0);
  EXPECT_DOUBLE_EQ(beyond.slid_fraction, 1.0);  // it left
  const SubstrateSlide none = substrate_slide({}, after, 50e-6, 20e-6);
  EXPECT_EQ(none.grains, 0u);
  EXPECT_EQ(none.slid_fraction, 0.0);
}

// A shared heap is a copy of the one the trial would build itself: the same bits either way. By
// default the heap follows the seed the trials of a replicate share (the plan's), not the trial's.
TEST(SpreadingScene, SharedHeapGivesTheSameTrialAsItsOwn) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet shared = tiny_scene(info);
  const sim::ParameterSet own = tiny_scene(info, "heap: {share: false}\n");
  const sim::TrialOutcome first = run_scene(shared, 1, 7);
  const sim::TrialOutcome second = run_scene(shared, 2, 7);  // the trial seed does not enter: the replicate's does
  const sim::TrialOutcome alone = run_scene(own, 3, 7);
  EXPECT_EQ(second.diagnostics.at("heap_reused"), 1.0);
  for (const auto& [name, value] : first.responses) {
    EXPECT_EQ(value, second.responses.at(name)) << name;
    EXPECT_EQ(value, alone.responses.at(name)) << name;
  }
}

// Without a cache (a trial run alone) nothing is shared: each run builds its own heap.
TEST(SpreadingScene, WithoutACacheEveryTrialBuildsItsHeap) {
  const sim::EngineInfo info = engine_info();
  const sim::ParameterSet p = tiny_scene(info, "heap: {seed: 13, min_settle_time: 0.1e-3}\npowder: {dose: 0.05e-3}\nu_tr: 1.0\nrelax_time: 0\n");
  sim::TrialContext alone;
  alone.seed = 1;
  EXPECT_EQ(info.make()->run(p, alone).diagnostics.at("heap_reused"), 0.0);
  EXPECT_EQ(info.make()->run(p, alone).diagnostics.at("heap_reused"), 0.0);
}

// The scheduling cost: the blade's travel time over the time step, times the powder over the
// sample. The quick strip (0.4 mm sample, 0.25 mm blade, relax 1 ms) at 0.01 m/s travels 65 ms + 1
// ms, at 0.1 m/s 6.5 + 1 ms: 66 / 7.5 = 8.8 times the cost; twice the width is twice the cost.
TEST(SpreadingScene, CostFollowsTravelTimeAndPowder) {
  const sim::EngineInfo info = engine_info();
  auto at = [&](const char* extra) {
    YAML::Node scene = YAML::Load(std::string("{fidelity: quick, relax_time: 1 ms, blade: {length: 0.25 mm}, ") + extra + "}");
    sim::Diagnostics d;
    scene = sim::with_preset(info, scene, "", d, "scene");
    return spreading_cost(sim::resolve_parameters(info.scene, scene));
  };
  const double slow = at("u_tr: 0.01 m/s, sample: {length: 0.4 mm, width: 0.2 mm}");
  EXPECT_NEAR(at("u_tr: 0.1 m/s, sample: {length: 0.4 mm, width: 0.2 mm}") / slow, 7.5 / 66.0, 1e-12);
  EXPECT_NEAR(at("u_tr: 0.01 m/s, sample: {length: 0.4 mm, width: 0.4 mm}") / slow, 2.0, 1e-12);
  EXPECT_TRUE(info.cost);
}

// Which seed builds the heap (`heap.seed`, read by TrialContext::seed_from_setting): a fixed one,
// the replicate's (the default), or the trial's own.
TEST(SpreadingScene, HeapSeedFollowsTheReplicateUnlessFixed) {
  sim::TrialContext in_plan;
  in_plan.seed = 11;
  in_plan.shared_seed = 29;
  EXPECT_EQ(in_plan.seed_from_setting(0), 29u);
  EXPECT_EQ(in_plan.seed_from_setting(-1), 11u);
  EXPECT_EQ(in_plan.seed_from_setting(5), 5u);
  sim::TrialContext alone;  // doe sim, a test: no replicate, the scene's seed
  alone.seed = 3;
  EXPECT_EQ(alone.seed_from_setting(0), 3u);
  // The plan's seeds: every replicate its own, none a trial's, none 0.
  std::set<std::uint64_t> seen;
  for (std::uint64_t plan = 1; plan <= 50; ++plan) {
    for (int replicate = 1; replicate <= 20; ++replicate) {
      const std::uint64_t s = sim::replicate_seed(plan, replicate);
      EXPECT_NE(s, 0u);
      EXPECT_TRUE(seen.insert(s).second) << plan << " " << replicate;
      for (int trial = 1; trial <= 81; ++trial) EXPECT_NE(s, sim::trial_seed(plan, trial));
    }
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

// A skip switch on the same heap as its reference run. A skipped piece of work changes the
// rounding, and the layer under a blade amplifies rounding the way it amplifies any disturbance, so
// the paired layers are not the same bits; a skip that changed the physics would move them by far
// more. Stated tolerance: the mean thickness and Sq within a quarter of the median diameter
// (21 um / 4), the coverage within 5 points; seen on heap 11: 0.8 um, 2.1 um and 0.3 points for
// resting, 0.8 um, 1.4 um and 1.5 points for the spill. (How far each skip moves the responses over
// many heaps, and what it saves, is the spreading benchmark's --ablations table.)
void expect_same_layer_within_a_quarter_diameter(const sim::TrialOutcome& with, const sim::TrialOutcome& without) {
  const double quarter = 0.25 * 21e-6;
  EXPECT_NEAR(with.responses.at("LTD"), without.responses.at("LTD"), quarter);
  EXPECT_NEAR(with.responses.at("Sq"), without.responses.at("Sq"), quarter);
  EXPECT_NEAR(with.responses.at("SCR"), without.responses.at("SCR"), 0.05);
}

// Resting far particles: with the resting distance cut to 60 um a good part of this short strip
// rests (the engine's own test shows a resting particle is not integrated and wakes when touched);
// without the switch nothing does. The heap is shared: the switch does not enter it.
TEST(SpreadingScene, RestingFarParticlesRestsSomeAndKeepsTheLayer) {
  const sim::EngineInfo info = engine_info();
  const sim::TrialOutcome with = run_scene(tiny_scene(info, "heap: {seed: 11}\nskip: {freeze: true, freeze_distance: 60e-6}\n"), 1);
  const sim::TrialOutcome without = run_scene(tiny_scene(info, "heap: {seed: 11}\nskip: {freeze: false}\n"), 1);
  EXPECT_EQ(without.diagnostics.at("heap_reused"), 1.0);
  EXPECT_GT(with.diagnostics.at("frozen_fraction"), 0.05);
  EXPECT_EQ(without.diagnostics.at("frozen_fraction"), 0.0);
  expect_same_layer_within_a_quarter_diameter(with, without);
}

// Removing the spill: particles pushed over the far plate (and, while the heap forms, any that
// fall outside the plates) are removed: here most of the heap (seen: 331 of 480) goes over the far
// plate. With the switch off only strays leave (the simulated domain's bounds, a crushed particle;
// seen: 2 of 549). The layer in the sample is kept.
TEST(SpreadingScene, RemovingTheSpillRemovesOnlyWhatLeftTheSample) {
  const sim::EngineInfo info = engine_info();
  const sim::TrialOutcome with = run_scene(tiny_scene(info, "heap: {seed: 11}\nskip: {remove_spilled: true}\n"), 1);
  const sim::TrialOutcome without = run_scene(tiny_scene(info, "heap: {seed: 11}\nskip: {remove_spilled: false}\n"), 1);
  const double heap_with = with.diagnostics.at("particles_in_heap"), heap_without = without.diagnostics.at("particles_in_heap");
  EXPECT_GT(heap_with - with.diagnostics.at("particles_left"), 0.25 * heap_with);
  EXPECT_LE(heap_without - without.diagnostics.at("particles_left"), 0.01 * heap_without);
  expect_same_layer_within_a_quarter_diameter(with, without);
  // The spill kept on the substrate just beyond a thin far plate (10 um: from 0.16 mm on, below the
  // blade's gap, so the blade leaves it there) is not the layer: every particle of the layer's table
  // lies over the 0.3 x 0.16 mm sample, though some are left within 0.03 mm of its far end.
  const sim::TrialOutcome thin =
      run_scene(tiny_scene(info, "heap: {seed: 11}\nskip: {remove_spilled: false}\nplates: {thickness: 10e-6}\n"), 1);
  const auto& table = thin.artifacts[1];
  ASSERT_EQ(table.name, "layer");
  EXPECT_GT(thin.diagnostics.at("particles_left"), thin.diagnostics.at("particles_in_layer") + 10);
  for (std::size_t k = 0; k < table.shape[0]; ++k) {
    EXPECT_LE(std::abs(table.values[5 * k + 2]), 0.5 * 0.3e-3) << "particle " << k;
    EXPECT_LE(std::abs(table.values[5 * k + 3]), 0.5 * 0.16e-3) << "particle " << k;
  }
}

}  // namespace
}  // namespace ptdoe::dem_spreading

