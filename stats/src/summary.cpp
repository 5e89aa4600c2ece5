#include "ptdoe/stats/summary.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace ptdoe::stats {

std::string significance_verdict(double p) {
  if (!std::isfinite(p)) return "untested (no error degrees of freedom)";
  if (p < 0.05) return "significant";
  if (p < 0.10) return "weak";
  return "not distinguishable from noise";
}

namespace {

// The p-value of a term's sequential sum of squares (the one its contribution is): F = (Seq SS /
// DF) / MSE. With uncoded predictors and interactions the adjusted test of a main effect mixes it
// with its products (u_tr and u_tr*A_vib are nearly collinear), so the share and the adjusted p can
// disagree; the summary's verdict goes with the share. NaN without error degrees of freedom.
double sequential_p(const RegressionResult& g, const AnovaRow& term) {
  if (!(g.error.dof > 0) || !(g.error.adj_ms > 0.0) || term.dof < 1) return NAN;
  return f_upper_tail(term.seq_ss / term.dof / g.error.adj_ms, term.dof, g.error.dof);
}

// A factor's curvature in words: its level means, and how far the middle levels lie from the
// straight line through the end levels (empty for an interaction or a factor with two levels).
std::string curvature(const ResponseAnalysis& r, const std::string& factor) {
  for (const auto& t : r.means) {
    if (t.factor != factor || t.means.size() < 3 || t.level_values.size() != t.means.size()) continue;
    const double x0 = t.level_values.front(), x1 = t.level_values.back(), y0 = t.means.front(), y1 = t.means.back();
    if (!(x1 != x0) || !std::isfinite(y0) || !std::isfinite(y1)) return "";
    double worst = 0.0;
    for (std::size_t l = 1; l + 1 < t.means.size(); ++l) {
      const double departure = t.means[l] - (y0 + (y1 - y0) * (t.level_values[l] - x0) / (x1 - x0));
      if (std::abs(departure) > std::abs(worst)) worst = departure;
    }
    std::vector<std::string> means;
    for (double m : t.means) means.push_back(fmt::format("{:.4g}", m));
    return fmt::format(": its level means are {} {}, the middle {} the line through the ends by {:.3g} {}", fmt::join(means, ", "), r.unit,
                       worst > 0 ? "above" : "below", std::abs(worst), r.unit);
  }
  return "";
}

// Whether the categorical ANOVA (factors as categories) calls a factor significant where the
// regression (a straight line in it) does not, or the other way round: a curved effect, or one
// the line overstates.
void compare_anovas(const ResponseAnalysis& r, ResponseSummary& s) {
  if (!r.regression || !r.anova_means) return;
  for (const auto& term : r.regression->terms) {
    const double p = sequential_p(*r.regression, term);
    for (const auto& row : r.anova_means->rows) {
      if (row.source != term.name || row.pooled || !std::isfinite(row.p) || !std::isfinite(p)) continue;
      // A clear disagreement only: significant at 5 % by one, above 20 % by the other (near 5 %
      // the two tests differ by chance).
      const bool line = p < 0.05, categories = row.p < 0.05;
      if (line == categories || std::max(p, row.p) < 0.2) continue;
      int error_dof = 0;
      for (const auto& e : r.anova_means->rows) {
        if (e.source == "Error") error_dof = e.dof;
      }
      s.warnings.push_back(fmt::format(
          "{}: the regression calls {} {} (p = {:.3g}) but the categorical ANOVA {} (p = {:.3g}, {} error degrees of freedom); the "
          "regression assumes a straight line in each factor, the categorical ANOVA does not, so {}{}",
          r.name, term.name, line ? "significant" : "not significant", p, categories ? "significant" : "not significant", row.p,
          error_dof, categories ? "its effect is probably curved (see its main-effects plot)"
                                : "the line may overstate an effect the levels do not show, or the categorical ANOVA lacks the power to see it",
          curvature(r, term.name)));
    }
  }
}

}  // namespace

std::vector<ResponseSummary> summarise(const Analysis& analysis) {
  std::vector<ResponseSummary> out;
  for (const auto& r : analysis.responses) {
    if (r.skipped) continue;
    ResponseSummary s;
    s.name = r.name;
    s.unit = r.unit;
    s.goal = r.goal;
    if (r.regression) {
      const auto& g = *r.regression;
      s.has_regression = true;
      s.r2 = g.r2;
      s.r2_adj = g.r2_adj;
      s.error_pct = g.error.contribution_pct;
      std::vector<const AnovaRow*> terms;
      for (const auto& t : g.terms) terms.push_back(&t);
      std::stable_sort(terms.begin(), terms.end(), [](const AnovaRow* a, const AnovaRow* b) { return a->contribution_pct > b->contribution_pct; });
      for (const AnovaRow* t : terms) {
        if (!s.dominant.empty() && t->contribution_pct < 5.0) break;
        const double p = sequential_p(g, *t);
        const auto k = static_cast<std::size_t>(t - g.terms.data());
        s.dominant.push_back({t->name, t->contribution_pct, p, significance_verdict(p),
                              k < g.contribution_intervals.size() ? g.contribution_intervals[k] : Interval{}});
      }
      if (g.r2_adj < 0.5) {
        s.warnings.push_back(fmt::format("{}: a weak model: adjusted R² {:.0f} %; its shares and optimum rest on little", r.name, 100.0 * g.r2_adj));
      }
      const double largest_term = terms.empty() ? 0.0 : terms.front()->contribution_pct;
      if (g.error.contribution_pct > largest_term) {
        s.warnings.push_back(fmt::format("{}: the error ({:.0f} % of the variation) is larger than any factor's share (at most {:.0f} %): "
                                         "scatter decides as much as the factors",
                                         r.name, g.error.contribution_pct, largest_term));
      }
      if (!s.dominant.empty() && s.dominant.front().verdict != "significant" && std::isfinite(s.dominant.front().p)) {
        s.warnings.push_back(fmt::format("{}: no factor is significant at 5 % (the largest, {}, has p = {:.3g})", r.name,
                                         s.dominant.front().name, s.dominant.front().p));
      }
    }
    compare_anovas(r, s);
    if (r.optimum.available && r.goal != "none") {
      std::vector<std::string> parts;
      for (std::size_t f = 0; f < analysis.input.factor_names.size() && f < r.optimum.values.size(); ++f) {
        parts.push_back(with_unit(analysis.input.factor_names[f], r.optimum.values[f], analysis.input.factor_units[f]));
      }
      s.optimum = fmt::format("{}", fmt::join(parts, ", "));
      s.has_prediction = true;
      s.predicted = r.optimum.predicted_regression ? *r.optimum.predicted_regression : r.optimum.predicted_additive;
      s.interval = r.optimum.predicted_regression ? r.optimum.regression_interval : r.optimum.additive_interval;
      s.interval_kind = r.optimum.predicted_regression ? "prediction interval" : "confidence interval (additive)";
      if (r.optimum.predicted_regression) {
        s.has_additive = true;
        s.additive_predicted = r.optimum.predicted_additive;
        s.additive_interval = r.optimum.additive_interval;
      }
      // A prediction beyond the range the response cannot leave (the engine's: a fraction's 0..1),
      // a percentage outside 0-100 % or a negative value of a response never negative in the data:
      // flagged, not clamped.
      const auto& bounds = analysis.input.responses[static_cast<std::size_t>(&r - analysis.responses.data())];
      const double lo = *std::min_element(r.values.begin(), r.values.end());
      if (s.predicted < bounds.lower || s.predicted > bounds.upper) {
        s.warnings.push_back(fmt::format("{}: the predicted optimum {:.4g} lies outside the range it cannot leave ({:.4g} to {:.4g}): the "
                                         "model extrapolates",
                                         r.name, s.predicted, bounds.lower, bounds.upper));
      } else if (r.unit == "%" && (s.predicted < 0.0 || s.predicted > 100.0)) {
        s.warnings.push_back(fmt::format("{}: the predicted optimum {:.4g} % lies outside 0-100 %: the model extrapolates", r.name, s.predicted));
      } else if (lo >= 0.0 && s.predicted < 0.0) {
        s.warnings.push_back(fmt::format("{}: the predicted optimum {:.4g} is negative where every trial's value is not: the model extrapolates",
                                         r.name, s.predicted));
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ptdoe::stats
