// Whole DEM scenes through `doe sim` that take minutes on one core: the repose heap at the
// calibrated work of adhesion and the drum's avalanches. This file carries the CTest label
// `physics` and stays out of the default suite (README, Testing).

#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "doe_sim.hpp"
#include <nlohmann/json.hpp>

namespace {
namespace fs = std::filesystem;
using ptdoe::testing::run_scene;
using ptdoe::testing::simulate;

// The heap the spreading scene's Gamma was calibrated on (scenes/repose_large.yaml: 0.4 mm ring,
// about 8 950 particles, G = 1 MPa, Gamma 0.2 mJ/m2 between particles and 0.05 against steel)
// gives the measured angle of repose of the paper's powder, 25.8 deg. Tolerance 5 deg: three
// standard deviations of one heap's angle over seeds (1.0-1.8 deg at 0.15-0.22 mJ/m2 on this
// heap); a flank fit that misses the slope, a lift that drags the heap, or cohesion off by a
// third (0.15 mJ/m2 gave 21 deg, 0.3 a standing column) falls outside. The heap must have slumped
// (not a standing column, reported as 90 deg) into a cone wider than the ring, its flank fitted
// by a straight line (r2 above 0.5).
TEST(DemPhysics, ReposeHeapAtTheCalibratedGammaGivesTheMeasuredAngle) {
  const nlohmann::json j = simulate(fs::path(PTDOE_SOURCE_DIR) / "scenes/repose_large.yaml");
  const double angle = j["responses"]["repose_angle"].get<double>() * 180.0 / std::numbers::pi;
  std::cout << "repose angle " << angle << " deg, heap radius " << 1e3 * j["responses"]["heap_radius"].get<double>()
            << " mm, fit r2 " << j["responses"]["fit_r2"].get<double>() << "\n";
  EXPECT_NEAR(angle, 25.8, 5.0);
  EXPECT_GT(j["responses"]["heap_radius"].get<double>(), 1.05 * 0.4e-3);
  EXPECT_GT(j["responses"]["fit_r2"].get<double>(), 0.5);
}

// dem.drum on cohesionless spheres (20 um, friction 0.34, rolling friction 0.05) turned at 30 rpm
// for 54 degrees: the surface steepens, fails and avalanches again and again. Asserted: at least
// two avalanches, each falling more than the 2 degree threshold (avalanche angle above the rest
// angle), at an angle in the range frictional spheres show in drums (20-40 degrees; this run
// gives 29.5 against a rest angle of 26.9), and a Froude number that keeps it quasi-static.
TEST(DemPhysics, DrumAvalanchesOfFrictionalSpheres) {
  const nlohmann::json j = run_scene(
      "simulator: dem.drum\nseed: 2\nscene:\n  drum: {radius: 0.25 mm, width: 0.05 mm, sides: 48}\n  fill: 0.2\n"
      "  particles: {d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n  material: {shear_modulus: 1 MPa}\n"
      "  rotation: {speed: 30 rpm, revolutions: 0.15}\n");
  const double avalanche = j["responses"]["avalanche_angle"].get<double>() * 180.0 / M_PI;
  const double rest = j["responses"]["rest_angle"].get<double>() * 180.0 / M_PI;
  EXPECT_GE(j["diagnostics"]["avalanches"].get<double>(), 2.0);
  EXPECT_GT(avalanche, rest + 2.0);
  EXPECT_GT(avalanche, 20.0);
  EXPECT_LT(avalanche, 40.0);
  EXPECT_LT(j["diagnostics"]["froude_number"].get<double>(), 1e-3);
}

}  // namespace
