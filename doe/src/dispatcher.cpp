#include "ptdoe/doe/dispatcher.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <mutex>
#include <thread>

#include <fmt/format.h>

namespace ptdoe::doe {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

// Holds an exclusive lock on DIR/.lock so that two runs never write one store.
class DirectoryLock {
 public:
  explicit DirectoryLock(const fs::path& dir) {
    const fs::path path = dir / ".lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) throw StoreError(fmt::format("cannot create {}", path.string()));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw StoreError(fmt::format("another doe run is writing {}; wait for it or use another -o directory",
                                   dir.string()));
    }
  }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

}  // namespace

TrialRecord run_trial(const Plan& plan, const Trial& trial, const std::atomic<bool>& cancel) {
  TrialRecord record;
  record.trial = trial.number;
  record.row = trial.row;
  record.replicate = trial.replicate;
  record.seed = trial.seed;
  for (std::size_t i = 0; i < plan.factors.size(); ++i) {
    record.factors[plan.factors[i].name] = trial.values[i];
    record.levels[plan.factors[i].name] = trial.levels[i] + 1;
  }
  const auto start = Clock::now();
  try {
    auto simulator = plan.engine->make();
    sim::TrialContext context{trial.number, trial.seed, &cancel, sim::replicate_seed(plan.seed, trial.replicate)};
    sim::TrialOutcome outcome = simulator->run(plan.parameters_for(trial), context);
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
      const auto values = plan.response_values(outcome.responses, trial.values);
      for (const auto& response : plan.responses) {
        const double v = values.at(response.name);
        if (response.derived() && !std::isfinite(v)) {
          problem = fmt::format("derived response '{}' = {} is {}", response.name, response.expression, std::isnan(v) ? "NaN" : "infinite");
          break;
        }
      }
    }
    record.responses = std::move(outcome.responses);
    record.diagnostics = std::move(outcome.diagnostics);
    record.notes = std::move(outcome.notes);
    record.artifacts = std::move(outcome.artifacts);
    record.status = problem.empty() ? "done" : "failed";
    record.message = problem;
  } catch (const sim::Cancelled&) {
    record.status = "cancelled";
    record.message = "interrupted";
  } catch (const std::exception& error) {
    record.status = "failed";
    record.message = error.what();
  } catch (...) {
    record.status = "failed";
    record.message = "the engine threw an unknown exception";
  }
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  record.finished_at = utc_timestamp();
  return record;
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
  const auto existing = store.trials();
  std::vector<Trial> pending;
  for (const auto& trial : plan.trials()) {
    const auto it = existing.find(trial.number);
    if (it == existing.end() || (options.retry_failed && it->second.status != "done")) pending.push_back(trial);
  }

  RunSummary summary;
  summary.total = plan.trial_count();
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

  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores, static_cast<int>(pending.size())));
  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<TrialRecord> finished;
  int workers_running = jobs;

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

  std::vector<std::thread> pool;
  if (!pending.empty()) {
    for (int w = 0; w < jobs; ++w) {
      pool.emplace_back([&] {
        while (!cancel.load()) {
          const std::size_t index = next.fetch_add(1);
          if (index >= pending.size()) break;
          TrialRecord record = run_trial(plan, pending[index], cancel);
          std::lock_guard guard(mutex);
          finished.push_back(std::move(record));
          ready.notify_one();
        }
        std::lock_guard guard(mutex);
        --workers_running;
        ready.notify_one();
      });
    }
  }
  report(pending.empty());
  auto last_report = Clock::now();
  const auto interval = std::chrono::duration<double>(options.commit_interval_s);
  for (bool more = !pending.empty(); more;) {
    std::vector<TrialRecord> batch;
    {
      std::unique_lock guard(mutex);
      ready.wait_for(guard, std::chrono::duration_cast<std::chrono::milliseconds>(interval),
                     [&] { return workers_running == 0 || (stop.load() && !cancel.load()); });
      more = workers_running > 0;
      batch.swap(finished);
    }
    if (stop.load() && !cancel.load()) {
      cancel = true;
      summary.interrupted = true;
    }
    std::erase_if(batch, [](const TrialRecord& r) { return r.status == "cancelled"; });
    store.commit(batch);
    for (const auto& record : batch) {
      ++summary.ran;
      if (record.status == "done") ++summary.done;
      else ++summary.failed;
    }
    if (!batch.empty() && (options.progress_in_place || !more ||
                           Clock::now() - last_report > std::chrono::seconds(1))) {
      report(!more);
      last_report = Clock::now();
    }
  }
  for (auto& worker : pool) worker.join();
  if (stop.load()) summary.interrupted = true;
  summary.pending = summary.total - summary.done - summary.failed;
  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace ptdoe::doe
