#include "ptdoe/evaluation/wire.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ptdoe::evaluation {
using nlohmann::json;

Bytes encode_request(const Request& request) {
  const json j = {{"id", request.id},
                  {"engine", request.engine != nullptr ? request.engine->kind : std::string()},
                  {"numbers", request.parameters.numbers()},
                  {"texts", request.parameters.texts()},
                  {"lists", request.parameters.lists()},
                  {"trial", request.trial},
                  {"seed", request.seed},
                  {"shared_seed", request.shared_seed},
                  {"cost", request.cost},
                  {"output_dir", request.output_dir}};
  return json::to_cbor(j);
}

Request decode_request(const Bytes& bytes, const EngineLookup& find) {
  try {
    const json j = json::from_cbor(bytes);
    Request request;
    request.id = j.at("id").get<std::size_t>();
    const auto kind = j.at("engine").get<std::string>();
    request.engine = find(kind);
    if (request.engine == nullptr) throw std::runtime_error("unknown engine '" + kind + "'");
    for (const auto& [key, value] : j.at("numbers").items()) request.parameters.set_number(key, value.get<double>());
    for (const auto& [key, value] : j.at("texts").items()) request.parameters.set_text(key, value.get<std::string>());
    for (const auto& [key, value] : j.at("lists").items()) request.parameters.set_list(key, value.get<std::vector<double>>());
    request.trial = j.at("trial").get<int>();
    request.seed = j.at("seed").get<std::uint64_t>();
    request.shared_seed = j.at("shared_seed").get<std::uint64_t>();
    request.cost = j.at("cost").get<double>();
    request.output_dir = j.at("output_dir").get<std::string>();
    return request;
  } catch (const json::exception& error) {
    throw std::runtime_error(std::string("not an evaluation request: ") + error.what());
  }
}

Bytes encode_result(const Result& result) {
  json artifacts = json::array();
  for (const auto& a : result.outcome.artifacts) {
    artifacts.push_back({{"name", a.name}, {"shape", a.shape}, {"values", a.values}, {"unit", a.unit}, {"grid_step", a.grid_step},
                         {"column_names", a.column_names}, {"column_units", a.column_units}});
  }
  const json j = {{"id", result.id},
                  {"status", result.status},
                  {"message", result.message},
                  {"wall_time_s", result.wall_time_s},
                  {"responses", result.outcome.responses},
                  {"diagnostics", result.outcome.diagnostics},
                  {"notes", result.outcome.notes},
                  {"stand_ins", result.outcome.stand_ins},
                  {"artifacts", artifacts}};
  return json::to_cbor(j);
}

Result decode_result(const Bytes& bytes) {
  try {
    const json j = json::from_cbor(bytes);
    Result result;
    result.id = j.at("id").get<std::size_t>();
    result.status = j.at("status").get<std::string>();
    result.message = j.at("message").get<std::string>();
    result.wall_time_s = j.at("wall_time_s").get<double>();
    result.outcome.responses = j.at("responses").get<std::map<std::string, double>>();
    result.outcome.diagnostics = j.at("diagnostics").get<std::map<std::string, double>>();
    result.outcome.notes = j.at("notes").get<std::map<std::string, std::string>>();
    result.outcome.stand_ins = j.at("stand_ins").get<std::set<std::string>>();
    for (const auto& a : j.at("artifacts")) {
      result.outcome.artifacts.push_back(
          {a.at("name").get<std::string>(), a.at("shape").get<std::vector<std::size_t>>(), a.at("values").get<std::vector<double>>(),
           a.at("unit").get<std::string>(), a.at("grid_step").get<double>(), a.at("column_names").get<std::vector<std::string>>(),
           a.at("column_units").get<std::vector<std::string>>()});
    }
    return result;
  } catch (const json::exception& error) {
    throw std::runtime_error(std::string("not an evaluation result: ") + error.what());
  }
}

}  // namespace ptdoe::evaluation
