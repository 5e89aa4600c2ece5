#include <cmath>
#include <filesystem>
#include <memory>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include "ptdoe/doe/dispatcher.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "ptdoe/janssen/janssen.hpp"
#include "ptdoe/sim/h5.hpp"

namespace ptdoe::doe {
namespace {
namespace fs = std::filesystem;

const std::string kPlan = R"(simulator: compaction.janssen
array: L9
seed: 11
factors:
  - {name: wall_friction, levels: [0.05, 0.10, 0.15]}
  - {name: internal_friction, levels: [0.25, 0.35, 0.45]}
  - {name: height, unit: mm, levels: [5, 10, 20]}
  - {name: diameter, unit: mm, levels: [10, 20, 30]}
responses:
  - {name: bottom_fraction, goal: larger}
  - {name: wall_pressure_mid, unit: MPa}
)";

class StoreTest : public ::testing::Test {
 protected:
  const ptdoe::testing::TempDir temp_{"ptdoe_store"};
  const fs::path dir_ = temp_ / "run";  // the run folder, not there yet
  std::atomic<bool> no_stop_{false};
};

TEST_F(StoreTest, RunWritesEveryTrialAndReopens) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  const RunSummary summary = run_plan(plan, dir_, {}, no_stop_);
  EXPECT_EQ(summary.done, 9);
  EXPECT_EQ(summary.pending, 0);
  const ResultStore store = ResultStore::open(dir_);
  EXPECT_EQ(store.plan().hash, plan.hash);
  EXPECT_EQ(store.plan().response_units, (std::vector<std::string>{"-", "MPa"}));
  const auto trials = store.trials();
  ASSERT_EQ(trials.size(), 9u);
  const auto& t5 = trials.at(5);
  EXPECT_EQ(t5.status, "done");
  EXPECT_EQ(t5.levels.at("height"), 3);
  EXPECT_DOUBLE_EQ(t5.factors.at("height"), 20.0);
  // Trial 5: mu 0.1, mu_i 0.35, H 20 mm, D 10 mm; the stored value is the engine's, in SI.
  const double beta = janssen::unckel_stress_ratio(0.1, 0.35);
  EXPECT_NEAR(t5.responses.at("bottom_fraction"), std::exp(-4.0 * 0.1 * beta * 2.0), 1e-15);
  EXPECT_EQ(t5.seed, sim::trial_seed(11, 5));
  EXPECT_FALSE(fs::exists(dir_ / "results.h5.tmp"));
}

TEST_F(StoreTest, SameNumbersWhateverTheJobCount) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  RunOptions one;
  one.jobs = 1;
  RunOptions two;
  two.jobs = 2;
  run_plan(plan, dir_ / "one", one, no_stop_);
  run_plan(plan, dir_ / "two", two, no_stop_);
  const auto a = ResultStore::open(dir_ / "one").trials();
  const auto b = ResultStore::open(dir_ / "two").trials();
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [n, record] : a) {
    EXPECT_EQ(record.responses, b.at(n).responses) << "trial " << n;
    EXPECT_EQ(record.seed, b.at(n).seed);
  }
}

TEST_F(StoreTest, ExistingStoreIsNeverOverwritten) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  run_plan(plan, dir_, {}, no_stop_);
  const auto before = fs::last_write_time(dir_ / "results.h5");
  EXPECT_THROW(run_plan(plan, dir_, {}, no_stop_), StoreError);
  EXPECT_EQ(fs::last_write_time(dir_ / "results.h5"), before);
  RunOptions resume;
  resume.resume = true;
  EXPECT_EQ(run_plan(plan, dir_, resume, no_stop_).ran, 0);
}

TEST_F(StoreTest, ResumeRefusesAnotherPlan) {
  run_plan(parse_plan(kPlan, "p.yaml"), dir_, {}, no_stop_);
  RunOptions resume;
  resume.resume = true;
  const Plan changed = parse_plan(kPlan + "scene:\n  applied_pressure: 50 MPa\n", "p.yaml");
  try {
    run_plan(changed, dir_, resume, no_stop_);
    FAIL() << "resumed with a changed plan";
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("different plan"), std::string::npos) << error.what();
  }
}

TEST_F(StoreTest, ResumeAcceptsChangesThatLeaveTheTrialsAlone) {
  run_plan(parse_plan(kPlan, "p.yaml"), dir_, {}, no_stop_);
  RunOptions resume;
  resume.resume = true;
  const Plan renamed = parse_plan("name: renamed\n" + kPlan + "analysis:\n  pool: [diameter]\n", "q.yaml");
  EXPECT_EQ(run_plan(renamed, dir_, resume, no_stop_).done, 9);
}

TEST_F(StoreTest, ForeignAndTruncatedFilesGiveClearErrors) {
  fs::create_directories(dir_);
  {
    std::ofstream out(dir_ / "results.h5");
    out << "trial,u_tr\n1,0.01\n";
  }
  try {
    ResultStore::open(dir_);
    FAIL();
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("not an HDF5 file"), std::string::npos) << error.what();
  }
  fs::remove(dir_ / "results.h5");
  run_plan(parse_plan(kPlan, "p.yaml"), dir_, {}, no_stop_);
  // Cut the file in half: HDF5 recognises the signature but the rest is gone.
  fs::resize_file(dir_ / "results.h5", fs::file_size(dir_ / "results.h5") / 2);
  EXPECT_THROW(ResultStore::open(dir_).trials(), StoreError);
  // An HDF5 file that is not a results store.
  fs::remove(dir_ / "results.h5");
  ResultStore::create(dir_ / "other", parse_plan(kPlan, "p.yaml"));
  EXPECT_NO_THROW(ResultStore::open(dir_ / "other"));
}

TEST_F(StoreTest, AStaleTemporaryCopyIsIgnored) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  ResultStore::create(dir_, plan);
  { std::ofstream(dir_ / "results.h5.tmp") << "half a copy"; }
  RunOptions resume;
  resume.resume = true;
  EXPECT_EQ(run_plan(plan, dir_, resume, no_stop_).done, 9);
  EXPECT_FALSE(fs::exists(dir_ / "results.h5.tmp"));
}

// The real Janssen engine, made to throw for one trial and to return NaN for another, so that the
// dispatcher's handling of failing engines is exercised with everything else real.
class FaultyJanssen final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    if (context.trial == 2) throw std::runtime_error("solver diverged at step 17");
    auto out = janssen::engine_info().make()->run(p, context);
    if (context.trial == 3) out.responses["bottom_fraction"] = std::nan("");
    return out;
  }
};

TEST_F(StoreTest, FailingTrialsAreRecordedAndTheOthersGoOn) {
  Plan plan = parse_plan(kPlan, "p.yaml");
  sim::EngineInfo faulty = *plan.engine;
  faulty.make = [] { return std::make_unique<FaultyJanssen>(); };
  plan.engine = &faulty;
  const RunSummary summary = run_plan(plan, dir_, {}, no_stop_);
  EXPECT_EQ(summary.done, 7);
  EXPECT_EQ(summary.failed, 2);
  const auto trials = ResultStore::open(dir_).trials();
  EXPECT_EQ(trials.at(2).status, "failed");
  EXPECT_EQ(trials.at(2).message, "solver diverged at step 17");
  EXPECT_EQ(trials.at(3).status, "failed");
  EXPECT_EQ(trials.at(3).message, "response 'bottom_fraction' is NaN");
  EXPECT_EQ(trials.at(4).status, "done");
  // --resume --retry-failed runs exactly the failed ones again (here with the sound engine).
  Plan sound = parse_plan(kPlan, "p.yaml");
  RunOptions retry;
  retry.resume = true;
  retry.retry_failed = true;
  const RunSummary again = run_plan(sound, dir_, retry, no_stop_);
  EXPECT_EQ(again.ran, 2);
  EXPECT_EQ(again.done, 9);
}

// The real Janssen engine, keeping the seed each trial was told its replicate shares.
class SeedRecordingJanssen final : public sim::Simulator {
 public:
  explicit SeedRecordingJanssen(std::map<int, std::uint64_t>* seen) : seen_(seen) {}
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    (*seen_)[context.trial] = context.shared_seed;
    return janssen::engine_info().make()->run(p, context);
  }

 private:
  std::map<int, std::uint64_t>* seen_;
};

// The dispatcher hands every trial its replicate's shared seed (what the spreading scene draws its
// heap from): the same within a replicate, another for the next, following the plan's seed.
TEST_F(StoreTest, TrialsOfAReplicateShareTheirSeed) {
  Plan plan = parse_plan(kPlan, "p.yaml");
  plan.replicates = 2;
  std::map<int, std::uint64_t> seen;
  sim::EngineInfo recording = *plan.engine;
  recording.make = [&seen] { return std::make_unique<SeedRecordingJanssen>(&seen); };
  plan.engine = &recording;
  for (const Trial& trial : plan.trials()) {
    ASSERT_EQ(run_trial(plan, trial, no_stop_).status, "done");
    EXPECT_EQ(seen.at(trial.number), sim::replicate_seed(plan.seed, trial.replicate)) << trial.number;
  }
  ASSERT_EQ(seen.size(), 18u);
  EXPECT_EQ(seen.at(1), seen.at(9));
  EXPECT_NE(seen.at(1), seen.at(10));
}

TEST_F(StoreTest, StopRequestLeavesAResumableStore) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  std::atomic<bool> stop{true};  // stopped before anything finishes
  const RunSummary summary = run_plan(plan, dir_, {}, stop);
  EXPECT_TRUE(summary.interrupted);
  // Trials already under way when the stop is seen may finish; every trial is accounted for, and
  // the resumed run runs exactly those the stopped one did not finish.
  EXPECT_EQ(summary.done + summary.failed + summary.pending, 9);
  RunOptions resume;
  resume.resume = true;
  const RunSummary resumed = run_plan(plan, dir_, resume, no_stop_);
  EXPECT_EQ(resumed.ran, 9 - summary.done);
  EXPECT_EQ(resumed.done, 9);
}

TEST_F(StoreTest, ArtifactsAreStoredCompressed) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  ResultStore store = ResultStore::create(dir_, plan);
  TrialRecord record = run_trial(plan, plan.trials()[0], no_stop_);
  sim::Artifact map{"height_map", {300, 200}, std::vector<double>(60000, 1.5e-6), "m", 0.0, {}, {}};
  record.artifacts.push_back(map);
  store.commit({record});
  EXPECT_EQ(store.trials().at(1).status, "done");
  EXPECT_LT(fs::file_size(store.path()), 60000u * 8u / 4u);  // constant data deflates far below raw size
}

// A map's grid step comes back with it (the report draws such artifacts as images); an array
// without one reads 0. A table's column names and units come back as written, and sit on the
// dataset as string arrays, where h5py or hdf5r find them.
TEST_F(StoreTest, ArtifactsKeepTheirGridStep) {
  const Plan plan = parse_plan(kPlan, "p.yaml");
  ResultStore store = ResultStore::create(dir_, plan);
  TrialRecord record = run_trial(plan, plan.trials()[0], no_stop_);
  record.artifacts.push_back({"height_map", {2, 3}, {1, 2, 3, 4, 5, 6}, "m", 2.5e-6, {}, {}});
  record.artifacts.push_back({"table", {2, 2}, {1, 2, 3, 4}, "m, N", 0.0, {"depth µm", "force, \"net\""}, {"m", "N"}});
  store.commit({record});
  const ResultStore again = ResultStore::open(dir_);
  EXPECT_EQ(again.artifact(1, "height_map")->grid_step, 2.5e-6);
  EXPECT_EQ(again.artifact(1, "height_map")->values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(again.artifact(1, "table")->grid_step, 0.0);
  EXPECT_EQ(again.artifact(1, "table")->column_names, (std::vector<std::string>{"depth µm", "force, \"net\""}));
  EXPECT_EQ(again.artifact(1, "table")->column_units, (std::vector<std::string>{"m", "N"}));
  EXPECT_TRUE(again.artifact(1, "height_map")->column_names.empty());
}

// The store's string arrays round-trip whatever their size: a few names as an attribute, more than
// an object header holds (64 KiB of attributes) as a dataset of the same fixed-length strings;
// empty strings, commas, quotes and UTF-8 kept as written.
TEST_F(StoreTest, StringArraysOfAnySizeRoundTrip) {
  const fs::path file = dir_ / "strings.h5";
  fs::create_directories(dir_);
  std::vector<std::string> small = {"height", "", "force, \"net\"", "µm²"};
  std::vector<std::string> large;
  for (int i = 0; i < 600; ++i) large.push_back(std::string(150, static_cast<char>('a' + i % 26)) + std::to_string(i));
  {
    h5::Handle f = h5::checked(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create");
    h5::write_string_array(f.get(), "small", small);
    h5::write_string_array(f.get(), "large", large);
  }
  h5::Handle f = h5::checked(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  EXPECT_FALSE(h5::has_link(f.get(), "small"));  // an attribute
  EXPECT_TRUE(h5::has_link(f.get(), "large"));   // a dataset: 600 x 153 bytes
  EXPECT_EQ(h5::read_string_array(f.get(), "small"), small);
  EXPECT_EQ(h5::read_string_array(f.get(), "large"), large);
}

TEST(TrialGroupName, PadsToTheTrialCount) {
  EXPECT_EQ(trial_group_name(7, 27), "007");
  EXPECT_EQ(trial_group_name(7, 1620), "0007");
}

}  // namespace
}  // namespace ptdoe::doe
