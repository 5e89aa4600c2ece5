#pragma once
// The whole analysis of a study, from a table of observations: for every response the regression
// ANOVA, the Taguchi response tables and categorical ANOVA, the optimum; then the weighted-mean
// fits. Plain data in, plain data out; the plan-aware caller builds the input.

#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "ptdoe/stats/regression.hpp"
#include "ptdoe/stats/taguchi.hpp"
#include "ptdoe/stats/weighted_mean.hpp"

namespace ptdoe::stats {

struct AnalysisInput {
  std::string title;
  std::vector<std::string> factor_names;
  std::vector<std::string> factor_units;
  std::vector<std::vector<double>> level_values;  // per factor
  // The array: levels of every column in every row (0-based), the level count of each column,
  // and the column (0-based) of every factor.
  std::vector<std::vector<int>> array_levels;
  std::vector<int> column_levels;
  std::vector<int> factor_columns;
  struct Interaction {
    int first = 0;  // factor indices
    int second = 0;
    std::vector<int> columns;  // 0-based array columns carrying it
  };
  std::vector<Interaction> interactions;
  // Observations: one per trial, with the array row it ran and its factor values.
  std::vector<int> trial;
  std::vector<int> row;           // 0-based array row
  // The replicate (block) of each observation; empty: one block. A replicate's trials share its
  // seed (for the spreading engine its heap), so its offset is a block effect, not error.
  std::vector<int> replicate;
  Eigen::MatrixXd factor_values;  // observations x factors, in the factors' units
  struct Response {
    std::string name;
    std::string unit;
    std::string goal;  // smaller | larger | nominal | none
    std::vector<double> values;  // per observation; NaN = missing
    std::vector<std::string> terms;  // regression model
    // The range the response cannot leave, in its unit (infinite where it has none).
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    // Trials whose value the engine could not measure and reported a stand-in for (a heap's
    // column that stood: 90 deg), or that is derived from one: missing here, said so.
    std::vector<int> stand_in_trials;
  };
  std::vector<Response> responses;
  bool coded = false;
  // The regression ANOVA fits each array row's mean of its replicates instead of every observation:
  // its shares are then those of the factors in the means' variation, the replicates' own scatter
  // (the pure error) reported beside it.
  bool regression_on_row_means = false;
  std::vector<std::string> pool;  // sources pooled into the error of the categorical ANOVA
  struct WeightedMean {
    std::vector<std::string> criteria;  // expressions over response names
    std::vector<std::string> against;   // indicator responses
    double step = 0.05;
    double min_weight = 0.05;
  };
  std::optional<WeightedMean> weighted_mean;
};

struct Optimum {
  bool available = false;
  std::string basis;         // "S/N" or "mean"
  std::vector<int> levels;   // 0-based, per factor; -1 for a factor the observations cannot estimate
  std::vector<double> values;  // NaN where the level is -1
  // Every factor has a level (a point the engine can run).
  bool complete() const;
  double predicted_additive = 0.0;
  std::optional<double> predicted_regression;
  // 95 % intervals: Taguchi's confidence interval of the additive prediction (+- sqrt(F(0.05; 1,
  // error dof) V_e / n_eff), n_eff = rows / (1 + the predicting factors' degrees of freedom), V_e the
  // categorical ANOVA's error of means) and the regression's t-based prediction interval for one run.
  Interval additive_interval;
  Interval regression_interval;
};

// The scatter of replicates about their array row's mean less their replicate's offset (the pure
// error), the offsets (blocks), and the regression's residual beyond both (the lack of fit), in the
// units of single observations. Present where some row holds two or more observations.
struct ReplicateScatter {
  int rows = 0;             // array rows observed
  int min_per_row = 0;      // observations in the least and the most replicated row
  int max_per_row = 0;
  bool regression_on_row_means = false;
  int blocks = 1;           // replicates seen
  AnovaRow between_blocks;  // the replicates' offsets (SS, dof, share), where blocks > 1
  // SS of the observations about a row-plus-replicate model (with one block: about the row means),
  // its dof (observations - rank of that model) and MS
  AnovaRow pure_error;
  double s = 0.0;           // sqrt of the pure error's MS: one observation's scatter
  // s / sqrt(replicates) where every row holds as many; NaN otherwise.
  double standard_error_of_row_mean = std::numeric_limits<double>::quiet_NaN();
  // SS, dof, MS, F against the pure error and p; F and p NaN where untestable (no dof left, or
  // a regression on unequally replicated row means).
  AnovaRow lack_of_fit;
};

struct ResponseAnalysis {
  std::string name;
  std::string unit;
  std::string goal;
  std::vector<double> values;  // per observation
  std::optional<RegressionResult> regression;
  std::optional<ReplicateScatter> replicates;
  std::string equation;  // "absLTD = 23.1 + 143 u_tr ..."
  std::vector<LevelTable> means;
  std::string sn_type;  // smaller | larger | nominal | "" when none
  std::vector<double> sn_by_row;
  std::vector<LevelTable> sn;
  std::optional<CategoricalAnova> anova_means;
  std::optional<CategoricalAnova> anova_sn;
  // Means of the response for each pair of levels of each requested interaction.
  struct InteractionMeans {
    int first = 0;
    int second = 0;
    std::vector<std::vector<double>> means;  // [level of first][level of second]
  };
  std::vector<InteractionMeans> interaction_means;
  Optimum optimum;
  std::vector<std::string> warnings;
  bool skipped = false;  // missing values or a constant response
};

struct WeightedMeanResult {
  std::string against;
  std::vector<std::string> criteria;
  WeightedMeanFit fit;
  std::vector<double> indicator;
  Optimum optimum;  // the levels that minimise the winning weighted mean
};

struct Analysis {
  AnalysisInput input;
  std::vector<ResponseAnalysis> responses;
  std::vector<WeightedMeanResult> weighted_means;
  std::vector<std::string> warnings;

  const ResponseAnalysis* response(const std::string& name) const;
};

Analysis analyse(const AnalysisInput& input);

// The machine-readable form (the shape documented in the README); NaN becomes null.
nlohmann::json to_json(const Analysis& analysis);

// The tables for a terminal.
void print_analysis(std::ostream& out, const Analysis& analysis);

// "u_tr = 0.01 m/s" (no unit shown for a pure number); "u_tr not estimable" for NaN.
std::string with_unit(const std::string& name, double value, const std::string& unit);

// "Regression ANOVA (uncoded predictors)", or "... on the 27 row means of 3 replicates ...".
std::string regression_heading(const ResponseAnalysis& response);

// One paragraph on the replicates: their scatter (pure error), a row mean's standard error and
// the lack-of-fit test; the unit is the response's.
std::string replicate_scatter_text(const ReplicateScatter& scatter, const std::string& unit);

// "y = 1.2 + 3.4 a - 5.6 a*b" with 4 significant digits.
std::string regression_equation(const std::string& response, const RegressionResult& regression);

}  // namespace ptdoe::stats
