#pragma once
// What the DEM engine's source files share (engine.cpp, neighbours.cpp, pair_forces.cpp,
// wall_forces.cpp, integration.cpp): the clock of their timings and the parts of the threads' cut.

#include <chrono>
#include <numbers>

#include <omp.h>

namespace ptdoe::dem::detail {

using Clock = std::chrono::steady_clock;
inline constexpr double kPi = std::numbers::pi;

inline double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Runs `body` on a team of `threads`, each thread taking its ThreadParts. One thread runs it
// directly: an OpenMP region costs about a microsecond even where its `if` leaves it one thread
// (libgomp builds the team anyway), 2-4 % of a small scene's steps. Inside another active region
// a team is opened all the same, so that the body's barriers and worksharing bind to it.
template <class Body>
void in_team(int threads, Body&& body) {
  if (threads > 1 || omp_in_parallel()) {
#pragma omp parallel num_threads(threads)
    body();
  } else {
    body();
  }
}

// The parts of the cut that the calling thread of a parallel region takes: its own, or several in
// turn when the team is smaller than asked for (a region nested in another runs on one thread).
// For a range-for, so that the loop bodies stay in place (and vectorise).
class ThreadParts {
 public:
  explicit ThreadParts(int parts) : first_(omp_get_thread_num()), step_(omp_get_num_threads()), parts_(parts) {}
  struct Iterator {
    int part, step;
    int operator*() const { return part; }
    Iterator& operator++() {
      part += step;
      return *this;
    }
    bool operator!=(const Iterator& end) const { return part < end.part; }
  };
  Iterator begin() const { return {first_, step_}; }
  Iterator end() const { return {parts_, step_}; }

 private:
  int first_, step_, parts_;
};

}  // namespace ptdoe::dem::detail
