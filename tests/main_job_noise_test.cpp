// The main job's noise is what the README says it is. A small cut of the main job's plan
// (plans/spreading_l27.yaml at its quick fidelity: trial 9's settings with the plan's slowest and
// fastest blade) runs on six heaps that the reference did not use, and each response's mean and
// heap-to-heap scatter at both speeds is compared with the reference measurement the README's noise
// table is taken from (plans/reference-runs/spreading_noise.yaml, `spreading_bench --noise 8`).
// Minutes of trials: CTest label `physics`, outside the default suite.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <filesystem>
#include <fstream>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "process.hpp"
#include "ptdoe/doe/plan.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace ptdoe {
namespace {

const std::string kPlan = std::string(PTDOE_SOURCE_DIR) + "/plans/spreading_l27.yaml";
const std::string kReference = std::string(PTDOE_SOURCE_DIR) + "/plans/reference-runs/spreading_noise.yaml";
const std::string kReplicated = std::string(PTDOE_SOURCE_DIR) + "/plans/reference-runs/main_job_replicates.yaml";

struct Sample {
  double mean = 0.0, variance = 0.0;
  double n = 0.0;
};

Sample sample(const std::vector<double>& v) {
  Sample s;
  s.n = static_cast<double>(v.size());
  for (double x : v) s.mean += x / s.n;
  for (double x : v) s.variance += (x - s.mean) * (x - s.mean) / (s.n - 1.0);
  return s;
}

// The plan's trial 9 with the blade speed replaced and heap `heap`; responses in the plan's units.
std::map<std::string, double> cut_trial(const doe::Plan& plan, double speed_plan_units, int heap) {
  const std::vector<doe::Trial> trials = plan.trials();
  doe::Trial trial = trials.at(8);
  for (std::size_t k = 0; k < plan.factors.size(); ++k) {
    if (plan.factors[k].name == "u_tr") trial.values[k] = speed_plan_units;
  }
  sim::ParameterSet p = plan.parameters_for(trial);
  p.set_number("heap.seed", heap);
  sim::TrialContext context;
  context.seed = static_cast<std::uint64_t>(heap);
  const sim::TrialOutcome out = plan.engine->make()->run(p, context);
  std::map<std::string, double> shown = plan.response_values(out.responses, trial.values);
  return shown;
}

// Per response and speed: the mean agrees with the reference's by Student's t on the pooled
// variance, and the variance by the F ratio, both two-sided at 99 % (12 checks: a false alarm in
// about one run of ten, reproducible since the heaps are fixed). What it resolves with 6 and 8
// heaps: a mean moved by about 1.6 pooled standard deviations, a scatter grown or shrunk by about
// three times.
TEST(MainJobNoise, IsWhatTheReadmeStates) {
  const doe::Plan plan = doe::load_plan(kPlan, "quick");
  const YAML::Node reference = YAML::LoadFile(kReference)["candidates"]["quick"];
  ASSERT_TRUE(reference) << kReference << " has no quick candidate";
  const doe::Factor* speed = plan.factor("u_tr");
  ASSERT_NE(speed, nullptr);
  const double slow = speed->levels.front(), fast = speed->levels.back();
  const int first_heap = 101, heaps = 6;  // the reference used heaps 1..8
  std::map<std::string, std::map<std::string, std::vector<double>>> measured;  // speed -> response -> values
  for (int k = 0; k < heaps; k += 2) {
    // Two heaps at a time (one per core); each heap's two speeds share it through the scene's cache.
    std::vector<std::future<std::pair<std::map<std::string, double>, std::map<std::string, double>>>> pair;
    for (int heap = first_heap + k; heap < first_heap + k + 2; ++heap) {
      pair.push_back(std::async(std::launch::async, [&plan, slow, fast, heap] {
        auto a = cut_trial(plan, slow, heap);
        auto b = cut_trial(plan, fast, heap);
        return std::pair{a, b};
      }));
    }
    for (auto& f : pair) {
      const auto [a, b] = f.get();
      for (const char* name : {"absLTD", "SCR", "Sq"}) {
        measured["slow"][name].push_back(a.at(name));
        measured["fast"][name].push_back(b.at(name));
      }
    }
  }
  const double level = 0.99;
  for (const char* name : {"absLTD", "SCR", "Sq"}) {
    for (const char* at : {"slow", "fast"}) {
      const Sample mine = sample(measured[at][name]);
      const Sample ref = sample(reference["responses"][name][at].as<std::vector<double>>());
      const double df = mine.n + ref.n - 2.0;
      const double pooled = ((mine.n - 1.0) * mine.variance + (ref.n - 1.0) * ref.variance) / df;
      const double t = (mine.mean - ref.mean) / std::sqrt(pooled * (1.0 / mine.n + 1.0 / ref.n));
      const double t_crit = boost::math::quantile(boost::math::students_t(df), 0.5 + 0.5 * level);
      const boost::math::fisher_f f_dist(mine.n - 1.0, ref.n - 1.0);
      const double ratio = mine.variance / ref.variance;
      std::cout << name << " " << at << ": " << mine.mean << " (sd " << std::sqrt(mine.variance) << ") against the reference's "
                << ref.mean << " (sd " << std::sqrt(ref.variance) << "): t " << t << ", variance ratio " << ratio << '\n';
      EXPECT_LT(std::abs(t), t_crit) << name << " at the " << at << " blade: the mean moved";
      EXPECT_GT(ratio, boost::math::quantile(f_dist, 0.5 - 0.5 * level)) << name << " at the " << at << " blade: less scatter";
      EXPECT_LT(ratio, boost::math::quantile(f_dist, 0.5 + 0.5 * level)) << name << " at the " << at << " blade: more scatter";
    }
  }
}

// The replicates' scatter the README states: the pure error at the fastest blade (where |LTD| and Sq
// scatter most) lay in a range over the four replicated main jobs of the reference
// (plans/reference-runs/main_job_replicates.yaml), since the heaps decide it too (one trial in 36
// can read 15 um off its row). The main job's fastest-blade rows, each on four heaps of another plan
// seed (102: heaps the reference did not use), run by `doe run --replicates 4 --trials ...` and
// analysed by `doe analyze`; each response's pure error (24 DF: 36 trials less 9 row and 3
// replicate means) must lie in that range widened by the two-sided 99 % F bounds for 24 and 24 DF
// (a factor 0.59 below and 1.72 above in S): a scatter doubled (trials that lost their heap) or
// collapsed (replicates sharing one) fails. About a minute and a half on two cores.
TEST(MainJobNoise, ReplicateScatterIsWhatTheReadmeStates) {
  const YAML::Node reference = YAML::LoadFile(kReplicated)["pure_error_at_the_fastest_blade"];
  ASSERT_TRUE(reference && reference.size() == 4) << kReplicated << " has not the four runs' pure error at 0.1 m/s";
  testing::TempDir dir("ptdoe_replicate_noise");
  std::string plan = testing::read_text(kPlan);
  const auto at = plan.find("\nseed: 2\n");
  ASSERT_NE(at, std::string::npos);
  plan.replace(at, 9, "\nseed: 102\n");
  const auto plan_file = dir / "plan.yaml";
  std::ofstream(plan_file) << plan;
  // The fastest blade is the third level of u_tr: rows 19-27 of each replicate's 27.
  const testing::ProcessResult run = testing::run_doe({"run", plan_file.string(), "-o", (dir / "run").string(), "--fidelity", "quick",
                                                       "--replicates", "4", "--trials", "19-27,46-54,73-81,100-108", "-q"});
  ASSERT_EQ(run.status, 0) << run.output;
  const auto shard = dir / "run" / "shards" / "trials-19-27_46-54_73-81_100-108";
  const auto json = dir / "analysis.json";
  const testing::ProcessResult analysis = testing::run_doe({"analyze", shard.string(), "--json", json.string()});
  ASSERT_EQ(analysis.status, 0) << analysis.output;
  const auto a = nlohmann::json::parse(std::ifstream(json));
  const boost::math::fisher_f f_dist(24.0, 24.0);
  const double below = std::sqrt(boost::math::quantile(f_dist, 0.005)), above = std::sqrt(boost::math::quantile(f_dist, 0.995));
  for (const char* name : {"absLTD", "SCR", "Sq"}) {
    const auto& replicates = a["responses"][name]["replicates"];
    ASSERT_TRUE(replicates.is_object()) << name;
    EXPECT_EQ(replicates["pure_error"]["dof"].get<int>(), 24) << name;
    double low = 1e300, high = 0.0;
    for (const auto& run_entry : reference) {
      low = std::min(low, run_entry.second[name].as<double>());
      high = std::max(high, run_entry.second[name].as<double>());
    }
    const double s = replicates["s"].get<double>();
    std::cout << name << ": pure error S " << s << " against the reference's " << low << " to " << high << " (accepted "
              << below * low << " to " << above * high << ")\n";
    EXPECT_GT(s, below * low) << name << ": less scatter than the README states";
    EXPECT_LT(s, above * high) << name << ": more scatter than the README states";
  }
}

}  // namespace
}  // namespace ptdoe
