// doe sim on DEM scenes: the measures of a bed checked on LIGGGHTS's own settled beds, a small
// poured bed end to end, and scene validation.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "doe_sim.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"
#include <nlohmann/json.hpp>

namespace {
namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;
};

Result doe(const std::string& arguments) {
  Result result;
  FILE* pipe = popen((std::string(PTDOE_DOE_EXE) + " " + arguments + " 2>&1").c_str(), "r");
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) result.output += buffer;
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

using ptdoe::testing::run_scene;

std::string fmt_snapshot(std::size_t k) {
  char name[64];
  std::snprintf(name, sizeof name, "trial_0001_%05zu.h5", k);
  return name;
}

std::string measured_scene(const std::string& file) {
  return "simulator: dem.bed\nscene:\n  box: {x: 1 mm, y: 1 mm, z: 1.2 mm, periodic_y: true}\n  particles: {from_file: " +
         std::string(PTDOE_SHARED_DIR) + "/reference/liggghts_baseline/" + file +
         "}\n  wall_material: {density: 3820 kg/m3, shear_modulus: 1e7 Pa, poisson_ratio: 0.3}\n"
         "  duration: 33.17 ns\n  measure: {z_low: 0.1 mm, z_high: 0.3 mm}\n";
}

// The baseline's README: the cohesive LIGGGHTS bed has solid fraction 0.615 at z = 0.1-0.3 mm and
// 2.6-2.7 contacts per particle. Measured by this code on LIGGGHTS's bed, after one step: the
// fraction within 0.002 (the third printed digit) and the contacts (walls included) in that range.
TEST(DemScenes, BedMeasuresAgreeWithLiggghtsOnItsOwnBed) {
  const nlohmann::json j = run_scene(measured_scene("bed_coh.txt"));
  EXPECT_NEAR(j["responses"]["packing_fraction"].get<double>(), 0.615, 0.002);
  EXPECT_GE(j["responses"]["coordination_with_walls"].get<double>(), 2.6);
  EXPECT_LE(j["responses"]["coordination_with_walls"].get<double>(), 2.7);
  EXPECT_EQ(j["diagnostics"]["particles"].get<double>(), 20000);
}

// A small bed poured from the paper's size distribution: the bottom slab packs at a random-packing
// density (between loose, 0.55 - 0.05, and dense random packing, 0.64, for frictional spheres), no
// particle is lost through the walls and no overlap exceeds 5% of a radius. (Microscopic particles
// in vacuum settle slowly: the top of such a bed still bounces after a few milliseconds.)
TEST(DemScenes, SmallPouredBedPacksWithoutLosses) {
  const nlohmann::json j = run_scene(
      "simulator: dem.bed\nseed: 3\nscene:\n  box: {x: 0.25 mm, y: 0.25 mm, z: 0.4 mm}\n  particles: {count: 200}\n"
      "  insertion: {z_low: 0.02 mm, z_high: 0.4 mm, velocity_z: -0.3 m/s}\n  duration: 4 ms\n"
      "  measure: {z_low: 0.02 mm, z_high: 0.05 mm}\n");
  const double phi = j["responses"]["packing_fraction"].get<double>();
  EXPECT_GT(phi, 0.50);
  EXPECT_LT(phi, 0.66);
  EXPECT_EQ(j["diagnostics"]["particles"].get<double>(), 200);
  EXPECT_LT(j["diagnostics"]["max_overlap_ratio"].get<double>(), 0.05);
  // The speed figure is what the run did over the time it took: particles x steps / wall time,
  // the steps covering the 4 ms asked for to one step.
  const auto& d = j["diagnostics"];
  EXPECT_NEAR(d["steps"].get<double>() * d["time_step"].get<double>(), 4e-3, d["time_step"].get<double>());
  EXPECT_NEAR(d["particle_steps_per_s"].get<double>(),
              d["particles"].get<double>() * d["steps"].get<double>() / d["wall_time_s"].get<double>(),
              1e-9 * d["particle_steps_per_s"].get<double>());
}

// A drum whose bed is glued solid (Gamma 50 mJ/m2, friction 1, rolling friction 0.5), turned by
// 0.05556 of a revolution (20 deg) at 200 rpm: it cannot avalanche.
const std::string kGluedDrum =
    "simulator: dem.drum\nseed: 2\nscene:\n  drum: {radius: 0.25 mm, width: 0.05 mm, sides: 48}\n  fill: 0.2\n"
    "  particles: {d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n  material: {shear_modulus: 1 MPa}\n"
    "  contact: {friction: 1.0, rolling_friction: 0.5, cohesion: jkr, work_of_adhesion: 0.05 J/m2}\n"
    "  wall_contact: {friction: 1.0, rolling_friction: 0.5, cohesion: jkr, work_of_adhesion: 0.05 J/m2}\n"
    "  rotation: {speed: 200 rpm, revolutions: 0.05556}\n  measure: {require_avalanche: false}\n";

// dem.drum end to end on a bed glued solid (Gamma 50 mJ/m2, friction 1, rolling friction 0.5):
// it cannot avalanche, so it turns with the drum and its surface, seen from the laboratory, steepens
// by the drum's turn, 20 degrees. Tolerance 3 degrees: as the bed turns, the fixed laboratory window
// samples another stretch of a surface that is neither flat nor smooth (particles of 20 um over a
// 250 um window). A wrong sense of gravity's turn would give -20, a missing turn 0.
TEST(DemScenes, GluedBedTurnsWithTheDrum) {
  const nlohmann::json j = run_scene(kGluedDrum);
  const double turned = (j["responses"]["avalanche_angle"].get<double>() - j["diagnostics"]["initial_angle"].get<double>()) * 180.0 / M_PI;
  EXPECT_NEAR(turned, 20.0, 3.0);
  EXPECT_EQ(j["diagnostics"]["avalanches"].get<double>(), 0.0);
  EXPECT_GT(j["diagnostics"]["particles"].get<double>(), 300.0);
  // The cohesive bound, not the Rayleigh fraction, set the step.
  EXPECT_LT(j["diagnostics"]["time_step_rayleigh_fraction"].get<double>(), 0.29);
}

// `doe sim --artifacts DIR` keeps the drum's angle history, which the JSON only names: one row a
// measurement, the same numbers the responses were taken from (the first row's angle is
// initial_angle and, without an avalanche, the steepest is avalanche_angle, both to the bit), and
// the last row at the drum's whole turn, 0.05556 of a revolution (20.0 deg), to within one step's
// turn. A history cut short, shifted a column or rounded would fail one of these.
TEST(DemScenes, SimKeepsTheDrumsAngleHistory) {
  const ptdoe::testing::TempDir temp("ptdoe_artifacts");
  const fs::path scene = temp / "drum.yaml";
  std::ofstream(scene) << kGluedDrum;
  const fs::path json = temp / "out.json", dir = temp / "arrays";
  const auto r = ptdoe::testing::run_doe({"sim", scene.string(), "--json", json.string(), "--artifacts", dir.string()});
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream jin(json);
  const nlohmann::json j = nlohmann::json::parse(jin);
  std::ifstream csv(dir / "surface_angle.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "time [s],drum_angle [rad],surface_angle [rad]");
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 3u) << line;
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), j["artifacts"][0]["shape"][0].get<std::size_t>());
  EXPECT_EQ(rows.front()[2], j["diagnostics"]["initial_angle"].get<double>());
  double steepest = rows.front()[2];
  for (const auto& row : rows) steepest = std::max(steepest, row[2]);
  EXPECT_EQ(steepest, j["responses"]["avalanche_angle"].get<double>());
  const double dt = j["diagnostics"]["time_step_s"].get<double>(), omega = 2.0 * M_PI * 200.0 / 60.0;
  EXPECT_NEAR(rows.back()[1], 2.0 * M_PI * 0.05556, omega * dt);
  EXPECT_NEAR(rows.back()[1], omega * rows.back()[0], 1e-9);
}

// air_drag reaches the heap's and the drum's engine (the drag law itself: Engine's
// FreeFallInAirReachesTerminalVelocity). A loose heap of 20 um grains (weight about 1.6e-10 N,
// Stokes drag at 0.1 m/s about 3.4e-10 N) runs out less far with it. The glued drum turns as one
// body in air that turns with it: its 20 degree turn stands (3 degrees, as above), while the fill's
// fall before the turn, through air, leaves other bits.
TEST(DemScenes, AirDragReachesTheHeapAndTheDrum) {
  const std::string heap =
      "simulator: dem.repose\nseed: 1\nscene:\n  cylinder: {radius: 0.1 mm, height: 0.6 mm}\n"
      "  particles: {count: 300, d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n  material: {shear_modulus: 1 MPa}\n"
      "  contact: {cohesion: jkr, work_of_adhesion: 0.00001 J/m2}\n  wall_contact: {cohesion: jkr, work_of_adhesion: 0.00001 J/m2}\n";
  const nlohmann::json still = run_scene(heap), dragged = run_scene(heap + "  air_drag: true\n");
  EXPECT_LT(dragged["responses"]["heap_radius"].get<double>(), 0.97 * still["responses"]["heap_radius"].get<double>());
  // The heap counts as at rest when the 0.99 quantile of its speeds (the sorted speeds' element
  // floor(0.99 (n - 1))) is below the rest speed, so the fit leaves out at most the n - 1 - that many
  // above it: 3 of about 200 (a count of the resting ones would be nearly all).
  for (const nlohmann::json* j : {&still, &dragged}) {
    const double moving = (*j)["diagnostics"]["moving_particles_left_out"].get<double>();
    const double n = (*j)["diagnostics"]["particles"].get<double>();
    EXPECT_GE(moving, 0.0);
    EXPECT_LE(moving, n - 1.0 - std::floor(0.99 * (n - 1.0)));
  }
  const std::string drum = kGluedDrum;
  const nlohmann::json turned_still = run_scene(drum), turned_dragged = run_scene(drum + "  air_drag: true\n");
  const double turned =
      (turned_dragged["responses"]["avalanche_angle"].get<double>() - turned_dragged["diagnostics"]["initial_angle"].get<double>()) * 180.0 / M_PI;
  EXPECT_NEAR(turned, 20.0, 3.0);
  EXPECT_NE(turned_dragged["diagnostics"]["initial_angle"], turned_still["diagnostics"]["initial_angle"]);
  // The paper's powder (d_min 5 um: 2.87 mm/s in air) under the default rest speed (5 mm/s) would
  // call a heap at rest while its fines still fall: refused, saying what to set.
  const ptdoe::testing::TempDir temp("ptdoe_drag_rest");
  const fs::path scene = temp / "drag.yaml";
  std::ofstream(scene) << "simulator: dem.repose\nscene:\n  air_drag: true\n";
  const Result refused = doe("sim " + scene.string());
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.output.find("with air_drag, settle.rest_speed (5 mm/s) must lie below the terminal speed in air of the smallest grains "
                                "(2.87 mm/s at particles.d_min = 5 um)"),
            std::string::npos) << refused.output;
  // ... and the spreading scene's heap, at any fidelity.
  std::ofstream(scene) << "simulator: dem.spreading\nscene:\n  fidelity: quick\n  air_drag: true\n";
  const Result spreading = doe("sim " + scene.string());
  EXPECT_EQ(spreading.status, 1);
  EXPECT_NE(spreading.output.find("with air_drag, heap.rest_speed (5 mm/s) must lie below"), std::string::npos) << spreading.output;
  // Coarse grains twice the powder's size (d_min 10 um) fall in air at about 11.5 mm/s, 4 times
  // as fast: the same rest speed passes the check (the run then stops at its 0.1 ms settling limit).
  std::ofstream(scene) << "simulator: dem.repose\nscene:\n  air_drag: true\n  coarse_grain: 2\n  cylinder: {radius: 0.5 mm, height: 2 mm}\n  settle: {max_time: 0.1 ms}\n";
  const Result coarse = doe("sim " + scene.string());
  EXPECT_EQ(coarse.output.find("must lie below the terminal speed"), std::string::npos) << coarse.output;
  EXPECT_NE(coarse.output.find("had not settled after 0.1 ms"), std::string::npos) << coarse.output;
}

// `floor: powder` rests the heap on a plane of the particles' own material and contact law. With
// the steel given the particles' material and contact, the two floors are the same floor: the same
// bits (the third material plumbed as the second). With the powder's friction 0.6 against steel's
// 0.1 (no cohesion) the base grips the powder floor and the heap runs out less far: its radius
// 0.39 mm against 0.45 on steel here, so at least 5 % smaller. A floor left on the steel's contact
// would give steel's radius to the bit.
TEST(DemScenes, AHeapOnAPowderFloorRestsOnTheParticlesContact) {
  const std::string heap =
      "simulator: dem.repose\nseed: 1\nscene:\n  cylinder: {radius: 0.1 mm, height: 0.6 mm}\n"
      "  particles: {count: 600, d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n  material: {shear_modulus: 1 MPa}\n";
  const std::string alike = heap + "  wall_material: {density: 3820 kg/m3, shear_modulus: 1 MPa, poisson_ratio: 0.3}\n"
                                   "  contact: {cohesion: jkr, work_of_adhesion: 0.01 mJ/m2}\n  wall_contact: {restitution: 0.5, friction: 0.34, "
                                   "cohesion: jkr, work_of_adhesion: 0.01 mJ/m2}\n";
  const nlohmann::json same_steel = run_scene(alike), same_powder = run_scene(alike + "  floor: powder\n");
  EXPECT_EQ(same_steel["responses"], same_powder["responses"]);
  const std::string grips = heap + "  contact: {friction: 0.6}\n  wall_contact: {friction: 0.1}\n";
  const nlohmann::json steel = run_scene(grips), powder = run_scene(grips + "  floor: powder\n");
  EXPECT_LT(powder["responses"]["heap_radius"].get<double>(), 0.95 * steel["responses"]["heap_radius"].get<double>());
  EXPECT_GT(powder["responses"]["repose_angle"].get<double>(), steel["responses"]["repose_angle"].get<double>());
}

// `coarse_grain: 2` runs the heap of the powder's grains twice as large with twice the work of
// adhesion and twice the skin, to the bit: the same responses and diagnostics as the scene written
// out so (only the wall time differs). A key the scene ignored, or scaled otherwise, would differ.
// The simplified JKR, which has no such rule, is refused, naming the contact.
TEST(DemScenes, ACoarseGrainedHeapIsTheScaledPowder) {
  const std::string ring = "simulator: dem.repose\nseed: 1\nscene:\n  cylinder: {radius: 0.2 mm, height: 1.2 mm}\n  material: {shear_modulus: 1 MPa}\n";
  const nlohmann::json coarse = run_scene(
      ring + "  coarse_grain: 2\n  particles: {count: 300, d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n"
             "  contact: {cohesion: jkr, work_of_adhesion: 0.01 mJ/m2}\n  wall_contact: {cohesion: jkr, work_of_adhesion: 0.005 mJ/m2}\n");
  const nlohmann::json written = run_scene(
      ring + "  skin: 4 um\n  particles: {count: 300, d10: 36 um, d50: 40 um, d90: 44 um, d_min: 30 um, d_max: 50 um}\n"
             "  contact: {cohesion: jkr, work_of_adhesion: 0.02 mJ/m2}\n  wall_contact: {cohesion: jkr, work_of_adhesion: 0.01 mJ/m2}\n");
  EXPECT_EQ(coarse["responses"], written["responses"]);
  nlohmann::json a = coarse["diagnostics"], b = written["diagnostics"];
  a.erase("wall_time_s");
  b.erase("wall_time_s");
  EXPECT_EQ(a, b);
  EXPECT_GT(coarse["diagnostics"]["particles"].get<double>(), 200.0);
  const ptdoe::testing::TempDir temp("ptdoe_coarse_sjkr");
  const fs::path scene = temp / "sjkr.yaml";
  std::ofstream(scene) << "simulator: dem.drum\nscene:\n  coarse_grain: 3\n  wall_contact: {cohesion: sjkr, cohesion_energy_density: 1e5 J/m3}\n";
  const Result refused = doe("sim " + scene.string());
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.output.find("coarse_grain 3 with wall_contact.cohesion sjkr"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find(scene.string()), std::string::npos) << refused.output;
}

// dem.repose on a column glued solid (Gamma 50 mJ/m2): when the ring is lifted away the column
// stands by itself, and the scene says so (90 deg, the column's flank, marked a stand-in) instead
// of fitting a slope to its flat top.
TEST(DemScenes, ReposeOfAColumnThatStands) {
  const nlohmann::json j = run_scene(
      "simulator: dem.repose\nseed: 1\nscene:\n  cylinder: {radius: 0.1 mm, height: 0.6 mm}\n"
      "  particles: {count: 300, d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n  material: {shear_modulus: 1 MPa}\n"
      "  contact: {cohesion: jkr, work_of_adhesion: 0.05 J/m2}\n  wall_contact: {cohesion: jkr, work_of_adhesion: 0.001 J/m2}\n");
  EXPECT_NEAR(j["responses"]["repose_angle"].get<double>(), M_PI / 2, 1e-12);
  EXPECT_LT(j["responses"]["heap_radius"].get<double>(), 1.05e-4);
  // ... and that the 90 deg stands in for a slope it could not measure (a calibration leaves it out).
  EXPECT_EQ(j["stand_ins"], nlohmann::json({"repose_angle", "repose_angle_sectors"}));
}

// A plan whose heaps stand at one level of the adhesion: the store keeps which responses were
// stand-ins, the export leaves their cells empty and names them, and the analysis leaves out the
// slope (and a response derived from it), naming the trials, while it analyses the heap's radius.
// Taken as values, the 90 deg would give the adhesion most of the slope's variation.
TEST(DemScenes, APlanLeavesTheStandingColumnsSlopesOut) {
  const ptdoe::testing::TempDir temp("ptdoe_stand_in_plan");
  const fs::path plan = temp / "plan.yaml";
  std::ofstream(plan) << "name: stands\nsimulator: dem.repose\narray: L4\nseed: 1\nfactors:\n"
                         "  - {name: contact.work_of_adhesion, unit: J/m2, levels: [0.00001, 0.05]}\n"
                         "  - {name: lift_speed, unit: mm/s, levels: [50, 60]}\n"
                         "responses:\n  - {name: repose_angle, unit: deg, goal: none}\n  - {name: twice, goal: none, expr: 2 * repose_angle}\n"
                         "  - {name: heap_radius, unit: mm, goal: smaller}\n"
                         "scene:\n  cylinder: {radius: 0.1 mm, height: 0.6 mm}\n"
                         "  particles: {count: 300, d10: 18 um, d50: 20 um, d90: 22 um, d_min: 15 um, d_max: 25 um}\n"
                         "  material: {shear_modulus: 1 MPa}\n  contact: {cohesion: jkr, work_of_adhesion: 0.05 J/m2}\n"
                         "  wall_contact: {cohesion: jkr, work_of_adhesion: 0.00001 J/m2}\n";
  const fs::path run = temp / "run";
  const Result ran = doe("run " + plan.string() + " -o " + run.string() + " -q");
  ASSERT_EQ(ran.status, 0) << ran.output;
  const Result exported = doe("export " + run.string());
  ASSERT_EQ(exported.status, 0) << exported.output;
  std::vector<std::string> lines;
  std::istringstream in(exported.output);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << exported.output;
  for (std::size_t trial = 1; trial <= 4; ++trial) {
    const bool stood = trial >= 3;  // (the glued half of L4)
    std::vector<std::string> cells;  // (the message, quoted, comes last: its comma is past cell 9)
    std::istringstream row(lines[trial]);
    for (std::string cell; cells.size() < 9 && std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 9u) << lines[trial];
    EXPECT_EQ(cells[6].empty(), stood) << "repose_angle: " << lines[trial];
    EXPECT_EQ(cells[7].empty(), stood) << "twice: " << lines[trial];
    EXPECT_FALSE(cells[8].empty()) << "heap_radius: " << lines[trial];
    EXPECT_EQ(lines[trial].find("stand-in, not measured: repose_angle, twice") != std::string::npos, stood) << lines[trial];
  }
  const Result analysed = doe("analyze " + run.string());
  ASSERT_EQ(analysed.status, 0) << analysed.output;
  EXPECT_NE(analysed.output.find("repose_angle has no value for trial(s) 3, 4 (a stand-in, not a measurement, in trial(s) 3, 4): not analysed"),
            std::string::npos) << analysed.output;
  EXPECT_NE(analysed.output.find("twice has no value for trial(s) 3, 4 (a stand-in"), std::string::npos) << analysed.output;
  const std::size_t radius = analysed.output.find("=== heap_radius");
  ASSERT_NE(radius, std::string::npos) << analysed.output;
  EXPECT_NE(analysed.output.find("Regression ANOVA", radius), std::string::npos) << analysed.output;
}

// doe metrics on a layer file in the paper's Table 5 layout: a square lattice of touching 50 um
// spheres (closed forms in surface_metrics_test: SCR = pi/4, PD_tr = 80%), with every JSON key.
TEST(DemScenes, MetricsCommandOnALatticeLayer) {
  const ptdoe::testing::TempDir temp("ptdoe_layer");
  const fs::path layer = temp / "ptdoe_layer.csv";
  const fs::path json = temp / "ptdoe_layer.json";
  {
    std::ofstream out(layer);
    out << "id,diameter,x,y,z\n";
    int id = 0;
    for (int i = 0; i < 20; ++i) {
      for (int j = 0; j < 20; ++j) out << id++ << ",5e-05," << -475.31e-6 + 50e-6 * i << "," << -475.47e-6 + 50e-6 * j << ",2.5e-05\n";
    }
  }
  const Result r = doe("metrics " + layer.string() + " --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ptdoe::testing::read_text(json));
  for (const char* key : {"mean_height_um", "LTD_um", "SCR_pct", "Sq_um", "Sa_um", "Ssk", "Sku", "PD_tr_pct"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["SCR_pct"].get<double>(), 25.0 * 3.14159265358979, 0.4);
  EXPECT_NEAR(j["PD_tr_pct"].get<double>(), 80.0, 0.4);
  EXPECT_NEAR(j["LTD_um"].get<double>(), j["mean_height_um"].get<double>() - 100.0, 1e-9);
  // A bad cell names its line and column.
  std::ofstream(layer) << "id,diameter,x,y,z\n1,5e-5,0,0,2.5e-5\n2,big,0,0,2.5e-5\n";
  const Result bad = doe("metrics " + layer.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("ptdoe_layer.csv:3: column diameter: 'big' is not a number"), std::string::npos) << bad.output;
  fs::remove(layer);
  fs::remove(json);
}

// Snapshots from a scene, for ParaView: `doe sim` writes one HDF5 file each `every` of simulated
// time (the first after the first step) and an XDMF index listing them all, in time order, each
// with its particle count; the trial's note names the index. In a plan the folder lies under the
// run's directory and each trial has its own series.
TEST(DemScenes, SnapshotsFromASceneAndFromAPlan) {
  const ptdoe::testing::TempDir temp("ptdoe_snapshots");
  const std::string bed =
      "  box: {x: 0.25 mm, y: 0.25 mm, z: 0.4 mm}\n  particles: {count: 200}\n"
      "  insertion: {z_low: 0.02 mm, z_high: 0.4 mm, velocity_z: -0.3 m/s}\n  duration: 1 ms\n"
      "  measure: {z_low: 0.02 mm, z_high: 0.05 mm}\n";
  const fs::path folder = temp.path() / "snaps";
  const nlohmann::json j = run_scene("simulator: dem.bed\nseed: 3\nscene:\n" + bed + "  output: {snapshots: {every: 0.25 ms, folder: '" +
                                     folder.string() + "'}}\n");
  EXPECT_EQ(j["diagnostics"]["snapshots"].get<double>(), 5);  // at 0 (one step in), 0.25, 0.5, 0.75 and 1 ms
  const fs::path index = folder / "trial_0001.xmf";
  EXPECT_EQ(j["notes"]["snapshots"].get<std::string>(), index.string());
  const std::string text = ptdoe::testing::read_text(index);
  std::vector<double> times;
  for (auto at = text.find("<Time Value=\""); at != std::string::npos; at = text.find("<Time Value=\"", at + 1)) {
    times.push_back(std::stod(text.substr(at + 13)));
  }
  ASSERT_EQ(times.size(), 5u);
  const double dt = j["diagnostics"]["time_step"].get<double>();
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_NEAR(times[k], 0.25e-3 * static_cast<double>(k), dt + 1e-12) << k;  // within a step of its mark
    EXPECT_TRUE(fs::exists(folder / fmt_snapshot(k))) << k;
  }
  EXPECT_NE(text.find("NumberOfElements=\"200\""), std::string::npos);

  // A plan over two trials: DIR/snapshots/trial_0001.xmf and trial_0002.xmf.
  const fs::path plan = temp.path() / "plan.yaml";
  std::ofstream(plan) << "name: snapshots\nsimulator: dem.bed\narray: L4\nfactors:\n  - {name: duration, unit: ms, levels: [0.5, 1]}\n"
                         "responses:\n  - {name: packing_fraction}\nscene:\n"
                      << bed.substr(0, bed.find("  duration")) << "  measure: {z_low: 0.02 mm, z_high: 0.05 mm}\n"
                      << "  output: {snapshots: {every: 0.5 ms}}\n";
  const fs::path run = temp.path() / "run";
  const Result ran = doe("run " + plan.string() + " -o " + run.string() + " -q");
  ASSERT_EQ(ran.status, 0) << ran.output;
  for (const char* trial : {"trial_0001.xmf", "trial_0002.xmf", "trial_0003.xmf", "trial_0004.xmf"}) {
    EXPECT_TRUE(fs::exists(run / "snapshots" / trial)) << trial;
  }
}

TEST(DemScenes, BadScenesAreReportedWithTheirLine) {
  const ptdoe::testing::TempDir temp("ptdoe_bad_scene");
  const fs::path scene = temp / "ptdoe_bad_scene.yaml";
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  particles: {count: 10, d10: 30 um}\n";
  const Result r = doe("sim " + scene.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("d10 < d50 < d90"), std::string::npos) << r.output;
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  insertion: {z_high: 2 mm}\n";
  EXPECT_NE(doe("sim " + scene.string()).output.find("insertion.z_high lies above the box"), std::string::npos);
  // The contact law is chosen by name: a model's parameter given for another model is an error at its
  // line, never ignored; a named model without its parameter is one too.
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  contact:\n    cohesion: sjkr\n    work_of_adhesion: 1 mJ/m2\n"
                          "    cohesion_energy_density: 5e4 J/m3\n  wall_contact: {work_of_adhesion: 1 mJ/m2}\n";
  const Result both = doe("sim " + scene.string());
  EXPECT_EQ(both.status, 1);
  EXPECT_NE(both.output.find(":5:5: scene.contact.work_of_adhesion: 'work_of_adhesion' belongs to cohesion: jkr or dmt, but cohesion is 'sjkr' here"),
            std::string::npos) << both.output;
  EXPECT_NE(both.output.find("scene.wall_contact.work_of_adhesion: 'work_of_adhesion' belongs to cohesion: jkr or dmt, but cohesion is 'none' here "
                             "(its default)"),
            std::string::npos) << both.output;
  EXPECT_EQ(both.output.find("cohesion_energy_density"), std::string::npos) << both.output;
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  contact: {cohesion: jkr}\n";
  const Result unset = doe("sim " + scene.string());
  EXPECT_EQ(unset.status, 1);
  EXPECT_NE(unset.output.find("contact.cohesion is jkr but contact.work_of_adhesion is 0"), std::string::npos) << unset.output;
  // The models come from the registry: a near miss is offered epsd2.
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  contact: {rolling: epsd}\n";
  const Result rolling = doe("sim " + scene.string());
  EXPECT_NE(rolling.output.find(":3:22: scene.contact.rolling: 'epsd' is not one of none, cdt, edem, epsd2 (did you mean 'epsd2'?)"),
            std::string::npos) << rolling.output;
  std::ofstream(scene) << "simulator: dem.bed\nscene:\n  partikles: {count: 10}\n";
  const Result typo = doe("sim " + scene.string());
  EXPECT_NE(typo.output.find(":3:3: scene.partikles: unknown key 'partikles' (did you mean 'particles'?)"), std::string::npos) << typo.output;
  fs::remove(scene);
}

}  // namespace
