#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "ptdoe/doe/response_surface.hpp"

namespace {

using ptdoe::doe::design_point;
using ptdoe::doe::face_centred_design;
using ptdoe::doe::QuadraticSurface;
using ptdoe::doe::solve_targets;

// The face-centred design: 2^k corners, 2k face centres and the centre, all distinct, every level
// in {-1, 0, 1}, each column balanced and the columns orthogonal (so that the linear effects do
// not mix).
TEST(ResponseSurface, FaceCentredDesignHasCornersFacesAndCentre) {
  for (int k = 2; k <= 4; ++k) {
    const auto design = face_centred_design(k);
    ASSERT_EQ(design.size(), static_cast<std::size_t>((1 << k) + 2 * k + 1)) << k;
    std::set<std::vector<double>> distinct(design.begin(), design.end());
    EXPECT_EQ(distinct.size(), design.size());
    int corners = 0, centres = 0;
    for (const auto& p : design) {
      const auto zeros = std::count(p.begin(), p.end(), 0.0);
      corners += zeros == 0;
      centres += zeros == k;
      for (double v : p) EXPECT_TRUE(v == -1.0 || v == 0.0 || v == 1.0);
    }
    EXPECT_EQ(corners, 1 << k);
    EXPECT_EQ(centres, 1);
    for (int i = 0; i < k; ++i) {
      double sum = 0.0;
      for (const auto& p : design) sum += p[static_cast<std::size_t>(i)];
      EXPECT_EQ(sum, 0.0);
      for (int j = i + 1; j < k; ++j) {
        double product = 0.0;
        for (const auto& p : design) product += p[static_cast<std::size_t>(i)] * p[static_cast<std::size_t>(j)];
        EXPECT_EQ(product, 0.0);
      }
    }
  }
  // Coded levels map onto the box, the ends exactly.
  const auto x = design_point({-1.0, 0.0, 1.0}, {0.1, 2.0, -3.0}, {0.3, 4.0, -1.0});
  EXPECT_EQ(x[0], 0.1);
  EXPECT_DOUBLE_EQ(x[1], 3.0);
  EXPECT_EQ(x[2], -1.0);
}

double quadratic(double x, double y) { return 3.0 + 2.0 * x - y + 0.5 * x * x + 4.0 * y * y - 1.5 * x * y; }

// A full quadratic sampled on the design is recovered exactly: its prediction off the design points
// matches to round-off (1e-9 relative: the fit is a QR solve on coded predictors).
TEST(ResponseSurface, QuadraticIsRecoveredFromItsDesign) {
  const std::vector<double> low{1.0, 10.0}, high{3.0, 20.0};
  std::vector<std::vector<double>> points;
  std::vector<double> values;
  for (const auto& coded : face_centred_design(2)) {
    points.push_back(design_point(coded, low, high));
    values.push_back(quadratic(points.back()[0], points.back()[1]));
  }
  const QuadraticSurface surface(points, values);
  for (const auto& [x, y] : {std::pair{1.7, 13.3}, std::pair{2.9, 19.1}, std::pair{0.5, 25.0}}) {
    EXPECT_NEAR(surface({x, y}), quadratic(x, y), 1e-9 * std::abs(quadratic(x, y))) << x << ", " << y;
  }
  EXPECT_NEAR(surface.r2(), 1.0, 1e-12);
}

std::vector<QuadraticSurface> surfaces_of(double (*f)(double, double), double (*g)(double, double), const std::vector<double>& low,
                                          const std::vector<double>& high) {
  std::vector<std::vector<double>> points;
  std::vector<double> fv, gv;
  for (const auto& coded : face_centred_design(2)) {
    points.push_back(design_point(coded, low, high));
    fv.push_back(f(points.back()[0], points.back()[1]));
    gv.push_back(g(points.back()[0], points.back()[1]));
  }
  return {QuadraticSurface(points, fv), QuadraticSurface(points, gv)};
}

// Two targets met together: x^2 + y = 5 and x - y^2 = 1 cross at (2, 1) in the box [0, 3]^2 (their
// other crossings lie outside it); the solver finds it to 1e-8 from any start of the design, and
// its slopes are the closed form's (2x, 1; 1, -2y), to 1e-6 (central differences).
TEST(ResponseSurface, SolverMeetsTwoTargetsWhereTheSurfacesCross) {
  const std::vector<double> low{0.0, 0.0}, high{3.0, 3.0};
  const auto surfaces = surfaces_of([](double x, double y) { return x * x + y; }, [](double x, double y) { return x - y * y; }, low, high);
  const auto solution = solve_targets(surfaces, {5.0, 1.0}, {1.0, 1.0}, low, high);
  EXPECT_NEAR(solution.x[0], 2.0, 1e-8);
  EXPECT_NEAR(solution.x[1], 1.0, 1e-8);
  EXPECT_LT(solution.misfit, 1e-8);
  EXPECT_FALSE(solution.on_bound);
  EXPECT_NEAR(solution.jacobian(0, 0), 4.0, 1e-6);
  EXPECT_NEAR(solution.jacobian(0, 1), 1.0, 1e-6);
  EXPECT_NEAR(solution.jacobian(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(solution.jacobian(1, 1), -2.0, 1e-6);
}

// A target beyond the box: f = x cannot reach 5 in [0, 1], so the nearest point is x = 1 (on the
// bound), with y still meeting its own target 0.5; the misfit is (5 - 1) / scale.
TEST(ResponseSurface, UnreachableTargetGivesTheNearestPointOnTheBound) {
  const std::vector<double> low{0.0, 0.0}, high{1.0, 1.0};
  const auto surfaces = surfaces_of([](double x, double) { return x; }, [](double, double y) { return y; }, low, high);
  const auto solution = solve_targets(surfaces, {5.0, 0.5}, {2.0, 1.0}, low, high);
  EXPECT_NEAR(solution.x[0], 1.0, 1e-12);
  EXPECT_NEAR(solution.x[1], 0.5, 1e-9);
  EXPECT_TRUE(solution.on_bound);
  EXPECT_NEAR(solution.misfit, 2.0, 1e-9);
}

}  // namespace
