#include "ptdoe/doe/dispatcher.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <numeric>
#include <set>

#include <fmt/format.h>

namespace ptdoe::doe {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

}  // namespace

evaluation::Request trial_request(const Plan& plan, const Trial& trial, const fs::path& output_dir) {
  evaluation::Request request;
  request.id = static_cast<std::size_t>(trial.number);
  request.engine = plan.engine;
  request.parameters = plan.parameters_for(trial);
  request.trial = trial.number;
  request.seed = trial.seed;
  request.shared_seed = sim::replicate_seed(plan.seed, trial.replicate);
  request.cost = plan.engine->cost ? plan.engine->cost(request.parameters) : 1.0;
  request.output_dir = output_dir.empty() ? std::string() : fs::absolute(output_dir).string();
  return request;
}

DirectoryLock::DirectoryLock(const fs::path& dir) {
  const fs::path path = dir / ".lock";
  fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd_ < 0) throw StoreError(fmt::format("cannot create {}", path.string()));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw StoreError(fmt::format("another doe run is writing {}; wait for it or use another -o directory", dir.string()));
  }
}

DirectoryLock::~DirectoryLock() { ::close(fd_); }

TrialRecord trial_record(const Plan& plan, const Trial& trial, evaluation::Result result) {
  TrialRecord record;
  record.trial = trial.number;
  record.row = trial.row;
  record.replicate = trial.replicate;
  record.seed = trial.seed;
  for (std::size_t i = 0; i < plan.factors.size(); ++i) {
    record.factors[plan.factors[i].name] = trial.values[i];
    record.levels[plan.factors[i].name] = trial.levels[i] + 1;
  }
  record.status = result.status;
  record.message = result.message;
  record.wall_time_s = result.wall_time_s;
  record.finished_at = utc_timestamp();
  if (result.status != "done") return record;
  sim::TrialOutcome& outcome = result.outcome;
  std::string problem;
  for (const auto& response : plan.responses) {
    if (response.derived()) continue;
    const auto it = outcome.responses.find(response.name);
    if (it == outcome.responses.end()) {
      problem = fmt::format("the engine returned no value for response '{}'", response.name);
      break;
    }
    if (!std::isfinite(it->second)) {
      problem = fmt::format("response '{}' is {}", response.name, std::isnan(it->second) ? "NaN" : "infinite");
      break;
    }
  }
  if (problem.empty()) {
    // A derived response that is not a number (1/(h - 5) at h = 5, sqrt of a negative) fails
    // the trial as an engine's NaN does, rather than leave a blank cell in a "done" row.
    try {
      const auto values = plan.response_values(outcome.responses, trial.values);
      for (const auto& response : plan.responses) {
        const double v = values.at(response.name);
        if (response.derived() && !std::isfinite(v)) {
          problem = fmt::format("derived response '{}' = {} is {}", response.name, response.expression, std::isnan(v) ? "NaN" : "infinite");
          break;
        }
      }
    } catch (const std::exception& error) {
      problem = error.what();
    }
  }
  record.responses = std::move(outcome.responses);
  record.diagnostics = std::move(outcome.diagnostics);
  record.notes = std::move(outcome.notes);
  record.stand_ins = std::move(outcome.stand_ins);
  record.artifacts = std::move(outcome.artifacts);
  record.status = problem.empty() ? "done" : "failed";
  record.message = problem;
  return record;
}

TrialRecord run_trial(const Plan& plan, const Trial& trial, const std::atomic<bool>& cancel) {
  return trial_record(plan, trial, evaluation::evaluate(trial_request(plan, trial), cancel, nullptr));
}

RunSummary run_plan(const Plan& plan, const fs::path& dir, const RunOptions& options, const std::atomic<bool>& stop) {
  if (!plan.engine->make) {
    throw std::runtime_error(fmt::format("simulator '{}' cannot run: {}", plan.simulator, plan.engine->unavailable_reason));
  }
  const bool had_dir = fs::exists(dir);
  fs::create_directories(dir);
  const bool had_lock = fs::exists(dir / ".lock");
  DirectoryLock lock(dir);
  const fs::path file = dir / ResultStore::kFileName;
  if (!options.resume && fs::exists(file)) {
    throw StoreError(fmt::format("{} already exists; pass --resume to finish that run, or choose another -o "
                                 "directory (nothing was overwritten)", file.string()));
  }
  ResultStore store = [&] {
    if (fs::exists(file)) return ResultStore::open(dir);
    try {
      return ResultStore::create(dir, plan);
    } catch (...) {
      // A run that could not even start leaves nothing behind: not the folder it made, not its lock.
      std::error_code ignored;
      if (!had_dir) fs::remove_all(dir, ignored);
      else if (!had_lock) fs::remove(dir / ".lock", ignored);
      throw;
    }
  }();
  if (store.plan().hash != plan.hash) {
    throw StoreError(fmt::format("{} was made from a different plan (hash {}, this plan {}); resuming would mix "
                                 "results: use another -o directory",
                                 file.string(), store.plan().hash, plan.hash));
  }
  const auto existing_all = store.trials();
  const std::set<int> wanted(options.trials.begin(), options.trials.end());
  auto in_run = [&](int number) { return wanted.empty() || wanted.count(number) > 0; };
  std::map<int, TrialRecord> existing;
  for (const auto& [number, record] : existing_all) {
    if (in_run(number)) existing.emplace(number, record);
  }
  std::vector<Trial> pending;
  for (const auto& trial : plan.trials()) {
    if (!in_run(trial.number)) continue;
    const auto it = existing.find(trial.number);
    if (it == existing.end() || (options.retry_failed && it->second.status != "done")) pending.push_back(trial);
  }

  RunSummary summary;
  summary.total = wanted.empty() ? plan.trial_count() : static_cast<int>(wanted.size());
  for (const auto& [number, record] : existing) {
    if (record.status == "done") ++summary.done;
    else ++summary.failed;
  }
  if (options.retry_failed) {
    for (const auto& trial : pending) {
      const auto it = existing.find(trial.number);
      if (it != existing.end() && it->second.status != "done") --summary.failed;
    }
  }

  std::unique_ptr<evaluation::Evaluator> evaluator =
      evaluation::make_evaluator(std::min<int>(evaluation::resolve_jobs(options.jobs), std::max<int>(1, static_cast<int>(pending.size()))));
  std::map<int, const Trial*> by_number;
  std::vector<evaluation::Request> requests;
  for (const auto& trial : pending) {
    by_number[trial.number] = &trial;
    requests.push_back(trial_request(plan, trial, dir));
  }

  const auto start = Clock::now();
  auto report = [&](bool final_line) {
    if (options.progress == nullptr) return;
    const int completed = summary.done + summary.failed;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const int remaining = summary.total - completed;
    std::string left = "?";
    if (summary.ran > 0) left = clock_text(elapsed / summary.ran * remaining);
    if (remaining == 0) left = clock_text(0);
    const std::string line = fmt::format("[{:>{}}/{}] {:5.1f}%  elapsed {}  left ~{}{}", completed,
                                         std::to_string(summary.total).size(), summary.total,
                                         100.0 * completed / std::max(1, summary.total), clock_text(elapsed), left,
                                         summary.failed ? fmt::format("  ({} failed)", summary.failed) : "");
    if (options.progress_in_place) {
      *options.progress << '\r' << line << "\x1b[K" << (final_line ? "\n" : "") << std::flush;
    } else {
      *options.progress << line << '\n' << std::flush;
    }
  };

  evaluator->map(std::move(requests));
  report(pending.empty());
  auto last_report = Clock::now();
  const auto interval = std::chrono::milliseconds(static_cast<long>(1000.0 * options.commit_interval_s));
  // Finished trials are committed in batches: each batch waits at most the commit interval.
  while (evaluator->outstanding() > 0) {
    std::vector<TrialRecord> batch;
    const auto batch_start = Clock::now();
    while (evaluator->outstanding() > 0 && Clock::now() - batch_start < interval) {
      if (stop.load() && !summary.interrupted) {
        evaluator->cancel();
        summary.interrupted = true;
      }
      for (auto& result : evaluator->synchronize_some(std::chrono::milliseconds(50))) {
        if (result.status == "cancelled") continue;
        const Trial& trial = *by_number.at(static_cast<int>(result.id));
        batch.push_back(trial_record(plan, trial, std::move(result)));
      }
    }
    store.commit(batch);
    for (const auto& record : batch) {
      ++summary.ran;
      if (record.status == "done") ++summary.done;
      else ++summary.failed;
    }
    const bool more = evaluator->outstanding() > 0;
    if (!batch.empty() && (options.progress_in_place || !more ||
                           Clock::now() - last_report > std::chrono::seconds(1))) {
      report(!more);
      last_report = Clock::now();
    }
  }
  if (stop.load()) summary.interrupted = true;
  summary.pending = summary.total - summary.done - summary.failed;
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

std::vector<int> shard_assignment(const Plan& plan, int shards) {
  if (shards < 1) throw std::invalid_argument(fmt::format("a plan cannot be cut into {} shards", shards));
  const auto trials = plan.trials();
  std::vector<double> cost;
  for (const auto& trial : trials) cost.push_back(trial_request(plan, trial).cost);
  std::vector<std::size_t> order(trials.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<int> shard_of(trials.size());
  for (std::size_t i = 0; i < order.size(); ++i) shard_of[order[i]] = static_cast<int>(i % static_cast<std::size_t>(shards)) + 1;
  return shard_of;
}

std::vector<int> shard_trials(const Plan& plan, int shard, int shards) {
  if (shards < 1 || shard < 1 || shard > shards) throw std::invalid_argument(fmt::format("shard {} of {} does not exist", shard, shards));
  const std::vector<int> shard_of = shard_assignment(plan, shards);
  std::vector<int> out;
  for (std::size_t i = 0; i < shard_of.size(); ++i) {
    if (shard_of[i] == shard) out.push_back(static_cast<int>(i) + 1);
  }
  return out;
}

namespace {

int whole_number_in(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::invalid_argument(fmt::format("'{}' in {} is not a whole number", text, what));
  return value;
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw std::invalid_argument(fmt::format("'{}' is not K/N (shard K of N, for instance 2/8)", text));
  const int k = whole_number_in(text.substr(0, slash), "--shard");
  const int n = whole_number_in(text.substr(slash + 1), "--shard");
  if (n < 1 || n > 100000) throw std::invalid_argument(fmt::format("--shard {}: N must be from 1 to 100000", text));
  if (k < 1 || k > n) throw std::invalid_argument(fmt::format("--shard {}: K must be from 1 to N = {}", text, n));
  return {k, n};
}

std::vector<int> parse_trial_list(const std::string& text, int count) {
  std::set<int> numbers;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::erase(item, ' ');
    if (item.empty()) throw std::invalid_argument(fmt::format("--trials '{}': an empty item (write 1-9,12)", text));
    const auto dash = item.find('-', 1);
    const int first = whole_number_in(item.substr(0, dash), "--trials");
    const int last = dash == std::string::npos ? first : whole_number_in(item.substr(dash + 1), "--trials");
    if (first < 1 || last > count || first > last) {
      throw std::invalid_argument(fmt::format("--trials '{}': {} is not a range within the plan's trials 1-{}", text, item, count));
    }
    for (int t = first; t <= last; ++t) numbers.insert(t);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {numbers.begin(), numbers.end()};
}

fs::path shard_directory(const fs::path& dir, const std::string& name) { return dir / "shards" / name; }

std::vector<fs::path> shard_stores(const fs::path& dir) {
  std::vector<fs::path> parts;
  std::error_code ec;
  if (!fs::is_directory(dir / "shards", ec)) return parts;
  for (const auto& entry : fs::directory_iterator(dir / "shards")) {
    if (entry.is_directory() && fs::exists(entry.path() / ResultStore::kFileName)) parts.push_back(entry.path());
  }
  std::sort(parts.begin(), parts.end());
  return parts;
}

}  // namespace ptdoe::doe
