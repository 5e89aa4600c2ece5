#pragma once
// What the DEM engine's source files share (engine.cpp, neighbours.cpp, pair_forces.cpp,
// wall_forces.cpp, integration.cpp): the clock of their timings and the parts of the threads' cut.

#include <chrono>
#include <cstddef>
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

// The particles' force and torque sums, as plain pointers.
struct ForceSums {
  double *fx, *fy, *fz, *tx, *ty, *tz;
};

// One contact's share added to particle p's sums, as every pass adds them: the force with `sign`
// (+1 on the pair's i or a wall's sphere, -1 on its j), then the torque's two terms in turn, the
// tangential one and, where it `rolls`, the rolling one with `rolling_sign`. Both torque terms in
// registers: stored in between, the sum waited on a store and a reload (the compiler cannot rule
// out that one array's store aliases the next load), 7 % of quick trial 9. (x + (-f) is x - f to
// the bit: the same sums as one statement per term.)
inline void add_share(const ForceSums& s, std::size_t p, double sign, const double (&force)[3], const double (&torque)[3], bool rolls,
                      double rolling_sign, const double (&rolling)[3]) {
  s.fx[p] += sign * force[0]; s.fy[p] += sign * force[1]; s.fz[p] += sign * force[2];
  const double tx = s.tx[p] + torque[0], ty = s.ty[p] + torque[1], tz = s.tz[p] + torque[2];
  s.tx[p] = rolls ? tx + rolling_sign * rolling[0] : tx;
  s.ty[p] = rolls ? ty + rolling_sign * rolling[1] : ty;
  s.tz[p] = rolls ? tz + rolling_sign * rolling[2] : tz;
}

}  // namespace ptdoe::dem::detail
