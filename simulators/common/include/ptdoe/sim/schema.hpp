#pragma once
// Declared parameters, in the manner of deal.II's ParameterHandler: every key of a plan or a scene
// has a type, a range, a default and a line of documentation. The same declaration validates the
// user's YAML (errors name line, column and key) and prints the documented defaults (`doe schema`).

#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "ptdoe/sim/units.hpp"

namespace ptdoe::sim {

struct SourceMark {
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

SourceMark mark_of(const YAML::Node& node);

struct Diagnostic {
  SourceMark mark;
  std::string path;  // key path such as "factors[2].levels"
  std::string message;
};

// Collects every problem of a document so that the user sees all of them at once.
class Diagnostics {
 public:
  void add(SourceMark mark, std::string path, std::string message);
  void add(const YAML::Node& node, std::string path, std::string message) {
    add(mark_of(node), std::move(path), std::move(message));
  }
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  // One line per problem: "FILE:LINE:COL: PATH: MESSAGE".
  std::string format(const std::string& file) const;

 private:
  std::vector<Diagnostic> items_;
};

// Thrown when a document fails validation; what() lists every diagnostic, one per line.
class ValidationError : public std::runtime_error {
 public:
  ValidationError(const std::string& file, Diagnostics diagnostics);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Runs `read` (a document's checks) and turns a yaml-cpp exception that escaped them, from a
// shape no check foresaw, into a ValidationError at its place in `file`.
template <typename Read>
auto locating_yaml_errors(const std::string& file, const std::string& what, Read&& read) {
  try {
    return read();
  } catch (const YAML::Exception& error) {
    Diagnostics d;
    d.add(SourceMark{error.mark.line + 1, error.mark.column + 1}, "", "cannot read this part of the " + what + ": " + error.msg);
    throw ValidationError(file, d);
  }
}

enum class FieldType { Real, Integer, Boolean, String, Choice, Quantity, List, Object, Any };

struct Field {
  std::string name;
  FieldType type = FieldType::Real;
  std::string doc;
  bool required = false;
  std::optional<double> default_number;  // SI for a quantity
  std::optional<std::string> default_text;
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  Dimension dimension = Dimension::Dimensionless;
  std::string display_unit;  // unit in which `doe schema` shows a quantity's default and range
  std::vector<std::string> choices;
  std::vector<Field> fields;  // members of an object
  std::vector<Field> item;    // the one element type of a list
  // A model's parameter: the key applies only while the sibling choice `only_with_key` has one of
  // `only_with_values`; given with another, it is an error (never silently ignored).
  std::string only_with_key;
  std::vector<std::string> only_with_values;
  // A setting of how a run is done, not of what it gives (threads, where the engine gives the same
  // bits on any count): a calibration's journal leaves it out of a run's key.
  bool result_neutral = false;
  // A key added to a scene after runs were kept under keys of its parameters (the journal): at its
  // default it reproduces the engine as it was without it, so there the journal leaves it out and
  // a run keeps its older key.
  bool keyed_only_off_default = false;

  // Chainable refinements.
  Field& req() { required = true; return *this; }
  Field& def(double value) { default_number = value; return *this; }
  Field& def(std::string text) { default_text = std::move(text); return *this; }
  Field& above(double value) { min = value; min_exclusive = true; return *this; }
  Field& at_least(double value) { min = value; min_exclusive = false; return *this; }
  Field& below(double value) { max = value; max_exclusive = true; return *this; }
  Field& at_most(double value) { max = value; max_exclusive = false; return *this; }
  Field& neutral() { result_neutral = true; return *this; }
  Field& added_later() { keyed_only_off_default = true; return *this; }
  Field& only_with(std::string sibling, std::vector<std::string> values) {
    only_with_key = std::move(sibling);
    only_with_values = std::move(values);
    return *this;
  }

  const Field* member(const std::string& key) const;
};

Field real_field(std::string name, std::string doc);
Field integer_field(std::string name, std::string doc);
Field boolean_field(std::string name, std::string doc);
Field string_field(std::string name, std::string doc);
Field choice_field(std::string name, std::vector<std::string> choices, std::string doc);
// A physical value: a plain number is read in SI units, "12 mm" in the unit written.
Field quantity_field(std::string name, Dimension dimension, std::string display_unit, std::string doc);
Field list_field(std::string name, Field item, std::string doc);
Field object_field(std::string name, std::vector<Field> fields, std::string doc);
Field any_field(std::string name, std::string doc);

bool is_numeric(const Field& field);

// Structural check of `node` against an object field: unknown keys (with the nearest valid key
// suggested), duplicate keys, wrong types, missing required keys and values out of range.
void check_object(const Field& schema, const YAML::Node& node, const std::string& path,
                  Diagnostics& diagnostics);

// The SI value of a numeric YAML scalar for `field`, or an explanation of why it is not one.
struct NumberOrError {
  std::optional<double> value;
  std::string error;
};
NumberOrError read_number(const Field& field, const YAML::Node& node);

// Empty when `value_si` lies in the field's range; otherwise a sentence saying what is allowed.
std::string range_violation(const Field& field, double value_si);

// A value of the field shown in its display unit ("2.5 um", "0.3").
std::string show_value(const Field& field, double value_si);

// Resolved parameters of an engine: declared defaults overridden by the scene and the factors.
// Nested objects are flattened to dotted keys ("material.density"). Numbers are SI.
class ParameterSet {
 public:
  void set_number(const std::string& key, double value_si) { numbers_[key] = value_si; }
  void set_text(const std::string& key, std::string text) { texts_[key] = std::move(text); }
  bool has(const std::string& key) const;
  double number(const std::string& key) const;
  long integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  const std::map<std::string, double>& numbers() const { return numbers_; }
  const std::map<std::string, std::string>& texts() const { return texts_; }
  // Lists of numbers (a tabulated curve); SI; empty when the key was not given.
  void set_list(const std::string& key, std::vector<double> values) { lists_[key] = std::move(values); }
  const std::vector<double>& list(const std::string& key) const;
  const std::map<std::string, std::vector<double>>& lists() const { return lists_; }

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, std::vector<double>> lists_;
};

// Defaults of `schema` overridden by the values in `node` (which check_object has accepted).
ParameterSet resolve_parameters(const Field& schema, const YAML::Node& node);

// Finds a flattened parameter ("material.density") in an object schema.
const Field* find_parameter(const Field& schema, const std::string& dotted_key);

// Every flattened numeric parameter key of an object schema.
std::vector<std::string> numeric_parameter_keys(const Field& schema);

// Prints a documented YAML template of an object schema: each key with its default and a comment
// giving type, unit, range and meaning.
void print_schema(std::ostream& out, const Field& schema, int indent = 0);

// The candidate closest to `word` by edit distance, when close enough to be a likely typo.
std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& candidates);
// " (did you mean 'NAME'?)" for the nearest candidate, or "" when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ptdoe::sim
