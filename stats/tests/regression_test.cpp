#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <gtest/gtest.h>

#include "ptdoe/stats/csv.hpp"
#include "ptdoe/stats/regression.hpp"

namespace ptdoe::stats {
namespace {

const std::string kGolden = std::string(PTDOE_SOURCE_DIR) + "/stats/tests/golden/";
const std::vector<std::string> kFactors = {"u_tr", "f_vib", "A_vib", "theta_rel"};

struct Golden {
  // (dataset, response, coded, kind, name) -> value
  std::map<std::tuple<std::string, std::string, int, std::string, std::string>, double> values;
  double get(const std::string& dataset, const std::string& response, int coded, const std::string& kind,
             const std::string& name = "") const {
    const auto it = values.find({dataset, response, coded, kind, name});
    if (it == values.end()) throw std::out_of_range(dataset + "/" + response + "/" + kind + "/" + name);
    return it->second;
  }
};

const Golden& golden() {
  static const Golden g = [] {
    Golden out;
    const CsvTable t = read_csv(kGolden + "golden.csv");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto& c = t.rows[r];
      out.values[{c[0], c[1], std::stoi(c[2]), c[3], c[4]}] = std::stod(c[5]);
    }
    return out;
  }();
  return g;
}

struct Data {
  Eigen::MatrixXd x;
  std::map<std::string, Eigen::VectorXd> y;
};

Data load(const std::string& path) {
  const CsvTable t = read_csv(path);
  Data d;
  d.x.resize(static_cast<Eigen::Index>(t.rows.size()), 4);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (int f = 0; f < 4; ++f) d.x(static_cast<Eigen::Index>(r), f) = t.number(r, t.column(kFactors[static_cast<std::size_t>(f)]));
  }
  for (const auto& name : t.header) {
    if (std::find(kFactors.begin(), kFactors.end(), name) != kFactors.end() || name == "trial") continue;
    Eigen::VectorXd v(static_cast<Eigen::Index>(t.rows.size()));
    for (std::size_t r = 0; r < t.rows.size(); ++r) v(static_cast<Eigen::Index>(r)) = t.number(r, t.column(name));
    d.y[name] = v;
  }
  return d;
}

std::vector<Term> terms(const std::vector<std::string>& names) {
  std::vector<Term> out;
  for (const auto& n : names) out.push_back(parse_term(n, kFactors));
  return out;
}

// Relative 1e-6 against R, as the issue asks; values that R computes as round-off-sized (an exact
// zero in exact arithmetic) get an absolute allowance of 1e-9 of the total SS instead.
void expect_close(double ours, double reference, double scale, const std::string& what) {
  EXPECT_NEAR(ours, reference, 1e-6 * std::abs(reference) + 1e-9 * scale) << what;
}

void compare(const std::string& dataset, const Data& data, const std::string& response,
             const std::vector<std::string>& model, int coded) {
  SCOPED_TRACE(dataset + " " + response + (coded ? " coded" : " uncoded"));
  const Golden& g = golden();
  const RegressionResult r = regression_anova(data.x, data.y.at(response), terms(model), coded != 0);
  const double sst = g.get(dataset, response, coded, "total_ss");
  expect_close(r.total.seq_ss, sst, sst, "total SS");
  expect_close(r.error.seq_ss, g.get(dataset, response, coded, "error_ss"), sst, "error SS");
  for (std::size_t t = 0; t < model.size(); ++t) {
    const std::string& name = model[t];
    expect_close(r.terms[t].seq_ss, g.get(dataset, response, coded, "seq_ss", name), sst, "Seq SS " + name);
    expect_close(r.terms[t].adj_ss, g.get(dataset, response, coded, "adj_ss", name), sst, "Adj SS " + name);
    expect_close(r.terms[t].f, g.get(dataset, response, coded, "f", name), 1.0, "F " + name);
    expect_close(r.terms[t].p, g.get(dataset, response, coded, "p", name), 0.0, "p " + name);
    expect_close(r.coefficients[t + 1], g.get(dataset, response, coded, "coef", name), 0.0, "coefficient " + name);
    EXPECT_NEAR(r.terms[t].contribution_pct, 100.0 * r.terms[t].seq_ss / sst, 1e-9);
  }
  expect_close(r.coefficients[0], g.get(dataset, response, coded, "coef", "(Intercept)"), 0.0, "intercept");
  expect_close(r.r2, g.get(dataset, response, coded, "r2"), 0.0, "R2");
  expect_close(r.r2_adj, g.get(dataset, response, coded, "r2_adj"), 0.0, "adjusted R2");
  expect_close(r.s, g.get(dataset, response, coded, "s"), 0.0, "S");
  expect_close(r.regression.f, g.get(dataset, response, coded, "regression_f"), 0.0, "regression F");
  expect_close(r.regression.p, g.get(dataset, response, coded, "regression_p"), 0.0, "regression p");
  EXPECT_EQ(r.error.dof, 27 - static_cast<int>(model.size()) - 1);
  // The bootstrap intervals of the contributions against R's own resampling of the same scheme
  // (20 000 samples, set.seed(7)): two random streams, so agreement is to the Monte Carlo error,
  // about 0.15 points at our 4 000 samples; 1 point allows six of those. Each interval holds the
  // observed share unless the share sits in a skewed tail (it is a percentile interval).
  ASSERT_EQ(r.contribution_intervals.size(), model.size());
  for (std::size_t t = 0; t < model.size(); ++t) {
    const Interval& ci = r.contribution_intervals[t];
    EXPECT_NEAR(ci.low, g.get(dataset, response, coded, "boot_low", model[t]), 1.0) << "bootstrap low " << model[t];
    EXPECT_NEAR(ci.high, g.get(dataset, response, coded, "boot_high", model[t]), 1.0) << "bootstrap high " << model[t];
    EXPECT_LE(ci.low, ci.high);
    EXPECT_GE(ci.low, 0.0);
    EXPECT_LE(ci.high, 100.0);
  }
  // 95 % intervals at two points against R's predict.lm: of one new run (prediction) and of the
  // mean response (confidence). Same relative 1e-6, on the interval's scale.
  const std::vector<std::pair<std::string, std::vector<double>>> points = {{"A", {0.01, 2000, 5, 5}}, {"B", {0.05, 1000, 2.5, 0}}};
  for (const auto& [label, x] : points) {
    const Interval pi = r.interval_at(x, 0.95, true), ci = r.interval_at(x, 0.95, false);
    const double scale = std::abs(g.get(dataset, response, coded, "pi_high", label)) + std::abs(g.get(dataset, response, coded, "pi_low", label));
    expect_close(pi.low, g.get(dataset, response, coded, "pi_low", label), scale, "prediction interval low at " + label);
    expect_close(pi.high, g.get(dataset, response, coded, "pi_high", label), scale, "prediction interval high at " + label);
    expect_close(ci.low, g.get(dataset, response, coded, "ci_low", label), scale, "confidence interval low at " + label);
    expect_close(ci.high, g.get(dataset, response, coded, "ci_high", label), scale, "confidence interval high at " + label);
    EXPECT_LT(pi.low, ci.low);
    EXPECT_GT(pi.high, ci.high);
  }
}

const std::vector<std::string> kPaperTerms = {"u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "u_tr*A_vib", "u_tr*theta_rel"};
const std::vector<std::string> kSkewTerms = {"u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "u_tr*A_vib", "A_vib*theta_rel"};

TEST(RegressionAnova, Table6MatchesR) {
  Data data = load(std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv");
  data.y["absSsk"] = data.y.at("Ssk").cwiseAbs();
  for (int coded : {0, 1}) {
    for (const char* r : {"absLTD", "SCR", "Sq"}) compare("table6", data, r, kPaperTerms, coded);
    for (const char* r : {"absSsk", "Sku"}) compare("table6", data, r, kSkewTerms, coded);
  }
}

TEST(RegressionAnova, SyntheticDataMatchesR) {
  const Data data = load(kGolden + "synthetic.csv");
  for (int coded : {0, 1}) {
    compare("synthetic", data, "y", {"u_tr", "f_vib", "A_vib", "theta_rel", "u_tr*f_vib", "f_vib*A_vib"}, coded);
  }
}

// The paper's Appendix A and equation 35 (figures as printed, to their printed precision).
TEST(RegressionAnova, ReproducesThePapersContributionsAndEquation35) {
  Data data = load(std::string(PTDOE_SHARED_DIR) + "/reference/spreading_l27_table6.csv");
  const RegressionResult ltd = regression_anova(data.x, data.y.at("absLTD"), terms(kPaperTerms));
  EXPECT_NEAR(ltd.terms[0].contribution_pct, 87.49, 0.005);
  EXPECT_NEAR(ltd.terms[2].contribution_pct, 5.70, 0.005);
  EXPECT_NEAR(ltd.regression.contribution_pct, 94.68, 0.005);
  const RegressionResult scr = regression_anova(data.x, data.y.at("SCR"), terms(kPaperTerms));
  EXPECT_NEAR(scr.terms[0].contribution_pct, 78.44, 0.005);
  const RegressionResult sq = regression_anova(data.x, data.y.at("Sq"), terms(kPaperTerms));
  EXPECT_NEAR(sq.terms[0].contribution_pct, 65.79, 0.005);
  const RegressionResult ssk = regression_anova(data.x, data.y.at("Ssk").cwiseAbs(), terms(kSkewTerms));
  const double eq35[] = {0.587, -0.90, 0.000295, 0.1455, 0.0112, -0.00318, -1.222, -0.00901};
  for (int i = 0; i < 8; ++i) {
    // Printed to 3-4 significant digits: agree to half a unit of the last printed digit.
    EXPECT_NEAR(ssk.coefficients[static_cast<std::size_t>(i)], eq35[i], 0.006 * std::abs(eq35[i])) << i;
  }
}

TEST(FDistribution, UpperTailMatchesRDownTo1e300) {
  const CsvTable t = read_csv(kGolden + "golden.csv");
  int checked = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][0] != "f_tail") continue;
    std::stringstream args(t.rows[r][4]);
    double f = 0, d1 = 0, d2 = 0;
    args >> f >> d1 >> d2;
    const double reference = std::stod(t.rows[r][5]);
    EXPECT_NEAR(f_upper_tail(f, d1, d2), reference, 1e-9 * reference) << t.rows[r][4];
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

// Predictors spanning 1e-6 to 1e6 and two nearly collinear columns (they differ by one part in a
// million): QR on equilibrated columns keeps the coefficients, where a 100-digit solution of the
// normal equations is the reference.
TEST(RegressionAnova, BadlyScaledNearlyCollinearStaysAccurate) {
  using Big = boost::multiprecision::cpp_bin_float_100;
  const int n = 30;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const double u = unit(random), v = unit(random), w = unit(random);
    x(i, 0) = 1e-6 * u;
    x(i, 1) = 1e6 * v;
    x(i, 2) = 1e6 * (v + 1e-6 * w);
    y(i) = 2.0 + 3e6 * x(i, 0) + 4e-6 * x(i, 1) - 1e-6 * x(i, 2) + 1e-3 * unit(random);
  }
  const std::vector<std::string> names = {"a", "b", "c"};
  const RegressionResult r = regression_anova(x, y, {parse_term("a", names), parse_term("b", names), parse_term("c", names)});
  // Reference: normal equations [1 x]^T [1 x] beta = [1 x]^T y in 100 digits, Gauss-Jordan.
  Big A[4][5] = {};
  for (int i = 0; i < n; ++i) {
    const Big row[4] = {Big(1), Big(x(i, 0)), Big(x(i, 1)), Big(x(i, 2))};
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) A[a][b] += row[a] * row[b];
      A[a][4] += row[a] * Big(y(i));
    }
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int rr = c + 1; rr < 4; ++rr) {
      if (abs(A[rr][c]) > abs(A[pivot][c])) pivot = rr;
    }
    for (int k = 0; k < 5; ++k) std::swap(A[c][k], A[pivot][k]);
    for (int rr = 0; rr < 4; ++rr) {
      if (rr == c) continue;
      const Big factor = A[rr][c] / A[c][c];
      for (int k = c; k < 5; ++k) A[rr][k] -= factor * A[c][k];
    }
  }
  for (int c = 0; c < 4; ++c) {
    const double reference = static_cast<double>(A[c][4] / A[c][c]);
    // The scaled problem's condition number is about 1e6, so about 1e-10 relative is attainable;
    // 1e-7 leaves room while still failing for the normal equations in double (cond^2 ~ 1e12).
    EXPECT_NEAR(r.coefficients[static_cast<std::size_t>(c)], reference, 1e-7 * std::abs(reference)) << "coefficient " << c;
  }
}

TEST(RegressionAnova, SingularAndDegenerateModels) {
  Eigen::MatrixXd x(6, 2);
  x << 1, 2, 2, 4, 3, 6, 4, 8, 5, 10, 6, 12;  // second factor = 2 x first
  Eigen::VectorXd y(6);
  y << 1, 3, 2, 5, 4, 6;
  const std::vector<std::string> names = {"a", "b"};
  try {
    regression_anova(x, y, {parse_term("a", names), parse_term("b", names)});
    FAIL() << "singular model accepted";
  } catch (const SingularModel& error) {
    EXPECT_NE(std::string(error.what()).find("'b'"), std::string::npos) << error.what();
  }
  EXPECT_THROW(parse_term("a*z", names), std::invalid_argument);
  Eigen::MatrixXd x1 = x.leftCols(1);
  const RegressionResult constant = regression_anova(x1, Eigen::VectorXd::Constant(6, 2.0), {parse_term("a", names)});
  EXPECT_FALSE(constant.warnings.empty());
  EXPECT_THROW(regression_anova(x1.topRows(2), y.head(2), {parse_term("a", names)}), SingularModel);
}

// The share a lone linear effect is expected to take, on hand-derived cases: with no effect every
// one of the n - 1 degrees of freedom takes an equal part (1/26 on an L27); two runs leave the
// term everything; the main job's design (9 runs at 0.01, 0.05 and 0.1) has k = 9 * 0.0040667 /
// 0.0081 = 4.5185, so r = 3.7 gives (4.5185 * 13.69 + 1) / (4.5185 * 13.69 + 26) = 0.71545.
TEST(ExpectedLinearShare, HandDerivedCases) {
  EXPECT_NEAR(expected_linear_share({0.01, 0.05, 0.1}, 9, 0.0), 1.0 / 26.0, 1e-15);
  EXPECT_NEAR(expected_linear_share({0.0, 1.0}, 1, 2.5), 1.0, 1e-15);
  EXPECT_NEAR(expected_linear_share({0.01, 0.05, 0.1}, 9, 3.7), 0.71545, 2e-5);
  EXPECT_NEAR(expected_linear_share({0.1, 0.05, 0.01}, 9, 3.7), 0.71545, 2e-5);  // order does not matter
  EXPECT_THROW(expected_linear_share({1.0}, 9, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ptdoe::stats

namespace ptdoe::stats {
namespace {

// The bootstrap's intervals cover the share they estimate: on a replicated synthetic design (the
// 3^3 factorial, y = 5 + 1.0 a + 0.35 b + N(0, 1), c inert) whose expected shares are known from
// 2 000 noise draws (40 %, 7 % and 2 %; their Monte Carlo error under 0.3 points), the 95 %
// intervals of 300 further draws hold the expected share of a in 90-98.5 % of the draws (300
// draws: the binomial sd of a 95 % coverage is 1.3 points, so the band is about -4 and +3 sd; the
// streams are seeded, so the test is repeatable), and those of the weak b and the inert c in at
// least 90 % (a share cannot fall below 0, so near 0 an interval covers more: here 98.7 % for b).
// An interval centred on the wrong value covers less; one that ignores the scatter, far less.
TEST(BootstrapIntervals, CoverTheExpectedSharesOfAReplicatedDesign) {
  const int n = 27;
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = i / 9 - 1;
    x(i, 1) = (i / 3) % 3 - 1;
    x(i, 2) = i % 3 - 1;
  }
  const std::vector<std::string> names = {"a", "b", "c"};
  const std::vector<Term> model = {parse_term("a", names), parse_term("b", names), parse_term("c", names)};
  std::mt19937_64 random(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  auto draw = [&] {
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y(i) = 5.0 + 1.0 * x(i, 0) + 0.35 * x(i, 1) + noise(random);
    return regression_anova(x, y, model);
  };
  std::vector<double> expected(3, 0.0);
  const int targets = 2000, trials = 300;
  for (int k = 0; k < targets; ++k) {
    const RegressionResult r = draw();
    for (std::size_t t = 0; t < 3; ++t) expected[t] += r.terms[t].contribution_pct / targets;
  }
  EXPECT_NEAR(expected[0], 40.3, 1.0);  // the draws as designed: a strong, b weak, c inert
  EXPECT_NEAR(expected[1], 6.9, 1.0);
  EXPECT_NEAR(expected[2], 2.2, 1.0);
  std::vector<int> covered(3, 0);
  for (int k = 0; k < trials; ++k) {
    const RegressionResult r = draw();
    for (std::size_t t = 0; t < 3; ++t) covered[t] += r.contribution_intervals[t].low <= expected[t] && expected[t] <= r.contribution_intervals[t].high;
  }
  EXPECT_GE(covered[0], static_cast<int>(0.90 * trials)) << "a";
  EXPECT_LE(covered[0], static_cast<int>(0.985 * trials)) << "a";
  EXPECT_GE(covered[1], static_cast<int>(0.90 * trials)) << "b";
  EXPECT_GE(covered[2], static_cast<int>(0.90 * trials)) << "c";
  std::printf("coverage of a, b, c: %d, %d, %d of %d\n", covered[0], covered[1], covered[2], trials);
}

}  // namespace
}  // namespace ptdoe::stats
