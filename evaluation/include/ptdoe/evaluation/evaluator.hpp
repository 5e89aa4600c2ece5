#pragma once
// The one way the commands run engines. A method (a plan's design, confirmation runs, a
// calibration) hands points to an evaluator with map() and collects what has finished with
// synchronize(); the backend decides where a point runs (threads of this process, or MPI ranks).
// An evaluation is a pure function of its request: the engine, its parameters and its seeds, so
// the answer does not depend on the backend, the number of workers or the order of finishing.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::evaluation {

// One point to evaluate.
struct Request {
  std::size_t id = 0;  // the caller's key, returned with the result
  const sim::EngineInfo* engine = nullptr;
  sim::ParameterSet parameters;
  int trial = 1;                  // the context's trial number
  std::uint64_t seed = 0;         // the trial's seed
  std::uint64_t shared_seed = 0;  // shared by the trials of a replicate (0: none)
  double cost = 1.0;              // relative cost estimate: the most costly waiting request runs first
  std::string output_dir;         // the context's output_dir (a run's directory; empty: the current one)
};

struct Result {
  std::size_t id = 0;
  std::string status;  // done | failed | cancelled
  std::string message;
  sim::TrialOutcome outcome;
  double wall_time_s = 0.0;
};

// Runs one request in this thread: never throws. An engine's exception becomes a failed result
// with its message; a cancelled run (the flag set) a cancelled one.
Result evaluate(const Request& request, const std::atomic<bool>& cancel, sim::SharedCache* cache);

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Queues requests (all at once, so that the most costly of them starts first); returns at once.
  virtual void map(std::vector<Request> requests) = 0;
  void map(Request request) {
    std::vector<Request> one;
    one.push_back(std::move(request));
    map(std::move(one));
  }
  // The results finished since the last call, in the order they finished: waits until at least
  // one is there, nothing is outstanding, or `wait` has passed.
  virtual std::vector<Result> synchronize_some(std::chrono::milliseconds wait) = 0;
  // Asks running engines to stop and drops what has not started (their results come back
  // cancelled); a later map() is not run.
  virtual void cancel() = 0;
  // Requests mapped whose results have not been collected yet.
  virtual std::size_t outstanding() const = 0;
  // How many requests run at once.
  virtual int workers() const = 0;

  // Waits for every outstanding request; the results in the order of their ids. While it waits,
  // `stop` (when given) becoming true cancels the rest.
  std::vector<Result> synchronize(const std::atomic<bool>* stop = nullptr);
};

// What a backend returns for a request it did not run because the evaluation was cancelled.
Result cancelled_result(std::size_t id);
// The request a free worker takes next: the most costly waiting, the earliest mapped among equals.
std::deque<Request>::iterator most_costly(std::deque<Request>& waiting);

// The thread backend: `jobs` worker threads in this process (0: one per core), started as requests
// arrive, sharing one cache for the evaluator's life.
std::unique_ptr<Evaluator> make_thread_evaluator(int jobs);

// The number of worker threads `jobs` means here (0: the cores).
int resolve_jobs(int jobs);

// The backend of this process: threads unless another was installed (`doe` under mpirun installs
// the MPI one on rank 0). Every command gets its evaluator here; `jobs` is the thread backend's.
using Backend = std::function<std::unique_ptr<Evaluator>(int jobs)>;
void install_backend(Backend backend);
std::unique_ptr<Evaluator> make_evaluator(int jobs);

}  // namespace ptdoe::evaluation
