#include "ptdoe/doe/analysis_input.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

namespace ptdoe::doe {
namespace {

// What the plan fixes: factors, array, interactions, models, settings.
stats::AnalysisInput skeleton(const Plan& plan) {
  stats::AnalysisInput in;
  in.title = plan.name;
  for (const auto& f : plan.factors) {
    in.factor_names.push_back(f.name);
    in.factor_units.push_back(f.unit);
    in.level_values.push_back(f.levels);
    in.factor_columns.push_back(f.column - 1);
  }
  in.array_levels = plan.array->rows;
  in.column_levels = plan.array->levels;
  for (const auto& i : plan.interactions) {
    stats::AnalysisInput::Interaction x;
    for (std::size_t k = 0; k < plan.factors.size(); ++k) {
      if (plan.factors[k].name == i.first) x.first = static_cast<int>(k);
      if (plan.factors[k].name == i.second) x.second = static_cast<int>(k);
    }
    for (int c : i.columns) x.columns.push_back(c - 1);
    in.interactions.push_back(x);
  }
  for (const auto& r : plan.responses) {
    in.responses.push_back({r.name, r.unit, r.goal, {}, plan.analysis.terms_for(r.name)});
    // The engine's range for the response, in the plan's unit (none for a derived response).
    for (const auto& spec : plan.engine->responses) {
      if (r.derived() || spec.name != r.name) continue;
      in.responses.back().lower = spec.lower / r.to_si;
      in.responses.back().upper = spec.upper / r.to_si;
    }
  }
  in.coded = plan.analysis.coded;
  in.regression_on_row_means = plan.analysis.regression_on_row_means;
  in.pool = plan.analysis.pool;
  if (plan.analysis.weighted_mean) {
    in.weighted_mean = stats::AnalysisInput::WeightedMean{plan.analysis.criteria, plan.analysis.against, plan.analysis.step,
                                                          plan.analysis.min_weight};
  }
  return in;
}

void add_observation(stats::AnalysisInput& in, int trial, int row, int replicate, const std::vector<double>& values,
                     const std::map<std::string, double>& responses) {
  in.trial.push_back(trial);
  in.row.push_back(row);
  in.replicate.push_back(replicate);
  const auto n = static_cast<Eigen::Index>(in.trial.size());
  in.factor_values.conservativeResize(n, static_cast<Eigen::Index>(values.size()));
  for (std::size_t f = 0; f < values.size(); ++f) in.factor_values(n - 1, static_cast<Eigen::Index>(f)) = values[f];
  for (auto& r : in.responses) r.values.push_back(responses.at(r.name));
}

}  // namespace

MeasuredResponses measured_responses(const Plan& plan, const TrialRecord& record, const Trial& trial) {
  MeasuredResponses out;
  if (record.stand_ins.empty()) {
    out.values = plan.response_values(record.responses, trial.values);
    return out;
  }
  std::map<std::string, double> measured = record.responses;
  for (const auto& name : record.stand_ins) measured[name] = std::nan("");
  out.values = plan.response_values(measured, trial.values);
  const auto as_reported = plan.response_values(record.responses, trial.values);
  for (const auto& r : plan.responses) {
    if (std::isnan(out.values.at(r.name)) && !std::isnan(as_reported.at(r.name))) out.stand_ins.push_back(r.name);
  }
  return out;
}

Plan stored_plan(const ResultStore& store) {
  return parse_plan(store.plan().resolved_yaml, store.path().string() + ":/plan");
}

stats::AnalysisInput analysis_input(const Plan& plan, const ResultStore& store) {
  stats::AnalysisInput in = skeleton(plan);
  const auto trials = plan.trials();
  for (const auto& [number, record] : store.trials()) {
    const Trial& trial = trials.at(static_cast<std::size_t>(number - 1));
    std::map<std::string, double> values;
    if (record.status == "done") {
      MeasuredResponses measured = measured_responses(plan, record, trial);
      values = std::move(measured.values);
      for (auto& r : in.responses) {
        if (std::find(measured.stand_ins.begin(), measured.stand_ins.end(), r.name) != measured.stand_ins.end()) {
          r.stand_in_trials.push_back(number);
        }
      }
    } else {
      for (const auto& r : plan.responses) values[r.name] = std::nan("");
    }
    add_observation(in, number, trial.row - 1, trial.replicate, trial.values, values);
  }
  return in;
}

stats::AnalysisInput analysis_input(const Plan& plan, const stats::CsvTable& table) {
  stats::AnalysisInput in = skeleton(plan);
  std::vector<int> factor_column;
  for (const auto& f : plan.factors) {
    const int c = table.column(f.name);
    if (c < 0) {
      throw stats::CsvError(fmt::format("{}: no column '{}' for factor {} (columns: {})", table.file, f.name, f.name,
                                        fmt::join(table.header, ", ")));
    }
    factor_column.push_back(c);
  }
  std::map<std::string, int> response_column;
  for (const auto& r : plan.responses) {
    if (r.derived()) continue;
    const int c = table.column(r.name);
    if (c < 0) {
      throw stats::CsvError(fmt::format("{}: no column '{}' for response {} (columns: {})", table.file, r.name, r.name,
                                        fmt::join(table.header, ", ")));
    }
    response_column[r.name] = c;
  }
  const int trial_column = table.column("trial");
  const auto trials = plan.trials();
  // Array rows by the factor levels they hold, to place rows without a trial column.
  std::map<std::vector<int>, std::vector<int>> rows_by_levels;
  for (const auto& t : trials) {
    if (t.replicate == 1) rows_by_levels[t.levels].push_back(t.row);
  }
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::string where = fmt::format("{}:{}", table.file, table.lines[r]);
    std::vector<double> values;
    std::vector<int> levels;
    for (std::size_t f = 0; f < plan.factors.size(); ++f) {
      const double v = table.number(r, factor_column[f]);
      const auto& ls = plan.factors[f].levels;
      int level = -1;
      for (std::size_t l = 0; l < ls.size(); ++l) {
        if (std::abs(v - ls[l]) <= 1e-9 * std::max(1.0, std::abs(ls[l]))) level = static_cast<int>(l);
      }
      if (level < 0) {
        throw stats::CsvError(fmt::format("{}: column {}: {} is not a level of {} ({} {})", where, plan.factors[f].name, v,
                                          plan.factors[f].name, fmt::join(ls, ", "), plan.factors[f].unit));
      }
      values.push_back(ls[static_cast<std::size_t>(level)]);
      levels.push_back(level);
    }
    int trial_number = 0;
    int row = 0;
    if (trial_column >= 0) {
      const double given = table.number(r, trial_column);
      if (!(given >= 1 && given <= plan.trial_count()) || given != std::floor(given)) {
        throw stats::CsvError(fmt::format("{}: column trial: {} is not a trial of the plan (1 to {})", where, given, plan.trial_count()));
      }
      trial_number = static_cast<int>(given);
      const Trial& t = trials[static_cast<std::size_t>(trial_number - 1)];
      if (t.levels != levels) {
        throw stats::CsvError(fmt::format("{}: the factor values are not those of trial {} of the plan", where, trial_number));
      }
      row = t.row;
    } else {
      const auto& candidates = rows_by_levels[levels];
      if (candidates.size() != 1) {
        throw stats::CsvError(fmt::format("{}: {} array rows hold these factor levels; add a 'trial' column", where,
                                          candidates.size()));
      }
      row = candidates.front();
      trial_number = row;
    }
    std::map<std::string, double> si;
    for (const auto& [name, c] : response_column) {
      // Missing cells are allowed (the analysis reports them); anything else must be a number.
      si[name] = table.empty_cell(r, c) ? std::nan("") : table.number(r, c) * plan.response(name)->to_si;
    }
    add_observation(in, trial_number, row - 1, trials[static_cast<std::size_t>(trial_number - 1)].replicate, values,
                    plan.response_values(si, values));
  }
  if (table.rows.empty()) throw stats::CsvError(table.file + ": no data rows");
  return in;
}

}  // namespace ptdoe::doe
