#include "ptdoe/stats/regression.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace ptdoe::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Residual sum of squares and coefficients of y on the columns of X, via Householder QR with
// column pivoting on unit-norm columns (scaling makes the rank decision and the accuracy
// independent of the predictors' units).
struct Fit {
  Eigen::VectorXd beta;
  double sse = 0.0;
  int rank = 0;
  Eigen::MatrixXd unscaled_covariance;  // (X'X)^-1, from the QR (full rank only)
};

Fit least_squares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  Eigen::VectorXd scale = X.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j) {
    if (scale(j) == 0.0) scale(j) = 1.0;
  }
  const Eigen::MatrixXd Xs = X * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xs);
  qr.setThreshold(1e-10);
  Fit fit;
  fit.rank = static_cast<int>(qr.rank());
  const Eigen::VectorXd b = qr.solve(y);
  fit.beta = b.cwiseQuotient(scale);
  fit.sse = (y - Xs * b).squaredNorm();
  if (fit.rank == Xs.cols()) {
    // Xs P = Q R, so (Xs'Xs)^-1 = P R^-1 R^-T P' and (X'X)^-1 = S^-1 (Xs'Xs)^-1 S^-1, S the scales.
    const Eigen::Index k = Xs.cols();
    const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(k, k).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd r_inverse = r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(k, k));
    const Eigen::MatrixXd p = qr.colsPermutation();
    const Eigen::MatrixXd scaled = p * r_inverse * r_inverse.transpose() * p.transpose();
    fit.unscaled_covariance = scale.cwiseInverse().asDiagonal() * scaled * scale.cwiseInverse().asDiagonal();
  }
  return fit;
}

double term_value(const Term& term, const Eigen::MatrixXd& x, Eigen::Index row) {
  double v = 1.0;
  for (int f : term.factors) v *= x(row, f);
  return v;
}

}  // namespace

Term parse_term(const std::string& text, const std::vector<std::string>& factor_names) {
  Term term;
  std::stringstream in(text);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(in, part, '*')) {
    const auto first = part.find_first_not_of(' ');
    const auto last = part.find_last_not_of(' ');
    part = first == std::string::npos ? "" : part.substr(first, last - first + 1);
    const auto it = std::find(factor_names.begin(), factor_names.end(), part);
    if (it == factor_names.end()) throw std::invalid_argument("'" + part + "' in term '" + text + "' is not a factor");
    term.factors.push_back(static_cast<int>(it - factor_names.begin()));
    parts.push_back(part);
  }
  if (parts.empty()) throw std::invalid_argument("empty model term");
  for (std::size_t i = 0; i < parts.size(); ++i) term.name += (i ? "*" : "") + parts[i];
  return term;
}

double f_upper_tail(double f, double d1, double d2) {
  if (!(d1 > 0.0) || !(d2 > 0.0) || !std::isfinite(f)) return kNaN;
  if (f <= 0.0) return 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f_distribution<double>(d1, d2), f));
}

std::vector<double> RegressionResult::design_row(const std::vector<double>& x) const {
  std::vector<double> row = {1.0};
  for (const auto& term : model) {
    double v = 1.0;
    for (int f : term.factors) {
      const double raw = x[static_cast<std::size_t>(f)];
      v *= coded ? (raw - centre[static_cast<std::size_t>(f)]) / half_range[static_cast<std::size_t>(f)] : raw;
    }
    row.push_back(v);
  }
  return row;
}

double RegressionResult::predict(const std::vector<double>& x) const {
  const std::vector<double> row = design_row(x);
  double value = 0.0;
  for (std::size_t j = 0; j < row.size(); ++j) value += coefficients[j] * row[j];
  return value;
}

Interval RegressionResult::interval_at(const std::vector<double>& x, double level, bool prediction) const {
  const int dof = error.dof;
  if (dof < 1 || unscaled_covariance.size() == 0 || !(s > 0.0) || !(level > 0.0 && level < 1.0)) return {};
  const std::vector<double> row = design_row(x);
  const Eigen::Map<const Eigen::VectorXd> x0(row.data(), static_cast<Eigen::Index>(row.size()));
  const double leverage = x0.dot(unscaled_covariance * x0);
  const double half = boost::math::quantile(boost::math::students_t_distribution<double>(dof), 0.5 + 0.5 * level) * s *
                      std::sqrt((prediction ? 1.0 : 0.0) + leverage);
  const double centre_value = predict(x);
  return {centre_value - half, centre_value + half};
}

RegressionResult regression_anova(const Eigen::MatrixXd& factors, const Eigen::VectorXd& y,
                                  const std::vector<Term>& terms, bool coded) {
  const Eigen::Index n = factors.rows();
  const int p = static_cast<int>(terms.size());
  if (n != y.size()) throw std::invalid_argument("factor and response tables differ in length");
  if (n < p + 2) {
    throw SingularModel("the model has " + std::to_string(p + 1) + " coefficients but only " + std::to_string(n) +
                        " observations: no degrees of freedom are left for the error");
  }
  RegressionResult out;
  out.coded = coded;
  out.model = terms;
  Eigen::MatrixXd x = factors;
  out.centre.assign(static_cast<std::size_t>(factors.cols()), 0.0);
  out.half_range.assign(static_cast<std::size_t>(factors.cols()), 1.0);
  if (coded) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      const double lo = x.col(j).minCoeff();
      const double hi = x.col(j).maxCoeff();
      out.centre[static_cast<std::size_t>(j)] = 0.5 * (lo + hi);
      out.half_range[static_cast<std::size_t>(j)] = hi > lo ? 0.5 * (hi - lo) : 1.0;
      x.col(j) = (x.col(j).array() - out.centre[static_cast<std::size_t>(j)]) / out.half_range[static_cast<std::size_t>(j)];
    }
  }
  Eigen::MatrixXd X(n, p + 1);
  X.col(0).setOnes();
  for (int t = 0; t < p; ++t) {
    for (Eigen::Index i = 0; i < n; ++i) X(i, t + 1) = term_value(terms[static_cast<std::size_t>(t)], x, i);
  }
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  const Fit full = least_squares(X, y);
  if (full.rank < p + 1) {
    // Name the first term that adds nothing to the ones before it.
    for (int t = 1; t <= p; ++t) {
      if (least_squares(X.leftCols(t + 1), y).rank < t + 1) {
        throw SingularModel("the model is singular: term '" + terms[static_cast<std::size_t>(t - 1)].name +
                            "' is a linear combination of the intercept and the terms before it");
      }
    }
    throw SingularModel("the model is singular");
  }
  const int error_dof = static_cast<int>(n) - p - 1;
  const double sse = full.sse;
  const double mse = sse / error_dof;
  if (sst == 0.0) out.warnings.push_back("the response is constant: there is no variation to explain");

  double previous_sse = sst;
  for (int t = 0; t < p; ++t) {
    AnovaRow row;
    row.name = terms[static_cast<std::size_t>(t)].name;
    row.dof = 1;
    const double nested_sse = least_squares(X.leftCols(t + 2), y).sse;
    row.seq_ss = std::max(0.0, previous_sse - nested_sse);
    previous_sse = nested_sse;
    Eigen::MatrixXd reduced(n, p);
    reduced << X.leftCols(t + 1), X.rightCols(p - t - 1);
    row.adj_ss = std::max(0.0, least_squares(reduced, y).sse - sse);
    row.adj_ms = row.adj_ss;
    row.contribution_pct = sst > 0.0 ? 100.0 * row.seq_ss / sst : 0.0;
    row.f = mse > 0.0 ? row.adj_ms / mse : kNaN;
    row.p = mse > 0.0 ? f_upper_tail(row.f, 1, error_dof) : kNaN;
    out.terms.push_back(row);
  }
  out.regression.name = "Regression";
  out.regression.dof = p;
  out.regression.seq_ss = out.regression.adj_ss = std::max(0.0, sst - sse);
  out.regression.adj_ms = out.regression.adj_ss / p;
  out.regression.contribution_pct = sst > 0.0 ? 100.0 * out.regression.seq_ss / sst : 0.0;
  out.regression.f = mse > 0.0 ? out.regression.adj_ms / mse : kNaN;
  out.regression.p = mse > 0.0 ? f_upper_tail(out.regression.f, p, error_dof) : kNaN;
  out.error = {"Error", error_dof, sse, sst > 0.0 ? 100.0 * sse / sst : 0.0, sse, mse, kNaN, kNaN};
  out.total = {"Total", static_cast<int>(n) - 1, sst, 100.0, kNaN, kNaN, kNaN, kNaN};
  if (mse == 0.0 && sst > 0.0) out.warnings.push_back("the model fits exactly (zero error): F and p are undefined");

  out.coefficient_names.push_back("(Intercept)");
  for (const auto& term : terms) out.coefficient_names.push_back(term.name);
  out.coefficients.assign(full.beta.data(), full.beta.data() + full.beta.size());
  out.r2 = sst > 0.0 ? 1.0 - sse / sst : kNaN;
  out.r2_adj = sst > 0.0 ? 1.0 - mse / (sst / static_cast<double>(n - 1)) : kNaN;
  out.s = std::sqrt(mse);
  out.unscaled_covariance = full.unscaled_covariance;
  const Eigen::VectorXd fitted = X * full.beta;
  out.fitted.assign(fitted.data(), fitted.data() + n);
  for (Eigen::Index i = 0; i < n; ++i) out.residuals.push_back(y(i) - fitted(i));
  out.contribution_intervals = bootstrap_contributions(X, out.fitted, out.residuals, error_dof);
  return out;
}

std::vector<Interval> bootstrap_contributions(const Eigen::MatrixXd& design, const std::vector<double>& fitted,
                                              const std::vector<double>& residuals, int error_dof, int samples, std::uint64_t seed) {
  const Eigen::Index n = design.rows(), k = design.cols();
  std::vector<Interval> out(static_cast<std::size_t>(std::max<Eigen::Index>(0, k - 1)));
  double spread = 0.0;
  for (const double r : residuals) spread += r * r;
  if (error_dof < 1 || !(spread > 0.0) || samples < 40 || n < 2) return out;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(design);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
  const double inflation = std::sqrt(static_cast<double>(n) / error_dof);
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
  std::vector<std::vector<double>> shares(static_cast<std::size_t>(k - 1), std::vector<double>(static_cast<std::size_t>(samples)));
  Eigen::VectorXd y(n);
  for (int b = 0; b < samples; ++b) {
    for (Eigen::Index i = 0; i < n; ++i) y(i) = fitted[static_cast<std::size_t>(i)] + inflation * residuals[static_cast<std::size_t>(pick(random))];
    const double total = (y.array() - y.mean()).square().sum();
    const Eigen::VectorXd z = q.transpose() * y;
    for (Eigen::Index j = 1; j < k; ++j) shares[static_cast<std::size_t>(j - 1)][static_cast<std::size_t>(b)] = total > 0.0 ? 100.0 * z(j) * z(j) / total : 0.0;
  }
  // Percentiles by the nearest rank of the sorted shares (R's quantile type 1).
  auto percentile = [&](std::vector<double>& v, double fraction) {
    const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
  };
  for (std::size_t j = 0; j < shares.size(); ++j) {
    std::sort(shares[j].begin(), shares[j].end());
    out[j] = {percentile(shares[j], 0.025), percentile(shares[j], 0.975)};
  }
  return out;
}

double expected_linear_share(const std::vector<double>& levels, int runs_per_level, double r) {
  if (levels.size() < 2 || runs_per_level < 1) throw std::invalid_argument("expected_linear_share needs two levels and a run at each");
  double mean = 0.0;
  for (double u : levels) mean += u / static_cast<double>(levels.size());
  double sxx = 0.0;
  for (double u : levels) sxx += runs_per_level * (u - mean) * (u - mean);
  const auto [low, high] = std::minmax_element(levels.begin(), levels.end());
  const double k = sxx / ((*high - *low) * (*high - *low));
  const double n = static_cast<double>(levels.size()) * runs_per_level;
  return (k * r * r + 1.0) / (k * r * r + n - 1.0);
}

}  // namespace ptdoe::stats
