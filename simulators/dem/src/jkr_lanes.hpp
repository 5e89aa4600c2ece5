#pragma once
// JKR contacts solved together in vector lanes: the pair loop's batches (pair_forces.cpp) and the
// wall pass's (wall_forces.cpp) gather their JKR contacts here. Each lane does what the scalar
// jkr_contact_fast does for its contact, so the bits are the same.

#include <cmath>
#include <cstdint>

#include "ptdoe/dem/contact.hpp"

namespace ptdoe::dem::detail {

// The contacts a batch holds at most (the pair loop's and the wall pass's): 256 ran quick trial 9
// 2 % faster than 128 and 11 % faster than 512 (whose batch no longer stays in the nearer caches),
// and the bed as fast as 128.
inline constexpr int kContactBatch = 256;

struct JkrBatch {
  int count = 0;
  int slot[kContactBatch];    // the contact's place in its batch's kept list (-1: crushed, solved for its radius only)
  int model[kContactBatch];   // its pair model's index
  int state[kContactBatch];   // jkr_newton_step's: 1 converged, 0 going on, -1 for the robust solver
  std::uint32_t pair[kContactBatch];  // the pair's list index, or the wall contact's particle
  alignas(64) double overlap[kContactBatch], r_star[kContactBatch], inverse_r[kContactBatch], e_star[kContactBatch], c[kContactBatch];
  alignas(64) double guess[kContactBatch], s[kContactBatch], root[kContactBatch];
};

// One per thread (OpenMP's threads persist), so engines on different threads never share one.
inline JkrBatch& thread_jkr_batch() {
  thread_local JkrBatch batch;
  return batch;
}

// Newton's steps from each contact's last radius (`guess`; none: state -1 for the robust solver),
// until every lane has converged or failed, or kJkrNewtonSteps.
inline void run_jkr_newton(JkrBatch& jb) {
#pragma omp simd
  for (int q = 0; q < jb.count; ++q) {
    const double guess = jb.guess[q];
    jb.inverse_r[q] = 1.0 / jb.r_star[q];
    jb.s[q] = std::sqrt(guess > 0.0 ? guess : 1.0);
    jb.state[q] = guess > 0.0 ? 0 : -1;
    jb.root[q] = 0.0;
  }
  bool running = true;
  for (int step = 0; step < kJkrNewtonSteps && running; ++step) {
    int moving = 0;
#pragma omp simd reduction(| : moving)
    for (int q = 0; q < jb.count; ++q) {
      double s = jb.s[q], root = jb.root[q];
      const int now = jkr_newton_step(s, jb.overlap[q], jb.inverse_r[q], jb.c[q], root);
      const bool active = jb.state[q] == 0;
      jb.s[q] = active ? s : jb.s[q];
      jb.root[q] = active ? root : jb.root[q];
      jb.state[q] = active ? now : jb.state[q];
      moving |= (active & (now == 0)) ? 1 : 0;
    }
    running = moving != 0;
  }
}

// Every lane's contact, radius in s and force in root: Newton's where it converged, else
// `robust(n)` (a JkrContact, by jkr_contact_robust with the lane's model).
template <class Robust>
void solve_jkr_lanes(JkrBatch& jb, Robust&& robust) {
  const int count = jb.count;
  run_jkr_newton(jb);
#pragma omp simd
  for (int n = 0; n < count; ++n) {
    const JkrContact solved = jkr_contact_of_root(jb.root[n], jb.inverse_r[n], jb.e_star[n], jb.c[n]);
    jb.s[n] = solved.radius;
    jb.root[n] = solved.force;
  }
  for (int n = 0; n < count; ++n) {
    if (jb.state[n] <= 0) {
      const JkrContact solved = robust(n);
      jb.s[n] = solved.radius;
      jb.root[n] = solved.force;
    }
  }
}

}  // namespace ptdoe::dem::detail
