#include "ptdoe/sim/schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace ptdoe::sim {

SourceMark mark_of(const YAML::Node& node) {
  if (!node.IsDefined()) return {};
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return {};
  return {mark.line + 1, mark.column + 1};
}

void Diagnostics::add(SourceMark mark, std::string path, std::string message) {
  items_.push_back({mark, std::move(path), std::move(message)});
}

std::string Diagnostics::format(const std::string& file) const {
  // In the order of the file, so that a long list reads top to bottom; a list of thousands (one
  // per entry of a huge list) is cut, saying how many more there are.
  constexpr std::size_t kShown = 100;
  std::vector<const Diagnostic*> sorted;
  for (const auto& item : items_) sorted.push_back(&item);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    return std::pair(a->mark.line, a->mark.column) < std::pair(b->mark.line, b->mark.column);
  });
  std::string out;
  for (std::size_t k = 0; k < sorted.size() && k < kShown; ++k) {
    const Diagnostic& item = *sorted[k];
    out += file;
    if (item.mark.line > 0) out += fmt::format(":{}:{}", item.mark.line, item.mark.column);
    out += ": ";
    if (!item.path.empty()) out += item.path + ": ";
    out += item.message;
    out += '\n';
  }
  if (sorted.size() > kShown) out += fmt::format("{}: ... and {} more problems\n", file, sorted.size() - kShown);
  if (!out.empty()) out.pop_back();
  return out;
}

ValidationError::ValidationError(const std::string& file, Diagnostics diagnostics)
    : std::runtime_error(diagnostics.format(file)), diagnostics_(std::move(diagnostics)) {}

const Field* Field::member(const std::string& key) const {
  for (const auto& field : fields) {
    if (field.name == key) return &field;
  }
  return nullptr;
}

namespace {

Field make_field(std::string name, FieldType type, std::string doc) {
  Field field;
  field.name = std::move(name);
  field.type = type;
  field.doc = std::move(doc);
  return field;
}

std::string type_name(const Field& field) {
  switch (field.type) {
    case FieldType::Real: return "number";
    case FieldType::Integer: return "integer";
    case FieldType::Boolean: return "boolean";
    case FieldType::String: return "string";
    case FieldType::Choice: return "one of " + fmt::format("{}", fmt::join(field.choices, " | "));
    case FieldType::Quantity: return dimension_name(field.dimension);
    case FieldType::List: return "list";
    case FieldType::Object: return "mapping";
    case FieldType::Any: return "mapping";
  }
  return "?";
}

std::string node_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

std::string trim(std::string text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// A plain number in a scalar, or nothing when the scalar is not entirely a finite number.
std::optional<double> plain_number(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string join_keys(const std::vector<Field>& fields) {
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

void check_value(const Field& field, const YAML::Node& node, const std::string& path,
                 Diagnostics& diagnostics);

void check_list(const Field& field, const YAML::Node& node, const std::string& path,
                Diagnostics& diagnostics) {
  if (!node.IsSequence()) {
    diagnostics.add(node, path, fmt::format("expected a list, got {}", node_kind(node)));
    return;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    check_value(field.item.front(), node[i], fmt::format("{}[{}]", path, i), diagnostics);
  }
}

void check_value(const Field& field, const YAML::Node& node, const std::string& path,
                 Diagnostics& diagnostics) {
  switch (field.type) {
    case FieldType::Object:
      check_object(field, node, path, diagnostics);
      return;
    case FieldType::List:
      check_list(field, node, path, diagnostics);
      return;
    case FieldType::Any:
      if (!node.IsMap() && !node.IsNull()) {
        diagnostics.add(node, path, fmt::format("expected a mapping, got {}", node_kind(node)));
      }
      return;
    default:
      break;
  }
  if (!node.IsScalar()) {
    diagnostics.add(node, path, fmt::format("expected {}, got {}", type_name(field), node_kind(node)));
    return;
  }
  if (field.type == FieldType::String) return;
  if (field.type == FieldType::Boolean) {
    bool value = false;
    if (!YAML::convert<bool>::decode(node, value)) {
      diagnostics.add(node, path, fmt::format("expected true or false, got '{}'", node.Scalar()));
    }
    return;
  }
  if (field.type == FieldType::Choice) {
    const auto& choices = field.choices;
    if (std::find(choices.begin(), choices.end(), node.Scalar()) == choices.end()) {
      std::string message = fmt::format("'{}' is not one of {}", node.Scalar(),
                                        fmt::join(choices, ", "));
      message += did_you_mean(node.Scalar(), choices);
      diagnostics.add(node, path, message);
    }
    return;
  }
  const NumberOrError number = read_number(field, node);
  if (!number.value) {
    diagnostics.add(node, path, number.error);
    return;
  }
  const std::string violation = range_violation(field, *number.value);
  if (!violation.empty()) diagnostics.add(node, path, violation);
}

std::string format_number(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

}  // namespace

Field real_field(std::string name, std::string doc) { return make_field(std::move(name), FieldType::Real, std::move(doc)); }
Field integer_field(std::string name, std::string doc) { return make_field(std::move(name), FieldType::Integer, std::move(doc)); }
Field boolean_field(std::string name, std::string doc) { return make_field(std::move(name), FieldType::Boolean, std::move(doc)); }
Field string_field(std::string name, std::string doc) { return make_field(std::move(name), FieldType::String, std::move(doc)); }
Field choice_field(std::string name, std::vector<std::string> choices, std::string doc) {
  Field field = make_field(std::move(name), FieldType::Choice, std::move(doc));
  field.choices = std::move(choices);
  return field;
}
Field quantity_field(std::string name, Dimension dimension, std::string display_unit, std::string doc) {
  Field field = make_field(std::move(name), FieldType::Quantity, std::move(doc));
  field.dimension = dimension;
  field.display_unit = std::move(display_unit);
  return field;
}
Field list_field(std::string name, Field item, std::string doc) {
  Field field = make_field(std::move(name), FieldType::List, std::move(doc));
  field.item.push_back(std::move(item));
  return field;
}
Field object_field(std::string name, std::vector<Field> fields, std::string doc) {
  Field field = make_field(std::move(name), FieldType::Object, std::move(doc));
  field.fields = std::move(fields);
  return field;
}
Field any_field(std::string name, std::string doc) { return make_field(std::move(name), FieldType::Any, std::move(doc)); }

bool is_numeric(const Field& field) {
  return field.type == FieldType::Real || field.type == FieldType::Integer ||
         field.type == FieldType::Quantity;
}

void check_object(const Field& schema, const YAML::Node& node, const std::string& path,
                  Diagnostics& diagnostics) {
  if (!node.IsMap()) {
    if (node.IsNull() && std::none_of(schema.fields.begin(), schema.fields.end(),
                                      [](const Field& f) { return f.required; })) {
      return;
    }
    diagnostics.add(node, path, fmt::format("expected a mapping, got {}", node_kind(node)));
    return;
  }
  std::vector<std::string> valid;
  for (const auto& field : schema.fields) valid.push_back(field.name);
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) {
      // `? [a, b]: c`, `{{a: 1}: 2}` or an anchored empty key: not a name.
      diagnostics.add(it->first, path, fmt::format("a key must be a plain name, got {}", node_kind(it->first)));
      continue;
    }
    const std::string key = it->first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second) {
      diagnostics.add(it->first, key_path, "duplicate key");
      continue;
    }
    const Field* field = schema.member(key);
    if (field == nullptr) {
      std::string message = fmt::format("unknown key '{}'", key);
      const std::string hint = did_you_mean(key, valid);
      message += hint.empty() ? fmt::format(" (valid keys: {})", join_keys(schema.fields)) : hint;
      diagnostics.add(it->first, key_path, message);
      continue;
    }
    check_value(*field, it->second, key_path, diagnostics);
  }
  // A model's parameter given, at other than its default, while its sibling choice names another
  // model (a resolved plan writes every default, so the default is no mistake).
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const Field* field = schema.member(it->first.Scalar());
    if (field == nullptr || field->only_with_key.empty()) continue;
    if (is_numeric(*field) && field->default_number) {
      const NumberOrError given = read_number(*field, it->second);
      if (!given.value || *given.value == *field->default_number) continue;  // unreadable: reported above
    }
    if (field->default_text && it->second.IsScalar() && it->second.Scalar() == *field->default_text) continue;
    const Field* choice = schema.member(field->only_with_key);
    std::string chosen = choice != nullptr && choice->default_text ? *choice->default_text : "";
    if (const YAML::Node given = node[field->only_with_key]; given && given.IsScalar()) chosen = given.Scalar();
    if (std::find(field->only_with_values.begin(), field->only_with_values.end(), chosen) != field->only_with_values.end()) continue;
    const std::string key_path = path.empty() ? field->name : path + "." + field->name;
    diagnostics.add(it->first, key_path,
                    fmt::format("'{}' belongs to {}: {}, but {} is '{}' here{}", field->name, field->only_with_key,
                                fmt::join(field->only_with_values, " or "), field->only_with_key, chosen,
                                node[field->only_with_key] ? "" : " (its default)"));
  }
  for (const auto& field : schema.fields) {
    if (field.required && !seen.contains(field.name)) {
      diagnostics.add(node, path.empty() ? field.name : path + "." + field.name,
                      fmt::format("missing required key '{}' ({})", field.name, field.doc));
    }
  }
}

NumberOrError read_number(const Field& field, const YAML::Node& node) {
  if (!node.IsScalar()) return {std::nullopt, fmt::format("expected {}, got {}", type_name(field), node_kind(node))};
  const std::string text = node.Scalar();
  if (field.type == FieldType::Quantity) {
    if (auto value = plain_number(text)) return {*value, {}};
    // "<number> <unit>": the number is the longest prefix strtod accepts.
    const std::string t = trim(text);
    char* end = nullptr;
    const double value = std::strtod(t.c_str(), &end);
    const std::string unit_text = trim(std::string(end));
    if (end == t.c_str() || unit_text.empty() || !std::isfinite(value)) {
      return {std::nullopt, fmt::format("expected a {} such as '{}' or a number in {}, got '{}'",
                                        dimension_name(field.dimension),
                                        "1 " + (field.display_unit.empty() ? si_symbol(field.dimension) : field.display_unit),
                                        si_symbol(field.dimension), text)};
    }
    const auto unit = find_unit(unit_text);
    const std::string allowed = fmt::format("{}", fmt::join(unit_symbols(field.dimension), ", "));
    if (!unit) {
      return {std::nullopt, fmt::format("unknown unit '{}' ({} units: {})", unit_text,
                                        dimension_name(field.dimension), allowed)};
    }
    if (unit->dimension != field.dimension) {
      return {std::nullopt, fmt::format("'{}' is a {}, but {} is a {} ({})", unit_text,
                                        dimension_name(unit->dimension), field.name,
                                        dimension_name(field.dimension), allowed)};
    }
    return {value * unit->to_si, {}};
  }
  const auto value = plain_number(text);
  if (!value) return {std::nullopt, fmt::format("expected {}, got '{}'", type_name(field), text)};
  if (field.type == FieldType::Integer && std::floor(*value) != *value) {
    return {std::nullopt, fmt::format("expected an integer, got '{}'", text)};
  }
  return {*value, {}};
}

std::string show_value(const Field& field, double value_si) {
  if (field.type == FieldType::Quantity) {
    const std::string unit = field.display_unit.empty() ? si_symbol(field.dimension) : field.display_unit;
    const auto u = find_unit(unit);
    const double shown = u ? value_si / u->to_si : value_si;
    return format_number(shown) + " " + unit;
  }
  return format_number(value_si);
}

std::string range_violation(const Field& field, double value_si) {
  const bool low = field.min && (field.min_exclusive ? value_si <= *field.min : value_si < *field.min);
  const bool high = field.max && (field.max_exclusive ? value_si >= *field.max : value_si > *field.max);
  if (!low && !high) return {};
  std::string allowed;
  if (field.min && field.max) {
    allowed = fmt::format("{} {} and {} {}", field.min_exclusive ? "above" : "at least",
                          show_value(field, *field.min), field.max_exclusive ? "below" : "at most",
                          show_value(field, *field.max));
  } else if (field.min) {
    allowed = fmt::format("{} {}", field.min_exclusive ? "above" : "at least", show_value(field, *field.min));
  } else {
    allowed = fmt::format("{} {}", field.max_exclusive ? "below" : "at most", show_value(field, *field.max));
  }
  return fmt::format("{} = {} is impossible: it must be {}", field.name, show_value(field, value_si), allowed);
}

bool ParameterSet::has(const std::string& key) const {
  return numbers_.contains(key) || texts_.contains(key);
}

double ParameterSet::number(const std::string& key) const {
  const auto it = numbers_.find(key);
  if (it == numbers_.end()) throw std::out_of_range("no numeric parameter '" + key + "'");
  return it->second;
}

long ParameterSet::integer(const std::string& key) const { return std::lround(number(key)); }

bool ParameterSet::flag(const std::string& key) const { return number(key) != 0.0; }

const std::string& ParameterSet::text(const std::string& key) const {
  const auto it = texts_.find(key);
  if (it == texts_.end()) throw std::out_of_range("no text parameter '" + key + "'");
  return it->second;
}

const std::vector<double>& ParameterSet::list(const std::string& key) const {
  static const std::vector<double> kEmpty;
  const auto it = lists_.find(key);
  return it == lists_.end() ? kEmpty : it->second;
}

namespace {

void resolve_into(const Field& schema, const YAML::Node& node, const std::string& prefix,
                  ParameterSet& out) {
  for (const auto& field : schema.fields) {
    const std::string key = prefix + field.name;
    const YAML::Node value = node.IsDefined() && node.IsMap() ? node[field.name] : YAML::Node();
    if (field.type == FieldType::Object) {
      resolve_into(field, value, key + ".", out);
      continue;
    }
    if (field.type == FieldType::List && is_numeric(field.item.front())) {
      std::vector<double> values;
      if (value.IsDefined() && value.IsSequence()) {
        for (const auto& element : value) {
          if (auto number = read_number(field.item.front(), element).value) values.push_back(*number);
        }
      }
      out.set_list(key, std::move(values));
      continue;
    }
    if (field.type == FieldType::List || field.type == FieldType::Any) continue;
    const bool given = value.IsDefined() && !value.IsNull();
    if (field.type == FieldType::String || field.type == FieldType::Choice) {
      if (given) out.set_text(key, value.Scalar());
      else if (field.default_text) out.set_text(key, *field.default_text);
      continue;
    }
    if (field.type == FieldType::Boolean) {
      bool flag = false;
      if (given && YAML::convert<bool>::decode(value, flag)) out.set_number(key, flag ? 1.0 : 0.0);
      else if (field.default_number) out.set_number(key, *field.default_number);
      continue;
    }
    if (given) {
      if (auto number = read_number(field, value).value) out.set_number(key, *number);
    } else if (field.default_number) {
      out.set_number(key, *field.default_number);
    }
  }
}

const Field* find_in(const Field& schema, const std::string& dotted) {
  const auto dot = dotted.find('.');
  const Field* head = schema.member(dotted.substr(0, dot));
  if (head == nullptr || dot == std::string::npos) return head;
  if (head->type != FieldType::Object) return nullptr;
  return find_in(*head, dotted.substr(dot + 1));
}

void collect_numeric(const Field& schema, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& field : schema.fields) {
    if (field.type == FieldType::Object) collect_numeric(field, prefix + field.name + ".", out);
    else if (is_numeric(field)) out.push_back(prefix + field.name);
  }
}

std::string default_shown(const Field& field) {
  if (field.required) return "<required>";
  if (field.default_text) return *field.default_text;
  if (field.default_number) {
    if (field.type == FieldType::Boolean) return *field.default_number != 0.0 ? "true" : "false";
    if (field.type == FieldType::Quantity) return show_value(field, *field.default_number);
    return format_number(*field.default_number);
  }
  return "";
}

std::string comment_of(const Field& field) {
  std::string comment = type_name(field);
  if (field.type == FieldType::Quantity) {
    comment += fmt::format(" [{}]", fmt::join(unit_symbols(field.dimension), ", "));
  }
  if (field.min || field.max) {
    std::string range;
    if (field.min) range += fmt::format("{} {}", field.min_exclusive ? ">" : ">=", show_value(field, *field.min));
    if (field.min && field.max) range += ", ";
    if (field.max) range += fmt::format("{} {}", field.max_exclusive ? "<" : "<=", show_value(field, *field.max));
    comment += ", " + range;
  }
  if (field.required) comment += ", required";
  if (!field.only_with_key.empty()) comment += fmt::format(", with {}: {}", field.only_with_key, fmt::join(field.only_with_values, " or "));
  if (field.result_neutral) comment += ", results the same for any value";
  return comment + ". " + field.doc;
}

void print_line(std::ostream& out, const std::string& text, const std::string& comment) {
  constexpr std::size_t kCommentColumn = 38;
  out << text;
  if (text.size() < kCommentColumn) out << std::string(kCommentColumn - text.size(), ' ');
  else out << "  ";
  out << "# " << comment << '\n';
}

}  // namespace

ParameterSet resolve_parameters(const Field& schema, const YAML::Node& node) {
  ParameterSet out;
  resolve_into(schema, node, "", out);
  return out;
}

const Field* find_parameter(const Field& schema, const std::string& dotted_key) {
  return find_in(schema, dotted_key);
}

std::vector<std::string> numeric_parameter_keys(const Field& schema) {
  std::vector<std::string> out;
  collect_numeric(schema, "", out);
  return out;
}

void print_schema(std::ostream& out, const Field& schema, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& field : schema.fields) {
    if (field.type == FieldType::Object) {
      print_line(out, pad + field.name + ":", comment_of(field));
      print_schema(out, field, indent + 2);
    } else if (field.type == FieldType::List && field.item.front().type == FieldType::Object) {
      print_line(out, pad + field.name + ":", comment_of(field) + "; each item:");
      std::ostringstream items;
      print_schema(items, field.item.front(), indent + 4);
      std::string text = items.str();
      // Mark the first member of the item as the start of a list element.
      if (text.size() >= static_cast<std::size_t>(indent + 4)) text.replace(static_cast<std::size_t>(indent + 2), 2, "- ");
      out << text;
    } else if (field.type == FieldType::List) {
      print_line(out, pad + field.name + ": [" + type_name(field.item.front()) + ", ...]",
                 comment_of(field) + "; items: " + comment_of(field.item.front()));
    } else if (field.type == FieldType::Any) {
      print_line(out, pad + field.name + ": {}", comment_of(field));
    } else {
      const std::string shown = default_shown(field);
      print_line(out, pad + field.name + ":" + (shown.empty() ? "" : " " + shown), comment_of(field));
    }
  }
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const auto near = nearest_name(word, candidates);
  return near ? fmt::format(" (did you mean '{}'?)", *near) : std::string();
}

std::optional<std::string> nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t above = row[j];
        const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                          std::tolower(static_cast<unsigned char>(b[j - 1]));
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& candidate : candidates) {
    const std::size_t d = distance(word, candidate);
    if (!best || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance <= allowed && best_distance < std::max(word.size(), best->size())) return best;
  return std::nullopt;
}

}  // namespace ptdoe::sim
