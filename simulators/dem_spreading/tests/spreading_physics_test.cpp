// The spreading scene's physics direction, the effect the paper attributes most of the layer's
// quality to (87 % of |LTD|, 78 % of SCR): a faster blade leaves a thinner layer (a larger |LTD|)
// that covers less of the substrate (a lower SCR). Whole quick-preset trials on several heaps, so
// this file carries the CTest label `physics` and stays out of the default suite (README, Testing).
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/dem_spreading/spreading.hpp"

namespace ptdoe::dem_spreading {
namespace {

// The paper's trial 9 settings but the blade speed, on the quick preset's strip and heap `heap`.
sim::TrialOutcome trial(double speed, int heap) {
  const sim::EngineInfo info = engine_info();
  YAML::Node written = YAML::Load("fidelity: quick\nf_vib: 2000\nA_vib: 5e-6\ntheta_rel: 0.0872664626\n");
  written["u_tr"] = speed;
  written["heap"]["seed"] = heap;
  sim::Diagnostics d;
  const YAML::Node scene = sim::with_preset(info, written, "", d, "scene");
  sim::check_object(info.scene, scene, "scene", d);
  EXPECT_TRUE(d.empty()) << d.format("physics scene");
  const sim::ParameterSet p = sim::resolve_parameters(info.scene, scene);
  info.check(p);
  sim::TrialContext context;
  context.seed = static_cast<std::uint64_t>(heap);
  return info.make()->run(p, context);
}

struct Paired {
  double mean = 0.0, standard_error = 0.0;
};

Paired paired(const std::vector<double>& differences) {
  const double n = static_cast<double>(differences.size());
  Paired p;
  for (double x : differences) p.mean += x / n;
  double ss = 0.0;
  for (double x : differences) ss += (x - p.mean) * (x - p.mean);
  p.standard_error = std::sqrt(ss / (n - 1.0) / n);
  return p;
}

// The paper's slow and fast blade (0.01 and 0.1 m/s) on the same six heaps, each heap spread at
// both speeds so that heap-to-heap scatter cancels in the paired difference. Asserted: the mean
// paired difference of |LTD| (fast minus slow) and of SCR (slow minus fast) exceeds 2.015 of its
// standard errors, the one-sided 95 % point of Student's t with 5 degrees of freedom. The heap
// seeds are fixed, so the verdict is reproducible; what it can miss is an effect too small to show
// in six pairs, not one that has changed sign.
TEST(SpreadingPhysics, FasterBladeLeavesAThinnerLayerThatCoversLess) {
  const int heaps = 6;
  const double t_95 = 2.015;
  std::vector<double> thinner, less_cover;
  for (int heap = 1; heap <= heaps; ++heap) {
    const sim::TrialOutcome slow = trial(0.01, heap), fast = trial(0.1, heap);
    const double ltd_slow = std::abs(slow.responses.at("LTD")), ltd_fast = std::abs(fast.responses.at("LTD"));
    thinner.push_back(1e6 * (ltd_fast - ltd_slow));
    less_cover.push_back(100.0 * (slow.responses.at("SCR") - fast.responses.at("SCR")));
    std::cout << "heap " << heap << ": |LTD| " << 1e6 * ltd_slow << " -> " << 1e6 * ltd_fast << " um, SCR "
              << 100.0 * slow.responses.at("SCR") << " -> " << 100.0 * fast.responses.at("SCR") << " %, Sq "
              << 1e6 * slow.responses.at("Sq") << " -> " << 1e6 * fast.responses.at("Sq") << " um\n";
  }
  const Paired ltd = paired(thinner), scr = paired(less_cover);
  std::cout << "|LTD| fast - slow: " << ltd.mean << " +- " << ltd.standard_error << " um; SCR slow - fast: " << scr.mean
            << " +- " << scr.standard_error << " points\n";
  EXPECT_GT(ltd.mean, t_95 * ltd.standard_error);
  EXPECT_GT(scr.mean, t_95 * scr.standard_error);
}

}  // namespace
}  // namespace ptdoe::dem_spreading
