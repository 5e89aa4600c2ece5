#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include "text_file.hpp"
#include <omp.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/output.hpp"
#include "ptdoe/dem/packing.hpp"
#include "ptdoe/sim/h5.hpp"

namespace ptdoe::dem {
namespace {
namespace fs = std::filesystem;

std::string fmt_time(double t) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", t);
  return buffer;
}

// A small falling, colliding, cohesive cloud on a vibrating floor: every kind of state is exercised.
// The cloud's scene: a vibrating steel floor (material 1) and 150 particles of 5-10 um radius
// falling onto it, the k-th of material material_of(k).
template <class MaterialOf>
void add_floor_and_cloud(Engine& engine, MaterialOf material_of) {
  Wall floor = Wall::plane({0, 0, 0}, {0, 0, 1});
  floor.material = 1;
  floor.motion().amplitude = {0, 0, 2e-6};
  floor.motion().frequency = 2000.0;
  engine.add_wall(floor);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> radii;
  for (int i = 0; i < 150; ++i) radii.push_back(5e-6 + 5e-6 * u(random));
  int count = 0;
  for (const auto& p : insert_without_overlap(radii, {0, 0, 0}, {2e-4, 2e-4, 1.2e-4}, random, 1000, true)) {
    engine.add_particle(p.centre, p.radius, material_of(count++), {0.0, 0.0, -0.2});
  }
}

Engine make_scene(int sort_every = 0, int threads = 1, Interaction pp = jkr_interaction(0.5, 0.34, 0.05, 0.05)) {
  EngineSettings settings;
  settings.sort_every = sort_every;
  settings.threads = threads;
  settings.time_step = 0.1 * rayleigh_time(5e-6, Material{});
  settings.periodic_y = true;
  settings.period_high_y = 2e-4;
  Engine engine({Material{}, Material{8000, 193e9, 0.275}}, {{pp, pp}, {pp, pp}}, settings);
  add_floor_and_cloud(engine, [](int) { return 0; });
  return engine;
}

// The cloud's pair model with LIGGGHTS's rolling spring (epsd2) in place of cdt: one more history.
Interaction with_rolling_spring() {
  Interaction pp = jkr_interaction(0.5, 0.34, 0.05, 0.05);
  pp.rolling = Rolling::epsd2;
  return pp;
}

// Takes epsd2's spring datasets (format 3's) out of an open restart file with one wall.
void drop_rolling_springs(hid_t f) {
  for (const char* axis : {"x", "y", "z"}) {
    ASSERT_GE(H5Ldelete(f, (std::string("pair_history/rolling.spring_torque_") + axis).c_str(), H5P_DEFAULT), 0);
    ASSERT_GE(H5Ldelete(f, (std::string("wall_0/history/rolling.spring_torque_") + axis).c_str(), H5P_DEFAULT), 0);
  }
}

// The two runs' particles agree bit for bit, particle by particle: ids, positions, velocities, spins.
void expect_same_bits(const Engine& first, const Engine& second) {
  const auto& a = first.particles();
  const auto& b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    EXPECT_EQ(a.x[i], b.x[i]);
    EXPECT_EQ(a.y[i], b.y[i]);
    EXPECT_EQ(a.z[i], b.z[i]);
    EXPECT_EQ(a.vx[i], b.vx[i]);
    EXPECT_EQ(a.vz[i], b.vz[i]);
    EXPECT_EQ(a.wx[i], b.wx[i]);
    EXPECT_EQ(a.wy[i], b.wy[i]);
  }
}

// Runs the scene 4000 steps straight and 2000 + 2000 through a restart file; they must agree
// exactly: the same operations in the same order on the same bits.
void expect_restart_continues_bit_for_bit(int sort_every, const std::string& name, int threads = 1, int resumed_threads = 0,
                                          Interaction pp = jkr_interaction(0.5, 0.34, 0.05, 0.05)) {
  const ptdoe::testing::TempDir temp(name);
  const fs::path dir = temp.path();
  fs::create_directories(dir);
  Engine reference = make_scene(sort_every, threads, pp);
  reference.run(4000);
  Engine first = make_scene(sort_every, threads, pp);
  first.run(2000);
  first.save_restart(dir / "state.h5");
  Engine resumed = make_scene(sort_every, resumed_threads > 0 ? resumed_threads : threads, pp);
  resumed.load_restart(dir / "state.h5");
  resumed.run(2000);
  expect_same_bits(reference, resumed);
  EXPECT_EQ(reference.time(), resumed.time());
  EXPECT_GT(reference.diagnostics().contacts, 0u);
  // The contact histories too, pair by pair: a history kept where the uninterrupted run forgot it
  // moves no particle until the pair touches again.
  reference.save_restart(dir / "reference_end.h5");
  resumed.save_restart(dir / "resumed_end.h5");
  h5::silence_hdf5();
  const hid_t a = H5Fopen((dir / "reference_end.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t b = H5Fopen((dir / "resumed_end.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  EXPECT_EQ(h5::read_integers(a, "pair_i"), h5::read_integers(b, "pair_i"));
  EXPECT_EQ(h5::read_integers(a, "pair_j"), h5::read_integers(b, "pair_j"));
  for (const char* slot : {"tangential.spring_x", "tangential.spring_y", "tangential.spring_z", "jkr.contact_radius",
                           "rolling.spring_torque_x"}) {
    const std::string name = std::string("pair_history/") + slot;
    EXPECT_EQ(h5::read_doubles(a, name), h5::read_doubles(b, name)) << name;
  }
  EXPECT_EQ(h5::read_integers(a, "pair_history/jkr.attached"), h5::read_integers(b, "pair_history/jkr.attached"));
  H5Fclose(a);
  H5Fclose(b);
  fs::remove_all(dir);
}

TEST(Restart, ContinuesBitForBit) { expect_restart_continues_bit_for_bit(0, "ptdoe_restart_test"); }

// With the particles renumbered along the Morton curve at every third neighbour build, a restart
// still continues bit for bit: the builds, and so the sorts, come at the same steps.
TEST(Restart, ContinuesBitForBitWithSpatialSorting) { expect_restart_continues_bit_for_bit(3, "ptdoe_restart_sort_test"); }

// On three threads, the cut between them follows their measured speeds, so a restarted run cuts
// elsewhere; the sums do not depend on the cut and the run still continues bit for bit.
TEST(Restart, ContinuesBitForBitOnThreeThreads) { expect_restart_continues_bit_for_bit(3, "ptdoe_restart_threads_test", 3); }

// Without cohesion (restitution 0.1, the cloud comes to rest on the vibrating floor), contacts open
// and close again after the restart, and a pair that parts must forget its tangential spring: the
// file gives back which pairs may still carry one (a restarted pair believed unloaded would keep
// its spring where the uninterrupted run drops it).
TEST(Restart, ContinuesBitForBitWithoutCohesion) {
  expect_restart_continues_bit_for_bit(3, "ptdoe_restart_hertz_test", 1, 1, hertz_interaction(0.1, 0.34, 0.05));
}

// Written on one thread, continued on two: the same bits as the run on one.
TEST(Restart, WrittenOnOneThreadContinuesOnTwo) { expect_restart_continues_bit_for_bit(3, "ptdoe_restart_one_two_test", 1, 2); }

// With epsd2's rolling spring, a history of its own (rolling.spring_torque_*), sorted every third
// build and continued on two threads: the same bits. The same file with the spring's datasets
// taken out (as format 2, which had none, would read: zero springs) continues otherwise, so the
// spring is both written and read.
TEST(Restart, ContinuesBitForBitWithTheRollingSpring) {
  expect_restart_continues_bit_for_bit(3, "ptdoe_restart_spring_test", 1, 2, with_rolling_spring());
  const ptdoe::testing::TempDir temp("ptdoe_restart_spring_zeroed_test");
  const fs::path dir = temp.path();
  fs::create_directories(dir);
  Engine reference = make_scene(3, 1, with_rolling_spring());
  reference.run(4000);
  Engine first = make_scene(3, 1, with_rolling_spring());
  first.run(2000);
  first.save_restart(dir / "state.h5");
  {
    h5::silence_hdf5();
    const hid_t f = H5Fopen((dir / "state.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    drop_rolling_springs(f);
    h5::write_int(f, "format_version", 2);
    H5Fclose(f);
  }
  Engine zeroed = make_scene(3, 1, with_rolling_spring());
  zeroed.load_restart(dir / "state.h5");
  zeroed.run(2000);
  double worst_spin = 0.0;
  for (std::size_t i = 0; i < reference.particles().size(); ++i) {
    worst_spin = std::max(worst_spin, std::abs(reference.particles().wx[i] - zeroed.particles().wx[i]));
  }
  EXPECT_GT(worst_spin, 1.0) << "rad/s: the springs made no difference";
  fs::remove_all(dir);
}

// A restart written on a contact's last step keeps which pairs may carry a tangential spring: two
// spheres meet obliquely (sliding past each other in y), the file of their last touching step is
// loaded and stepped once; they part in that step, and the spring is forgotten as in the run that
// never stopped. (The pair loop reads the springs of touching pairs only, so a flag lost in the
// file would leave this spring in place.)
TEST(Restart, APairPartingRightAfterTheRestartForgetsItsSpring) {
  const ptdoe::testing::TempDir temp("ptdoe_restart_parting_test");
  const fs::path dir = temp.path();
  fs::create_directories(dir);
  const double r = 10e-6;
  auto make = [&]() {
    EngineSettings settings;
    settings.gravity = {};
    settings.diagnostics_every = 0;
    settings.time_step = 0.05 * rayleigh_time(r, Material{});
    const Interaction pp = hertz_interaction(0.5, 0.34, 0.5);
    Engine engine({Material{}}, {{pp}}, settings);
    engine.add_particle({0, 0, 0}, r, 0, {0.005, 0.002, 0});
    engine.add_particle({2 * r + 0.2e-6, 0, 0}, r, 0, {-0.005, -0.002, 0});
    return engine;
  };
  auto springs = [&](Engine& engine, const std::string& file) {
    engine.save_restart(dir / file);
    const hid_t f = H5Fopen((dir / file).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    double sum = 0.0;
    for (const char* axis : {"x", "y", "z"}) {
      for (const double v : h5::read_doubles(f, std::string("pair_history/tangential.spring_") + axis)) sum += std::abs(v);
    }
    H5Fclose(f);
    return sum;
  };
  Engine engine = make();
  bool touched = false;
  double last_spring = 0.0;
  while (engine.steps() < 20000) {
    engine.step();
    if (engine.diagnostics().contacts > 0) {
      touched = true;
      last_spring = springs(engine, "last_touching.h5");
    } else if (touched) {
      break;
    }
  }
  ASSERT_TRUE(touched);
  ASSERT_GT(last_spring, 0.0) << "the sliding loaded no spring";
  ASSERT_EQ(engine.neighbour_pairs(), 1u);  // still listed: the first pass sees it apart
  EXPECT_EQ(springs(engine, "parted.h5"), 0.0);
  Engine resumed = make();
  resumed.load_restart(dir / "last_touching.h5");
  resumed.step();
  EXPECT_EQ(resumed.diagnostics().contacts, 0u);
  EXPECT_EQ(springs(resumed, "resumed_parted.h5"), 0.0);
  fs::remove_all(dir);
}

// epsd2's spring is forgotten when its contact ends, as LIGGGHTS's is: two spheres spun in
// opposite senses about z (rolling on each other, no slip) meet head on at 0.01 m/s and part
// again. Mid-contact the restart file holds a torque about z for the pair; once they are apart
// (still listed as neighbours, within the skin), zero.
TEST(RollingSpring, IsForgottenWhenItsContactEnds) {
  const ptdoe::testing::TempDir temp("ptdoe_rolling_spring_reset_test");
  const fs::path dir = temp.path();
  fs::create_directories(dir);
  const double r = 10e-6;
  EngineSettings settings;
  settings.gravity = {};
  settings.diagnostics_every = 0;
  settings.time_step = 0.05 * rayleigh_time(r, Material{});
  Interaction pp = hertz_interaction(0.5, 0.34, 0.05);
  pp.rolling = Rolling::epsd2;
  Engine engine({Material{}}, {{pp}}, settings);
  engine.add_particle({0, 0, 0}, r, 0, {0.005, 0, 0}, {0, 0, 500.0});
  engine.add_particle({2 * r + 0.2e-6, 0, 0}, r, 0, {-0.005, 0, 0}, {0, 0, -500.0});
  auto spring_z = [&]() {
    engine.save_restart(dir / "state.h5");
    const hid_t f = H5Fopen((dir / "state.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const std::vector<double> values = h5::read_doubles(f, "pair_history/rolling.spring_torque_z");
    H5Fclose(f);
    return values.size() == 1 ? values[0] : std::nan("");
  };
  long touching = 0, apart_after = 0;
  while (engine.steps() < 20000 && apart_after < 200) {
    engine.step();
    if (engine.diagnostics().contacts > 0) {
      if (++touching == 40) {
        EXPECT_GT(spring_z(), 0.0) << "mid-contact";
      }
    } else if (touching > 0) {
      ++apart_after;
    }
  }
  ASSERT_GT(touching, 40);
  ASSERT_EQ(apart_after, 200);
  ASSERT_EQ(engine.neighbour_pairs(), 1u);  // still listed: the gather pass saw it apart
  EXPECT_EQ(spring_z(), 0.0);
  fs::remove_all(dir);
}

// Restart files name the contact histories by slot (from format 2: pair_history/tangential.spring_x,
// wall_N/history/jkr.contact_radius, ...; format 3 added rolling.spring_torque_*). A file of
// format 1 (no format_version, a dataset per field: pair_sx, pair_radius, wall_N/sx, ...), made
// here from a new file by moving its datasets to the old names, and one of format 2 (the slots
// without the rolling spring), still continue bit for bit (the scene rolls by cdt, which keeps no
// history); a format newer than the program's is refused, saying which it reads, and so is a
// history of the wrong length.
TEST(Restart, ReadsTheFirstFormatAndRefusesANewerOne) {
  const ptdoe::testing::TempDir temp("ptdoe_restart_formats_test");
  const fs::path dir = temp.path();
  fs::create_directories(dir);
  Engine reference = make_scene();
  reference.run(4000);
  Engine first = make_scene();
  first.run(2000);
  first.save_restart(dir / "state.h5");
  first.save_restart(dir / "second.h5");
  {
    h5::silence_hdf5();
    const hid_t f = H5Fopen((dir / "state.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    drop_rolling_springs(f);
    auto move = [&](const std::string& from, const std::string& to) { ASSERT_GE(H5Lmove(f, from.c_str(), f, to.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0) << from; };
    const std::vector<std::pair<std::string, std::string>> names = {{"tangential.spring_x", "sx"}, {"tangential.spring_y", "sy"},
                                                                    {"tangential.spring_z", "sz"}, {"jkr.contact_radius", "radius"}};
    for (const auto& [slot, field] : names) move("pair_history/" + slot, "pair_" + field);
    move("pair_history/jkr.attached", "pair_attached");
    for (const auto& [slot, field] : names) move("wall_0/history/" + slot, "wall_0/" + field);
    move("wall_0/history/contact.active", "wall_0/active");
    ASSERT_GE(H5Adelete(f, "format_version"), 0);
    H5Fclose(f);
  }
  Engine resumed = make_scene();
  resumed.load_restart(dir / "state.h5");
  resumed.run(2000);
  expect_same_bits(reference, resumed);
  EXPECT_GT(reference.diagnostics().contacts, 0u);
  {
    const hid_t f = H5Fopen((dir / "second.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    drop_rolling_springs(f);
    h5::write_int(f, "format_version", 2);
    H5Fclose(f);
  }
  Engine second = make_scene();
  second.load_restart(dir / "second.h5");
  second.run(2000);
  expect_same_bits(reference, second);

  first.save_restart(dir / "newer.h5");
  {
    const hid_t f = H5Fopen((dir / "newer.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    h5::write_int(f, "format_version", 4);
    H5Fclose(f);
  }
  Engine refused = make_scene();
  try {
    refused.load_restart(dir / "newer.h5");
    FAIL() << "a restart file of a newer format was read";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("format 4; this program reads formats 1 to 3"), std::string::npos) << error.what();
  }

  // A history dataset of the wrong length (a corrupt or hand-edited file) is named, not read past.
  first.save_restart(dir / "short.h5");
  {
    const hid_t f = H5Fopen((dir / "short.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "pair_history/tangential.spring_y", H5P_DEFAULT), 0);
    const double one = 0.0;
    h5::write_matrix(f, "pair_history/tangential.spring_y", H5T_NATIVE_DOUBLE, &one, 1, 1);
    H5Fclose(f);
  }
  Engine short_history = make_scene();
  try {
    short_history.load_restart(dir / "short.h5");
    FAIL() << "a history of the wrong length was read";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("'tangential.spring_y' holds 1 values for"), std::string::npos) << error.what();
  }
  fs::remove_all(dir);
}

// Threads own particles (a cut of the pair list, moved at each build to follow the threads'
// speeds); each particle sums its pairs' shares in list order, first as i, then as j. The cloud
// on three threads then moves exactly as on one: same bits. A share lost or added twice at a cut,
// or taken in another order, breaks that.
TEST(Threads, ThreeThreadsMoveTheCloudExactlyAsOneDoes) {
  Engine one = make_scene(1, 1);
  Engine three = make_scene(1, 3);
  one.run(12000);
  three.run(12000);
  expect_same_bits(one, three);
  EXPECT_GT(one.diagnostics().contacts, 20u);
}

// Without JKR, with one particle material and nothing to wake or crush, the pair loop's second pass
// runs vectorised; it must do what the branching pass does, bit for bit. A wake speed (with no
// frozen particle to wake) sends the same cloud through the branching pass. Without cohesion
// (restitution 0.1, so that the cloud comes to rest in contact on the vibrating floor) and with the
// simplified JKR (k = 2e5 J/m3, which glues this cloud's particles); each with cdt's rolling torque
// and with epsd2's spring, whose history both passes carry through the batch.
TEST(PairLoop, VectorisedSecondPassGivesTheBranchingPassBits) {
  const std::pair<Rolling, double> cases[] = {{Rolling::cdt, 0.0}, {Rolling::cdt, 2e5}, {Rolling::epsd2, 0.0}, {Rolling::epsd2, 2e5}};
  for (const auto& [rolling, k] : cases) {
    Interaction pp = k > 0.0 ? sjkr_interaction(0.5, 0.34, 0.05, k) : hertz_interaction(0.1, 0.34, 0.05);
    pp.rolling = rolling;
    Engine vectorised = make_scene(1, 1, pp);
    Engine branching = make_scene(1, 1, pp);
    branching.set_wake_speed(1e-30);
    vectorised.run(12000);
    branching.run(12000);
    expect_same_bits(vectorised, branching);
    EXPECT_GT(vectorised.diagnostics().contacts, 5u) << k;  // a layer on the floor: few pairs touch at the end
  }
}

// One JKR pair model for every pair (a single particle material) sends the second pass through
// jkr_normals, which decides the pairs' fates (tear-off, crushing) vectorised; the same cloud with
// every other particle of a second material of the same properties goes through the branching
// pass. Bit for bit alike: with cdt's torque and epsd2's spring, with resting particles that wake
// (a fifth of the cloud frozen in the air), with a crushing bound low enough that the fall crushes
// some (3 % of the smaller radius: two), and at a work of adhesion (2 mJ/m2) at which the
// vibrating floor tears contacts off (some 170 times; a handful at 50 mJ/m2). A fate lost (a torn contact kept, its history not forgotten, a crushed pair's
// radius not solved) or a slot shifted when a pair is dropped breaks it.
Engine make_jkr_cloud(bool two_materials, double work_of_adhesion, Rolling rolling, bool wake, bool crush,
                      double near_fraction = EngineSettings{}.near_skin_fraction, int threads = 1, bool near_always = false) {
  EngineSettings settings;
  settings.sort_every = 1;
  settings.near_skin_fraction = near_fraction;
  settings.near_lists_always = near_always;
  settings.threads = threads;
  settings.time_step = 0.1 * rayleigh_time(5e-6, Material{});
  settings.periodic_y = true;
  settings.period_high_y = 2e-4;
  settings.remove_crushed = crush;
  settings.crush_overlap_ratio = 0.03;
  Interaction pp = jkr_interaction(0.5, 0.34, 0.05, work_of_adhesion);
  pp.rolling = rolling;
  const std::vector<Interaction> row(3, pp);
  Engine engine({Material{}, Material{8000, 193e9, 0.275}, Material{}}, {row, row, row}, settings);
  add_floor_and_cloud(engine, [two_materials](int k) { return two_materials && k % 2 == 1 ? 2 : 0; });
  if (wake) {
    std::vector<unsigned char> frozen(engine.particles().size(), 0);
    for (std::size_t i = 0; i < frozen.size(); i += 5) frozen[i] = 1;
    engine.set_frozen(frozen);
    engine.set_wake_speed(0.05);
  }
  return engine;
}

TEST(PairLoop, JkrPassGivesTheBranchingPassBits) {
  struct Case {
    double work_of_adhesion;
    Rolling rolling;
    bool wake, crush;
  };
  for (const Case& c : {Case{0.05, Rolling::cdt, false, false}, Case{0.05, Rolling::epsd2, false, false}, Case{0.05, Rolling::cdt, true, false},
                        Case{0.05, Rolling::cdt, false, true}, Case{0.002, Rolling::epsd2, false, false}}) {
    Engine uniform = make_jkr_cloud(false, c.work_of_adhesion, c.rolling, c.wake, c.crush);
    Engine branching = make_jkr_cloud(true, c.work_of_adhesion, c.rolling, c.wake, c.crush);
    uniform.run(12000);
    branching.run(12000);
    SCOPED_TRACE(::testing::Message() << "Gamma " << c.work_of_adhesion << ", epsd2 " << (c.rolling == Rolling::epsd2) << ", wake " << c.wake << ", crush " << c.crush);
    expect_same_bits(uniform, branching);
    EXPECT_GT(uniform.diagnostics().contacts, 5u);
    if (c.wake) {
      EXPECT_LT(uniform.frozen_count(), 30u);  // some of the 30 frozen woke
    }
    if (c.crush) {
      EXPECT_GT(uniform.diagnostics().crushed, 0);
    }
  }
}

// The pair loop reads the near lists (the listed pairs within an eighth of the skin, or held by
// JKR), taken anew once a particle has moved half that; a pair they leave out cannot touch before
// the next take, so the run is the whole list's, bit for bit: through JKR's tear-offs (2 mJ/m2),
// wakes, crushing and epsd2's spring, on one thread and three, with the near lists in use
// throughout and where the engine's rule puts them (build by build, where they should pay). A pair
// left out that could touch (a near skin dropped or not halved for the check, a JKR-held pair
// dropped) or a list check skipped when the near lists cannot vouch for it breaks it; the lists
// must also be shorter than the list and taken between builds, or they would prove nothing.
TEST(PairLoop, NearListsGiveTheWholeListsBits) {
  struct Case {
    double work_of_adhesion;
    Rolling rolling;
    bool wake, crush;
    int threads;
    double fraction = EngineSettings{}.near_skin_fraction;
  };
  // The last case's near skin (20 nm) is shorter than the stretch at which JKR's contacts tear off
  // at 50 mJ/m2 (50-63 nm for these spheres), so that the held pairs must be kept for being held.
  for (const Case& c : {Case{0.05, Rolling::cdt, false, false, 1}, Case{0.002, Rolling::epsd2, false, false, 1},
                        Case{0.05, Rolling::epsd2, true, false, 1}, Case{0.05, Rolling::cdt, false, true, 1},
                        Case{0.002, Rolling::epsd2, true, false, 3}, Case{0.05, Rolling::cdt, false, false, 1, 0.01}}) {
    const double fraction = c.fraction;
    Engine near = make_jkr_cloud(false, c.work_of_adhesion, c.rolling, c.wake, c.crush, fraction, c.threads, true);
    Engine chosen = make_jkr_cloud(false, c.work_of_adhesion, c.rolling, c.wake, c.crush, fraction, c.threads);
    Engine whole = make_jkr_cloud(false, c.work_of_adhesion, c.rolling, c.wake, c.crush, 0.0, 1);
    long shortest = std::numeric_limits<long>::max();
    for (int leg = 0; leg < 12; ++leg) {
      near.run(1000);
      chosen.run(1000);
      whole.run(1000);
      shortest = std::min(shortest, static_cast<long>(whole.neighbour_pairs()) - static_cast<long>(near.diagnostics().near_pairs));
    }
    SCOPED_TRACE(::testing::Message() << "Gamma " << c.work_of_adhesion << ", epsd2 " << (c.rolling == Rolling::epsd2) << ", wake " << c.wake
                                      << ", crush " << c.crush << ", threads " << c.threads);
    expect_same_bits(near, whole);
    expect_same_bits(chosen, whole);
    const Diagnostics d = near.diagnostics();
    EXPECT_GT(d.near_takes, 2 * d.neighbour_builds);
    EXPECT_EQ(whole.diagnostics().near_takes, whole.diagnostics().neighbour_builds);  // the whole list: taken at each build only
    EXPECT_GT(shortest, 0);  // shorter at every twelfth of the run
    EXPECT_GT(d.contacts, 5u);
  }
}

// Inside another parallel region the engine's regions get a team of one (nested regions off); that
// thread takes the parts of the cut in turn, and the cloud moves exactly as on three threads.
TEST(Threads, ARunInsideAParallelRegionTakesEveryPartOfTheCut) {
  omp_set_max_active_levels(1);
  Engine top = make_scene(1, 3);
  top.run(4000);
  Engine nested = make_scene(1, 3);
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    nested.run(4000);
  }
  expect_same_bits(top, nested);
  EXPECT_GT(top.diagnostics().contacts, 0u);
}

// Renumbering carries every particle's state and every contact's history along: the cloud sorted
// at every build (while it lands and its contacts hold springs and JKR necks) moves as the
// unsorted one does, particle by particle (by id), to rounding: the forces are summed in another
// order, nothing else changes. A spring carried to the wrong pair, or not turned round when its
// pair's ends swap, moves particles by far more.
// The same with epsd2's rolling spring, which turns round with its pair's ends too.
void expect_sorting_carries_the_histories(const Interaction& pp) {
  Engine plain = make_scene(0, 1, pp);
  Engine sorted = make_scene(1, 1, pp);
  plain.run(12000);
  sorted.run(12000);
  const auto& a = plain.particles();
  const auto& b = sorted.particles();
  ASSERT_EQ(a.size(), b.size());
  std::vector<std::size_t> at(a.size());
  for (std::size_t i = 0; i < b.size(); ++i) at[static_cast<std::size_t>(b.id[i])] = i;
  std::size_t moved = 0;
  double worst = 0.0, worst_spin = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t k = at[static_cast<std::size_t>(a.id[i])];
    moved += k != i;
    worst = std::max({worst, std::abs(a.x[i] - b.x[k]), std::abs(a.y[i] - b.y[k]), std::abs(a.z[i] - b.z[k])});
    worst_spin = std::max({worst_spin, std::abs(a.wx[i] - b.wx[k]), std::abs(a.wy[i] - b.wy[k])});
    EXPECT_EQ(a.radius[i], b.radius[k]);
  }
  EXPECT_GT(moved, a.size() / 2);  // the order did change
  EXPECT_GT(plain.diagnostics().contacts, 20u);
  // Seen: 4e-16 m and 3e-6 rad/s apart after 12 000 steps; with the swapped springs left
  // unturned, 4e-8 m and 380 rad/s.
  EXPECT_LT(worst, 1e-12) << "positions differ by " << worst << " m";
  EXPECT_LT(worst_spin, 1e-3) << "spins differ by " << worst_spin << " rad/s";
}

TEST(SpatialSort, CarriesTheStateAndTheContactHistories) {
  expect_sorting_carries_the_histories(jkr_interaction(0.5, 0.34, 0.05, 0.05));
  expect_sorting_carries_the_histories(with_rolling_spring());
}

// A cloud of 5-20 um spheres (as the poured bed) in a box periodic in y, `count` of them spread
// uniformly over `low`..`high` and `strays` more over `stray_low`..`stray_high`, sorted once.
Engine sorted_cloud(int count, Vec3 low, Vec3 high, int strays, Vec3 stray_low, Vec3 stray_high, double period_y, double& r_max) {
  EngineSettings settings;
  settings.sort_every = 1;
  settings.gravity = {};
  settings.max_overlap_ratio = 1e9;  // random positions overlap; only the order is tested
  settings.periodic_y = true;
  settings.period_high_y = period_y;
  Engine engine({Material{}}, {{hertz_interaction(0.5, 0.34, 0.05)}}, settings);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  r_max = 0.0;
  for (int i = 0; i < count + strays; ++i) {
    const Vec3 lo = i < count ? low : stray_low, hi = i < count ? high : stray_high;
    const double r = 5e-6 * std::pow(4.0, u(random));
    r_max = std::max(r_max, r);
    engine.add_particle({lo.x + (hi.x - lo.x) * u(random), lo.y + (hi.y - lo.y) * u(random), lo.z + (hi.z - lo.z) * u(random)}, r, 0);
  }
  engine.step();  // the first build sorts
  return engine;
}

// How far the first and second halves of the order overlap along x.
double halves_overlap_along_x(const Engine& engine) {
  const auto& p = engine.particles();
  const std::size_t n = p.size(), half = n / 2;
  double first_high = -1.0, second_low = 1.0;
  for (std::size_t i = 0; i < half; ++i) first_high = std::max(first_high, p.x[i]);
  for (std::size_t i = half; i < n; ++i) second_low = std::min(second_low, p.x[i]);
  return first_high - second_low;
}

// The order runs in slabs across the axis of widest spread (a periodic axis's spread counted
// half), so a cut of the order between threads is a plane and the particles the far side lends to
// the near side's pairs lie in a short stretch after the cut. The box is a little longer in the
// periodic y than in x: the order must still run along x (a cut across y meets the wrap as well).
// The plain Morton order (its widest axis on top) put the halves' boundary across y and spread the
// lent particles over the whole far half.
TEST(SpatialSort, RunsInSlabsSoThatACutBetweenThreadsIsAPlane) {
  double r_max = 0.0;
  const Engine engine = sorted_cloud(6000, {0, 0, 0}, {1e-3, 1.05e-3, 3e-4}, 0, {}, {}, 1.05e-3, r_max);
  // Both halves share at most the slab the cut falls in: under twice the largest pair's reach.
  const double reach = 2.0 * r_max + engine.settings().skin;
  const double overlap = halves_overlap_along_x(engine);
  EXPECT_LT(overlap, 2.0 * reach) << "the halves overlap across x by " << overlap << " m";
  // The far half's particles in a pair with the near half's: within the cut's slab and the next,
  // a sixth of the particles at most here (1 mm in slabs under 84 um); the Morton order spread them
  // over the whole far half.
  const std::size_t n = engine.particles().size(), half = n / 2;
  std::size_t last_lent = half;
  for (const auto& [i, j] : engine.candidate_pairs()) {
    if (i < half && j >= half) last_lent = std::max(last_lent, j);
  }
  EXPECT_GT(last_lent, half);
  EXPECT_LT(last_lent - half, n / 6) << "lent particles run to index " << last_lent << " of " << n;
}

// The slabs' axis follows the spread of the particles, not the box's extent: a flat bed (1 mm
// wide, 0.15 mm deep) with a few particles still falling up to 1.05 mm spans more height than
// width, yet its order must run along x (across the height, a cut would meet the whole floor).
TEST(SpatialSort, SlabsFollowTheSpreadNotAFewStrayParticles) {
  double r_max = 0.0;
  const Engine engine = sorted_cloud(6000, {0, 0, 0}, {1e-3, 1e-3, 1.5e-4}, 20, {0, 0, 0.9e-3}, {1e-3, 1e-3, 1.05e-3}, 1e-3, r_max);
  const double reach = 2.0 * r_max + engine.settings().skin;
  const double overlap = halves_overlap_along_x(engine);
  EXPECT_LT(overlap, 2.0 * reach) << "the halves overlap across x by " << overlap << " m";
}

TEST(Snapshots, HdfAndXdmfDescribeEverySnapshot) {
  const ptdoe::testing::TempDir temp("ptdoe_snapshot_test");
  const fs::path dir = temp / "series";
  fs::remove_all(dir);
  Engine engine = make_scene();
  SnapshotSeries series(dir, "cloud");
  series.write(engine);
  engine.run(500);
  const fs::path second = series.write(engine);
  EXPECT_TRUE(fs::exists(dir / "cloud_00000.h5"));
  h5::silence_hdf5();
  h5::Handle file(H5Fopen(second.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  ASSERT_TRUE(file.valid());
  const auto positions = h5::read_doubles(file.get(), "position");
  ASSERT_EQ(positions.size(), 3 * engine.particles().size());
  EXPECT_EQ(positions[3 * 7 + 2], engine.particles().z[7]);
  EXPECT_EQ(h5::read_doubles(file.get(), "radius")[7], engine.particles().radius[7]);
  const std::string text = ptdoe::testing::read_text(series.index());
  EXPECT_NE(text.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(text.find("cloud_00001.h5:/position"), std::string::npos);
  EXPECT_NE(text.find("Attribute Name=\"force\" AttributeType=\"Vector\""), std::string::npos);
  EXPECT_NE(text.find(fmt_time(engine.time())), std::string::npos);
  fs::remove_all(dir);
}

// A series name with XML's special characters is escaped in the index; one that is not a plain
// file name (a separator, a control character) is refused.
TEST(Snapshots, NamesAreEscapedInTheIndexAndMustBePlainFileNames) {
  const ptdoe::testing::TempDir temp("ptdoe_snapshot_names");
  const fs::path dir = temp / "series";
  fs::remove_all(dir);
  Engine engine = make_scene();
  SnapshotSeries series(dir, "a&b<\"c'>");
  series.write(engine);
  EXPECT_TRUE(fs::exists(dir / "a&b<\"c'>_00000.h5"));
  const std::string xmf = ptdoe::testing::read_text(series.index());
  EXPECT_NE(xmf.find("Name=\"a&amp;b&lt;&quot;c&apos;&gt;_00000.h5\""), std::string::npos) << xmf;
  EXPECT_NE(xmf.find(">a&amp;b&lt;&quot;c&apos;&gt;_00000.h5:/position<"), std::string::npos);
  EXPECT_THROW(SnapshotSeries(dir, "../up"), std::invalid_argument);
  EXPECT_THROW(SnapshotSeries(dir, "a\nb"), std::invalid_argument);
  EXPECT_THROW(SnapshotSeries(dir, ""), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ptdoe::dem
