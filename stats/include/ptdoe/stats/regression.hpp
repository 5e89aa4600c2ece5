#pragma once
// Regression ANOVA as Minitab reports it: ordinary least squares on continuous predictors (the
// factor values, uncoded unless asked) and chosen products of two factors, solved by QR on
// column-equilibrated predictors, never by the normal equations.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace ptdoe::stats {

// A model term: one factor, or the product of several (1-based indices into the factor list).
struct Term {
  std::vector<int> factors;  // 0-based factor indices
  std::string name;          // "u_tr" or "u_tr*f_vib"
};

// Parses "u_tr*f_vib" against the factor names; throws std::invalid_argument naming the unknown part.
Term parse_term(const std::string& text, const std::vector<std::string>& factor_names);

struct AnovaRow {
  std::string name;
  int dof = 0;
  double seq_ss = 0.0;
  double contribution_pct = 0.0;
  double adj_ss = 0.0;
  double adj_ms = 0.0;
  double f = 0.0;  // NaN where undefined (no error degrees of freedom)
  double p = 0.0;
};

// An interval [low, high]; NaN ends where it cannot be computed (no error degrees of freedom).
struct Interval {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
  bool valid() const { return std::isfinite(low) && std::isfinite(high); }
};

struct RegressionResult {
  std::vector<AnovaRow> terms;
  AnovaRow regression;
  AnovaRow error;
  AnovaRow total;
  std::vector<std::string> coefficient_names;  // "(Intercept)" first, then the terms
  std::vector<double> coefficients;            // in the units of the factors (coded units when coded)
  double r2 = 0.0;
  double r2_adj = 0.0;
  double s = 0.0;
  std::vector<double> fitted;
  std::vector<double> residuals;
  bool coded = false;
  std::vector<double> centre;      // coding: x_coded = (x - centre) / half_range
  std::vector<double> half_range;
  std::vector<std::string> warnings;

  // The model's prediction at factor values x (in the factors' own units).
  double predict(const std::vector<double>& x) const;
  // The t-based interval at x holding `level` of the probability: of one new run there
  // (`prediction`, s sqrt(1 + x0'(X'X)^-1 x0)) or of the mean response there (s sqrt(x0'(X'X)^-1 x0)),
  // on the error's degrees of freedom; invalid without error degrees of freedom or scatter.
  Interval interval_at(const std::vector<double>& x, double level = 0.95, bool prediction = true) const;
  // The model's predictors at x: 1, then each term's value (coded where the fit is).
  std::vector<double> design_row(const std::vector<double>& x) const;
  std::vector<Term> model;
  Eigen::MatrixXd unscaled_covariance;  // (X'X)^-1 of the fitted predictors
  // 95 % intervals of each term's contribution (percent, in the order of `terms`) by a residual
  // bootstrap: is a share real or scatter? Invalid without error degrees of freedom.
  std::vector<Interval> contribution_intervals;
};

// Thrown for a model the data cannot determine (a term that is a combination of the others).
class SingularModel : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Fits y on the terms; `factors` is n x k (column j = factor j), y has n values.
RegressionResult regression_anova(const Eigen::MatrixXd& factors, const Eigen::VectorXd& y,
                                   const std::vector<Term>& terms, bool coded = false);

// The residual bootstrap of the terms' sequential contributions: `samples` responses made of the
// fitted values plus residuals drawn with replacement, scaled by sqrt(n / error dof) so that their
// variance is the model's; each projected on the same design (one QR without pivoting: the squared
// components of Q'y are the sequential sums of squares); the 2.5 and 97.5 percentiles of each
// term's share of the total. A fixed seed makes it repeatable. `design` is X (n x (terms + 1), the
// intercept first) as fitted.
std::vector<Interval> bootstrap_contributions(const Eigen::MatrixXd& design, const std::vector<double>& fitted,
                                              const std::vector<double>& residuals, int error_dof, int samples = 4000,
                                              std::uint64_t seed = 20261218);

// Upper tail P(F > f) of Fisher's F(d1, d2), computed directly as a complement so that it stays
// accurate far below the double epsilon (down to about 1e-300).
double f_upper_tail(double f, double d1, double d2);

// The share of the total sum of squares that a single first regression term is expected to take
// when the response is linear in its factor and nothing else acts: `runs_per_level` runs at each of
// `levels`, the response changing by r noise standard deviations from the lowest to the highest
// level. E[SS_term] = k r^2 + 1 and E[SS_total] = k r^2 + n - 1 (in units of the noise variance),
// k = runs_per_level * sum (u - mean u)^2 / (u_max - u_min)^2. Tells how large an effect a
// design needs for its contribution table to show it (the spreading noise study).
double expected_linear_share(const std::vector<double>& levels, int runs_per_level, double r);

}  // namespace ptdoe::stats
