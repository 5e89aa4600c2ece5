#pragma once
// Runs a plan's trials on a pool of worker threads, in-process, and commits finished trials to the
// result store in batches.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ptdoe/doe/plan.hpp"
#include "ptdoe/evaluation/evaluator.hpp"
#include "ptdoe/doe/result_store.hpp"

namespace ptdoe::doe {

struct RunOptions {
  int jobs = 0;               // worker threads (the thread backend's; under mpirun the ranks decide); 0 = the number of cores
  bool resume = false;        // continue an existing store
  bool retry_failed = false;  // with resume: run failed trials again
  double commit_interval_s = 0.5;  // how long finished trials may wait for the next commit
  std::ostream* progress = nullptr;  // where the progress line goes (nullptr: nowhere)
  bool progress_in_place = false;    // rewrite one line (a terminal) instead of printing lines
  // Only these trial numbers (a shard's); empty: every trial of the plan.
  std::vector<int> trials;
};

struct RunSummary {
  int total = 0;
  int done = 0;
  int failed = 0;
  int pending = 0;
  int ran = 0;  // trials finished in this call
  bool interrupted = false;
  double wall_time_s = 0.0;
};

// An exclusive lock on DIR/.lock, so that two runs (or a run and a merge) never write one store;
// throws StoreError when another process holds it.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir);
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();

 private:
  int fd_ = -1;
};

// A trial as the evaluator runs it: the plan's parameters for it, its seeds, the engine's cost estimate.
// `output_dir`: where the trial may write files beside the store (the run's directory).
evaluation::Request trial_request(const Plan& plan, const Trial& trial, const std::filesystem::path& output_dir = {});
// The record of a trial from its evaluation: a missing or non-finite response (an engine's or a
// derived one) fails it with the reason.
TrialRecord trial_record(const Plan& plan, const Trial& trial, evaluation::Result result);
// Runs one trial of the plan in this thread: never throws; a throwing engine, a missing or
// non-finite response gives a record with status "failed" and the message.
TrialRecord run_trial(const Plan& plan, const Trial& trial, const std::atomic<bool>& cancel);

// Runs every trial not yet in DIR/results.h5 (all of them for a new store). `stop` is polled;
// when it becomes true the run stops handing out trials, asks running engines to cancel, commits
// what finished and returns with `interrupted` set.
RunSummary run_plan(const Plan& plan, const std::filesystem::path& dir, const RunOptions& options,
                    const std::atomic<bool>& stop);

// Shards for batch schedulers: shard K of N (1-based) holds every N-th trial of the plan in the
// order of the engine's cost estimate, most costly first (ties by trial number), so that the long
// trials are dealt out evenly. Depends on the plan alone.
std::vector<int> shard_trials(const Plan& plan, int shard, int shards);
// The shard (1..N) of every trial, trial 1 first: the cut shard_trials takes its part of.
std::vector<int> shard_assignment(const Plan& plan, int shards);
// "K/N" as (K, N); throws std::invalid_argument with the reason.
std::pair<int, int> parse_shard(const std::string& text);
// "1-9,12" as trial numbers within 1..count, sorted, each once; throws std::invalid_argument.
std::vector<int> parse_trial_list(const std::string& text, int count);
// Where a shard's store lives: DIR/shards/K-of-N (DIR/shards/trials-LIST for a list).
std::filesystem::path shard_directory(const std::filesystem::path& dir, const std::string& name);
// The shard stores of a run directory (DIR/shards/*/results.h5), in name order; none without shards.
std::vector<std::filesystem::path> shard_stores(const std::filesystem::path& dir);

}  // namespace ptdoe::doe
