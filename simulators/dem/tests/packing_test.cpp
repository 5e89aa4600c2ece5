#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "ptdoe/dem/packing.hpp"
#include "ptdoe/dem/repose.hpp"

namespace ptdoe::dem {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Packing, SlabVolumeOfASphere) {
  const double r = 2.0;
  EXPECT_NEAR(sphere_slab_volume(0.0, r, -5.0, 5.0), 4.0 / 3.0 * kPi * r * r * r, 1e-12);
  EXPECT_NEAR(sphere_slab_volume(0.0, r, 0.0, 5.0), 2.0 / 3.0 * kPi * r * r * r, 1e-12);
  // A cap of height h: pi h^2 (3 r - h) / 3.
  const double h = 0.5;
  EXPECT_NEAR(sphere_slab_volume(0.0, r, r - h, 10.0), kPi * h * h * (3 * r - h) / 3.0, 1e-12);
  EXPECT_EQ(sphere_slab_volume(0.0, r, 3.0, 4.0), 0.0);
}

TEST(Packing, InsertionLeavesNoOverlaps) {
  std::mt19937_64 random(9);
  std::vector<double> radii;
  for (int i = 0; i < 2000; ++i) radii.push_back(i % 10 == 0 ? 20e-6 : 5e-6);
  const Vec3 lo{0, 0, 0}, hi{1e-3, 1e-3, 0.5e-3};
  for (bool periodic : {false, true}) {
    const auto placed = insert_without_overlap(radii, lo, hi, random, 1000, periodic);
    ASSERT_EQ(placed.size(), radii.size());
    for (std::size_t i = 0; i < placed.size(); ++i) {
      const auto& a = placed[i];
      EXPECT_GE(a.centre.x - a.radius, lo.x);
      EXPECT_LE(a.centre.z + a.radius, hi.z);
      if (!periodic) {
        EXPECT_GE(a.centre.y - a.radius, lo.y);
      }
      for (std::size_t j = i + 1; j < placed.size(); ++j) {
        const auto& b = placed[j];
        double dy = b.centre.y - a.centre.y;
        if (periodic) dy -= 1e-3 * std::nearbyint(dy / 1e-3);
        const double d2 = std::pow(b.centre.x - a.centre.x, 2) + dy * dy + std::pow(b.centre.z - a.centre.z, 2);
        ASSERT_GE(d2, std::pow(a.radius + b.radius, 2)) << i << " " << j;
      }
    }
  }
}

// Spheres on the surface of a 30-degree cone (tops on z = H - tan(30 deg) rho): the fitted flank
// angle is 30 degrees (the bins sample the surface exactly, so to 0.1 degree).
TEST(Packing, HeapSlopeOfAKnownCone) {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  const double r = 5e-6, height = 3e-4, slope = std::tan(30.0 * kPi / 180.0);
  for (int k = 0; k < 4000; ++k) {
    const double rho = 5e-4 * (k + 0.5) / 4000.0, phi = 2.399963 * k;  // golden-angle spiral
    centres.push_back({rho * std::cos(phi), rho * std::sin(phi), height - slope * rho - r});
    radii.push_back(r);
  }
  const SlopeFit fit = heap_slope(centres, radii, 1e-4, 4e-4, 12);
  EXPECT_NEAR(fit.angle * 180.0 / kPi, 30.0, 0.1);
  EXPECT_GT(fit.r2, 0.99);
  EXPECT_THROW(heap_slope(centres, radii, 4e-4, 1e-4, 12), std::invalid_argument);
}

// The 30-degree cone at rest and one grain falling through the fit's range at 50 mm/s, 1 mm above
// the surface (as one let go of by the rising cylinder's wall): with every particle its bin's top
// is the grain's and the envelope's slope is far from 30 deg; the resting particles alone give 30
// deg again (to 0.1, as above) and the grain is counted as left out. A particle exactly at the rest
// speed is not at rest (the settling test counts those below it).
TEST(Packing, AFallingGrainIsNoPartOfTheHeapsFlank) {
  std::vector<Vec3> centres, velocities;
  std::vector<double> radii;
  const double r = 5e-6, height = 3e-4, slope = std::tan(30.0 * kPi / 180.0), rest_speed = 5e-3;
  for (int k = 0; k < 4000; ++k) {
    const double rho = 5e-4 * (k + 0.5) / 4000.0, phi = 2.399963 * k;  // golden-angle spiral
    centres.push_back({rho * std::cos(phi), rho * std::sin(phi), height - slope * rho - r});
    radii.push_back(r);
    velocities.push_back({0.0, k % 2 == 0 ? 1e-3 : -2e-3, 0.0});  // creeping, below the rest speed
  }
  centres.push_back({3.5e-4, 0.0, height - slope * 3.5e-4 + 1e-3});
  radii.push_back(r);
  velocities.push_back({0.0, 0.0, -5e-2});
  centres.push_back({2e-4, 0.0, height - slope * 2e-4 + 5e-4});
  radii.push_back(r);
  velocities.push_back({rest_speed, 0.0, 0.0});
  EXPECT_GT(std::abs(heap_slope(centres, radii, 1e-4, 4e-4, 12).angle * 180.0 / kPi - 30.0), 5.0);
  const RestingParticles surface = resting_particles(centres, radii, velocities, rest_speed);
  EXPECT_EQ(surface.left_out, 2u);
  EXPECT_EQ(surface.centres.size(), 4000u);
  EXPECT_EQ(surface.radii.size(), 4000u);
  const SlopeFit fit = heap_slope(surface.centres, surface.radii, 1e-4, 4e-4, 12);
  EXPECT_NEAR(fit.angle * 180.0 / kPi, 30.0, 0.1);
  EXPECT_GT(fit.r2, 0.99);
  velocities.pop_back();
  EXPECT_THROW(resting_particles(centres, radii, velocities, rest_speed), std::invalid_argument);
}

// A lopsided heap: a 30-degree flank where x > 0, a 20-degree one where x < 0 (tops on
// z = H - tan(angle) rho). The highest tops over every azimuth are the gentler side's (higher at
// each radius), so heap_slope finds 20 deg; the eight sectors (four on each side, their edges on
// the x = 0 line) find 30 and 20 each, 25 deg on average, a spread of sqrt(8 * 25 / 7) = 5.35 deg.
// The bins sample each surface exactly, so to 0.3 degree.
TEST(Packing, HeapSectorSlopesOfALopsidedCone) {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  const double r = 5e-6, height = 3e-4;
  for (int k = 0; k < 16000; ++k) {
    const double rho = 5e-4 * (k + 0.5) / 16000.0, phi = 2.399963 * k;  // golden-angle spiral
    const double x = rho * std::cos(phi), y = rho * std::sin(phi);
    const double slope = std::tan((x > 0.0 ? 30.0 : 20.0) * kPi / 180.0);
    centres.push_back({x, y, height - slope * rho - r});
    radii.push_back(r);
  }
  EXPECT_NEAR(heap_slope(centres, radii, 1e-4, 4e-4, 12).angle * 180.0 / kPi, 20.0, 0.3);
  const SectorSlopes sectors = heap_sector_slopes(centres, radii, 1e-4, 4e-4, 12, 8);
  ASSERT_EQ(sectors.angles.size(), 8u);
  int steep = 0;
  for (const double a : sectors.angles) {
    const double degrees = a * 180.0 / kPi;
    EXPECT_TRUE(std::abs(degrees - 30.0) < 0.3 || std::abs(degrees - 20.0) < 0.3) << degrees;
    steep += degrees > 25.0;
  }
  EXPECT_EQ(steep, 4);
  EXPECT_NEAR(sectors.mean * 180.0 / kPi, 25.0, 0.3);
  EXPECT_NEAR(sectors.spread * 180.0 / kPi, std::sqrt(8.0 * 25.0 / 7.0), 0.3);
  // A sector holding nothing is left out, not fitted.
  std::vector<Vec3> half;
  std::vector<double> half_radii;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    if (centres[i].x > 0.0) half.push_back(centres[i]), half_radii.push_back(r);
  }
  EXPECT_EQ(heap_sector_slopes(half, half_radii, 1e-4, 4e-4, 12, 8).angles.size(), 4u);
}

// A drum's surface: tops on the laboratory line z = -tan(30 deg) x (rising towards -x), the
// particles given in a drum frame turned by 0.4 rad. Turned back, the fit finds 30 degrees (the bins
// sample the line exactly: to 0.1 degree); with the wrong tilt it does not.
TEST(Packing, DrumSurfaceSeenFromTheTurnedDrum) {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  const double r = 5e-6, slope = std::tan(30.0 * kPi / 180.0), tilt = 0.4;
  const double c = std::cos(tilt), s = std::sin(tilt);
  for (int k = 0; k < 2000; ++k) {
    const double x = -3e-4 + 6e-4 * (k + 0.5) / 2000.0;
    for (double depth : {0.0, 2.0 * r, 4.0 * r}) {  // a few layers below the top one
      const double z = -slope * x - r - depth;
      centres.push_back({x * c - z * s, 1e-5 * (k % 7), x * s + z * c});  // laboratory -> drum frame
      radii.push_back(r);
    }
  }
  const SlopeFit fit = drum_surface(centres, radii, tilt, 2.5e-4, 16);
  EXPECT_NEAR(fit.angle * 180.0 / kPi, 30.0, 0.1);
  EXPECT_GT(fit.r2, 0.99);
  EXPECT_NEAR(drum_surface(centres, radii, 0.0, 2.5e-4, 16).angle * 180.0 / kPi, 30.0 - 0.4 * 180.0 / kPi, 0.5);
}

// n samples of a straight run of the surface angle from `from` towards `to`, every other one raised by
// `wiggle`.
void ramp(std::vector<double>& angles, double from, double to, int n, double wiggle = 0.0) {
  for (int k = 0; k < n; ++k) angles.push_back(from + (to - from) * k / n + (k % 2 ? wiggle : 0.0));
}

// Avalanches in a sawtooth: rises to 36 and 37 deg, falls to 28 and 27, then rises without failing.
// Wiggles of 0.5 deg (below the 2 deg drop) are not avalanches.
TEST(Packing, AvalanchesOfASawtooth) {
  std::vector<double> angles;
  for (const auto& [from, to, n] : {std::tuple{20, 36, 40}, {36, 28, 5}, {28, 37, 30}, {37, 27, 6}, {27, 33, 20}}) ramp(angles, from, to, n, 0.5);
  const Avalanches found = find_avalanches(angles, 2.0);
  ASSERT_EQ(found.peaks.size(), 2u);
  ASSERT_EQ(found.rests.size(), 2u);
  // Each peak is the highest sample before the fall (the last rising sample with its wiggle).
  EXPECT_NEAR(found.peaks[0], 36.0, 0.6);
  EXPECT_NEAR(found.peaks[1], 37.0, 0.6);
  EXPECT_NEAR(found.rests[0], 28.0, 1e-12);
  EXPECT_NEAR(found.rests[1], 27.0, 1e-12);
  EXPECT_TRUE(find_avalanches(std::vector<double>(10, 30.0), 2.0).peaks.empty());
}

// A freshly settled bed that slumps as the drum starts (3.9 to 4.3 deg, then down to 2.2: a drop of
// 2.1 deg, past the 2 deg threshold) was never lifted to failure. Only the two avalanches after the
// drum has raised the surface count (36 and 35 deg, falling to 28 and 27); the slump's low is no
// rest angle. Counting the slump put a 4.3 deg "avalanche" into a 1.5 mm drum's mean (29.5 for 34.6).
TEST(Packing, ASettlingSlumpAtTheStartIsNoAvalanche) {
  std::vector<double> angles = {3.9, 4.1, 4.3, 3.6, 2.8, 2.2, 2.4};
  for (const auto& [from, to, n] : {std::tuple{2.4, 36.0, 60}, {36.0, 28.0, 5}, {28.0, 35.0, 30}, {35.0, 27.0, 6}, {27.0, 30.0, 10}}) ramp(angles, from, to, n);
  const Avalanches found = find_avalanches(angles, 2.0);
  ASSERT_EQ(found.peaks.size(), 2u);
  ASSERT_EQ(found.rests.size(), 2u);
  EXPECT_NEAR(found.peaks[0], 36.0, 0.6);
  EXPECT_NEAR(found.peaks[1], 35.0, 0.3);
  EXPECT_NEAR(found.rests[0], 28.0, 1e-12);
  EXPECT_NEAR(found.rests[1], 27.0, 1e-12);
  // A surface already near its angle when the drum starts: the first failure, before the drum has
  // lifted it by the drop, is left out too; the next one counts.
  std::vector<double> steep = {35.0, 35.5, 36.0, 31.0, 29.0};
  for (int k = 1; k <= 16; ++k) steep.push_back(29.0 + 0.5 * k);
  for (int k = 1; k <= 8; ++k) steep.push_back(37.0 - k);
  const Avalanches later = find_avalanches(steep, 2.0);
  ASSERT_EQ(later.peaks.size(), 1u);
  EXPECT_NEAR(later.peaks[0], 37.0, 1e-12);
}

// The spread of a run's avalanches: peaks at 30, 34 and 32 deg (straight ramps, 5 deg falls) have
// a sample standard deviation of 2 deg (the n - 1 form; n would give 1.63); one peak has none.
TEST(Packing, AvalanchePeaksSpread) {
  std::vector<double> angles;
  for (const double peak : {30.0, 34.0, 32.0}) {
    for (int k = 0; k <= 10; ++k) angles.push_back(peak - 5.0 + 0.5 * k);
    for (int k = 1; k <= 10; ++k) angles.push_back(peak - 0.5 * k);
  }
  const Avalanches found = find_avalanches(angles, 2.0);
  ASSERT_EQ(found.peaks.size(), 3u);
  EXPECT_NEAR(found.peak_spread(), 2.0, 1e-12);
  Avalanches one;
  one.peaks = {33.0};
  EXPECT_TRUE(std::isnan(one.peak_spread()));
}

TEST(Packing, ImpossibleInsertionSaysSo) {
  std::mt19937_64 random(1);
  const std::vector<double> radii(200, 10e-6);
  try {
    insert_without_overlap(radii, {0, 0, 0}, {5e-5, 5e-5, 5e-5}, random, 50);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("found no free place"), std::string::npos) << error.what();
  }
}

// A LIGGGHTS dump of two frames (the format `dump custom` writes; three atoms each).
std::string two_frames() {
  auto frame = [](int step, double z) {
    return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff pp ff\n0 0.001\n0 0.001\n0 0.0012\n"
           "ITEM: ATOMS id type radius x y z vx vy vz \n1 1 1e-05 1e-4 2e-4 " + std::to_string(z) + " 0 0 -0.1 \n"
           "2 1 2e-05 3e-4 2e-4 " + std::to_string(z) + " 0 0 -0.2\n3 1 1.5e-05 5e-4 2e-4 " + std::to_string(z) + " 0.5 0 0\n";
  };
  return frame(1000, 0.0005) + frame(2000, 0.0003);
}

std::string dump_error(const std::string& text, long long timestep = -1) {
  try {
    parse_liggghts_dump(text, "d.txt", timestep);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "accepted";
}

// The last frame by default, or the one named: several frames are not merged into one bed.
TEST(LiggghtsDump, TakesTheLastFrameOrTheNamedOne) {
  const DumpState last = parse_liggghts_dump(two_frames(), "d.txt");
  ASSERT_EQ(last.placements.size(), 3u);
  EXPECT_EQ(last.timestep, 2000);
  EXPECT_DOUBLE_EQ(last.placements[1].centre.z, 0.0003);
  EXPECT_DOUBLE_EQ(last.placements[1].radius, 2e-5);
  EXPECT_DOUBLE_EQ(last.velocities[0].z, -0.1);
  const DumpState first = parse_liggghts_dump(two_frames(), "d.txt", 1000);
  EXPECT_DOUBLE_EQ(first.placements[1].centre.z, 0.0005);
  EXPECT_EQ(dump_error(two_frames(), 1500), "d.txt: no frame of timestep 1500");
  // The columns are found by name: another order, no velocities.
  const DumpState reordered = parse_liggghts_dump(
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS x y z radius id\n1e-4 2e-4 3e-4 1e-5 7\n", "d.txt");
  EXPECT_DOUBLE_EQ(reordered.placements[0].centre.y, 2e-4);
  EXPECT_DOUBLE_EQ(reordered.placements[0].radius, 1e-5);
  EXPECT_DOUBLE_EQ(reordered.velocities[0].x, 0.0);
}

// Malformed lines are refused at their line (they were skipped), and the atom count is checked.
TEST(LiggghtsDump, MalformedLinesAndCountsAreRefusedWithTheirLine) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = two_frames();
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_EQ(dump_error(with("2 1 2e-05 3e-4 2e-4 0.000500 0 0 -0.2", "2 1 2e-05 3e-4 2e-4 nan 0 0 -0.2")),
            "d.txt:11: '2 1 2e-05 3e-4 2e-4 nan 0 0 -0.2' is not a row of finite numbers (id type radius x y z vx vy vz)");
  EXPECT_EQ(dump_error(with("2 1 2e-05 3e-4 2e-4 0.000500 0 0 -0.2", "2 1 2e-05 3e-4 2e-4 0.0005 0 0")),
            "d.txt:11: 8 values, but the ATOMS header has 9 columns (id type radius x y z vx vy vz)");
  EXPECT_NE(dump_error(with("2 1 2e-05 3e-4 2e-4 0.000500 0 0 -0.2", "2 1 2e-05 3e-4 two 0.0005 0 0 -0.2")).find("d.txt:11: "), std::string::npos);
  EXPECT_EQ(dump_error(with("NUMBER OF ATOMS\n3", "NUMBER OF ATOMS\n4")),
            "d.txt:13: the frame of timestep 1000 ends after 3 atoms, but ITEM: NUMBER OF ATOMS says 4");
  EXPECT_EQ(dump_error(with("NUMBER OF ATOMS\n3", "NUMBER OF ATOMS\n2")),
            "d.txt:12: more atoms than the 2 that ITEM: NUMBER OF ATOMS says for timestep 1000");
  EXPECT_EQ(dump_error(with("ITEM: NUMBER OF ATOMS\n3\n", "")), "d.txt:7: ITEM: ATOMS without ITEM: NUMBER OF ATOMS before it in its frame");
  EXPECT_EQ(dump_error(with("1 1 1e-05", "1 1 -1e-05")), "d.txt:10: radius -1e-05 is not positive");
  EXPECT_EQ(dump_error("random text\n"), "d.txt:1: 'random text' is not part of a LIGGGHTS dump (expected an ITEM: line)");
  // Found by the fuzzer: a timestep beyond what a long long holds was cast regardless.
  EXPECT_EQ(dump_error(with("TIMESTEP\n1000", "TIMESTEP\n2.2e87")), "d.txt:2: expected the timestep (one whole number)");
  EXPECT_EQ(dump_error(""), "d.txt: no ITEM: ATOMS frame: not a LIGGGHTS dump, or empty");
}

// The baseline's LIGGGHTS bed reads whole: 20 000 atoms in its one frame.
TEST(LiggghtsDump, ReadsTheBaselineBed) {
  const DumpState bed = read_liggghts_dump(std::string(PTDOE_SHARED_DIR) + "/reference/liggghts_baseline/bed_coh.txt");
  EXPECT_EQ(bed.placements.size(), 20000u);
  EXPECT_EQ(bed.timestep, 150001);
  EXPECT_DOUBLE_EQ(bed.placements[0].radius, 1.05e-05);
}

}  // namespace
}  // namespace ptdoe::dem
