#pragma once
// The answer of an analysis in a few lines per response, for the first screen of a report: which
// factors matter (their share of the variation, their p-value and a verdict in words), the
// optimum with its predicted value, how well the model fits, and warnings where the analysis is
// weak or contradicts itself.

#include <string>
#include <vector>

#include "ptdoe/stats/analysis.hpp"

namespace ptdoe::stats {

// p < 0.05: significant; p < 0.10: weak; above: not distinguishable from noise; NaN (no error
// degrees of freedom): untested.
std::string significance_verdict(double p);

struct FactorEffect {
  std::string name;
  double contribution_pct = 0.0;
  double p = 0.0;  // of its sequential sum of squares (the one its share is); NaN without error degrees of freedom
  std::string verdict;
  Interval contribution_interval;  // 95 %, the residual bootstrap's
};

struct ResponseSummary {
  std::string name, unit, goal;
  std::vector<FactorEffect> dominant;  // regression terms by contribution, those of at least 5 % (the first always)
  std::string optimum;                 // "u_tr = 0.01 m/s, f_vib = 2000 Hz" or "" without a goal
  double predicted = 0.0;              // the regression's prediction at the optimum (the additive model's without one)
  bool has_prediction = false;
  // Its 95 % interval: the regression's prediction interval for one run there, or Taguchi's
  // confidence interval of the additive prediction where that is the prediction.
  Interval interval;
  std::string interval_kind;  // "prediction interval" | "confidence interval (additive)"
  // Beside a regression's prediction: the Taguchi additive model's, with its confidence interval.
  bool has_additive = false;
  double additive_predicted = 0.0;
  Interval additive_interval;
  double r2 = 0.0, r2_adj = 0.0, error_pct = 0.0;
  bool has_regression = false;
  std::vector<std::string> warnings;  // in words
};

// One summary per analysed response (skipped ones left out).
std::vector<ResponseSummary> summarise(const Analysis& analysis);

}  // namespace ptdoe::stats
