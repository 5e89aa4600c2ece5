// The time step: the synchronised velocity-Verlet integration around the force computation.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "engine_threads.hpp"
#include "records.hpp"

namespace ptdoe::dem {

using namespace detail;

namespace {
// Particles a chunk of the drift: 50 kB of its 25 arrays, about the first cache level.
constexpr long kIntegrationChunk = 256;
// From this many particles, the 14 arrays that the force pass reads (112 bytes a particle) outgrow
// a second-level cache of 1 MB, and the kinematics records pay on one thread: +2 % on the bed of
// 20 000, -2 % on quick trial 9's 1 000 (interleaved runs).
constexpr std::size_t kRecordsFrom = 8192;
}  // namespace

bool Engine::records_pay() const { return settings_.threads > 1 || p_.size() >= kRecordsFrom; }

namespace {
// Whether a particle of [begin, end) lies farther than `reach` from where (bx, by, bz) found it.
// Vectorised on plain pointers, with wrap_dy written out.
bool moved_beyond(const Particles& p, const EngineSettings& settings, const double* bx, const double* by, const double* bz, double reach,
                  long begin, long end) {
  const double limit = reach * reach;
  const double *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
  const bool periodic = settings.periodic_y;
  const double length = settings.period_high_y - settings.period_low_y, half = 0.5 * length;
  int moved = 0;
#pragma omp simd reduction(| : moved)
  for (long i = begin; i < end; ++i) {
    const double dx = x[i] - bx[i], dz = z[i] - bz[i];
    double dy = y[i] - by[i];
    if (periodic) dy = dy > half ? dy - length : dy < -half ? dy + length : dy;
    moved |= dx * dx + dy * dy + dz * dz > limit ? 1 : 0;
  }
  return moved != 0;
}
}  // namespace

bool Engine::moved_half_skin(long begin, long end) const {
  return moved_beyond(p_, settings_, built_x_.data(), built_y_.data(), built_z_.data(), 0.5 * settings_.skin, begin, end);
}

bool Engine::moved_half_near_skin(long begin, long end) const {
  return moved_beyond(p_, settings_, near_x_.data(), near_y_.data(), near_z_.data(), 0.5 * near_skin(), begin, end);
}

// The first half kick of the current forces, the drift, and (synchronised) the velocities the
// forces of the new positions see (the other half kick with the same forces), for the particles
// [begin, end); a frozen particle keeps its state, its force-velocities zero. The step and the
// settings are locals here, the arrays plain pointers: captured by reference in the team's body
// they may alias the stores, which reloads them in the loop and keeps it scalar.
void Engine::first_half_kick_and_drift(long begin, long end) {
  const StepArrays a = step_arrays();
  const double dt = settings_.time_step;
  const bool sync = settings_.integrator == Integrator::Synchronized, periodic = settings_.periodic_y;
  const double low = settings_.period_low_y, high = settings_.period_high_y, length = high - low;
#pragma omp simd
  for (long i = begin; i < end; ++i) {
    const bool live = a.frozen[i] == 0;
    const double kick = 0.5 * dt * a.inverse_mass[i], spin = 0.5 * dt * a.inverse_inertia[i];
    const double kx = kick * a.fx[i], ky = kick * a.fy[i], kz = kick * a.fz[i];
    const double sx = spin * a.tx[i], sy = spin * a.ty[i], sz = spin * a.tz[i];
    const double nvx = a.vx[i] + kx, nvy = a.vy[i] + ky, nvz = a.vz[i] + kz;
    const double nwx = a.wx[i] + sx, nwy = a.wy[i] + sy, nwz = a.wz[i] + sz;
    double ny = a.y[i] + dt * nvy;
    // A step moves a particle far less than the period: one wrap at most, no division.
    if (periodic) ny = ny < low ? ny + length : ny >= high ? ny - length : ny;
    a.x[i] = live ? a.x[i] + dt * nvx : a.x[i];
    a.y[i] = live ? ny : a.y[i];
    a.z[i] = live ? a.z[i] + dt * nvz : a.z[i];
    a.vx[i] = live ? nvx : a.vx[i]; a.vy[i] = live ? nvy : a.vy[i]; a.vz[i] = live ? nvz : a.vz[i];
    a.wx[i] = live ? nwx : a.wx[i]; a.wy[i] = live ? nwy : a.wy[i]; a.wz[i] = live ? nwz : a.wz[i];
    a.ux[i] = live ? nvx + (sync ? kx : 0.0) : 0.0;
    a.uy[i] = live ? nvy + (sync ? ky : 0.0) : 0.0;
    a.uz[i] = live ? nvz + (sync ? kz : 0.0) : 0.0;
    a.ox[i] = live ? nwx + (sync ? sx : 0.0) : 0.0;
    a.oy[i] = live ? nwy + (sync ? sy : 0.0) : 0.0;
    a.oz[i] = live ? nwz + (sync ? sz : 0.0) : 0.0;
  }
}

void Engine::set_kinematics(long begin, long end) {
  const StepArrays a = step_arrays();
  const double* const fields[kRecordNumbers] = {a.ux, a.uy, a.uz, a.ox, a.oy, a.oz, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz,
                                                a.inverse_mass, a.inverse_inertia, nullptr, nullptr};
  arrays_to_records(fields, kinematics_.data()->number, begin, end);
}

// The second half kick of the step, with the new forces, for the particles [begin, end) (as
// first_half_kick_and_drift, vectorised on locals).
void Engine::second_half_kick(long begin, long end) {
  const StepArrays a = step_arrays();
  const double half_dt = 0.5 * settings_.time_step;
#pragma omp simd
  for (long i = begin; i < end; ++i) {
    const bool live = a.frozen[i] == 0;
    const double kick_speed = half_dt * a.inverse_mass[i], spin_speed = half_dt * a.inverse_inertia[i];
    a.vx[i] = live ? a.vx[i] + kick_speed * a.fx[i] : a.vx[i];
    a.vy[i] = live ? a.vy[i] + kick_speed * a.fy[i] : a.vy[i];
    a.vz[i] = live ? a.vz[i] + kick_speed * a.fz[i] : a.vz[i];
    a.wx[i] = live ? a.wx[i] + spin_speed * a.tx[i] : a.wx[i];
    a.wy[i] = live ? a.wy[i] + spin_speed * a.ty[i] : a.wy[i];
    a.wz[i] = live ? a.wz[i] + spin_speed * a.tz[i] : a.wz[i];
  }
}

// The body forces on the particles [begin, end), which start their sums: gravity; in a turning
// frame its inertial forces, with the velocities the other forces see; the air's drag.
void Engine::body_forces(long begin, long end) {
  const Vec3 spin = settings_.frame_spin;
  const bool turning = spin.dot(spin) > 0.0, drag = settings_.air_drag;
  if (!turning && !drag) {  // gravity alone, vectorised (the loop below reloads every array's pointer)
    double *fx = p_.fx.data(), *fy = p_.fy.data(), *fz = p_.fz.data(), *tx = p_.tx.data(), *ty = p_.ty.data(), *tz = p_.tz.data();
    const double* mass = p_.mass.data();
    const Vec3 g = settings_.gravity;
#pragma omp simd
    for (long i = begin; i < end; ++i) {
      fx[i] = mass[i] * g.x; fy[i] = mass[i] * g.y; fz[i] = mass[i] * g.z;
      tx[i] = 0.0; ty[i] = 0.0; tz[i] = 0.0;
    }
    return;
  }
  for (long ii = begin; ii < end; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    p_.fx[i] = p_.mass[i] * settings_.gravity.x;
    p_.fy[i] = p_.mass[i] * settings_.gravity.y;
    p_.fz[i] = p_.mass[i] * settings_.gravity.z;
    p_.tx[i] = p_.ty[i] = p_.tz[i] = 0.0;
    if (turning && !p_.frozen[i]) {
      const Vec3 r = p_.position(i) - settings_.frame_origin;
      const Vec3 coriolis = spin.cross(Vec3{ux_[i], uy_[i], uz_[i]}) * 2.0;
      const Vec3 centrifugal = spin.cross(spin.cross(r));
      p_.fx[i] -= p_.mass[i] * (coriolis.x + centrifugal.x);
      p_.fy[i] -= p_.mass[i] * (coriolis.y + centrifugal.y);
      p_.fz[i] -= p_.mass[i] * (coriolis.z + centrifugal.z);
      const Vec3 gyro = spin.cross(Vec3{ox_[i], oy_[i], oz_[i]}) * (1.0 / p_.inverse_inertia[i]);
      p_.tx[i] -= gyro.x;
      p_.ty[i] -= gyro.y;
      p_.tz[i] -= gyro.z;
    }
    if (drag) {
      const double speed = std::sqrt(ux_[i] * ux_[i] + uy_[i] * uy_[i] + uz_[i] * uz_[i]);
      if (speed > 0.0) {
        const double c = schiller_naumann_drag(2.0 * p_.radius[i], speed, settings_.air_density, settings_.air_viscosity) / speed;
        p_.fx[i] -= c * ux_[i];
        p_.fy[i] -= c * uy_[i];
        p_.fz[i] -= c * uz_[i];
      }
    }
  }
}

void Engine::compute_forces(bool kick, int moved_known, bool near_moved) {
  const std::size_t n = p_.size();
  // Rebuild the neighbour list once any particle has moved half the skin.
  const int threads = std::max(1, settings_.threads);
  bool rebuild = built_x_.size() != n;
  if (!rebuild && moved_known >= 0) {
    rebuild = moved_known != 0;
  } else if (!rebuild) {
    std::atomic<int> moved{0};
    in_team(threads, [&] {
      for (const int part : ThreadParts(threads)) {
        // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
        const std::pair<long, long> owned = owned_particles(part, threads);
        if (moved_half_skin(owned.first, owned.second)) moved.store(1, std::memory_order_relaxed);
      }
    });
    rebuild = moved.load() != 0;
  }
  if (built_wall_offset_.size() != walls_.size()) rebuild = true;
  // A wall that has moved its skin needs only its candidates anew.
  bool rebuild_walls = false;
  const double wall_limit = settings_.wall_skin * settings_.wall_skin;
  for (std::size_t w = 0; !rebuild && !rebuild_walls && w < walls_.size(); ++w) {
    const Vec3 moved = walls_[w].motion().offset(time_) - built_wall_offset_[w];
    rebuild_walls = moved.dot(moved) > wall_limit;
  }
  if (rebuild_walls && !rebuild) build_wall_candidates();
  if (rebuild) {
    if (settings_.remove_outside || !crushed_.empty()) {
      const std::size_t before = p_.size();
      remove_outside();
      if (p_.size() != before) {
        // Keep the force-velocity arrays aligned with the particles.
        ux_ = p_.vx; uy_ = p_.vy; uz_ = p_.vz; ox_ = p_.wx; oy_ = p_.wy; oz_ = p_.wz;
      }
    }
    build_neighbours();
  }
  const auto start = Clock::now();
  if (pair_cut_.size() != static_cast<std::size_t>(threads) + 1) cut_pairs();  // (and the near lists stale)
  if (near_moved && near_lists_used()) near_stale_ = true;
  const bool near_taken = near_stale_;
  prepare_contact_forces();
  Clock::time_point contacts_end, walls_end;  // as thread 0 saw them
  // The records the force pass reads: the step's drift wrote them, unless a build has sorted or
  // removed the particles since (or no drift came before).
  records_in_use_ = records_pay();
  const bool kinematics_written = kinematics_set_ && !rebuild;
  kinematics_set_ = false;
  if (records_in_use_) kinematics_.resize(p_.size());
  // One team for the forces and the kick that follows: body forces, pairs (a barrier before the
  // shares that cross between threads are added), walls, the kick, each thread on the particles
  // it owns (see owned_particles), so that only the pair loop waits for the other threads.
  in_team(threads, [&] {
  if (records_in_use_ && !kinematics_written) {  // (the pair loop reads other threads' particles' records)
    for (const int part : ThreadParts(threads)) {
      const std::pair<long, long> owned = owned_particles(part, threads);
      set_kinematics(owned.first, owned.second);
    }
#pragma omp barrier
  }
  for (const int part : ThreadParts(threads)) {
    // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
    const std::pair<long, long> owned = owned_particles(part, threads);
    body_forces(owned.first, owned.second);
  }
  pair_forces_team();
  if (omp_get_thread_num() == 0) contacts_end = Clock::now();
  wall_forces_team();
  if (omp_get_thread_num() == 0) walls_end = Clock::now();
  // The second half kick of the step, with the new forces.
  if (kick) {
    for (const int part : ThreadParts(threads)) {
      // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
      const std::pair<long, long> owned = owned_particles(part, threads);
      second_half_kick(owned.first, owned.second);
    }
  }
  });
  timings_.contacts_s += std::chrono::duration<double>(contacts_end - start).count();
  timings_.walls_s += std::chrono::duration<double>(walls_end - contacts_end).count();
  if (kick) timings_.integration_s += seconds_since(walls_end);
  if (near_taken) {
    // Until a particle moves half the near skin, none lies farther from where the build found it
    // than it then did plus that: the list needs no check while this stays within half the skin
    // (with a margin over the rounding of the distances).
    near_stale_ = false;
    ++near_takes_;
    const double farthest = *std::max_element(near_offset_.begin(), near_offset_.end());
    long close = 0;
    for (const long c : near_close_) close += c;
    near_share_ = pairs_.empty() ? 1.0 : static_cast<double>(close) / static_cast<double>(pairs_.size());
    outer_settled_ = near_lists_used() && farthest + 0.5 * near_skin() < 0.999 * 0.5 * settings_.skin;
  }
  finish_contact_forces();
}

Engine::StepArrays Engine::step_arrays() {
  return {p_.x.data(),  p_.y.data(),  p_.z.data(),  p_.vx.data(), p_.vy.data(), p_.vz.data(), p_.wx.data(), p_.wy.data(),
          p_.wz.data(), ux_.data(),   uy_.data(),   uz_.data(),   ox_.data(),   oy_.data(),   oz_.data(),   p_.fx.data(),
          p_.fy.data(), p_.fz.data(), p_.tx.data(), p_.ty.data(), p_.tz.data(), p_.inverse_mass.data(),
          p_.inverse_inertia.data(), p_.frozen.data()};
}

void Engine::step() {
  const std::size_t n = p_.size();
  if (reference_energy_ < 0.0 && settings_.diagnostics_every > 0) check();  // the runaway reference
  if (!forces_valid_) {
    ux_ = p_.vx; uy_ = p_.vy; uz_ = p_.vz; ox_ = p_.wx; oy_ = p_.wy; oz_ = p_.wz;
    compute_forces(false);
    forces_valid_ = true;
  }
  const auto start = Clock::now();
  const double dt = settings_.time_step;
  ux_.resize(n); uy_.resize(n); uz_.resize(n); ox_.resize(n); oy_.resize(n); oz_.resize(n);
  const bool records = records_pay();
  if (records) kinematics_.resize(n);
  const int threads = std::max(1, settings_.threads);
  const bool check_moved = built_x_.size() == n;
  // The near lists' check where they are in use and not to be taken anew anyway; the list's check
  // where the near lists' cannot vouch for it (outer_settled_).
  const bool check_near = check_moved && near_lists_used() && !near_stale_ && near_x_.size() == n;
  const bool check_list = check_moved && !(check_near && outer_settled_);
  std::atomic<int> moved{0}, near_moved{0};
  // Both halves of the integration on raw pointers with selects for the frozen particles, so that
  // they vectorise (over the vectors with branches they did not, and took 13 % of a bed's run
  // without gaining from a second thread). Pointers taken afresh for each loop: the force
  // computation between them may remove particles.
  in_team(threads, [&] {
    for (const int part : ThreadParts(threads)) {
      // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
      const std::pair<long, long> owned = owned_particles(part, threads);
      // With records, in chunks that stay in the first cache level, so that the records and the
      // skin check read what the drift has just written there (a thread's range streams 2 MB in a
      // bed of 20 000); without, in one loop as before.
      const long chunk = records ? kIntegrationChunk : std::max(1L, owned.second - owned.first);
      bool moved_here = false, near_moved_here = false;
      for (long begin = owned.first; begin < owned.second; begin += chunk) {
        const long end = std::min(begin + chunk, owned.second);
        first_half_kick_and_drift(begin, end);
        if (records) set_kinematics(begin, end);
        // Whether any particle has moved half the skin since the list was built, or half the near
        // skin since the near lists were taken (for compute_forces, in the same team: one region
        // fewer a step).
        if (check_list && !moved_here) moved_here = moved_half_skin(begin, end);
        if (check_near && !near_moved_here) near_moved_here = moved_half_near_skin(begin, end);
      }
      if (moved_here) moved.store(1, std::memory_order_relaxed);
      if (near_moved_here) near_moved.store(1, std::memory_order_relaxed);
    }
  });
  kinematics_set_ = records;
  time_ += dt;
  timings_.integration_s += seconds_since(start);
  // The list's check, where skipped, is known to be negative unless the near lists' was positive.
  const bool near_moved_now = !check_near || near_moved.load() != 0;
  const int list_moved = !check_moved ? -1 : check_list ? moved.load() : near_moved_now ? -1 : 0;
  compute_forces(true, list_moved, near_moved_now);  // with the second half kick
  ++step_;
  if (settings_.diagnostics_every > 0 && step_ % settings_.diagnostics_every == 0) check();
  if (snapshots_ && time_ >= next_snapshot_ && snapshots_written_ < snapshots_most_) {
    snapshots_->write(*this);
    ++snapshots_written_;
    // The next mark after now, in one step however short the interval (no loop over marks).
    next_snapshot_ += snapshot_every_ * (std::floor((time_ - next_snapshot_) / snapshot_every_) + 1.0);
  }
}

void Engine::set_snapshots(std::shared_ptr<SnapshotSeries> series, double every, int most) {
  if (series && !(every > 0.0)) throw std::invalid_argument("snapshots need a positive interval");
  snapshots_ = std::move(series);
  snapshot_every_ = every;
  next_snapshot_ = time_;
  snapshots_most_ = most;
  snapshots_written_ = 0;
}

void Engine::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

}  // namespace ptdoe::dem
