#include "ptdoe/compaction_mc/contact_statistics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ptdoe::compaction_mc {
namespace {

TEST(CumulativeCurve, UniformQuantilesAndMean) {
  const CumulativeCurve c = uniform_size_curve(200e-6, 300e-6);
  EXPECT_DOUBLE_EQ(c.quantile(0.0), 200e-6);
  EXPECT_NEAR(c.quantile(0.25), 225e-6, 1e-18);
  EXPECT_NEAR(c.mean(), 250e-6, 1e-18);
}

TEST(CumulativeCurve, RejectsCurvesThatAreNotCumulative) {
  EXPECT_THROW((CumulativeCurve{{1e-4, 2e-4}, {0.0, 0.8}}.validate("feret")), std::invalid_argument);
  EXPECT_THROW((CumulativeCurve{{2e-4, 1e-4}, {0.0, 1.0}}.validate("feret")), std::invalid_argument);
  EXPECT_THROW((CumulativeCurve{{1e-4, 2e-4, 3e-4}, {0.0, 0.6, 0.5}}.validate("feret")), std::invalid_argument);
  EXPECT_NO_THROW((CumulativeCurve{{1e-4, 2e-4, 3e-4}, {0.0, 0.6, 1.0}}.validate("feret")));
}

// Chords of one sphere size cut by isotropic lines: P(l < x) = (x/D)^2, mean 2D/3 (Cauchy 4V/S).
// Tolerance 1e-12: the law is exact for one size, only the tabulation interpolates.
TEST(SphereChords, OneSizeFollowsTheClosedForm) {
  const double d = 250e-6;
  const CumulativeCurve chords = sphere_chord_curve(uniform_size_curve(d, d), 101);
  for (std::size_t i = 0; i < chords.size.size(); ++i) {
    const double x = chords.size[i] / d;
    EXPECT_NEAR(chords.cumulative[i], x * x, 1e-12) << "at " << x;
  }
  // Piecewise-linear between nodes: mean within 1e-4 relative of 2D/3.
  EXPECT_NEAR(chords.mean(), 2.0 * d / 3.0, 1e-4 * d);
}

// A spread of sizes: the chord curve weighs each sphere by D^2, so for two sizes D and 2D (equal
// numbers) P(l < D) = (1*1 + 4*(1/4)) / 5 = 0.4 exactly.
TEST(SphereChords, SizesWeighByCrossSection) {
  const CumulativeCurve two{{1e-4, 1e-4, 2e-4, 2e-4}, {0.0, 0.5, 0.5, 1.0}};
  const CumulativeCurve chords = sphere_chord_curve(two, 201);
  // The node at l = 1e-4 is the middle of 201 points over [0, 2e-4].
  EXPECT_NEAR(chords.cumulative[100], 0.4, 1e-3);  // midpoint quadrature over the two sizes
}

// Length-weighted sectioning of one-size chords: the filament length drawn by length has CDF
// (x/D)^3, so its quantile is D u^(1/3); the cut BA is that times a uniform.
TEST(SectionSampler, LengthWeightedFilamentQuantiles) {
  const double d = 250e-6;
  const CumulativeCurve feret = uniform_size_curve(d, d);
  const SectionSampler sampler(feret, sphere_chord_curve(feret, 401), 1025);
  for (double u : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    // Tolerance 2e-3 relative: 401-point chord table and 1025-point quantile table.
    EXPECT_NEAR(sampler.radial(u, 1.0), d * std::cbrt(u), 2e-3 * d) << u;
    EXPECT_NEAR(sampler.axial(u, 0.5), 0.5 * d, 1e-12);
  }
}

}  // namespace
}  // namespace ptdoe::compaction_mc
