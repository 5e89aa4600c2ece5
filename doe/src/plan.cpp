#include "ptdoe/doe/plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "ptdoe/doe/column_assignment.hpp"
#include "ptdoe/stats/expression.hpp"
#include "ptdoe/stats/regression.hpp"
#include "ptdoe/stats/text.hpp"
#include "registry/registry.hpp"

namespace ptdoe::doe {

using sim::Diagnostics;
using sim::Field;
using sim::SourceMark;

const Field& plan_schema() {
  static const Field schema = sim::object_field("plan", {
      sim::string_field("name", "short name of the study; defaults to the file name"),
      sim::string_field("description", "free text kept with the results"),
      sim::string_field("simulator", "registered engine kind that runs a trial (see the list below)").req(),
      sim::string_field("array", "orthogonal array (L4, L8, L9, L12, L16, L16', L18, L25, L27, L32, L36, L64, "
                                 "L64', L81) or auto for the smallest that fits").def(std::string("auto")),
      sim::integer_field("seed", "plan seed; each trial's seed is derived from it and the trial number")
          .at_least(0).at_most(9007199254740992.0).def(1.0),
      sim::integer_field("replicates", "runs of every array row (each with its own seed)").at_least(1).at_most(1000).def(1.0),
      sim::list_field("factors", sim::object_field("factor", {
          sim::string_field("name", "an engine parameter (a numeric key of the scene)").req(),
          sim::string_field("unit", "unit the levels are written in; required for physical quantities"),
          sim::list_field("levels", sim::real_field("level", "a level value"),
                          "level values, strictly increasing or decreasing, as many as the column has").req(),
          sim::integer_field("column", "array column (1-based); omitted: placed automatically").at_least(1).at_most(1000),
      }, "a factor"), "the factors varied by the array").req(),
      sim::list_field("interactions", sim::list_field("pair", sim::string_field("factor", "factor name"), "two factor names"),
                      "two-factor interactions to keep free of confounding, e.g. [[u_tr, f_vib]]"),
      sim::any_field("interaction_columns",
                     "written by doe into stored plans: the array columns each interaction occupies (ignored when read)"),
      sim::list_field("responses", sim::object_field("response", {
          sim::string_field("name", "a response the engine returns").req(),
          sim::string_field("unit", "unit to report it in (defaults to SI; a label for a derived response)"),
          sim::choice_field("goal", {"smaller", "larger", "nominal", "none"}, "which values are better")
              .def(std::string("none")),
          sim::string_field("expr", "makes it a derived response: an expression over the responses listed before "
                                    "it (in their units) and the factors, e.g. abs(LTD)"),
      }, "a response"), "the responses to record; omitted: every response of the engine"),
      sim::object_field("analysis", {
          sim::list_field("terms", sim::string_field("term", "a factor or a product such as u_tr*f_vib"),
                          "regression model terms; default: every factor and every requested interaction"),
          sim::any_field("response_terms", "per-response models: a mapping from response name to its list of terms"),
          sim::boolean_field("coded", "regression on coded predictors (-1..1) instead of the factor values").def(0.0),
          sim::choice_field("replicates", {"observations", "mean"},
                            "what the regression ANOVA fits where rows are replicated: every observation (its error holds "
                            "the replicates' scatter), or each row's mean of its replicates (shares of the means' variation); "
                            "either way the pure error and the lack of fit are reported")
              .def(std::string("observations")),
          sim::list_field("pool", sim::string_field("source", "a factor or interaction (a*b)"),
                          "sources pooled into the error of the Taguchi (categorical) ANOVA"),
          sim::object_field("weighted_mean", {
              sim::list_field("criteria", sim::string_field("criterion", "an expression over responses, e.g. 100 - SCR"),
                              "criteria normalised to 0..1 and weighted").req(),
              sim::list_field("against", sim::string_field("indicator", "a response"), "indicators each weighted mean is fitted against").req(),
              sim::real_field("step", "weight grid step; 1 / step must be whole").above(0.0).at_most(1.0).def(0.05),
              sim::real_field("min_weight", "smallest weight any criterion gets").at_least(0.0).below(1.0).def(0.05),
          }, "the weighted-mean fit of seed 002 section 4"),
          sim::list_field("confirm", sim::any_field("point", "name: and a value for every factor, in its unit"),
                          "extra points `doe confirm` runs besides the predicted optima"),
      }, "how `doe analyze` and `doe report` treat the results"),
      sim::any_field("scene", "engine settings; see the engine's schema below"),
  }, "a DoE plan");
  return schema;
}

std::string text_hash(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", hash);
}

const Factor* Plan::factor(const std::string& wanted) const {
  for (const auto& f : factors) {
    if (f.name == wanted) return &f;
  }
  return nullptr;
}

const Response* Plan::response(const std::string& wanted) const {
  for (const auto& r : responses) {
    if (r.name == wanted) return &r;
  }
  return nullptr;
}

std::map<std::string, double> Plan::response_values(const std::map<std::string, double>& si_responses,
                                                    const std::vector<double>& factor_values) const {
  std::map<std::string, double> out;
  for (const auto& r : responses) {
    if (!r.derived()) {
      const auto it = si_responses.find(r.name);
      out[r.name] = it == si_responses.end() ? std::nan("") : it->second / r.to_si;
      continue;
    }
    out[r.name] = stats::Expression::parse(r.expression).evaluate([&](const std::string& name) {
      if (const auto it = out.find(name); it != out.end()) return it->second;
      for (std::size_t i = 0; i < factors.size(); ++i) {
        if (factors[i].name == name) return factor_values[i];
      }
      return std::nan("");
    });
  }
  return out;
}

std::vector<Trial> Plan::trials() const {
  std::vector<Trial> out;
  const int runs = array->runs();
  for (int replicate = 0; replicate < replicates; ++replicate) {
    for (int row = 0; row < runs; ++row) {
      Trial trial;
      trial.number = replicate * runs + row + 1;
      trial.row = row + 1;
      trial.replicate = replicate + 1;
      for (const auto& f : factors) {
        const int level = array->rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(f.column - 1)];
        trial.levels.push_back(level);
        trial.values.push_back(f.levels[static_cast<std::size_t>(level)]);
      }
      trial.seed = sim::trial_seed(seed, trial.number);
      out.push_back(std::move(trial));
    }
  }
  return out;
}

sim::ParameterSet Plan::parameters_for(const Trial& trial) const {
  sim::ParameterSet parameters = base_parameters;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    parameters.set_number(factors[i].name, trial.values[i] * factors[i].to_si);
  }
  return parameters;
}

namespace {

std::string show_number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

double number_of(const YAML::Node& node) {
  return std::strtod(node.Scalar().c_str(), nullptr);
}

bool is_dimensionless_unit(const std::string& unit) {
  const auto u = sim::find_unit(unit);
  return u && u->dimension == sim::Dimension::Dimensionless;
}

// The most levels a factor may list: no array of the catalogue has a column with more, so a
// longer list is a mistake, refused before any check that looks at every level.
constexpr std::size_t kMostLevels = 100;
// Names and units are labels in tables, plots and file headers: one line of reasonable length.
constexpr std::size_t kLongestLabel = 200;

// A name, unit or title must be one printable line (a newline would break the store's name
// lists, a CSV header or a table); a description may span lines but holds no other control
// characters.
void check_label(const YAML::Node& node, const std::string& path, Diagnostics& d, bool multiline = false) {
  if (!node.IsDefined() || !node.IsScalar()) return;
  const std::string& text = node.Scalar();
  if (!multiline && text.size() > kLongestLabel) {
    d.add(node, path, fmt::format("{} characters; a name or unit has at most {}", text.size(), kLongestLabel));
    return;
  }
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const bool allowed = multiline && (c == '\n' || c == '\t');
    if ((byte < 0x20 || byte == 0x7f) && !allowed) {
      d.add(node, path, fmt::format("holds the control character 0x{:02X}; {}", byte,
                                    multiline ? "only line breaks and tabs are allowed" : "a name or unit is one line of text"));
      return;
    }
  }
}

// The names a plan declares, as written (even those whose entries have errors), so that a later
// section naming them is not blamed for the earlier section's mistake.
struct DeclaredNames {
  std::vector<std::string> factors;
  std::vector<std::string> responses;
};

DeclaredNames declared_names(const YAML::Node& root) {
  DeclaredNames out;
  auto collect = [](const YAML::Node& list, std::vector<std::string>& into) {
    if (!list.IsDefined() || !list.IsSequence()) return;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node name = list[i].IsMap() ? list[i]["name"] : YAML::Node();
      if (name.IsDefined() && name.IsScalar()) into.push_back(name.Scalar());
    }
  };
  collect(root["factors"], out.factors);
  collect(root["responses"], out.responses);
  return out;
}

// Paths with structural errors ("factors[2]", "analysis"), so that the semantic checks skip just
// what they cannot read and still report everything else.
bool has_problem_under(const Diagnostics& d, const std::string& path) {
  return std::any_of(d.items().begin(), d.items().end(), [&](const sim::Diagnostic& item) {
    return item.path == path || item.path.starts_with(path + ".") || item.path.starts_with(path + "[");
  });
}

// Reads factor entries (structure already checked) and checks names, units and levels.
void read_factors(const YAML::Node& node, const sim::EngineInfo& engine, const YAML::Node& scene,
                  Plan& plan, Diagnostics& d, const Diagnostics& structure) {
  const std::vector<std::string> candidates = sim::numeric_parameter_keys(engine.scene);
  if (node.IsSequence() && node.size() == 0) {
    d.add(node, "factors", "a plan needs at least one factor (every trial would be the same)");
    return;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node entry = node[i];
    const std::string path = fmt::format("factors[{}]", i);
    if (has_problem_under(structure, path)) continue;
    if (entry["levels"].size() > kMostLevels) {
      d.add(entry["levels"], path + ".levels",
            fmt::format("{} levels; a factor has at most {} (the arrays offered have at most 5 levels a column)",
                        entry["levels"].size(), kMostLevels));
      continue;
    }
    Factor f;
    f.name = entry["name"].Scalar();
    f.mark = sim::mark_of(entry["name"]);
    if (!names.insert(f.name).second) {
      d.add(entry["name"], path + ".name", fmt::format("factor '{}' is listed twice", f.name));
      continue;
    }
    f.parameter = sim::find_parameter(engine.scene, f.name);
    if (f.parameter == nullptr || !sim::is_numeric(*f.parameter)) {
      std::string message = fmt::format("'{}' is not a numeric parameter of {}", f.name, engine.kind);
      const std::string hint = sim::did_you_mean(f.name, candidates);
      message += hint.empty() ? fmt::format(" (its parameters: {})", fmt::join(candidates, ", ")) : hint;
      d.add(entry["name"], path + ".name", message);
      continue;
    }
    if (scene.IsMap() && scene[f.name].IsDefined()) {
      d.add(scene[f.name], "scene." + f.name,
            fmt::format("'{}' is a factor and also set in the scene; the factor's levels decide it, so "
                        "remove it from the scene", f.name));
    }
    const Field& parameter = *f.parameter;
    // Units: a physical quantity needs one of its dimension; a pure number takes '-', '%' or none.
    const YAML::Node unit_node = entry["unit"];
    if (parameter.type == sim::FieldType::Quantity) {
      const auto allowed = fmt::format("{}", fmt::join(sim::unit_symbols(parameter.dimension), ", "));
      if (!unit_node.IsDefined()) {
        d.add(entry, path + ".unit", fmt::format("factor '{}' is a {} and needs a unit ({})", f.name,
                                                 sim::dimension_name(parameter.dimension), allowed));
        continue;
      }
      const auto unit = sim::find_unit(unit_node.Scalar());
      if (!unit) {
        d.add(unit_node, path + ".unit", fmt::format("unknown unit '{}' ({} units: {})", unit_node.Scalar(),
                                                     sim::dimension_name(parameter.dimension), allowed));
        continue;
      }
      if (unit->dimension != parameter.dimension) {
        d.add(unit_node, path + ".unit",
              fmt::format("'{}' is a {} unit, but {} is a {} ({})", unit_node.Scalar(),
                          sim::dimension_name(unit->dimension), f.name, sim::dimension_name(parameter.dimension),
                          allowed));
        continue;
      }
      f.unit = unit->symbol;
      f.to_si = unit->to_si;
    } else if (unit_node.IsDefined()) {
      if (!is_dimensionless_unit(unit_node.Scalar())) {
        d.add(unit_node, path + ".unit", fmt::format("'{}' is a pure number; its unit can only be -, 1 or %",
                                                     f.name));
        continue;
      }
      f.unit = unit_node.Scalar();
      f.to_si = sim::find_unit(f.unit)->to_si;
    } else {
      f.unit = "-";
    }
    // Levels: at least two, distinct, monotonic, each a possible value of the parameter.
    const YAML::Node levels = entry["levels"];
    bool levels_ok = true;
    for (std::size_t k = 0; k < levels.size(); ++k) f.levels.push_back(number_of(levels[k]));
    if (f.levels.size() < 2) {
      d.add(levels, path + ".levels", "a factor needs at least two levels");
      levels_ok = false;
    }
    {
      std::set<double> seen;
      for (std::size_t k = 0; levels_ok && k < f.levels.size(); ++k) {
        if (!seen.insert(f.levels[k]).second) {
          d.add(levels[k], fmt::format("{}.levels[{}]", path, k),
                fmt::format("duplicate level {} of '{}'", show_number(f.levels[k]), f.name));
          levels_ok = false;
        }
      }
    }
    if (levels_ok && f.levels.size() > 2) {
      const bool increasing = f.levels[1] > f.levels[0];
      for (std::size_t k = 2; k < f.levels.size(); ++k) {
        if ((f.levels[k] > f.levels[k - 1]) != increasing) {
          d.add(levels[k], fmt::format("{}.levels[{}]", path, k),
                fmt::format("levels of '{}' must be strictly {} (monotonic); {} breaks the order", f.name,
                            increasing ? "increasing" : "decreasing", show_number(f.levels[k])));
          levels_ok = false;
          break;
        }
      }
    }
    for (std::size_t k = 0; levels_ok && k < f.levels.size(); ++k) {
      const double si = f.levels[k] * f.to_si;
      const double magnitude = std::abs(f.levels[k]);
      std::string violation = sim::range_violation(parameter, si);
      if (violation.empty() && (magnitude > 1e150 || (magnitude != 0.0 && magnitude < 1e-150))) {
        // The regression's products of such levels overflow or underflow in double precision.
        violation = fmt::format("level {} of '{}' is beyond what the analysis can hold (magnitudes 1e-150 to 1e150); use another unit",
                                show_number(f.levels[k]), f.name);
      }
      if (violation.empty() && parameter.type == sim::FieldType::Integer && std::floor(si) != si) {
        violation = fmt::format("'{}' takes whole numbers, not {}", f.name, show_number(f.levels[k]));
      }
      if (!violation.empty()) {
        d.add(levels[k], fmt::format("{}.levels[{}]", path, k), violation);
        levels_ok = false;
      }
    }
    if (!levels_ok) continue;
    if (entry["column"].IsDefined()) {
      f.column = static_cast<int>(number_of(entry["column"]));
      f.column_given = true;
      f.column_mark = sim::mark_of(entry["column"]);
    }
    plan.factors.push_back(std::move(f));
  }
}

void read_responses(const YAML::Node& node, const sim::EngineInfo& engine, Plan& plan, Diagnostics& d,
                    const Diagnostics& structure) {
  std::vector<std::string> offered;
  for (const auto& r : engine.responses) offered.push_back(r.name);
  if (!node.IsDefined() || node.IsNull()) {
    for (const auto& r : engine.responses) {
      plan.responses.push_back({r.name, sim::si_symbol(r.dimension), 1.0, "none", r.dimension, ""});
    }
    return;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node entry = node[i];
    const std::string path = fmt::format("responses[{}]", i);
    if (has_problem_under(structure, path)) continue;
    const std::size_t before = d.items().size();
    check_label(entry["name"], path + ".name", d);
    check_label(entry["unit"], path + ".unit", d);
    if (d.items().size() != before) continue;
    Response r;
    r.name = entry["name"].Scalar();
    r.goal = entry["goal"].IsDefined() ? entry["goal"].Scalar() : "none";
    if (!names.insert(r.name).second) {
      d.add(entry["name"], path + ".name", fmt::format("response '{}' is listed twice", r.name));
      continue;
    }
    const auto spec = std::find_if(engine.responses.begin(), engine.responses.end(),
                                   [&](const sim::ResponseSpec& s) { return s.name == r.name; });
    if (entry["expr"].IsDefined()) {
      if (spec != engine.responses.end()) {
        d.add(entry["name"], path + ".name", fmt::format("'{}' is a response of {}; a derived response needs another name", r.name, engine.kind));
        continue;
      }
      r.expression = entry["expr"].Scalar();
      r.unit = entry["unit"].IsDefined() ? entry["unit"].Scalar() : "-";
      try {
        const auto expression = stats::Expression::parse(r.expression);
        for (const auto& used : expression.names()) {
          const bool earlier = std::any_of(plan.responses.begin(), plan.responses.end(), [&](const Response& o) { return o.name == used; });
          if (!earlier && plan.factor(used) == nullptr) {
            d.add(entry["expr"], path + ".expr",
                  fmt::format("'{}' in '{}' is neither a response listed before '{}' nor a factor", used, r.expression, r.name));
          }
        }
      } catch (const stats::ExpressionError& error) {
        d.add(entry["expr"], path + ".expr", error.what());
      }
      plan.responses.push_back(std::move(r));
      continue;
    }
    if (spec == engine.responses.end()) {
      std::string message = fmt::format("{} has no response '{}'", engine.kind, r.name);
      const std::string hint = sim::did_you_mean(r.name, offered);
      message += hint.empty() ? fmt::format(" (it returns: {}; a derived response needs expr:)", fmt::join(offered, ", ")) : hint;
      d.add(entry["name"], path + ".name", message);
      continue;
    }
    r.dimension = spec->dimension;
    r.unit = sim::si_symbol(spec->dimension);
    if (entry["unit"].IsDefined()) {
      const auto unit = sim::find_unit(entry["unit"].Scalar());
      if (!unit || unit->dimension != spec->dimension) {
        d.add(entry["unit"], path + ".unit",
              fmt::format("'{}' is not a {} unit ({})", entry["unit"].Scalar(), sim::dimension_name(spec->dimension),
                          fmt::join(sim::unit_symbols(spec->dimension), ", ")));
        continue;
      }
      r.unit = unit->symbol;
      r.to_si = unit->to_si;
    }
    plan.responses.push_back(std::move(r));
  }
}

std::vector<std::string> string_list(const YAML::Node& node) {
  std::vector<std::string> out;
  for (std::size_t i = 0; node.IsDefined() && node.IsSequence() && i < node.size(); ++i) out.push_back(node[i].Scalar());
  return out;
}

// Reads `analysis:` once factors, responses and interactions are known.
// With `combinations`, each confirmation point is also checked as a whole by the engine (which
// needs the resolved scene); without, only what the names and ranges decide.
void read_analysis(const YAML::Node& node, Plan& plan, const DeclaredNames& declared, Diagnostics& d, bool combinations) {
  AnalysisSettings& a = plan.analysis;
  a = AnalysisSettings{};
  const std::vector<std::string>& factor_names = declared.factors;
  std::vector<std::string> response_names = declared.responses;
  if (response_names.empty()) {
    for (const auto& r : plan.responses) response_names.push_back(r.name);
  }
  a.terms.clear();
  for (const auto& f : plan.factors) a.terms.push_back(f.name);
  for (const auto& i : plan.interactions) a.terms.push_back(i.first + "*" + i.second);
  if (!node.IsDefined() || node.IsNull()) return;
  auto check_terms = [&](const YAML::Node& list, const std::string& path) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      try {
        out.push_back(stats::parse_term(list[i].Scalar(), factor_names).name);
      } catch (const std::invalid_argument& error) {
        d.add(list[i], fmt::format("{}[{}]", path, i), error.what());
      }
    }
    return out;
  };
  if (node["terms"].IsDefined()) a.terms = check_terms(node["terms"], "analysis.terms");
  const YAML::Node per = node["response_terms"];
  if (per.IsDefined() && per.IsMap()) {
    for (auto it = per.begin(); it != per.end(); ++it) {
      const std::string name = it->first.Scalar();
      if (std::find(response_names.begin(), response_names.end(), name) == response_names.end()) {
        std::string message = fmt::format("'{}' is not a response of this plan", name);
        message += sim::did_you_mean(name, response_names);
        d.add(it->first, "analysis.response_terms." + name, message);
        continue;
      }
      if (!it->second.IsSequence()) {
        d.add(it->second, "analysis.response_terms." + name, "expected a list of terms");
        continue;
      }
      a.response_terms[name] = check_terms(it->second, "analysis.response_terms." + name);
    }
  }
  if (node["coded"].IsDefined()) a.coded = node["coded"].as<bool>();
  if (node["replicates"].IsDefined()) a.regression_on_row_means = node["replicates"].Scalar() == "mean";
  std::vector<std::string> sources = factor_names;
  for (const auto& i : plan.interactions) sources.push_back(i.first + "*" + i.second);
  a.pool = string_list(node["pool"]);
  for (std::size_t i = 0; i < a.pool.size(); ++i) {
    if (std::find(sources.begin(), sources.end(), a.pool[i]) == sources.end()) {
      d.add(node["pool"][i], fmt::format("analysis.pool[{}]", i),
            fmt::format("'{}' is not a factor or requested interaction (sources: {})", a.pool[i], fmt::join(sources, ", ")));
    }
  }
  const YAML::Node wm = node["weighted_mean"];
  if (wm.IsDefined()) {
    a.weighted_mean = true;
    a.criteria = string_list(wm["criteria"]);
    a.against = string_list(wm["against"]);
    if (wm["step"].IsDefined()) a.step = number_of(wm["step"]);
    if (wm["min_weight"].IsDefined()) a.min_weight = number_of(wm["min_weight"]);
    for (std::size_t i = 0; i < a.criteria.size(); ++i) {
      try {
        const auto criterion = stats::Expression::parse(a.criteria[i]);
        for (const auto& used : criterion.names()) {
          if (std::find(response_names.begin(), response_names.end(), used) == response_names.end()) {
            d.add(wm["criteria"][i], fmt::format("analysis.weighted_mean.criteria[{}]", i),
                  fmt::format("'{}' is not a response of this plan", used));
          }
        }
      } catch (const stats::ExpressionError& error) {
        d.add(wm["criteria"][i], fmt::format("analysis.weighted_mean.criteria[{}]", i), error.what());
      }
    }
    for (std::size_t i = 0; i < a.against.size(); ++i) {
      if (std::find(response_names.begin(), response_names.end(), a.against[i]) == response_names.end()) {
        d.add(wm["against"][i], fmt::format("analysis.weighted_mean.against[{}]", i),
              fmt::format("'{}' is not a response of this plan", a.against[i]));
      }
    }
    const double units = 1.0 / a.step;
    if (std::abs(units - std::round(units)) > 1e-9) d.add(wm["step"], "analysis.weighted_mean.step", "1 / step must be a whole number");
    if (a.min_weight * static_cast<double>(a.criteria.size()) > 1.0 + 1e-12) {
      d.add(wm["min_weight"], "analysis.weighted_mean.min_weight", "the minimum weights of all criteria add up to more than 1");
    }
  }
  const YAML::Node confirm = node["confirm"];
  for (std::size_t i = 0; confirm.IsDefined() && i < confirm.size(); ++i) {
    const YAML::Node point = confirm[i];
    const std::string path = fmt::format("analysis.confirm[{}]", i);
    if (!point.IsMap()) {
      d.add(point, path, "expected a mapping with name: and a value for every factor");
      continue;
    }
    ConfirmationPoint c;
    c.name = point["name"].IsDefined() && point["name"].IsScalar() ? point["name"].Scalar() : fmt::format("point {}", i + 1);
    check_label(point["name"], path + ".name", d);
    for (auto it = point.begin(); it != point.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (key != "name" && std::find(factor_names.begin(), factor_names.end(), key) == factor_names.end()) {
        std::string message = fmt::format("'{}' is not a factor", key);
        message += sim::did_you_mean(key, factor_names);
        d.add(it->first, path + "." + key, message);
      }
    }
    bool complete = true;
    for (const auto& f : plan.factors) {
      const YAML::Node value = point[f.name];
      if (!value.IsDefined()) {
        d.add(point, path, fmt::format("'{}' needs a value for factor '{}' (in {})", c.name, f.name, f.unit));
        complete = false;
        continue;
      }
      const auto number = sim::read_number(sim::real_field(f.name, ""), value);
      if (!number.value) {
        d.add(value, path + "." + f.name, number.error);
        complete = false;
        continue;
      }
      const std::string violation = sim::range_violation(*f.parameter, *number.value * f.to_si);
      if (!violation.empty()) {
        d.add(value, path + "." + f.name, violation);
        complete = false;
      }
      c.values.push_back(*number.value);
    }
    if (complete && combinations && plan.engine->check) {
      sim::ParameterSet parameters = plan.base_parameters;
      for (std::size_t k = 0; k < plan.factors.size(); ++k) parameters.set_number(plan.factors[k].name, c.values[k] * plan.factors[k].to_si);
      try {
        plan.engine->check(parameters);
      } catch (const sim::InvalidParameters& error) {
        d.add(point, path, fmt::format("'{}' is impossible: {}", c.name, error.what()));
        complete = false;
      }
    }
    if (complete) a.confirm.push_back(std::move(c));
  }
}

// Reads `interactions:` against the factor names the plan declares (before any array is known).
void read_interactions(const YAML::Node& pairs, const DeclaredNames& declared, Plan& plan, Diagnostics& d) {
  for (std::size_t i = 0; pairs.IsSequence() && i < pairs.size(); ++i) {
    const YAML::Node pair = pairs[i];
    const std::string path = fmt::format("interactions[{}]", i);
    if (pair.size() != 2) {
      d.add(pair, path, fmt::format("an interaction names two factors, got {}", pair.size()));
      continue;
    }
    bool known = true;
    for (int side = 0; side < 2; ++side) {
      const std::string name = pair[side].Scalar();
      if (std::find(declared.factors.begin(), declared.factors.end(), name) == declared.factors.end()) {
        d.add(pair[side], fmt::format("{}[{}]", path, side),
              fmt::format("'{}' is not a factor of this plan{}", name, sim::did_you_mean(name, declared.factors)));
        known = false;
      }
    }
    if (!known) continue;
    if (pair[0].Scalar() == pair[1].Scalar()) {
      d.add(pair, path, "an interaction needs two different factors");
      continue;
    }
    plan.interactions.push_back({pair[0].Scalar(), pair[1].Scalar(), {}});
  }
}

// The factor indices of the plan's interactions (every name known by now).
std::vector<std::pair<int, int>> interaction_indices(const Plan& plan) {
  std::vector<std::pair<int, int>> out;
  auto index = [&](const std::string& name) {
    for (std::size_t k = 0; k < plan.factors.size(); ++k) {
      if (plan.factors[k].name == name) return static_cast<int>(k);
    }
    return -1;
  };
  for (const auto& i : plan.interactions) out.emplace_back(index(i.first), index(i.second));
  return out;
}

// Checks explicit columns, then places the free factors; records interactions' columns.
void assign(const YAML::Node& root, Plan& plan, Diagnostics& d) {
  const OrthogonalArray& array = *plan.array;
  AssignmentRequest request;
  std::map<int, std::string> used;
  for (const auto& f : plan.factors) {
    request.factor_levels.push_back(static_cast<int>(f.levels.size()));
    request.fixed_columns.push_back(f.column_given ? f.column : 0);
  }
  request.interactions = interaction_indices(plan);
  if (!d.empty()) return;
  // Explicit columns: in range, the right number of levels, not shared.
  for (auto& f : plan.factors) {
    if (!f.column_given) continue;
    const std::string path = fmt::format("factors[{}].column", &f - plan.factors.data());
    if (f.column > array.columns()) {
      d.add(f.column_mark, path, fmt::format("{} has columns 1 to {}; column {} does not exist", array.name,
                                             array.columns(), f.column));
      continue;
    }
    const int column_levels = array.levels[static_cast<std::size_t>(f.column - 1)];
    if (column_levels != static_cast<int>(f.levels.size())) {
      d.add(f.mark, fmt::format("factors[{}].levels", &f - plan.factors.data()),
            fmt::format("'{}' has {} levels but column {} of {} has {}", f.name, f.levels.size(), f.column,
                        array.name, column_levels));
      continue;
    }
    if (auto [it, fresh] = used.emplace(f.column, f.name); !fresh) {
      d.add(f.column_mark, path, fmt::format("column {} already holds '{}'", f.column, it->second));
    }
  }
  if (!d.empty()) return;
  // Explicit columns that collide with the columns of a requested interaction between fixed factors.
  for (std::size_t i = 0; i < request.interactions.size(); ++i) {
    const auto [a, b] = request.interactions[i];
    const Factor& fa = plan.factors[static_cast<std::size_t>(a)];
    const Factor& fb = plan.factors[static_cast<std::size_t>(b)];
    if (!fa.column_given || !fb.column_given) continue;
    const auto cols = array.interaction_columns(fa.column, fb.column);
    if (!cols) break;  // reported by assign_columns below
    for (const auto& f : plan.factors) {
      if (f.column_given && std::find(cols->begin(), cols->end(), f.column) != cols->end()) {
        d.add(f.column_mark, fmt::format("factors[{}].column", &f - plan.factors.data()),
              fmt::format("column {} of {} holds the interaction {} x {} (columns {}); '{}' placed there would "
                          "be confounded with it",
                          f.column, array.name, fa.name, fb.name, fmt::join(*cols, ", "), f.name));
      }
    }
  }
  if (!d.empty()) return;
  std::string why;
  const auto assignment = assign_columns(array, request, why);
  if (!assignment) {
    d.add(sim::mark_of(root["array"].IsDefined() ? root["array"] : root["factors"]), "array", why);
    return;
  }
  for (std::size_t i = 0; i < plan.factors.size(); ++i) plan.factors[i].column = assignment->columns[i];
  for (std::size_t i = 0; i < plan.interactions.size(); ++i) plan.interactions[i].columns = assignment->interactions[i];
}

// For `array: auto`: the smallest array of the catalogue that holds the factors and interactions.
const OrthogonalArray* choose_array(const Plan& plan, std::string& why) {
  AssignmentRequest request;
  for (const auto& f : plan.factors) {
    request.factor_levels.push_back(static_cast<int>(f.levels.size()));
    request.fixed_columns.push_back(f.column_given ? f.column : 0);
  }
  request.interactions = interaction_indices(plan);
  for (const auto& array : catalogue()) {
    bool columns_fit = true;
    for (int c : request.fixed_columns) columns_fit = columns_fit && c <= array.columns();
    std::string reason;
    if (columns_fit && assign_columns(array, request, reason)) return &array;
  }
  why = "no array of the catalogue holds these factors (levels and interactions); arrays offered: " +
        offered_arrays();
  return nullptr;
}

// The resolved plan as YAML: every default filled in, columns assigned. With `trials_only`, just
// what decides the trials and their results (engine, array, seed, factors, scene): the part whose
// hash ties a result store to its plan, so that names, responses and analysis settings may change
// without invalidating finished trials.
std::string resolve_text(const Plan& plan, bool trials_only) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  if (!trials_only) {
    out << YAML::Key << "name" << YAML::Value << plan.name;
    if (!plan.description.empty()) out << YAML::Key << "description" << YAML::Value << plan.description;
  }
  out << YAML::Key << "simulator" << YAML::Value << plan.simulator;
  out << YAML::Key << "array" << YAML::Value << plan.array->name;
  out << YAML::Key << "seed" << YAML::Value << plan.seed;
  out << YAML::Key << "replicates" << YAML::Value << plan.replicates;
  out << YAML::Key << "factors" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : plan.factors) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << f.name << YAML::Key << "unit" << YAML::Value
        << f.unit << YAML::Key << "levels" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double v : f.levels) out << show_number(v);
    out << YAML::EndSeq << YAML::Key << "column" << YAML::Value << f.column << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!trials_only && !plan.interactions.empty()) {
    out << YAML::Key << "interactions" << YAML::Value << YAML::BeginSeq;
    for (const auto& i : plan.interactions) {
      out << YAML::Flow << YAML::BeginSeq << i.first << i.second << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    out << YAML::Key << "interaction_columns" << YAML::Value << YAML::BeginMap;
    for (const auto& i : plan.interactions) {
      out << YAML::Key << (i.first + "*" + i.second) << YAML::Value << YAML::Flow << i.columns;
    }
    out << YAML::EndMap;
  }
  if (!trials_only) {
  out << YAML::Key << "responses" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : plan.responses) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name << YAML::Key << "unit" << YAML::Value
        << r.unit << YAML::Key << "goal" << YAML::Value << r.goal;
    if (r.derived()) out << YAML::Key << "expr" << YAML::Value << r.expression;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  const AnalysisSettings& a = plan.analysis;
  out << YAML::Key << "analysis" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "terms" << YAML::Value << YAML::Flow << a.terms;
  if (!a.response_terms.empty()) {
    out << YAML::Key << "response_terms" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, terms] : a.response_terms) out << YAML::Key << name << YAML::Value << YAML::Flow << terms;
    out << YAML::EndMap;
  }
  out << YAML::Key << "coded" << YAML::Value << a.coded;
  // Written only where set, so that the resolved plan of an earlier study is unchanged.
  if (a.regression_on_row_means) out << YAML::Key << "replicates" << YAML::Value << "mean";
  if (!a.pool.empty()) out << YAML::Key << "pool" << YAML::Value << YAML::Flow << a.pool;
  if (a.weighted_mean) {
    out << YAML::Key << "weighted_mean" << YAML::Value << YAML::BeginMap << YAML::Key << "criteria" << YAML::Value << YAML::Flow
        << a.criteria << YAML::Key << "against" << YAML::Value << YAML::Flow << a.against << YAML::Key << "step" << YAML::Value
        << show_number(a.step) << YAML::Key << "min_weight" << YAML::Value << show_number(a.min_weight) << YAML::EndMap;
  }
  if (!a.confirm.empty()) {
    out << YAML::Key << "confirm" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : a.confirm) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name;
      for (std::size_t i = 0; i < plan.factors.size(); ++i) out << YAML::Key << plan.factors[i].name << YAML::Value << show_number(c.values[i]);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  }
  // The scene as nested mappings again (the parameter set holds dotted keys such as
  // "particles.d_min"), so that the stored plan reads back like the user's.
  YAML::Node scene(YAML::NodeType::Map);
  auto slot = [&scene](const std::string& dotted) {
    std::vector<YAML::Node> path{scene};
    std::size_t begin = 0;
    for (std::size_t dot = dotted.find('.'); dot != std::string::npos; dot = dotted.find('.', begin)) {
      path.push_back(path.back()[dotted.substr(begin, dot - begin)]);
      begin = dot + 1;
    }
    return path.back()[dotted.substr(begin)];
  };
  for (const auto& key : sim::numeric_parameter_keys(plan.engine->scene)) {
    if (plan.factor(key) != nullptr || !plan.base_parameters.has(key)) continue;
    const Field* field = sim::find_parameter(plan.engine->scene, key);
    slot(key) = sim::show_value(*field, plan.base_parameters.number(key));
  }
  for (const auto& [key, text] : plan.base_parameters.texts()) slot(key) = text;
  for (const auto& [key, value] : plan.base_parameters.numbers()) {
    const Field* field = sim::find_parameter(plan.engine->scene, key);
    if (field != nullptr && field->type == sim::FieldType::Boolean) slot(key) = value != 0.0;
  }
  for (const auto& [key, values] : plan.base_parameters.lists()) {
    const Field* field = sim::find_parameter(plan.engine->scene, key);
    if (field == nullptr || values.empty()) continue;
    YAML::Node list = slot(key);
    for (double v : values) list.push_back(sim::show_value(field->item.front(), v));
    list.SetStyle(YAML::EmitterStyle::Flow);
  }
  out << YAML::Key << "scene" << YAML::Value << scene;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

namespace {

Plan parse_plan_checked(const std::string& text, const std::string& file, const std::string& fidelity, int replicates);

}  // namespace

Plan parse_plan(const std::string& text, const std::string& file, const std::string& fidelity, int replicates) {
  return sim::locating_yaml_errors(file, "plan", [&] { return parse_plan_checked(text, file, fidelity, replicates); });
}

namespace {

Plan parse_plan_checked(const std::string& text, const std::string& file, const std::string& fidelity, int replicates) {
  Diagnostics d;
  if (const auto bad = stats::first_invalid_utf8(text)) {
    d.add(SourceMark{bad->line, bad->column}, "", stats::describe_invalid_utf8(text, *bad));
    throw sim::ValidationError(file, d);
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    d.add(SourceMark{error.mark.line + 1, error.mark.column + 1}, "", "not valid YAML: " + error.msg);
    throw sim::ValidationError(file, d);
  }
  if (!root.IsMap()) {
    d.add(root, "", "a plan is a YAML mapping with keys simulator, factors, ...");
    throw sim::ValidationError(file, d);
  }
  // Every independent problem is reported at once: the structure first, then each section that
  // could be read, checked against the names the plan declares.
  sim::check_object(plan_schema(), root, "", d);
  const Diagnostics structure = d;
  const auto sound = [&](const char* key) { return !has_problem_under(structure, key); };
  const DeclaredNames declared = declared_names(root);

  Plan plan;
  plan.file = file;
  plan.source_text = text;
  plan.name = root["name"].IsDefined() && root["name"].IsScalar() ? root["name"].Scalar() : std::filesystem::path(file).stem().string();
  plan.description = root["description"].IsDefined() && root["description"].IsScalar() ? root["description"].Scalar() : "";
  check_label(root["name"], "name", d);
  check_label(root["description"], "description", d, true);
  if (sound("simulator") && root["simulator"].IsDefined()) {
    plan.simulator = root["simulator"].Scalar();
    plan.engine = engines::find(plan.simulator);
    if (plan.engine == nullptr) d.add(root["simulator"], "simulator", engines::unknown_kind(plan.simulator));
  }
  if (sound("seed")) plan.seed = root["seed"].IsDefined() ? static_cast<std::uint64_t>(number_of(root["seed"])) : 1;
  if (sound("replicates")) plan.replicates = root["replicates"].IsDefined() ? static_cast<int>(number_of(root["replicates"])) : 1;
  if (replicates > 0) plan.replicates = replicates;  // the command line's

  if (plan.engine != nullptr) {
    plan.scene = root["scene"].IsDefined() && sound("scene") ? root["scene"] : YAML::Node(YAML::NodeType::Map);
    plan.scene = sim::with_preset(*plan.engine, plan.scene, fidelity, d, "scene");
    if (sound("scene")) sim::check_object(plan.engine->scene, plan.scene, "scene", d);
    if (root["factors"].IsDefined() && root["factors"].IsSequence()) read_factors(root["factors"], *plan.engine, plan.scene, plan, d, structure);
    if (!root["responses"].IsDefined() || root["responses"].IsNull() || root["responses"].IsSequence()) read_responses(root["responses"], *plan.engine, plan, d, structure);
  }
  // The array by name, when one is named (auto needs the factors).
  const std::string array_name = root["array"].IsDefined() && sound("array") ? root["array"].Scalar() : "auto";
  if (array_name != "auto") {
    plan.array = find_array(array_name);
    if (plan.array == nullptr) {
      std::string message = fmt::format("unknown array '{}'", array_name);
      message += sim::did_you_mean(array_name, array_names());
      message += "; arrays offered: " + offered_arrays();
      d.add(root["array"], "array", message);
    }
  }
  if (sound("interactions")) read_interactions(root["interactions"], declared, plan, d);
  if (plan.engine != nullptr && sound("analysis")) read_analysis(root["analysis"], plan, declared, d, false);
  if (!d.empty()) throw sim::ValidationError(file, d);

  plan.base_parameters = sim::resolve_parameters(plan.engine->scene, plan.scene);
  if (array_name == "auto") {
    std::string why;
    plan.array = choose_array(plan, why);
    if (plan.array == nullptr) {
      d.add(root["factors"], "array", why);
      throw sim::ValidationError(file, d);
    }
  }
  // Factors whose level count matches no column of the array.
  std::set<int> column_levels(plan.array->levels.begin(), plan.array->levels.end());
  for (std::size_t i = 0; i < plan.factors.size(); ++i) {
    const auto& f = plan.factors[i];
    if (!column_levels.contains(static_cast<int>(f.levels.size()))) {
      d.add(root["factors"][i]["levels"], fmt::format("factors[{}].levels", i),
            fmt::format("'{}' has {} levels, but the columns of {} have {}", f.name, f.levels.size(),
                        plan.array->name, fmt::join(column_levels, " or ")));
    }
  }
  if (!d.empty()) throw sim::ValidationError(file, d);
  assign(root, plan, d);
  if (!d.empty()) throw sim::ValidationError(file, d);
  // With the interactions' columns known: the default model, and the confirmation points'
  // combinations, which need the resolved scene.
  read_analysis(root["analysis"], plan, declared, d, true);
  if (!d.empty()) throw sim::ValidationError(file, d);

  // Combinations the per-parameter ranges cannot express, trial by trial.
  if (plan.engine->check) {
    int reported = 0;
    for (const auto& trial : plan.trials()) {
      if (trial.replicate > 1) break;
      try {
        plan.engine->check(plan.parameters_for(trial));
      } catch (const sim::InvalidParameters& error) {
        std::vector<std::string> settings;
        for (std::size_t i = 0; i < plan.factors.size(); ++i) {
          settings.push_back(fmt::format("{} = {} {}", plan.factors[i].name, show_number(trial.values[i]),
                                         plan.factors[i].unit));
        }
        d.add(root["factors"], "factors",
              fmt::format("trial {} ({}) is impossible: {}", trial.number, fmt::join(settings, ", "), error.what()));
        if (++reported == 5) break;
      }
    }
    if (!d.empty()) throw sim::ValidationError(file, d);
  }
  plan.resolved_text = resolve_text(plan, false);
  plan.hash = text_hash(resolve_text(plan, true));
  return plan;
}

}  // namespace

Plan load_plan(const std::string& path, const std::string& fidelity, int replicates) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    Diagnostics d;
    d.add(SourceMark{}, "", "cannot read the plan file (does it exist?)");
    throw sim::ValidationError(path, d);
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_plan(buffer.str(), path, fidelity, replicates);
}

}  // namespace ptdoe::doe
