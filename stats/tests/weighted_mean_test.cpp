#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ptdoe/stats/csv.hpp"
#include "ptdoe/stats/weighted_mean.hpp"

namespace ptdoe::stats {
namespace {

TEST(LineFit, ExactLine) {
  const LineFit fit = fit_line({1, 2, 3, 4}, {3, 5, 7, 9});
  EXPECT_NEAR(fit.slope, 2.0, 1e-14);
  EXPECT_NEAR(fit.intercept, 1.0, 1e-14);
  EXPECT_NEAR(fit.r2, 1.0, 1e-14);
  EXPECT_THROW(fit_line({1, 1}, {2, 3}), std::invalid_argument);
  EXPECT_THROW(min_max_normalise({4, 4, 4}), std::invalid_argument);
}

// Table 6's criteria of the paper's weighted mean (|LTD|, 100 - SCR, Sq) and one indicator column.
struct Table6Criteria {
  std::vector<double> ltd, scr, sq, indicator;
};

Table6Criteria table6_criteria(const std::string& indicator) {
  const CsvTable t = read_csv(std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv");
  Table6Criteria c;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    c.ltd.push_back(std::abs(t.number(r, t.column("LTD"))));
    c.scr.push_back(100.0 - t.number(r, t.column("SCR")));
    c.sq.push_back(t.number(r, t.column("Sq")));
    c.indicator.push_back(t.number(r, t.column(indicator)));
  }
  return c;
}

// The paper's section 4 (from its Table 6): weights 0.35, 0.05, 0.60, WM = 0.6449 Ssk + 0.9549,
// R^2 = 0.8869, printed to four decimals (so agreement to 5e-5).
TEST(WeightedMean, ReproducesThePapersSskFit) {
  const Table6Criteria c = table6_criteria("Ssk");
  const WeightedMeanFit fit = fit_weighted_mean({c.ltd, c.scr, c.sq}, c.indicator, 0.05, 0.05);
  ASSERT_EQ(fit.weights.size(), 3u);
  EXPECT_NEAR(fit.weights[0], 0.35, 1e-12);
  EXPECT_NEAR(fit.weights[1], 0.05, 1e-12);
  EXPECT_NEAR(fit.weights[2], 0.60, 1e-12);
  EXPECT_NEAR(fit.line.slope, 0.6449, 5e-5);
  EXPECT_NEAR(fit.line.intercept, 0.9549, 5e-5);
  EXPECT_NEAR(fit.line.r2, 0.8869, 5e-5);
  EXPECT_EQ(fit.combinations, 171);  // compositions of 20 steps into 3 parts of at least 1
}

// Against Sku the same criteria give weights 0.60 / 0.05 / 0.35 (the paper prints 0.40 / 0.20 /
// 0.40 with R^2 = 0.9499, which Table 6 does not reproduce): slope, intercept and R^2 from a grid
// search and lm() in R (golden/make_taguchi_golden.R), to 1e-9.
TEST(WeightedMean, SkuFitOfTable6MatchesR) {
  const Table6Criteria c = table6_criteria("Sku");
  const WeightedMeanFit fit = fit_weighted_mean({c.ltd, c.scr, c.sq}, c.indicator, 0.05, 0.05);
  ASSERT_EQ(fit.weights.size(), 3u);
  EXPECT_NEAR(fit.weights[0], 0.60, 1e-12);
  EXPECT_NEAR(fit.weights[1], 0.05, 1e-12);
  EXPECT_NEAR(fit.weights[2], 0.35, 1e-12);
  EXPECT_NEAR(fit.line.slope, -0.24135512723912464, 1e-9);
  EXPECT_NEAR(fit.line.intercept, 1.4644739632142629, 1e-9);
  EXPECT_NEAR(fit.line.r2, 0.93202584998402249, 1e-9);
  // The weighted mean itself, trial 1: 0.60 n(|LTD|) + 0.05 n(100 - SCR) + 0.35 n(Sq), with
  // n(v) = (v - min) / (max - min) over the 27 trials.
  auto normalised = [](const std::vector<double>& v, std::size_t i) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return (v[i] - *lo) / (*hi - *lo);
  };
  EXPECT_NEAR(fit.weighted_mean[0], 0.60 * normalised(c.ltd, 0) + 0.05 * normalised(c.scr, 0) + 0.35 * normalised(c.sq, 0), 1e-12);
}

}  // namespace
}  // namespace ptdoe::stats
