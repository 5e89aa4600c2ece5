#include "ptdoe/stats/taguchi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include "ptdoe/stats/regression.hpp"

namespace ptdoe::stats {

double signal_to_noise(SignalToNoise type, const std::vector<double>& y) {
  if (y.empty()) throw std::invalid_argument("no observations");
  const double n = static_cast<double>(y.size());
  switch (type) {
    case SignalToNoise::SmallerIsBetter: {
      double sum = 0.0;
      for (double v : y) sum += v * v;
      if (sum == 0.0) throw std::invalid_argument("smaller-the-better S/N is undefined when every value is 0");
      return -10.0 * std::log10(sum / n);
    }
    case SignalToNoise::LargerIsBetter: {
      double sum = 0.0;
      for (double v : y) {
        if (v == 0.0) throw std::invalid_argument("larger-the-better S/N is undefined for a value of 0");
        sum += 1.0 / (v * v);
      }
      return -10.0 * std::log10(sum / n);
    }
    case SignalToNoise::NominalIsBest: {
      if (y.size() < 2) {
        throw std::invalid_argument("nominal-the-best S/N needs replicates (at least two observations per row)");
      }
      const double mean = std::accumulate(y.begin(), y.end(), 0.0) / n;
      double ss = 0.0;
      for (double v : y) ss += (v - mean) * (v - mean);
      const double variance = ss / (n - 1.0);
      if (variance == 0.0) throw std::invalid_argument("nominal-the-best S/N is undefined when the replicates agree exactly");
      return 10.0 * std::log10(mean * mean / variance);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<LevelTable> response_table(const std::vector<std::string>& factor_names,
                                       const std::vector<std::vector<double>>& level_values,
                                       const std::vector<std::vector<int>>& levels, const std::vector<double>& values,
                                       const std::vector<bool>& estimable) {
  std::vector<LevelTable> out;
  for (std::size_t f = 0; f < factor_names.size(); ++f) {
    LevelTable table;
    table.factor = factor_names[f];
    table.level_values = level_values[f];
    const std::size_t count = level_values[f].size();
    std::vector<double> sum(count, 0.0);
    std::vector<int> n(count, 0);
    for (std::size_t row = 0; row < values.size(); ++row) {
      const auto level = static_cast<std::size_t>(levels[f][row]);
      sum[level] += values[row];
      ++n[level];
    }
    for (std::size_t l = 0; l < count; ++l) table.means.push_back(n[l] ? sum[l] / n[l] : std::nan(""));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const double m : table.means) {
      if (std::isnan(m)) continue;  // a level no row has
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
    const bool ranked = estimable.empty() || estimable[f];
    table.delta = ranked && hi >= lo ? hi - lo : std::nan("");
    out.push_back(std::move(table));
  }
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < out.size(); ++f) {
    if (!std::isnan(out[f].delta)) order.push_back(f);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return out[a].delta > out[b].delta; });
  for (std::size_t r = 0; r < order.size(); ++r) out[order[r]].rank = static_cast<int>(r) + 1;
  return out;
}

CategoricalAnova categorical_anova(const std::vector<std::vector<int>>& array_levels, const std::vector<int>& column_levels,
                                   const std::vector<Source>& sources, const std::vector<double>& values,
                                   const std::vector<std::string>& pool) {
  const std::size_t n = values.size();
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  double sst = 0.0;
  for (double v : values) sst += (v - mean) * (v - mean);
  auto column_ss = [&](int column) {
    const int count = column_levels[static_cast<std::size_t>(column)];
    std::vector<double> sum(static_cast<std::size_t>(count), 0.0);
    std::vector<int> k(static_cast<std::size_t>(count), 0);
    for (std::size_t row = 0; row < n; ++row) {
      const auto level = static_cast<std::size_t>(array_levels[row][static_cast<std::size_t>(column)]);
      sum[level] += values[row];
      ++k[level];
    }
    double ss = 0.0;
    for (std::size_t l = 0; l < sum.size(); ++l) {
      if (k[l]) ss += k[l] * std::pow(sum[l] / k[l] - mean, 2);
    }
    return ss;
  };
  CategoricalAnova out;
  double error_ss = sst;
  int error_dof = static_cast<int>(n) - 1;
  for (const auto& source : sources) {
    CategoricalRow row;
    row.source = source.name;
    for (int c : source.columns) {
      row.ss += column_ss(c);
      row.dof += column_levels[static_cast<std::size_t>(c)] - 1;
    }
    row.pooled = std::find(pool.begin(), pool.end(), source.name) != pool.end();
    if (!row.pooled) {
      error_ss -= row.ss;
      error_dof -= row.dof;
    }
    out.rows.push_back(row);
  }
  error_ss = std::max(0.0, error_ss);
  const double mse = error_dof > 0 ? error_ss / error_dof : std::nan("");
  if (error_dof == 0) {
    out.warnings.push_back("no free columns are left for the error: pool the weakest sources to test the others");
  }
  for (auto& row : out.rows) {
    row.ms = row.dof ? row.ss / row.dof : 0.0;
    row.contribution_pct = sst > 0.0 ? 100.0 * row.ss / sst : 0.0;
    if (row.pooled || !(mse > 0.0)) {
      row.f = row.p = std::nan("");
    } else {
      row.f = row.ms / mse;
      row.p = f_upper_tail(row.f, row.dof, error_dof);
    }
  }
  CategoricalRow error{pool.empty() ? "Error" : "Error (pooled)", error_dof, error_ss, mse, std::nan(""), std::nan(""),
                       sst > 0.0 ? 100.0 * error_ss / sst : 0.0, false};
  out.rows.push_back(error);
  out.rows.push_back({"Total", static_cast<int>(n) - 1, sst, std::nan(""), std::nan(""), std::nan(""), 100.0, false});
  return out;
}

}  // namespace ptdoe::stats
