#include "ptdoe/compaction_mc/contact_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace ptdoe::compaction_mc {

void CumulativeCurve::validate(const char* what) const {
  if (size.size() != cumulative.size()) {
    throw std::invalid_argument(fmt::format("{}: {} sizes but {} cumulative fractions", what, size.size(),
                                            cumulative.size()));
  }
  if (size.size() < 2) throw std::invalid_argument(fmt::format("{}: needs at least two points", what));
  if (!(size.front() >= 0.0)) throw std::invalid_argument(fmt::format("{}: sizes must not be negative", what));
  for (std::size_t i = 1; i < size.size(); ++i) {
    if (!(size[i] >= size[i - 1])) {
      throw std::invalid_argument(fmt::format("{}: sizes must increase (point {} is {} m after {} m)", what,
                                              i + 1, size[i], size[i - 1]));
    }
    if (!(cumulative[i] >= cumulative[i - 1])) {
      throw std::invalid_argument(fmt::format("{}: cumulative fractions must not decrease (point {})", what, i + 1));
    }
  }
  if (cumulative.front() != 0.0 || std::abs(cumulative.back() - 1.0) > 1e-9) {
    throw std::invalid_argument(fmt::format(
        "{}: a cumulative curve runs from 0 to 1 (this one from {} to {})", what, cumulative.front(),
        cumulative.back()));
  }
  if (!(size.back() > 0.0)) throw std::invalid_argument(fmt::format("{}: the largest size must be positive", what));
}

double CumulativeCurve::quantile(double u) const {
  if (u <= 0.0) return size.front();
  if (u >= 1.0) return size.back();
  const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u);
  const std::size_t i = static_cast<std::size_t>(it - cumulative.begin());
  if (i == 0) return size.front();
  const double span = cumulative[i] - cumulative[i - 1];
  if (span <= 0.0) return size[i];
  return size[i - 1] + (size[i] - size[i - 1]) * (u - cumulative[i - 1]) / span;
}

double CumulativeCurve::mean() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < size.size(); ++i) {
    sum += (cumulative[i] - cumulative[i - 1]) * 0.5 * (size[i] + size[i - 1]);
  }
  return sum;
}

CumulativeCurve uniform_size_curve(double d_min, double d_max) {
  if (!(d_min > 0.0) || !(d_max >= d_min)) {
    throw std::invalid_argument(fmt::format("particle sizes need 0 < d_min <= d_max (got {} m and {} m)", d_min, d_max));
  }
  return CumulativeCurve{{d_min, d_max}, {0.0, 1.0}};
}

CumulativeCurve sphere_chord_curve(const CumulativeCurve& diameters, int points) {
  // Midpoint quadrature over the diameter quantiles; each sphere weighs D^2 (its cross-section).
  constexpr int kQuadrature = 4000;
  std::vector<double> d(kQuadrature);
  std::vector<double> w(kQuadrature);
  double total = 0.0;
  for (int k = 0; k < kQuadrature; ++k) {
    d[k] = diameters.quantile((k + 0.5) / kQuadrature);
    w[k] = d[k] * d[k];
    total += w[k];
  }
  const double longest = diameters.size.back();
  CumulativeCurve chords;
  points = std::max(points, 3);
  for (int i = 0; i < points; ++i) {
    const double x = longest * i / (points - 1);
    double below = 0.0;
    for (int k = 0; k < kQuadrature; ++k) {
      const double ratio = std::min(1.0, x / d[k]);
      below += w[k] * ratio * ratio;
    }
    chords.size.push_back(x);
    chords.cumulative.push_back(i == points - 1 ? 1.0 : below / total);
  }
  return chords;
}

namespace {

// Quantiles of the length-weighted version of a number curve: within a segment the number density
// is uniform, so the weighted CDF is quadratic there and is inverted exactly.
std::vector<double> length_weighted_quantiles(const CumulativeCurve& curve, int n) {
  const double mean = curve.mean();
  std::vector<double> node(curve.size.size(), 0.0);  // weighted CDF at the curve's nodes
  for (std::size_t i = 1; i < curve.size.size(); ++i) {
    node[i] = node[i - 1] + (curve.cumulative[i] - curve.cumulative[i - 1]) * 0.5 * (curve.size[i] + curve.size[i - 1]) / mean;
  }
  node.back() = 1.0;
  std::vector<double> table(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const double u = static_cast<double>(t) / (n - 1);
    std::size_t i = static_cast<std::size_t>(std::lower_bound(node.begin(), node.end(), u) - node.begin());
    if (i == 0) { table[t] = curve.size.front(); continue; }
    if (i >= node.size()) i = node.size() - 1;
    const double a = curve.size[i - 1];
    const double b = curve.size[i];
    const double density = (curve.cumulative[i] - curve.cumulative[i - 1]);  // number fraction in [a, b]
    if (density <= 0.0 || b <= a) { table[t] = b; continue; }
    // Weighted mass from a to x: density/(b-a) * (x^2 - a^2)/2 / mean = u - node[i-1].
    const double target = (u - node[i - 1]) * mean * 2.0 * (b - a) / density;
    table[t] = std::clamp(std::sqrt(a * a + target), a, b);
  }
  return table;
}

std::vector<double> number_quantiles(const CumulativeCurve& curve, int n) {
  std::vector<double> table(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) table[t] = curve.quantile(static_cast<double>(t) / (n - 1));
  return table;
}

}  // namespace

SectionSampler::SectionSampler(const CumulativeCurve& feret, const CumulativeCurve& filament, int table_points)
    : feret_(number_quantiles(feret, table_points)),
      filament_by_length_(length_weighted_quantiles(filament, table_points)),
      mean_feret_(feret.mean()) {}

double SectionSampler::lookup(const std::vector<double>& table, double u) const {
  const double x = u * static_cast<double>(table.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), table.size() - 2);
  const double f = x - static_cast<double>(i);
  return table[i] + (table[i + 1] - table[i]) * f;
}

}  // namespace ptdoe::compaction_mc
