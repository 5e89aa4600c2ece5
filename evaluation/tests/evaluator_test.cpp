// The evaluator against the real closed-form engine: its results are the engine's own, whatever
// the number of workers or the order of finishing; failures and interruptions come back as
// results; the most costly waiting request starts first; the cache builds a value once.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include <fmt/format.h>

#include "ptdoe/evaluation/evaluator.hpp"
#include "ptdoe/evaluation/wire.hpp"
#include "ptdoe/janssen/janssen.hpp"

namespace ptdoe::evaluation {
namespace {

const sim::EngineInfo& janssen() {
  static const sim::EngineInfo info = janssen::engine_info();
  return info;
}

sim::ParameterSet janssen_at(double wall_friction, double height, long slices = 2000) {
  YAML::Node scene = YAML::Load(fmt::format("{{wall_friction: {}, height: {}, method: quadrature, slices: {}}}", wall_friction, height, slices));
  return sim::resolve_parameters(janssen().scene, scene);
}

// `count` requests, ids 0.., of the Janssen engine at `parameters`.
std::vector<Request> janssen_requests(std::size_t count, const sim::ParameterSet& parameters) {
  std::vector<Request> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    out[i].id = i;
    out[i].engine = &janssen();
    out[i].parameters = parameters;
  }
  return out;
}

std::vector<Request> grid_requests() {
  std::vector<Request> out;
  std::size_t id = 0;
  for (const double mu : {0.05, 0.1, 0.15}) {
    for (const double h : {0.005, 0.01, 0.02}) {
      Request r;
      r.id = id++;
      r.engine = &janssen();
      r.parameters = janssen_at(mu, h);
      r.trial = static_cast<int>(r.id) + 1;
      r.seed = 100 + r.id;
      out.push_back(std::move(r));
    }
  }
  return out;
}

// Every result is what the engine gives when called directly, to the bit, in id order, with 1 or 3
// workers.
TEST(ThreadEvaluator, ResultsAreTheEnginesOwnWhateverTheWorkers) {
  for (const int jobs : {1, 3}) {
    auto evaluator = make_thread_evaluator(jobs);
    EXPECT_EQ(evaluator->workers(), jobs);
    evaluator->map(grid_requests());
    const std::vector<Result> results = evaluator->synchronize();
    ASSERT_EQ(results.size(), 9u);
    EXPECT_EQ(evaluator->outstanding(), 0u);
    const auto requests = grid_requests();
    for (std::size_t i = 0; i < results.size(); ++i) {
      EXPECT_EQ(results[i].id, i);
      EXPECT_EQ(results[i].status, "done") << results[i].message;
      std::atomic<bool> never{false};
      sim::TrialContext context;
      context.cancel = &never;
      const auto direct = janssen().make()->run(requests[i].parameters, context);
      EXPECT_EQ(results[i].outcome.responses, direct.responses);
    }
  }
}

// An engine's refusal is a failed result with its words, not an exception out of the evaluator;
// the other requests are unaffected.
TEST(ThreadEvaluator, AnEngineErrorIsAFailedResult) {
  auto evaluator = make_thread_evaluator(2);
  std::vector<Request> requests = janssen_requests(2, janssen_at(0.1, 0.01));
  requests[0].parameters = janssen_at(0.5, 0.01);  // above mu_i / (1 + mu_i) = 0.2: Unckel has no real root
  evaluator->map(std::move(requests));
  const auto results = evaluator->synchronize();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].status, "failed");
  EXPECT_NE(results[0].message.find("no real solution"), std::string::npos) << results[0].message;
  EXPECT_EQ(results[1].status, "done");
}

// With one worker and a batch mapped at once, the requests run most costly first (ties in the
// order mapped): the finishing order says so.
TEST(ThreadEvaluator, MostCostlyWaitingRequestRunsFirst) {
  auto evaluator = make_thread_evaluator(1);
  const std::vector<double> costs = {1.0, 5.0, 2.0, 5.0, 0.5};
  std::vector<Request> requests = janssen_requests(costs.size(), janssen_at(0.1, 0.01));
  for (std::size_t i = 0; i < costs.size(); ++i) requests[i].cost = costs[i];
  evaluator->map(std::move(requests));
  std::vector<std::size_t> order;
  while (evaluator->outstanding() > 0) {
    for (const auto& r : evaluator->synchronize_some(std::chrono::milliseconds(100))) order.push_back(r.id);
  }
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 3, 2, 0, 4}));
}

// A stop while an engine runs (a quadrature of 4e9 slices: minutes) ends it within its polling
// interval; the request that had not started comes back cancelled too, and nothing hangs.
TEST(ThreadEvaluator, StopCancelsRunningAndWaitingRequests) {
  auto evaluator = make_thread_evaluator(1);
  std::vector<Request> requests = janssen_requests(2, janssen_at(0.1, 0.01, 4000000000L));
  evaluator->map(std::move(requests));
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  const auto results = evaluator->synchronize(&stop);
  stopper.join();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].status, "cancelled");
  EXPECT_EQ(results[1].status, "cancelled");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  evaluator->map(grid_requests());  // after a cancel nothing more runs
  for (const auto& r : evaluator->synchronize()) EXPECT_EQ(r.status, "cancelled");
}

// Concurrent requests for one key build the value once and share it; a build that throws leaves
// no entry, so the next request builds again.
TEST(SharedCache, BuildsOnceAndForgetsAFailedBuild) {
  sim::SharedCache cache;
  std::atomic<int> builds{0};
  std::vector<std::shared_ptr<const int>> got(4);
  std::vector<int> reused(4);
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        bool r = false;
        got[t] = cache.get<int>("heap", [&] {
          ++builds;
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          return 42;
        }, r);
        reused[t] = r;
      });
    }
  }
  EXPECT_EQ(builds.load(), 1);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(got[t].get(), got[0].get());
  EXPECT_EQ(reused[0] + reused[1] + reused[2] + reused[3], 3);
  bool r = false;
  EXPECT_THROW(cache.get<int>("bad", [&]() -> int { throw std::runtime_error("no heap"); }, r), std::runtime_error);
  EXPECT_EQ(*cache.get<int>("bad", [] { return 7; }, r), 7);
  EXPECT_FALSE(r);
}

}  // namespace
}  // namespace ptdoe::evaluation

namespace ptdoe::evaluation {
namespace {

// A request and a result survive the bytes between processes bit for bit: doubles that need all 17
// digits, NaN and infinity, texts and lists, an artifact, a note that is not UTF-8.
TEST(Wire, RequestsAndResultsRoundTripExactly) {
  Request request;
  request.id = 17;
  request.engine = &janssen();
  request.parameters = janssen_at(0.1, 0.01);
  request.parameters.set_number("odd", 0.1 + 0.2);
  request.parameters.set_list("curve", {1e-300, -0.0, 3.0000000000000004});
  request.trial = 5;
  request.seed = 18446744073709551557ull;
  request.shared_seed = 3;
  request.cost = 2.5;
  request.output_dir = "/runs/a run";
  const Request back = decode_request(encode_request(request), [](const std::string& kind) {
    return kind == "compaction.janssen" ? &janssen() : nullptr;
  });
  EXPECT_EQ(back.id, 17u);
  EXPECT_EQ(back.engine, &janssen());
  EXPECT_EQ(back.parameters.numbers(), request.parameters.numbers());
  EXPECT_EQ(back.parameters.texts(), request.parameters.texts());
  EXPECT_EQ(back.parameters.lists(), request.parameters.lists());
  EXPECT_EQ(back.seed, request.seed);
  EXPECT_EQ(back.shared_seed, 3u);
  EXPECT_EQ(back.trial, 5);
  EXPECT_EQ(back.output_dir, "/runs/a run");
  EXPECT_THROW(decode_request(encode_request(request), [](const std::string&) { return nullptr; }), std::runtime_error);

  Result result;
  result.id = 4;
  result.status = "done";
  result.wall_time_s = 1.25;
  result.outcome.responses = {{"a", 1.0 / 3.0}, {"nan", std::numeric_limits<double>::quiet_NaN()}, {"inf", -std::numeric_limits<double>::infinity()}};
  result.outcome.diagnostics = {{"steps", 4069550.0}};
  result.outcome.notes = {{"raw", std::string("\xff\xfe bytes")}};
  result.outcome.stand_ins = {"a", "inf"};
  result.outcome.artifacts = {{"height_map", {2, 3}, {0.1, 0.2, 0.3, 0.4, 0.5, 6e-7}, "m", 2e-6, {}, {}},
                              {"table", {1, 2}, {1.0, 2.0}, "m, N", 0.0, {"x", "force"}, {"m", "N"}}};
  const Result r = decode_result(encode_result(result));
  EXPECT_EQ(r.id, 4u);
  EXPECT_EQ(r.status, "done");
  EXPECT_EQ(r.outcome.responses.at("a"), 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(r.outcome.responses.at("nan")));
  EXPECT_EQ(r.outcome.responses.at("inf"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.outcome.diagnostics, result.outcome.diagnostics);
  EXPECT_EQ(r.outcome.notes, result.outcome.notes);
  EXPECT_EQ(r.outcome.stand_ins, result.outcome.stand_ins);
  ASSERT_EQ(r.outcome.artifacts.size(), 2u);
  EXPECT_EQ(r.outcome.artifacts[0].shape, result.outcome.artifacts[0].shape);
  EXPECT_EQ(r.outcome.artifacts[0].values, result.outcome.artifacts[0].values);
  EXPECT_EQ(r.outcome.artifacts[0].unit, "m");
  EXPECT_EQ(r.outcome.artifacts[0].grid_step, 2e-6);
  EXPECT_EQ(r.outcome.artifacts[1].column_names, (std::vector<std::string>{"x", "force"}));
  EXPECT_EQ(r.outcome.artifacts[1].column_units, (std::vector<std::string>{"m", "N"}));
  EXPECT_THROW(decode_result(Bytes{0x01, 0x02}), std::runtime_error);
}

}  // namespace
}  // namespace ptdoe::evaluation
