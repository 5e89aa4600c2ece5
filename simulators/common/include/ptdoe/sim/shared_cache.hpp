#pragma once
// What the trials of one run may share (the spreading scene's settled heap): each value is built
// once per key by the first trial that asks, while later ones wait for it and then share it. The
// evaluator that runs the trials owns the cache, so its life is the run's, whichever backend runs
// the trials (threads of one process, or each MPI rank with its own).

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ptdoe::sim {

class SharedCache {
 public:
  explicit SharedCache(std::size_t kept = 4) : kept_(kept) {}
  SharedCache(const SharedCache&) = delete;
  SharedCache& operator=(const SharedCache&) = delete;

  // The value under `key`, built by `build` if no trial has built it yet; `reused` says whether it
  // was there (or being built by another trial) already. A build that throws leaves no entry, so
  // the next trial tries again. The `kept` most recent keys are kept.
  template <typename T>
  std::shared_ptr<const T> get(const std::string& key, const std::function<T()>& build, bool& reused) {
    auto made = find_or_build(key, [&]() -> std::shared_ptr<const void> { return std::make_shared<const T>(build()); }, reused);
    return std::static_pointer_cast<const T>(made);
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return entries_.size();
  }

 private:
  using Value = std::shared_ptr<const void>;
  Value find_or_build(const std::string& key, const std::function<Value()>& build, bool& reused) {
    std::shared_future<Value> future;
    std::promise<Value> promise;
    bool mine = false;
    {
      std::lock_guard lock(mutex_);
      const auto it = entries_.find(key);
      if (it != entries_.end()) {
        future = it->second;
      } else {
        future = promise.get_future().share();
        if (order_.size() >= kept_ && !order_.empty()) {
          entries_.erase(order_.front());
          order_.erase(order_.begin());
        }
        entries_[key] = future;
        order_.push_back(key);
        mine = true;
      }
    }
    reused = !mine;
    if (!mine) return future.get();
    try {
      promise.set_value(build());
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        entries_.erase(key);
        std::erase(order_, key);
      }
      promise.set_exception(std::current_exception());
    }
    return future.get();
  }

  std::size_t kept_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_future<Value>> entries_;
  std::vector<std::string> order_;
};

}  // namespace ptdoe::sim
