// The main job's noise is what the README says it is. A small cut of the main job's plan
// (plans/spreading_l27.yaml at its quick fidelity: trial 9's settings with the plan's slowest and
// fastest blade) runs on six heaps that the reference did not use, and each response's mean and
// heap-to-heap scatter at both speeds is compared with the reference measurement the README's noise
// table is taken from (plans/reference-runs/spreading_noise.yaml, `spreading_bench --noise 8`).
// Minutes of trials: CTest label `physics`, outside the default suite.
#include <cmath>
#include <future>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/doe/plan.hpp"

namespace ptdoe {
namespace {

const std::string kPlan = std::string(PTDOE_SOURCE_DIR) + "/plans/spreading_l27.yaml";
const std::string kReference = std::string(PTDOE_SOURCE_DIR) + "/plans/reference-runs/spreading_noise.yaml";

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

}  // namespace
}  // namespace ptdoe
