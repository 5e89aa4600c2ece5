#pragma once
// Taguchi analysis with the factors as categories: response tables of means and of
// signal-to-noise ratios per level, and the analysis of variance by array columns.

#include <optional>
#include <string>
#include <vector>

namespace ptdoe::stats {

enum class SignalToNoise { SmallerIsBetter, LargerIsBetter, NominalIsBest };

// S/N of the observations of one array row, in dB:
//   smaller: -10 log10(mean y^2), larger: -10 log10(mean 1/y^2), nominal: 10 log10(mean^2 / s^2).
// Throws std::invalid_argument when it is undefined (nominal with fewer than two observations or
// no spread, larger with a zero value).
double signal_to_noise(SignalToNoise type, const std::vector<double>& observations);

struct LevelTable {
  std::string factor;
  std::vector<double> level_values;
  std::vector<double> means;  // one per level; NaN for a level no row has
  double delta = 0.0;         // max - min of the level means (NaN when not estimable)
  int rank = 0;               // 1 = largest delta; 0 = not ranked (not estimable)
};

// Response table: for each factor the mean of `values` over the rows at each level.
// levels[f][row] is the 0-based level of factor f in that row. A factor whose `estimable` entry
// is false (when given) gets no delta and no rank; the others are ranked among themselves.
std::vector<LevelTable> response_table(const std::vector<std::string>& factor_names,
                                       const std::vector<std::vector<double>>& level_values,
                                       const std::vector<std::vector<int>>& levels,
                                       const std::vector<double>& values,
                                       const std::vector<bool>& estimable = {});

struct CategoricalRow {
  std::string source;
  int dof = 0;
  double ss = 0.0;
  double ms = 0.0;
  double f = 0.0;  // NaN when the error has no degrees of freedom
  double p = 0.0;
  double contribution_pct = 0.0;
  bool pooled = false;
};

struct CategoricalAnova {
  std::vector<CategoricalRow> rows;  // factors and interactions, then "Error" (and pooled), "Total"
  std::vector<std::string> warnings;
};

// Sources for the categorical ANOVA: a factor or an interaction, each the set of array columns
// (0-based) whose level sums carry it.
struct Source {
  std::string name;
  std::vector<int> columns;
};

// ANOVA of `values` (one per array row) by columns of the array (`array_levels[row][column]`):
// each source's SS is the sum of its columns' SS; the error is what the free columns carry; the
// sources named in `pool` join the error.
CategoricalAnova categorical_anova(const std::vector<std::vector<int>>& array_levels,
                                   const std::vector<int>& column_levels, const std::vector<Source>& sources,
                                   const std::vector<double>& values, const std::vector<std::string>& pool);

}  // namespace ptdoe::stats
