#include "run_journal.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "ptdoe/doe/plan.hpp"

namespace ptdoe::doe {

namespace {
// The entry of one line, or an error sentence.
struct Entry {
  std::string key;
  RunJournal::Run run;
  std::string error;
};

Entry read_entry(const std::string& line) {
  Entry entry;
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& error) {
    entry.error = fmt::format("not JSON ({})", error.what());
    return entry;
  }
  if (!json.is_object() || !json.contains("key") || !json["key"].is_string()) {
    entry.error = "no 'key' (a run of doe calibrate has one)";
    return entry;
  }
  if (!json.contains("responses") || !json["responses"].is_object()) {
    entry.error = "no 'responses' object";
    return entry;
  }
  entry.key = json["key"].get<std::string>();
  for (const auto& [name, value] : json["responses"].items()) {
    if (!value.is_number()) {
      entry.error = fmt::format("key 'responses.{}': not a number", name);
      return entry;
    }
    entry.run.responses[name] = value.get<double>();
  }
  if (json.contains("stand_ins")) {
    const nlohmann::json& names = json["stand_ins"];
    const bool listed = names.is_array() && std::all_of(names.begin(), names.end(), [](const nlohmann::json& n) { return n.is_string(); });
    if (!listed) {
      entry.error = "key 'stand_ins': not a list of response names";
      return entry;
    }
    for (const auto& name : names) entry.run.stand_ins.insert(name.get<std::string>());
  }
  if (json.contains("commit") && json["commit"].is_string()) entry.run.commit = json["commit"].get<std::string>();
  return entry;
}
}  // namespace

RunJournal::RunJournal(std::string path) : path_(std::move(path)) {
  std::uintmax_t keep = 0;  // bytes of whole lines
  if (std::filesystem::exists(path_)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path_));
    std::stringstream whole;
    whole << in.rdbuf();
    const std::string text = whole.str();
    std::size_t begin = 0;
    int line_number = 0;
    while (begin < text.size()) {
      ++line_number;
      const std::size_t newline = text.find('\n', begin);
      const bool complete = newline != std::string::npos;
      const std::string line = text.substr(begin, complete ? newline - begin : std::string::npos);
      const std::size_t next = complete ? newline + 1 : text.size();
      if (line.find_first_not_of(" \t\r") == std::string::npos) {
        if (complete) keep = next;
        begin = next;
        continue;
      }
      Entry entry = read_entry(line);
      if (!entry.error.empty()) {
        if (!complete) {  // cut short while it was written: dropped
          ++dropped_;
          break;
        }
        throw std::runtime_error(fmt::format("{}, line {}: {}; not a journal of doe calibrate's runs (move it away or name another file)",
                                             path_, line_number, entry.error));
      }
      if (!complete) {  // whole JSON but no newline: kept, and the newline written before the next run
        runs_[entry.key] = std::move(entry.run);
        keep = text.size();
        break;
      }
      runs_[entry.key] = std::move(entry.run);
      keep = next;
      begin = next;
    }
    if (keep < text.size() && dropped_ > 0) std::filesystem::resize_file(path_, keep);
    const bool needs_newline = keep > 0 && keep == text.size() && text.back() != '\n';
    out_.open(path_, std::ios::app | std::ios::binary);
    if (needs_newline) out_ << '\n';
  } else {
    out_.open(path_, std::ios::app | std::ios::binary);
  }
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot be written", path_));
  out_.flush();
}

std::string RunJournal::key_of(const std::string& kind, const sim::ParameterSet& parameters, std::uint64_t seed, const sim::Field* scene,
                               bool with_neutral) {
  auto decides = [&](const std::string& key) {
    const sim::Field* field = scene != nullptr ? sim::find_parameter(*scene, key) : nullptr;
    return field == nullptr || with_neutral || !field->result_neutral;
  };
  // (a key added later, at the default that reproduces the engine before it: not in the key)
  auto at_old_default = [&](const std::string& key, double value) {
    const sim::Field* field = scene != nullptr ? sim::find_parameter(*scene, key) : nullptr;
    return field != nullptr && field->keyed_only_off_default && field->default_number && *field->default_number == value;
  };
  auto at_old_default_text = [&](const std::string& key, const std::string& value) {
    const sim::Field* field = scene != nullptr ? sim::find_parameter(*scene, key) : nullptr;
    return field != nullptr && field->keyed_only_off_default && field->default_text && *field->default_text == value;
  };
  std::string text = fmt::format("{}\nseed {}\n", kind, seed);
  for (const auto& [key, value] : parameters.numbers()) {
    if (decides(key) && !at_old_default(key, value)) text += fmt::format("{} {:a}\n", key, value);  // hex float: every bit
  }
  for (const auto& [key, value] : parameters.texts()) {
    if (decides(key) && !at_old_default_text(key, value)) text += fmt::format("{} '{}'\n", key, value);
  }
  for (const auto& [key, values] : parameters.lists()) {
    if (!decides(key)) continue;
    text += key;
    for (const double v : values) text += fmt::format(" {:a}", v);
    text += '\n';
  }
  return text_hash(text);
}

const RunJournal::Run* RunJournal::find(const std::string& key) const {
  const auto it = runs_.find(key);
  return it == runs_.end() ? nullptr : &it->second;
}

void RunJournal::append(const std::string& key, nlohmann::json about, const std::map<std::string, double>& responses,
                        const std::set<std::string>& stand_ins) {
  nlohmann::json line = std::move(about);
  line["key"] = key;
  if (!commit_.empty()) line["commit"] = commit_;
  // Finite values only (JSON has no NaN): a run without a requested response is run again.
  std::map<std::string, double> finite;
  for (const auto& [name, value] : responses) {
    if (std::isfinite(value)) finite[name] = value;
  }
  line["responses"] = finite;
  if (!stand_ins.empty()) line["stand_ins"] = stand_ins;
  out_ << line.dump() << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("{}: a run could not be written", path_));
  runs_[key] = {std::move(finite), stand_ins, commit_};
}

}  // namespace ptdoe::doe
