#include "ptdoe/evaluation/evaluator.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace ptdoe::evaluation {
using Clock = std::chrono::steady_clock;

Result evaluate(const Request& request, const std::atomic<bool>& cancel, sim::SharedCache* cache) {
  Result result;
  result.id = request.id;
  const auto start = Clock::now();
  try {
    if (request.engine == nullptr || !request.engine->make) throw std::runtime_error("no runnable engine for this request");
    if (cancel.load()) throw sim::Cancelled();
    sim::TrialContext context;
    context.trial = request.trial;
    context.seed = request.seed;
    context.cancel = &cancel;
    context.shared_seed = request.shared_seed;
    context.output_dir = request.output_dir;
    context.cache = cache;
    result.outcome = request.engine->make()->run(request.parameters, context);
    result.status = "done";
  } catch (const sim::Cancelled&) {
    result.status = "cancelled";
    result.message = "interrupted";
  } catch (const std::bad_alloc&) {
    result.status = "failed";
    result.message = "out of memory";
  } catch (const std::exception& error) {
    result.status = "failed";
    result.message = error.what();
  } catch (...) {
    result.status = "failed";
    result.message = "the engine threw an unknown exception";
  }
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

std::vector<Result> Evaluator::synchronize(const std::atomic<bool>* stop) {
  std::vector<Result> all;
  while (outstanding() > 0) {
    if (stop != nullptr && stop->load()) cancel();
    auto some = synchronize_some(std::chrono::milliseconds(100));
    std::move(some.begin(), some.end(), std::back_inserter(all));
  }
  std::sort(all.begin(), all.end(), [](const Result& a, const Result& b) { return a.id < b.id; });
  return all;
}

Result cancelled_result(std::size_t id) {
  Result r;
  r.id = id;
  r.status = "cancelled";
  r.message = "interrupted";
  return r;
}

std::deque<Request>::iterator most_costly(std::deque<Request>& waiting) {
  return std::max_element(waiting.begin(), waiting.end(), [](const Request& a, const Request& b) { return a.cost < b.cost; });
}

int resolve_jobs(int jobs) { return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

namespace {

class ThreadEvaluator final : public Evaluator {
 public:
  explicit ThreadEvaluator(int jobs) : jobs_(resolve_jobs(jobs)) {}
  ~ThreadEvaluator() override {
    cancel();
    for (auto& worker : pool_) worker.join();
  }

  void map(std::vector<Request> requests) override {
    std::lock_guard lock(mutex_);
    outstanding_ += requests.size();
    for (auto& request : requests) {
      if (cancel_.load()) {
        finished_.push_back(cancelled_result(request.id));
        ready_.notify_all();
        continue;
      }
      waiting_.push_back(std::move(request));
      // A new worker while fewer than `jobs` run and more requests wait than workers are idle.
      if (static_cast<int>(pool_.size()) < jobs_ && waiting_.size() > static_cast<std::size_t>(idle_)) pool_.emplace_back([this] { work(); });
      work_.notify_one();
    }
  }

  std::vector<Result> synchronize_some(std::chrono::milliseconds wait) override {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, wait, [&] { return !finished_.empty() || outstanding_ == 0; });
    std::vector<Result> out(std::make_move_iterator(finished_.begin()), std::make_move_iterator(finished_.end()));
    finished_.clear();
    outstanding_ -= out.size();
    return out;
  }

  void cancel() override {
    std::lock_guard lock(mutex_);
    cancel_ = true;
    for (const auto& request : waiting_) finished_.push_back(cancelled_result(request.id));
    waiting_.clear();
    work_.notify_all();
    ready_.notify_all();
  }

  std::size_t outstanding() const override {
    std::lock_guard lock(mutex_);
    return outstanding_;
  }

  int workers() const override { return jobs_; }

 private:
  void work() {
    std::unique_lock lock(mutex_);
    while (true) {
      ++idle_;
      work_.wait(lock, [&] { return cancel_.load() || !waiting_.empty(); });
      --idle_;
      if (waiting_.empty()) return;  // cancelled
      // The most costly waiting request first (the earliest among equals): long trials do not
      // start last and leave the other workers idle at the end.
      const auto next = most_costly(waiting_);
      Request request = std::move(*next);
      waiting_.erase(next);
      lock.unlock();
      Result result = evaluate(request, cancel_, &cache_);
      lock.lock();
      finished_.push_back(std::move(result));
      ready_.notify_all();
    }
  }

  const int jobs_;
  mutable std::mutex mutex_;
  std::condition_variable work_, ready_;
  std::deque<Request> waiting_;
  std::vector<Result> finished_;
  std::vector<std::thread> pool_;
  std::size_t outstanding_ = 0;
  int idle_ = 0;
  std::atomic<bool> cancel_{false};
  sim::SharedCache cache_;
};

}  // namespace

std::unique_ptr<Evaluator> make_thread_evaluator(int jobs) { return std::make_unique<ThreadEvaluator>(jobs); }

namespace {
Backend& installed_backend() {
  static Backend backend;
  return backend;
}
}  // namespace

void install_backend(Backend backend) { installed_backend() = std::move(backend); }

std::unique_ptr<Evaluator> make_evaluator(int jobs) {
  const Backend& backend = installed_backend();
  return backend ? backend(jobs) : make_thread_evaluator(jobs);
}

}  // namespace ptdoe::evaluation
