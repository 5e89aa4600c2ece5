// The repose heap end to end at the calibrated work of adhesion, through `doe sim`: minutes on one
// core, so this file carries the CTest label `physics` and stays out of the default suite (README,
// Testing).

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <nlohmann/json.hpp>

namespace {
namespace fs = std::filesystem;

// The heap the spreading scene's Gamma was calibrated on (scenes/repose_large.yaml: 0.4 mm ring,
// about 8 950 particles, G = 1 MPa, Gamma 0.2 mJ/m2 between particles and 0.05 against steel)
// gives the measured angle of repose of the paper's powder, 25.8 deg. Tolerance 5 deg: three
// standard deviations of one heap's angle over seeds (1.0-1.8 deg at 0.15-0.22 mJ/m2 on this
// heap); a flank fit that misses the slope, a lift that drags the heap, or cohesion off by a
// third (0.15 mJ/m2 gave 21 deg, 0.3 a standing column) falls outside. The heap must have slumped
// (not a standing column, reported as 90 deg) into a cone wider than the ring, its flank fitted
// by a straight line (r2 above 0.5).
TEST(DemPhysics, ReposeHeapAtTheCalibratedGammaGivesTheMeasuredAngle) {
  const ptdoe::testing::TempDir temp("ptdoe_repose");
  const fs::path json = temp / "repose.json";
  const std::string command = std::string(PTDOE_DOE_EXE) + " sim " + PTDOE_SOURCE_DIR + "/scenes/repose_large.yaml --json " +
                              json.string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  std::ifstream in(json);
  std::stringstream body;
  body << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(body.str());
  const double angle = j["responses"]["repose_angle"].get<double>() * 180.0 / std::numbers::pi;
  std::cout << "repose angle " << angle << " deg, heap radius " << 1e3 * j["responses"]["heap_radius"].get<double>()
            << " mm, fit r2 " << j["responses"]["fit_r2"].get<double>() << "\n";
  EXPECT_NEAR(angle, 25.8, 5.0);
  EXPECT_GT(j["responses"]["heap_radius"].get<double>(), 1.05 * 0.4e-3);
  EXPECT_GT(j["responses"]["fit_r2"].get<double>(), 0.5);
}

}  // namespace
