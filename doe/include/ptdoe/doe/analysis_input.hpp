#pragma once
// Turns a plan and its results (a result store, or a CSV table of measured or foreign data) into
// the plain table the statistics module analyses.

#include <map>
#include <string>
#include <vector>

#include "ptdoe/doe/plan.hpp"
#include "ptdoe/doe/result_store.hpp"
#include "ptdoe/stats/analysis.hpp"
#include "ptdoe/stats/csv.hpp"

namespace ptdoe::doe {

// The plan a store was made from (its resolved YAML, checked again).
Plan stored_plan(const ResultStore& store);

// A done trial's responses in the plan's units, derived ones computed, where a response whose
// engine value is a stand-in (TrialRecord::stand_ins), or one derived from such a value, is NaN:
// not a measurement. `stand_ins` names those plan responses, in the plan's order.
struct MeasuredResponses {
  std::map<std::string, double> values;
  std::vector<std::string> stand_ins;
};
MeasuredResponses measured_responses(const Plan& plan, const TrialRecord& record, const Trial& trial);

// Every recorded trial; failed ones give missing values, and stand-ins too (the analysis
// reports both, naming the stand-ins' trials).
stats::AnalysisInput analysis_input(const Plan& plan, const ResultStore& store);

// One CSV row per trial with a column per factor (the plan's names and units) and per engine
// response; a `trial` column, when present, ties each row to the plan's trial, otherwise the
// factor levels find the array row. Derived responses are computed from their expressions.
// Throws stats::CsvError naming file, line and column for a value that is missing, not a
// number, or not a level of the plan.
stats::AnalysisInput analysis_input(const Plan& plan, const stats::CsvTable& table);

}  // namespace ptdoe::doe
