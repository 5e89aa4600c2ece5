#pragma once
// A plan: the YAML document that names the engine, the factors and their levels, the array, the
// responses and the scene. Loading validates everything and assigns array columns; a loaded plan
// expands into trials.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ptdoe/doe/orthogonal_array.hpp"
#include "ptdoe/sim/schema.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::doe {

struct Factor {
  std::string name;
  std::string unit;    // unit the levels are written in ("-" for a pure number)
  double to_si = 1.0;  // level_si = level * to_si
  std::vector<double> levels;  // in `unit`
  int column = 0;              // 1-based array column
  bool column_given = false;
  const sim::Field* parameter = nullptr;  // the engine parameter the factor sets
  sim::SourceMark mark;                   // of the factor's entry
  sim::SourceMark column_mark;
};

struct Response {
  std::string name;
  std::string unit;
  double to_si = 1.0;
  std::string goal;  // smaller | larger | nominal | none
  sim::Dimension dimension = sim::Dimension::Dimensionless;
  // A derived response: an expression over earlier responses (in their plan units) and factors,
  // such as "abs(LTD)"; empty for a response the engine returns.
  std::string expression;
  bool derived() const { return !expression.empty(); }
};

// A point at which `doe confirm` runs the engine besides the predicted optima.
struct ConfirmationPoint {
  std::string name;
  std::vector<double> values;  // per factor, in its plan unit
};

struct AnalysisSettings {
  std::vector<std::string> terms;  // default regression model
  std::map<std::string, std::vector<std::string>> response_terms;  // per-response models
  bool coded = false;
  bool regression_on_row_means = false;  // analysis.replicates: mean
  std::vector<std::string> pool;
  bool weighted_mean = false;
  std::vector<std::string> criteria;
  std::vector<std::string> against;
  double step = 0.05;
  double min_weight = 0.05;
  std::vector<ConfirmationPoint> confirm;

  const std::vector<std::string>& terms_for(const std::string& response) const {
    const auto it = response_terms.find(response);
    return it == response_terms.end() ? terms : it->second;
  }
};

struct Interaction {
  std::string first;
  std::string second;
  std::vector<int> columns;  // 1-based columns that carry it
};

struct Trial {
  int number = 0;     // 1-based
  int row = 0;        // 1-based array row
  int replicate = 0;  // 1-based
  std::vector<int> levels;     // 0-based level index of each factor
  std::vector<double> values;  // each factor's value in its plan unit
  std::uint64_t seed = 0;
};

struct Plan {
  std::string file;  // as given, for messages
  std::string name;
  std::string description;
  std::string simulator;
  const sim::EngineInfo* engine = nullptr;
  const OrthogonalArray* array = nullptr;
  std::vector<Factor> factors;
  std::vector<Interaction> interactions;
  std::vector<Response> responses;
  AnalysisSettings analysis;
  YAML::Node scene;
  sim::ParameterSet base_parameters;  // engine defaults overridden by the scene
  std::uint64_t seed = 1;
  int replicates = 1;
  std::string source_text;    // the file as written
  std::string resolved_text;  // the plan with every default filled in (YAML)
  std::string hash;           // of what decides the trials (engine, array, seed, factors, scene)

  int trial_count() const { return array->runs() * replicates; }
  std::vector<Trial> trials() const;
  sim::ParameterSet parameters_for(const Trial& trial) const;
  const Factor* factor(const std::string& name) const;
  const Response* response(const std::string& name) const;
  // Every plan response of a trial in its plan unit: engine responses converted from SI, derived
  // ones evaluated in order. A response the engine did not return is NaN.
  std::map<std::string, double> response_values(const std::map<std::string, double>& si_responses,
                                                const std::vector<double>& factor_values) const;
};

// The declared plan schema (what `doe schema` prints).
const sim::Field& plan_schema();

// Reads and validates a plan file; throws sim::ValidationError naming file, line and key.
// `fidelity`, when not empty, replaces the scene's `fidelity` (for engines with presets);
// `replicates`, when positive, the plan's `replicates`.
Plan load_plan(const std::string& path, const std::string& fidelity = "", int replicates = 0);

// The same from text; `file` is used in messages.
Plan parse_plan(const std::string& text, const std::string& file, const std::string& fidelity = "", int replicates = 0);

// 64-bit FNV-1a of a text, as 16 hex digits (a change detector, not a cryptographic hash).
std::string text_hash(const std::string& text);

}  // namespace ptdoe::doe
