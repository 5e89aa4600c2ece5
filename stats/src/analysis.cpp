#include "ptdoe/stats/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include <boost/math/distributions/fisher_f.hpp>
#include <fmt/format.h>

#include "ptdoe/stats/expression.hpp"

namespace ptdoe::stats {
namespace {

std::optional<SignalToNoise> sn_for_goal(const std::string& goal) {
  if (goal == "smaller") return SignalToNoise::SmallerIsBetter;
  if (goal == "larger") return SignalToNoise::LargerIsBetter;
  if (goal == "nominal") return SignalToNoise::NominalIsBest;
  return std::nullopt;
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Level of factor f in every observation.
std::vector<std::vector<int>> observation_levels(const AnalysisInput& in) {
  std::vector<std::vector<int>> levels(in.factor_names.size());
  for (std::size_t f = 0; f < in.factor_names.size(); ++f) {
    for (int r : in.row) {
      levels[f].push_back(in.array_levels[static_cast<std::size_t>(r)][static_cast<std::size_t>(in.factor_columns[f])]);
    }
  }
  return levels;
}

// Which observations each array row holds (a row not run holds none).
std::vector<std::vector<std::size_t>> observations_of_rows(const AnalysisInput& in) {
  std::vector<std::vector<std::size_t>> rows(in.array_levels.size());
  for (std::size_t i = 0; i < in.row.size(); ++i) rows[static_cast<std::size_t>(in.row[i])].push_back(i);
  return rows;
}

// The values grouped by array row (`row_members` from observations_of_rows); empty when some row has none.
std::vector<std::vector<double>> by_row(const std::vector<std::vector<std::size_t>>& row_members, const std::vector<double>& values) {
  std::vector<std::vector<double>> rows;
  for (const auto& members : row_members) {
    if (members.empty()) return {};
    rows.emplace_back();
    for (std::size_t i : members) rows.back().push_back(values[i]);
  }
  return rows;
}

// What the regression fits: every observation, or (regression_on_row_means) one point per observed
// array row, its factor values and the mean of its replicates.
struct RegressionData {
  Eigen::MatrixXd factors;
  Eigen::VectorXd y;
};

RegressionData regression_data(const AnalysisInput& in, const std::vector<double>& values,
                               const std::vector<std::vector<std::size_t>>& rows) {
  if (!in.regression_on_row_means) {
    return {in.factor_values, Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()))};
  }
  const auto observed = static_cast<Eigen::Index>(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return !r.empty(); }));
  RegressionData d{Eigen::MatrixXd(observed, in.factor_values.cols()), Eigen::VectorXd(observed)};
  Eigen::Index k = 0;
  for (const auto& members : rows) {
    if (members.empty()) continue;
    d.factors.row(k) = in.factor_values.row(static_cast<Eigen::Index>(members.front()));
    double sum = 0.0;
    for (std::size_t i : members) sum += values[i];
    d.y(k++) = sum / static_cast<double>(members.size());
  }
  return d;
}

// The residual sum of squares of y on indicators of the observations' rows and (with more than one)
// their replicates, and its degrees of freedom: n - the rank of that model.
std::pair<double, int> residual_of_rows_and_replicates(const AnalysisInput& in, const std::vector<double>& values,
                                                       const std::vector<int>& replicate_index, int replicates) {
  const auto n = static_cast<Eigen::Index>(values.size());
  const auto rows = static_cast<Eigen::Index>(in.array_levels.size());
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(n, rows + std::max(0, replicates - 1));
  for (Eigen::Index i = 0; i < n; ++i) {
    design(i, in.row[static_cast<std::size_t>(i)]) = 1.0;
    const int b = replicate_index[static_cast<std::size_t>(i)];
    if (b > 0) design(i, rows + b - 1) = 1.0;
  }
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(values.data(), n);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  qr.setThreshold(1e-9);
  const Eigen::VectorXd residual = y - design * qr.solve(y);
  return {residual.squaredNorm(), static_cast<int>(n) - static_cast<int>(qr.rank())};
}

// The replicates' scatter: the pure error (observations about their row's mean, less the offset
// each replicate shares, since its trials share its seed) and the lack of fit (the regression's
// residual beyond that and the replicates' offsets), in single observations' units. A regression
// on balanced row means of n replicates has n times its residual SS as the lack of fit: the same
// F as the regression on every observation.
std::optional<ReplicateScatter> replicate_scatter(const AnalysisInput& in, const std::vector<double>& values,
                                                  const std::vector<std::vector<std::size_t>>& rows,
                                                  const std::optional<RegressionResult>& regression) {
  ReplicateScatter out;
  out.regression_on_row_means = in.regression_on_row_means;
  double within_rows = 0.0;
  int observations = 0;
  for (const auto& members : rows) {
    if (members.empty()) continue;
    const int n = static_cast<int>(members.size());
    out.min_per_row = out.rows == 0 ? n : std::min(out.min_per_row, n);
    out.max_per_row = std::max(out.max_per_row, n);
    ++out.rows;
    observations += n;
    double mean = 0.0;
    for (std::size_t i : members) mean += values[i];
    mean /= n;
    for (std::size_t i : members) within_rows += (values[i] - mean) * (values[i] - mean);
  }
  if (out.max_per_row < 2) return std::nullopt;
  std::map<int, int> block_of;
  for (int r : in.replicate) block_of.emplace(r, static_cast<int>(block_of.size()));
  std::vector<int> replicate_index(values.size(), 0);
  for (std::size_t i = 0; i < in.replicate.size() && i < values.size(); ++i) replicate_index[i] = block_of.at(in.replicate[i]);
  out.blocks = std::max<int>(1, static_cast<int>(block_of.size()));
  const auto [pure, pure_dof] = residual_of_rows_and_replicates(in, values, replicate_index, out.blocks);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double grand = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  double total = 0.0;
  for (double v : values) total += (v - grand) * (v - grand);
  const auto share = [total](double part) { return total > 0.0 ? 100.0 * part / total : 0.0; };
  const int block_dof = observations - out.rows - pure_dof;
  const double block_ss = std::max(0.0, within_rows - pure);
  out.between_blocks = {"Replicates", block_dof, block_ss, share(block_ss), block_ss, block_dof > 0 ? block_ss / block_dof : nan, nan, nan};
  if (pure_dof < 1) return std::nullopt;
  out.pure_error = {"Pure error", pure_dof, pure, share(pure), pure, pure / pure_dof, nan, nan};
  out.s = std::sqrt(out.pure_error.adj_ms);
  const bool balanced = out.min_per_row == out.max_per_row;
  if (balanced) out.standard_error_of_row_mean = out.s / std::sqrt(static_cast<double>(out.max_per_row));
  out.lack_of_fit = {"Lack of fit", 0, nan, 0.0, nan, nan, nan, nan};
  if (!regression) return out;
  if (in.regression_on_row_means) {
    if (!balanced) return out;
    out.lack_of_fit.dof = regression->error.dof;
    out.lack_of_fit.adj_ss = out.max_per_row * regression->error.seq_ss;
  } else {
    out.lack_of_fit.dof = regression->error.dof - pure_dof - block_dof;
    out.lack_of_fit.adj_ss = regression->error.seq_ss - pure - block_ss;
  }
  out.lack_of_fit.seq_ss = out.lack_of_fit.adj_ss;
  out.lack_of_fit.contribution_pct = share(out.lack_of_fit.adj_ss);
  if (out.lack_of_fit.dof < 1) return out;
  out.lack_of_fit.adj_ms = out.lack_of_fit.adj_ss / out.lack_of_fit.dof;
  if (out.pure_error.adj_ms > 0.0) {
    out.lack_of_fit.f = out.lack_of_fit.adj_ms / out.pure_error.adj_ms;
    out.lack_of_fit.p = f_upper_tail(out.lack_of_fit.f, out.lack_of_fit.dof, out.pure_error.dof);
  }
  return out;
}

std::vector<Source> sources_of(const AnalysisInput& in) {
  std::vector<Source> sources;
  for (std::size_t f = 0; f < in.factor_names.size(); ++f) sources.push_back({in.factor_names[f], {in.factor_columns[f]}});
  for (const auto& i : in.interactions) {
    sources.push_back({in.factor_names[static_cast<std::size_t>(i.first)] + "*" + in.factor_names[static_cast<std::size_t>(i.second)],
                       i.columns});
  }
  return sources;
}

// Best level of every ranked factor from a response table; `larger` picks maxima. A factor the
// observations cannot estimate (not ranked) is left undecided: level -1, value NaN, no part in
// the prediction.
Optimum optimum_from(const std::vector<LevelTable>& basis_table, bool larger, const std::vector<LevelTable>& means,
                     double grand_mean, const AnalysisInput& in) {
  Optimum o;
  o.available = true;
  o.predicted_additive = grand_mean;
  for (std::size_t f = 0; f < basis_table.size(); ++f) {
    const auto& m = basis_table[f].means;
    int level = -1;
    for (std::size_t l = 0; basis_table[f].rank > 0 && l < m.size(); ++l) {
      if (std::isnan(m[l])) continue;
      if (level < 0 || (larger ? m[l] > m[static_cast<std::size_t>(level)] : m[l] < m[static_cast<std::size_t>(level)])) {
        level = static_cast<int>(l);
      }
    }
    o.levels.push_back(level);
    if (level < 0) {
      o.values.push_back(std::nan(""));
      continue;
    }
    o.values.push_back(in.level_values[f][static_cast<std::size_t>(level)]);
    o.predicted_additive += means[f].means[static_cast<std::size_t>(level)] - grand_mean;
  }
  return o;
}

// Taguchi's 95 % confidence interval of the additive prediction (Roy's form): the error variance of
// the categorical ANOVA of means over the effective number of runs behind the prediction.
Interval additive_interval(const Optimum& o, const CategoricalAnova& anova, const AnalysisInput& in) {
  const auto error = std::find_if(anova.rows.begin(), anova.rows.end(), [](const CategoricalRow& r) { return r.source.rfind("Error", 0) == 0; });
  if (error == anova.rows.end() || error->dof < 1 || !(error->ms > 0.0)) return {};
  int dof = 0;
  for (std::size_t f = 0; f < o.levels.size(); ++f) {
    if (o.levels[f] >= 0) dof += static_cast<int>(in.level_values[f].size()) - 1;
  }
  const double effective_runs = static_cast<double>(in.array_levels.size()) / (1.0 + dof);
  const double f = boost::math::quantile(boost::math::complement(boost::math::fisher_f_distribution<double>(1.0, error->dof), 0.05));
  const double half = std::sqrt(f * error->ms / effective_runs);
  return {o.predicted_additive - half, o.predicted_additive + half};
}

// Which factors the observations can estimate. A factor seen at one level has no effect to
// estimate; one whose level indicators add nothing to those of the factors before it (as when
// only some rows of an array were run) is confounded with them and cannot be told apart. Both
// are left out of the ranking, the regression and the optimum, with a warning saying why.
struct Estimability {
  std::vector<bool> estimable;
  std::vector<std::string> warnings;
};

Estimability estimability(const AnalysisInput& in, const std::vector<std::vector<int>>& levels) {
  const auto n = static_cast<Eigen::Index>(in.trial.size());
  Estimability out;
  Eigen::MatrixXd design = Eigen::MatrixXd::Ones(n, 1);
  auto rank_of = [](const Eigen::MatrixXd& m) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
    qr.setThreshold(1e-9);
    return static_cast<int>(qr.rank());
  };
  int rank = n > 0 ? 1 : 0;
  for (std::size_t f = 0; f < in.factor_names.size(); ++f) {
    std::set<int> seen(levels[f].begin(), levels[f].end());
    if (seen.size() < 2) {
      out.estimable.push_back(false);
      out.warnings.push_back(fmt::format(
          "the design is not estimable for {}: it was observed at one level only ({}), so it has no effect to estimate; "
          "left out of the ranking, the regression and the optimum",
          in.factor_names[f], seen.empty() ? "none" : fmt::format("{}", in.level_values[f][static_cast<std::size_t>(*seen.begin())])));
      continue;
    }
    Eigen::MatrixXd extended(n, design.cols() + static_cast<Eigen::Index>(seen.size()) - 1);
    extended.leftCols(design.cols()) = design;
    Eigen::Index column = design.cols();
    for (auto level = std::next(seen.begin()); level != seen.end(); ++level, ++column) {
      for (Eigen::Index i = 0; i < n; ++i) extended(i, column) = levels[f][static_cast<std::size_t>(i)] == *level ? 1.0 : 0.0;
    }
    const int extended_rank = rank_of(extended);
    if (extended_rank - rank < static_cast<int>(seen.size()) - 1) {
      // Name the earlier factor whose level decides this one's, where there is one.
      std::vector<std::string> before;
      std::string decided_by;
      for (std::size_t g = 0; g < f; ++g) {
        if (!out.estimable[g]) continue;
        before.push_back(in.factor_names[g]);
        std::map<int, int> mapping;
        bool function = true;
        for (std::size_t i = 0; i < levels[f].size() && function; ++i) {
          const auto [it, fresh] = mapping.emplace(levels[g][i], levels[f][i]);
          function = fresh || it->second == levels[f][i];
        }
        if (function && decided_by.empty()) decided_by = in.factor_names[g];
      }
      out.estimable.push_back(false);
      out.warnings.push_back(fmt::format(
          "the design is not estimable for {}: in these {} observations its levels are confounded with {} (they do not vary "
          "independently), so its effect cannot be told apart; left out of the ranking, the regression and the optimum",
          in.factor_names[f], n, decided_by.empty() ? "the factors before it (" + fmt::format("{}", fmt::join(before, ", ")) + ")" : decided_by));
      continue;
    }
    design = std::move(extended);
    rank = extended_rank;
    out.estimable.push_back(true);
  }
  return out;
}

// Values too large for sums of squares in double precision (their squares overflow), or too
// small (their squares underflow), cannot be analysed faithfully: refused by name.
constexpr double kLargestAnalysable = 1e150;
constexpr double kSmallestAnalysable = 1e-150;

std::string significant(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

std::string with_unit(const std::string& name, double value, const std::string& unit) {
  if (std::isnan(value)) return name + " not estimable";
  if (unit.empty() || unit == "-") return fmt::format("{} = {}", name, value);
  return fmt::format("{} = {} {}", name, value, unit);
}

const ResponseAnalysis* Analysis::response(const std::string& name) const {
  for (const auto& r : responses) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::string regression_heading(const ResponseAnalysis& r) {
  const std::string predictors = r.regression && r.regression->coded ? "coded" : "uncoded";
  if (!r.replicates || !r.replicates->regression_on_row_means) return "Regression ANOVA (" + predictors + " predictors)";
  const auto& x = *r.replicates;
  const std::string replicates = x.min_per_row == x.max_per_row ? std::to_string(x.max_per_row)
                                                                 : fmt::format("{} to {}", x.min_per_row, x.max_per_row);
  return fmt::format("Regression ANOVA on the {} row means of {} replicates ({} predictors)", x.rows, replicates, predictors);
}

std::string replicate_scatter_text(const ReplicateScatter& x, const std::string& unit) {
  const std::string u = unit.empty() || unit == "-" ? "" : " " + unit;
  std::string out = x.min_per_row == x.max_per_row ? fmt::format("Replicates: {} in each of {} rows", x.max_per_row, x.rows)
                                                   : fmt::format("Replicates: {} to {} in each of {} rows", x.min_per_row, x.max_per_row, x.rows);
  if (x.blocks > 1) {
    out += fmt::format("; the replicates' offsets (a replicate's trials share its seed: blocks) {:.1f} % of the observations' variation",
                       x.between_blocks.contribution_pct);
  }
  out += fmt::format("; their scatter about the row means{} (pure error) S = {:.4g}{} on {} DF, {:.1f} %", x.blocks > 1 ? " less those offsets" : "",
                     x.s, u, x.pure_error.dof, x.pure_error.contribution_pct);
  if (std::isfinite(x.standard_error_of_row_mean)) out += fmt::format("; a row mean's standard error {:.4g}{}", x.standard_error_of_row_mean, u);
  if (std::isfinite(x.lack_of_fit.f)) {
    out += fmt::format(". Lack of fit: F = {:.3g} on {} and {} DF, p = {:.3g} ({})", x.lack_of_fit.f, x.lack_of_fit.dof, x.pure_error.dof,
                       x.lack_of_fit.p,
                       x.lack_of_fit.p < 0.05 ? "the model leaves out more than the replicates' scatter"
                                              : "what the model leaves out is within the replicates' scatter");
  } else {
    out += ". No lack-of-fit test";
  }
  return out + ".";
}

std::string regression_equation(const std::string& response, const RegressionResult& r) {
  std::string out = response + " = " + significant(r.coefficients[0]);
  for (std::size_t t = 1; t < r.coefficients.size(); ++t) {
    const double c = r.coefficients[t];
    out += fmt::format(" {} {} {}", c < 0 ? "-" : "+", significant(std::abs(c)), r.coefficient_names[t]);
  }
  return out;
}

Analysis analyse(const AnalysisInput& in) {
  Analysis out;
  out.input = in;
  const auto levels = observation_levels(in);
  const auto sources = sources_of(in);
  const Estimability design = estimability(in, levels);
  out.warnings = design.warnings;
  auto estimable_term = [&](const Term& term) {
    return std::all_of(term.factors.begin(), term.factors.end(), [&](int f) { return design.estimable[static_cast<std::size_t>(f)]; });
  };
  const auto row_members = observations_of_rows(in);
  for (const auto& response : in.responses) {
    ResponseAnalysis ra;
    ra.name = response.name;
    ra.unit = response.unit;
    ra.goal = response.goal;
    ra.values = response.values;
    std::vector<int> missing;
    for (std::size_t i = 0; i < response.values.size(); ++i) {
      if (!std::isfinite(response.values[i])) missing.push_back(in.trial[i]);
    }
    if (!missing.empty()) {
      ra.skipped = true;
      const std::string stand_ins =
          response.stand_in_trials.empty()
              ? std::string()
              : fmt::format(" (a stand-in, not a measurement, in trial(s) {})", fmt::join(response.stand_in_trials, ", "));
      ra.warnings.push_back(fmt::format("{} has no value for trial(s) {}{}: not analysed", response.name, fmt::join(missing, ", "), stand_ins));
      out.responses.push_back(std::move(ra));
      continue;
    }
    const auto out_of_range = std::find_if(response.values.begin(), response.values.end(), [](double v) {
      return std::abs(v) > kLargestAnalysable || (v != 0.0 && std::abs(v) < kSmallestAnalysable);
    });
    if (out_of_range != response.values.end()) {
      ra.skipped = true;
      ra.warnings.push_back(fmt::format(
          "{} of trial {} is {:g}, beyond what sums of squares hold in double precision (magnitudes {:g} to {:g}): not analysed; "
          "give the response in another unit",
          response.name, in.trial[static_cast<std::size_t>(out_of_range - response.values.begin())], *out_of_range, kSmallestAnalysable,
          kLargestAnalysable));
      out.responses.push_back(std::move(ra));
      continue;
    }
    const auto [lo, hi] = std::minmax_element(response.values.begin(), response.values.end());
    if (*lo == *hi) {
      ra.skipped = true;
      ra.warnings.push_back(fmt::format("{} is constant ({}) over all trials: nothing to analyse", response.name, *lo));
      out.responses.push_back(std::move(ra));
      continue;
    }
    const RegressionData fitted = regression_data(in, response.values, row_members);
    try {
      std::vector<Term> terms, left_out;
      for (const auto& t : response.terms) {
        Term term = parse_term(t, in.factor_names);
        (estimable_term(term) ? terms : left_out).push_back(std::move(term));
      }
      if (!left_out.empty()) {
        std::vector<std::string> names;
        for (const auto& t : left_out) names.push_back(t.name);
        ra.warnings.push_back(fmt::format("{}: regression without {} (not estimable from these observations)", response.name, fmt::join(names, ", ")));
      }
      if (terms.empty()) throw SingularModel("no model term is estimable from these observations");
      ra.regression = regression_anova(fitted.factors, fitted.y, terms, in.coded);
      ra.equation = regression_equation(response.name, *ra.regression);
      for (const auto& w : ra.regression->warnings) ra.warnings.push_back(response.name + ": " + w);
    } catch (const std::exception& error) {
      ra.warnings.push_back(fmt::format("{}: no regression: {}", response.name, error.what()));
    }
    ra.replicates = replicate_scatter(in, response.values, row_members, ra.regression);
    if (in.regression_on_row_means && ra.replicates && ra.replicates->min_per_row != ra.replicates->max_per_row) {
      ra.warnings.push_back(fmt::format(
          "{}: the array rows hold {} to {} replicates, so their means are not equally precise; the regression on the row means "
          "weighs them alike and has no lack-of-fit test",
          response.name, ra.replicates->min_per_row, ra.replicates->max_per_row));
    }
    ra.means = response_table(in.factor_names, in.level_values, levels, response.values, design.estimable);
    const double grand = mean_of(response.values);
    const auto rows = by_row(row_members, response.values);
    std::vector<double> row_means;
    for (const auto& r : rows) row_means.push_back(mean_of(r));
    if (rows.empty()) {
      ra.warnings.push_back(response.name + ": some array rows have no observation; no categorical ANOVA");
    } else {
      ra.anova_means = categorical_anova(in.array_levels, in.column_levels, sources, row_means, in.pool);
    }
    const auto sn_type = sn_for_goal(response.goal);
    if (sn_type && !rows.empty()) {
      ra.sn_type = response.goal;
      try {
        for (const auto& r : rows) ra.sn_by_row.push_back(signal_to_noise(*sn_type, r));
        std::vector<std::vector<int>> row_levels(in.factor_names.size());
        for (std::size_t f = 0; f < in.factor_names.size(); ++f) {
          for (const auto& array_row : in.array_levels) row_levels[f].push_back(array_row[static_cast<std::size_t>(in.factor_columns[f])]);
        }
        ra.sn = response_table(in.factor_names, in.level_values, row_levels, ra.sn_by_row, design.estimable);
        ra.anova_sn = categorical_anova(in.array_levels, in.column_levels, sources, ra.sn_by_row, in.pool);
      } catch (const std::invalid_argument& error) {
        ra.warnings.push_back(fmt::format("{}: no S/N ratio: {}", response.name, error.what()));
        ra.sn_by_row.clear();
        ra.sn.clear();
        ra.sn_type.clear();
      }
    }
    for (const auto& i : in.interactions) {
      ResponseAnalysis::InteractionMeans im;
      im.first = i.first;
      im.second = i.second;
      const auto na = in.level_values[static_cast<std::size_t>(i.first)].size();
      const auto nb = in.level_values[static_cast<std::size_t>(i.second)].size();
      std::vector<std::vector<double>> sum(na, std::vector<double>(nb, 0.0));
      std::vector<std::vector<int>> count(na, std::vector<int>(nb, 0));
      for (std::size_t k = 0; k < response.values.size(); ++k) {
        const auto a = static_cast<std::size_t>(levels[static_cast<std::size_t>(i.first)][k]);
        const auto b = static_cast<std::size_t>(levels[static_cast<std::size_t>(i.second)][k]);
        sum[a][b] += response.values[k];
        ++count[a][b];
      }
      im.means = sum;
      for (std::size_t a = 0; a < na; ++a) {
        for (std::size_t b = 0; b < nb; ++b) im.means[a][b] = count[a][b] ? sum[a][b] / count[a][b] : std::nan("");
      }
      ra.interaction_means.push_back(im);
    }
    if (!ra.sn.empty()) {
      ra.optimum = optimum_from(ra.sn, true, ra.means, grand, in);
      ra.optimum.basis = "S/N";
    } else if (response.goal == "smaller" || response.goal == "larger") {
      ra.optimum = optimum_from(ra.means, response.goal == "larger", ra.means, grand, in);
      ra.optimum.basis = "mean";
    }
    if (ra.optimum.available && ra.regression) ra.optimum.predicted_regression = ra.regression->predict(ra.optimum.values);
    if (ra.optimum.available && ra.regression && ra.optimum.complete()) ra.optimum.regression_interval = ra.regression->interval_at(ra.optimum.values);
    if (ra.optimum.available && ra.anova_means) ra.optimum.additive_interval = additive_interval(ra.optimum, *ra.anova_means, in);
    out.responses.push_back(std::move(ra));
  }

  if (in.weighted_mean) {
    const auto& spec = *in.weighted_mean;
    std::map<std::string, const std::vector<double>*> by_name;
    for (const auto& r : in.responses) by_name[r.name] = &r.values;
    try {
      std::vector<std::vector<double>> criteria;
      for (const auto& text : spec.criteria) {
        const Expression e = Expression::parse(text);
        std::vector<double> values;
        for (std::size_t i = 0; i < in.trial.size(); ++i) {
          const double v = e.evaluate([&](const std::string& name) {
            const auto it = by_name.find(name);
            if (it == by_name.end()) throw std::invalid_argument("criterion '" + text + "' names '" + name + "', which is not a response");
            return (*it->second)[i];
          });
          if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("criterion '{}' has no value in trial {}", text, in.trial[i]));
          values.push_back(v);
        }
        criteria.push_back(values);
      }
      for (const auto& against : spec.against) {
        const auto it = by_name.find(against);
        if (it == by_name.end()) throw std::invalid_argument("weighted-mean indicator '" + against + "' is not a response");
        WeightedMeanResult result;
        result.against = against;
        result.criteria = spec.criteria;
        result.indicator = *it->second;
        result.fit = fit_weighted_mean(criteria, result.indicator, spec.step, spec.min_weight);
        const auto table = response_table(in.factor_names, in.level_values, levels, result.fit.weighted_mean, design.estimable);
        result.optimum = optimum_from(table, false, table, mean_of(result.fit.weighted_mean), in);
        result.optimum.basis = "weighted mean (smaller is better)";
        out.weighted_means.push_back(std::move(result));
      }
    } catch (const std::exception& error) {
      out.warnings.push_back(std::string("no weighted-mean fit: ") + error.what());
    }
  }
  for (const auto& r : out.responses) out.warnings.insert(out.warnings.end(), r.warnings.begin(), r.warnings.end());
  return out;
}

bool Optimum::complete() const {
  return available && std::all_of(levels.begin(), levels.end(), [](int l) { return l >= 0; });
}

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json level_tables(const std::vector<LevelTable>& tables) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& t : tables) {
    nlohmann::json means = nlohmann::json::array();
    for (double m : t.means) means.push_back(number(m));
    out[t.factor] = {{"levels", t.level_values}, {"values", means}, {"delta", number(t.delta)},
                     {"rank", t.rank > 0 ? nlohmann::json(t.rank) : nlohmann::json(nullptr)}};
  }
  return out;
}

nlohmann::json categorical(const CategoricalAnova& a) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : a.rows) {
    rows.push_back({{"source", r.source}, {"dof", r.dof}, {"ss", number(r.ss)}, {"ms", number(r.ms)}, {"f", number(r.f)},
                    {"p", number(r.p)}, {"contribution_pct", number(r.contribution_pct)}, {"pooled", r.pooled}});
  }
  return rows;
}

nlohmann::json optimum_json(const Optimum& o, const AnalysisInput& in) {
  if (!o.available) return nullptr;
  nlohmann::json levels = nlohmann::json::object();
  nlohmann::json index = nlohmann::json::object();
  for (std::size_t f = 0; f < o.levels.size(); ++f) {
    levels[in.factor_names[f]] = number(o.values[f]);  // null: not estimable
    index[in.factor_names[f]] = o.levels[f] >= 0 ? nlohmann::json(o.levels[f] + 1) : nlohmann::json(nullptr);
  }
  nlohmann::json out = {{"basis", o.basis}, {"values", levels}, {"levels", index},
                        {"predicted_additive", number(o.predicted_additive)}};
  out["predicted_regression"] = o.predicted_regression ? number(*o.predicted_regression) : nlohmann::json(nullptr);
  auto interval = [](const Interval& i) { return i.valid() ? nlohmann::json::array({i.low, i.high}) : nlohmann::json(nullptr); };
  out["additive_interval_95"] = interval(o.additive_interval);
  out["regression_prediction_interval_95"] = interval(o.regression_interval);
  return out;
}

}  // namespace

nlohmann::json to_json(const Analysis& a) {
  nlohmann::json out;
  out["title"] = a.input.title;
  out["factors"] = nlohmann::json::array();
  for (std::size_t f = 0; f < a.input.factor_names.size(); ++f) {
    out["factors"].push_back({{"name", a.input.factor_names[f]}, {"unit", a.input.factor_units[f]}, {"levels", a.input.level_values[f]}});
  }
  out["observations"] = a.input.trial.size();
  out["responses"] = nlohmann::json::object();
  for (const auto& r : a.responses) {
    nlohmann::json j = {{"unit", r.unit}, {"goal", r.goal}, {"skipped", r.skipped}, {"warnings", r.warnings}};
    if (r.regression) {
      const auto& g = *r.regression;
      nlohmann::json terms = nlohmann::json::array();
      for (std::size_t k = 0; k < g.terms.size(); ++k) {
        const auto& t = g.terms[k];
        const Interval ci = k < g.contribution_intervals.size() ? g.contribution_intervals[k] : Interval{};
        terms.push_back({{"name", t.name}, {"dof", t.dof}, {"seq_ss", number(t.seq_ss)}, {"contribution_pct", number(t.contribution_pct)},
                         {"contribution_ci_95", ci.valid() ? nlohmann::json::array({ci.low, ci.high}) : nlohmann::json(nullptr)},
                         {"adj_ss", number(t.adj_ss)}, {"adj_ms", number(t.adj_ms)}, {"f", number(t.f)}, {"p", number(t.p)}});
      }
      nlohmann::json coefficients = nlohmann::json::object();
      for (std::size_t c = 0; c < g.coefficients.size(); ++c) coefficients[g.coefficient_names[c]] = number(g.coefficients[c]);
      j["regression"] = {
          {"terms", terms},
          {"regression", {{"dof", g.regression.dof}, {"ss", number(g.regression.seq_ss)}, {"ms", number(g.regression.adj_ms)},
                          {"f", number(g.regression.f)}, {"p", number(g.regression.p)},
                          {"contribution_pct", number(g.regression.contribution_pct)}}},
          {"error", {{"dof", g.error.dof}, {"ss", number(g.error.seq_ss)}, {"ms", number(g.error.adj_ms)},
                     {"contribution_pct", number(g.error.contribution_pct)}}},
          {"total", {{"dof", g.total.dof}, {"ss", number(g.total.seq_ss)}}},
          {"coefficients", coefficients},
          {"coded", g.coded},
          {"equation", r.equation},
          {"r2", number(g.r2)},
          {"r2_adj", number(g.r2_adj)},
          {"s", number(g.s)}};
      j["regression"]["on_row_means"] = r.replicates && r.replicates->regression_on_row_means;
    } else {
      j["regression"] = nullptr;
    }
    if (r.replicates) {
      const auto& x = *r.replicates;
      const auto row = [](const AnovaRow& a) {
        return nlohmann::json{{"dof", a.dof}, {"ss", number(a.adj_ss)}, {"ms", number(a.adj_ms)}, {"contribution_pct", number(a.contribution_pct)},
                              {"f", number(a.f)}, {"p", number(a.p)}};
      };
      j["replicates"] = {{"rows", x.rows}, {"min_per_row", x.min_per_row}, {"max_per_row", x.max_per_row}, {"blocks", x.blocks},
                         {"between_blocks", row(x.between_blocks)},
                         {"pure_error", row(x.pure_error)}, {"s", number(x.s)},
                         {"standard_error_of_row_mean", number(x.standard_error_of_row_mean)}, {"lack_of_fit", row(x.lack_of_fit)}};
    } else {
      j["replicates"] = nullptr;
    }
    nlohmann::json taguchi = {{"means", level_tables(r.means)}};
    taguchi["sn_type"] = r.sn_type.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.sn_type);
    taguchi["sn"] = r.sn.empty() ? nlohmann::json(nullptr) : level_tables(r.sn);
    taguchi["anova_means"] = r.anova_means ? categorical(*r.anova_means) : nlohmann::json(nullptr);
    taguchi["anova_sn"] = r.anova_sn ? categorical(*r.anova_sn) : nlohmann::json(nullptr);
    j["taguchi"] = taguchi;
    j["optimum"] = optimum_json(r.optimum, a.input);
    out["responses"][r.name] = j;
  }
  out["weighted_mean"] = nlohmann::json::object();
  for (const auto& w : a.weighted_means) {
    nlohmann::json weights = nlohmann::json::object();
    for (std::size_t c = 0; c < w.criteria.size(); ++c) weights[w.criteria[c]] = w.fit.weights[c];
    out["weighted_mean"][w.against] = {{"weights", weights},
                                       {"slope", number(w.fit.line.slope)},
                                       {"intercept", number(w.fit.line.intercept)},
                                       {"r2", number(w.fit.line.r2)},
                                       {"combinations", w.fit.combinations},
                                       {"optimum", optimum_json(w.optimum, a.input)}};
  }
  out["warnings"] = a.warnings;
  return out;
}

namespace {

std::string cell(double v, int digits = 5) {
  if (!std::isfinite(v)) return "";
  return fmt::format("{:.{}g}", v, digits);
}

void table(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()));
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    std::string line = "  ";
    for (std::size_t c = 0; c < r.size(); ++c) {
      const std::string pad(width[c] - r[c].size(), ' ');
      line += c == 0 ? r[c] + pad : pad + r[c];
      line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
}

void print_level_table(std::ostream& out, const std::string& title, const std::vector<LevelTable>& tables) {
  out << title << '\n';
  std::size_t levels = 0;
  for (const auto& t : tables) levels = std::max(levels, t.means.size());
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"Level"};
  for (const auto& t : tables) header.push_back(t.factor);
  rows.push_back(header);
  for (std::size_t l = 0; l < levels; ++l) {
    std::vector<std::string> r = {std::to_string(l + 1)};
    for (const auto& t : tables) r.push_back(l < t.means.size() ? cell(t.means[l]) : "");
    rows.push_back(r);
  }
  std::vector<std::string> delta = {"Delta"}, rank = {"Rank"};
  for (const auto& t : tables) {
    delta.push_back(cell(t.delta));
    rank.push_back(t.rank > 0 ? std::to_string(t.rank) : "-");
  }
  rows.push_back(delta);
  rows.push_back(rank);
  table(out, rows);
}

}  // namespace

void print_analysis(std::ostream& out, const Analysis& a) {
  // What concerns the whole design (factors it cannot estimate) comes before the tables it shapes.
  for (const auto& w : a.warnings) {
    if (w.starts_with("the design is not estimable")) out << "warning: " << w << '\n';
  }
  for (const auto& r : a.responses) {
    out << fmt::format("\n=== {} [{}], goal {} ===\n", r.name, r.unit, r.goal);
    if (r.skipped) {
      for (const auto& w : r.warnings) out << "  warning: " << w << '\n';
      continue;
    }
    if (r.regression) {
      const auto& g = *r.regression;
      out << regression_heading(r) << '\n';
      std::vector<std::vector<std::string>> rows = {{"Source", "DF", "Seq SS", "Contribution", "Adj SS", "Adj MS", "F-Value", "P-Value"}};
      auto row = [&](const AnovaRow& x, bool tested) {
        rows.push_back({x.name, std::to_string(x.dof), cell(x.seq_ss, 6), fmt::format("{:.2f}%", x.contribution_pct),
                        tested || x.name == "Error" ? cell(x.adj_ss, 6) : "", tested || x.name == "Error" ? cell(x.adj_ms, 6) : "",
                        tested ? fmt::format("{:.2f}", x.f) : "", tested ? fmt::format("{:.3f}", x.p) : ""});
      };
      row(g.regression, std::isfinite(g.regression.f));
      for (const auto& t : g.terms) row(t, std::isfinite(t.f));
      row(g.error, false);
      row(g.total, false);
      table(out, rows);
      out << fmt::format("  S = {:.6g}   R-sq = {:.2f}%   R-sq(adj) = {:.2f}%\n", g.s, 100.0 * g.r2, 100.0 * g.r2_adj);
      std::vector<std::string> intervals;
      for (std::size_t k = 0; k < g.terms.size() && k < g.contribution_intervals.size(); ++k) {
        const Interval& ci = g.contribution_intervals[k];
        if (ci.valid()) intervals.push_back(fmt::format("{} {:.1f}-{:.1f}%", g.terms[k].name, ci.low, ci.high));
      }
      if (!intervals.empty()) out << "  Contributions, 95 % intervals (residual bootstrap): " << fmt::format("{}", fmt::join(intervals, ", ")) << '\n';
      out << "  " << r.equation << '\n';
    }
    if (r.replicates) out << "  " << replicate_scatter_text(*r.replicates, r.unit) << '\n';
    print_level_table(out, "Response table for means", r.means);
    if (!r.sn.empty()) print_level_table(out, fmt::format("Response table for S/N ratios ({} is better)", r.sn_type), r.sn);
    if (r.anova_means) {
      out << "Analysis of variance for means (factors as categories)\n";
      std::vector<std::vector<std::string>> rows = {{"Source", "DF", "SS", "MS", "F", "P", "Contribution"}};
      for (const auto& x : r.anova_means->rows) {
        rows.push_back({x.source + (x.pooled ? " (pooled)" : ""), std::to_string(x.dof), cell(x.ss, 6), cell(x.ms, 6), cell(x.f, 4),
                        cell(x.p, 3), fmt::format("{:.2f}%", x.contribution_pct)});
      }
      table(out, rows);
      for (const auto& w : r.anova_means->warnings) out << "  note: " << w << '\n';
    }
    if (r.optimum.available) {
      std::vector<std::string> settings;
      for (std::size_t f = 0; f < r.optimum.values.size(); ++f) {
        settings.push_back(with_unit(a.input.factor_names[f], r.optimum.values[f], a.input.factor_units[f]));
      }
      out << fmt::format("Optimum (by {}): {}\n", r.optimum.basis, fmt::join(settings, ", "));
      out << fmt::format("  predicted {}: {:.5g} (additive model", r.name, r.optimum.predicted_additive);
      if (r.optimum.additive_interval.valid()) {
        out << fmt::format("; 95 % confidence interval {:.5g} .. {:.5g}", r.optimum.additive_interval.low, r.optimum.additive_interval.high);
      }
      out << ")";
      if (r.optimum.predicted_regression) {
        out << fmt::format(", {:.5g} (regression", *r.optimum.predicted_regression);
        if (r.optimum.regression_interval.valid()) {
          out << fmt::format("; 95 % prediction interval {:.5g} .. {:.5g}", r.optimum.regression_interval.low, r.optimum.regression_interval.high);
        }
        out << ")";
      }
      out << '\n';
    }
    for (const auto& w : r.warnings) out << "  warning: " << w << '\n';
  }
  for (const auto& w : a.weighted_means) {
    std::vector<std::string> weights;
    for (std::size_t c = 0; c < w.criteria.size(); ++c) weights.push_back(fmt::format("{}: {:.2f}", w.criteria[c], w.fit.weights[c]));
    out << fmt::format("\n=== Weighted mean against {} ===\n  weights {}\n  WM = {:.4f} {} {:+.4f}, R^2 = {:.4f} ({} combinations)\n",
                       w.against, fmt::join(weights, ", "), w.fit.line.slope, w.against, w.fit.line.intercept, w.fit.line.r2,
                       w.fit.combinations);
    std::vector<std::string> settings;
    for (std::size_t f = 0; f < w.optimum.values.size(); ++f) {
      settings.push_back(with_unit(a.input.factor_names[f], w.optimum.values[f], a.input.factor_units[f]));
    }
    out << fmt::format("  multi-response optimum (smallest weighted mean): {}\n", fmt::join(settings, ", "));
  }
  for (const auto& w : a.warnings) {
    if (w.starts_with("the design is not estimable")) continue;
    if (std::none_of(a.responses.begin(), a.responses.end(), [&](const ResponseAnalysis& r) {
          return std::find(r.warnings.begin(), r.warnings.end(), w) != r.warnings.end();
        })) {
      out << "warning: " << w << '\n';
    }
  }
}

}  // namespace ptdoe::stats
