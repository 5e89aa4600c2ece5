#include <cmath>

#include <gtest/gtest.h>

#include "ptdoe/janssen/janssen.hpp"

namespace ptdoe::janssen {
namespace {

sim::ParameterSet defaults() {
  return sim::resolve_parameters(engine_info().scene, YAML::Node(YAML::NodeType::Map));
}

// Unckel's check value (seed 000, appendix 2.1): mu = 0, mu_i = 0.25 gives beta = 2/3 exactly.
TEST(Unckel, FrictionlessWallGivesTwoThirds) {
  EXPECT_NEAR(unckel_stress_ratio(0.0, 0.25), 2.0 / 3.0, 1e-15);
}

// For mu = 0 the relation reduces to beta = 1 / (1 + 2 mu_i) (closed form, round-off tolerance).
TEST(Unckel, FrictionlessWallClosedForm) {
  for (double mu_i : {0.1, 0.5, 1.0, 3.0}) EXPECT_NEAR(unckel_stress_ratio(0.0, mu_i), 1.0 / (1.0 + 2.0 * mu_i), 1e-14);
}

// mu = 0.15, mu_i = 0.25 by hand: sqrt(0.0625 - 1.5625 * 0.0225) = 0.1653594569,
// beta = 1.0846405431 / 1.4153594569 = 0.7663357. The thesis prints 0.72 for this case, which does
// not follow from its own eq. 11; the relation, not the printed figure, is the reference.
TEST(Unckel, HandComputedCase) { EXPECT_NEAR(unckel_stress_ratio(0.15, 0.25), 0.7663357, 1e-7); }

// At mu = mu_i / (1 + mu_i) the root vanishes and beta = 1; beyond it there is no real solution.
TEST(Unckel, DomainEdge) {
  EXPECT_NEAR(unckel_stress_ratio(max_wall_friction(0.25), 0.25), 1.0, 1e-7);
  EXPECT_THROW(unckel_stress_ratio(0.21, 0.25), sim::InvalidParameters);
  EXPECT_THROW(unckel_stress_ratio(-0.1, 0.25), sim::InvalidParameters);
}

TEST(Janssen, ExponentialDecay) {
  // p(h) = p0 exp(-4 mu beta h / D): at h = D / (4 mu beta) the pressure is p0 / e.
  const double beta = unckel_stress_ratio(0.1, 0.3);
  const double depth = 0.02 / (4.0 * 0.1 * beta);
  EXPECT_NEAR(axial_pressure(1e6, 0.1, beta, depth, 0.02), 1e6 / std::exp(1.0), 1e-6);
}

// Simpson's rule is exact for a constant integrand: quadrature equals the closed form to round-off.
TEST(Janssen, QuadratureMatchesClosedFormForConstantFriction) {
  sim::ParameterSet p = defaults();
  auto engine = engine_info().make();
  const auto closed = engine->run(p, {});
  p.set_text("method", "quadrature");
  const auto numeric = engine->run(p, {});
  for (const auto& [name, value] : closed.responses) {
    EXPECT_NEAR(numeric.responses.at(name), value, 1e-12 * std::abs(value)) << name;
  }
  EXPECT_EQ(numeric.notes.at("method"), "quadrature");
}

// A friction that varies linearly with depth: Simpson's error falls as h^4, so 20x more intervals
// agree to 1e-10 relative; and the result lies between the closed forms at the end frictions.
TEST(Janssen, DepthDependentFrictionConverges) {
  sim::ParameterSet p = defaults();
  p.set_number("wall_friction", 0.05);
  p.set_number("wall_friction_gradient", 8.0);  // 0.05 at the top to 0.131 at 10.16 mm
  auto engine = engine_info().make();
  p.set_number("slices", 200);
  const double coarse = engine->run(p, {}).responses.at("bottom_fraction");
  p.set_number("slices", 4000);
  const double fine = engine->run(p, {}).responses.at("bottom_fraction");
  EXPECT_NEAR(coarse, fine, 1e-10 * fine);
  const double h = p.number("height");
  const double d = p.number("diameter");
  const double top = std::exp(-4.0 * 0.05 * unckel_stress_ratio(0.05, 0.25) * h / d);
  const double mu_bottom = 0.05 + 8.0 * h;
  const double bottom = std::exp(-4.0 * mu_bottom * unckel_stress_ratio(mu_bottom, 0.25) * h / d);
  EXPECT_LT(fine, top);
  EXPECT_GT(fine, bottom);
}

TEST(Janssen, ResponsesAreConsistent) {
  const sim::ParameterSet p = defaults();
  const auto out = engine_info().make()->run(p, {});
  const double mu = p.number("wall_friction");
  const double beta = unckel_stress_ratio(mu, p.number("internal_friction"));
  const double ratio = p.number("height") / p.number("diameter");
  EXPECT_NEAR(out.responses.at("bottom_fraction"), std::exp(-4.0 * mu * beta * ratio), 1e-15);
  EXPECT_NEAR(out.responses.at("bottom_fraction") + out.responses.at("friction_loss_fraction"), 1.0, 1e-15);
  const double p_mid = p.number("applied_pressure") * std::exp(-2.0 * mu * beta * ratio);
  EXPECT_NEAR(out.responses.at("wall_pressure_mid"), beta * p_mid, 1e-9 * p_mid);
}

TEST(Janssen, CheckRejectsImpossibleCombinations) {
  sim::ParameterSet p = defaults();
  const auto info = engine_info();
  EXPECT_NO_THROW(info.check(p));
  p.set_number("wall_friction", 0.3);  // above 0.25 / 1.25 = 0.2
  EXPECT_THROW(info.check(p), sim::InvalidParameters);
  p.set_number("wall_friction", 0.1);
  p.set_number("wall_friction_gradient", -100.0);  // negative friction at the bottom
  EXPECT_THROW(info.check(p), sim::InvalidParameters);
}

TEST(Janssen, CancellationIsHonoured) {
  sim::ParameterSet p = defaults();
  p.set_text("method", "quadrature");
  p.set_number("slices", 1e8);
  std::atomic<bool> cancel{true};
  sim::TrialContext context;
  context.trial = 1;
  context.seed = 1;
  context.cancel = &cancel;
  EXPECT_THROW(engine_info().make()->run(p, context), sim::Cancelled);
}

}  // namespace
}  // namespace ptdoe::janssen
