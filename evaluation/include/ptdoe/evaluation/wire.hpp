#pragma once
// Requests and results as bytes, for backends whose workers live in other processes (MPI ranks).
// CBOR (RFC 8949) through nlohmann::json: every double travels as its own bits (NaN and infinities
// included), so a result decoded on the manager is the one the worker computed.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ptdoe/evaluation/evaluator.hpp"

namespace ptdoe::evaluation {

using Bytes = std::vector<std::uint8_t>;
// Finds an engine by its kind (the registry's find); nullptr when unknown.
using EngineLookup = std::function<const sim::EngineInfo*(const std::string&)>;

Bytes encode_request(const Request& request);
// Throws std::runtime_error for bytes that are not a request, or an engine `find` does not know.
Request decode_request(const Bytes& bytes, const EngineLookup& find);

Bytes encode_result(const Result& result);
Result decode_result(const Bytes& bytes);

}  // namespace ptdoe::evaluation
