// The pair loop: the list cut between the threads, the batches and their passes, the deterministic
// sums of the shares.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "engine_threads.hpp"
#include "jkr_lanes.hpp"
#include "records.hpp"

namespace ptdoe::dem {

using namespace detail;

// The pair loop goes through the listed pairs in batches. A scalar pass keeps the touching pairs
// (without a branch per pair: whether a listed pair touches is a coin toss the branch predictor
// loses); a second scalar pass does what must branch (the JKR Newton solve, tear-off, waking,
// crushing, the worst overlap); a vectorised pass computes the forces of the whole batch; a last
// scalar pass adds them to the particles in pair order, so every sum, and every bit of the result,
// is that of one pair after another.
constexpr int kPairBatch = kContactBatch;  // jkr_lanes.hpp
constexpr double kEdemRolling = 1.0, kSpringRolling = 2.0;  // PairBatch::rolling_rule
struct PairBatch {
  // In: the pair (its list index and particles), centre offset j - i, distance, radii, stiffnesses,
  // damping ratio, elastic force, Coulomb and rolling limits, the spring before the step.
  std::uint32_t pair[kPairBatch], i[kPairBatch], j[kPairBatch];
  alignas(64) double dx[kPairBatch], dy[kPairBatch], dz[kPairBatch], dist[kPairBatch], ri[kPairBatch], rj[kPairBatch];
  alignas(64) double sn[kPairBatch], st[kPairBatch], zeta[kPairBatch], tangential_damping[kPairBatch];
  alignas(64) double elastic[kPairBatch], limit[kPairBatch], rolling_limit[kPairBatch], rolls[kPairBatch];
  // The pair model's rolling rule: 0 cdt (or none), else kEdemRolling (edem_rolling_torques) or
  // kSpringRolling (pass 3, with the spring in and out in m*, where some model has it).
  alignas(64) double rolling_rule[kPairBatch];
  // Out: the force on i, the torques of the tangential force on i and j, the rolling torque on i
  // (applied where `rolls`), the spring after the step (in place of the one before).
  alignas(64) double fx[kPairBatch], fy[kPairBatch], fz[kPairBatch];
  alignas(64) double tix[kPairBatch], tiy[kPairBatch], tiz[kPairBatch], tjx[kPairBatch], tjy[kPairBatch], tjz[kPairBatch];
  alignas(64) double rx[kPairBatch], ry[kPairBatch], rz[kPairBatch];
  alignas(64) double qx[kPairBatch], qy[kPairBatch], qz[kPairBatch];  // edem's rolling: the torque added on j
  alignas(64) double sx[kPairBatch], sy[kPairBatch], sz[kPairBatch];
  // epsd2's spring, in and out (where a model has it). Last: arrays put before the others moved
  // their offsets and cost the engine without epsd2 2-3 % (interleaved runs on the bed).
  alignas(64) double mx[kPairBatch], my[kPairBatch], mz[kPairBatch];
  // JKR's pass (jkr_normals): the pair's attached flag in and out, its tear-off distance, and what
  // becomes of it (kKept, kTorn, kCrushed).
  alignas(64) double attached[kPairBatch], tear_off[kPairBatch], fate[kPairBatch];
  // Pass 3's copies of the two particles' kinematics records, number by number (records.hpp).
  alignas(64) double ki[kRecordNumbers][kPairBatch], kj[kRecordNumbers][kPairBatch];
};
constexpr double kKept = 0.0, kTorn = 1.0, kCrushed = 2.0;  // PairBatch::fate
namespace {

double rolling_rule_of(Rolling model) { return model == Rolling::edem ? kEdemRolling : model == Rolling::epsd2 ? kSpringRolling : 0.0; }

// One per thread (OpenMP's threads persist), so engines on different threads never share one.
thread_local PairBatch pair_batch;

// What the forces need of a kept pair's normal slot (Model: Engine's PairModel).
template <class Model>
void store_normal(PairBatch& b, int slot, const Model& m, double r_star, const NormalForce& normal) {
  b.sn[slot] = mindlin_normal_stiffness(m.e_star, normal.contact_radius);
  b.st[slot] = mindlin_tangential_stiffness(m.g_star, normal.contact_radius);
  b.elastic[slot] = normal.elastic;
  b.limit[slot] = coulomb_limit(m.friction, normal.load);
  b.rolling_limit[slot] = rolling_torque_limit(m.rolling, r_star, normal.load);
}

// The normal slots of a batch's solved JKR contacts, each in its own place, under one pair model
// `m`: a function of its own with the stiffness's radius fixed at compile time, so that the loop
// vectorises and the default radius costs no square root of the overlap.
template <JkrStiffness kStiffness, class Model>
void jkr_normal_lanes(PairBatch& b, const JkrBatch& jb, const Model& m) {
  const int count = jb.count;
  const double gamma = m.gamma, e_star = m.e_star;
  const JkrLoad load = m.jkr_load;
#pragma omp simd
  for (int n = 0; n < count; ++n) {
    const double r_star = jb.r_star[n];
    store_normal(b, n, m, r_star,
                 jkr_normal_of(JkrContact{jb.s[n], jb.root[n]}, jkr_pull_off_force(r_star, gamma), load, e_star, r_star, kStiffness, jb.overlap[n]));
  }
}

// The loop of plain_normals, returning the batch's worst overlap ratio: a function of its own, so
// that the model's numbers are its locals (captured by reference in a lambda they may alias the
// batch's stores, which reloads them for every pair and keeps the loop scalar).
template <bool kSjkr, class Model>
double plain_normal_lanes(PairBatch& b, int count, const Model& m) {
  const double e_star = m.e_star, g_star = m.g_star, k_sjkr = m.sjkr, friction = m.friction, rolling = m.rolling;
  const double zeta = m.zeta, tangential_damping = m.tangential_damping_factor, rolls = m.rolling > 0.0 ? 1.0 : 0.0;
  const double rolling_rule = rolling_rule_of(m.rolling_model);
  double batch_worst = 0.0;
#pragma omp simd reduction(max : batch_worst)
  for (int q = 0; q < count; ++q) {
    const double ri = b.ri[q], rj = b.rj[q];
    const double sum = ri + rj;
    const double dist = std::sqrt(b.dist[q]);
    const double overlap = sum - dist;
    const double r_star = ri * rj / sum;
    NormalForce normal = hertz_normal(e_star, r_star, overlap);
    if constexpr (kSjkr) add_sjkr_attraction(normal, k_sjkr, sjkr_contact_area(overlap, dist, ri, rj));
    const double ratio = overlap / std::min(ri, rj);
    b.fx[q] = ratio;
    batch_worst = std::max(batch_worst, ratio);
    b.dist[q] = dist;
    b.sn[q] = mindlin_normal_stiffness(e_star, normal.contact_radius);
    b.st[q] = mindlin_tangential_stiffness(g_star, normal.contact_radius);
    b.zeta[q] = zeta;
    b.tangential_damping[q] = tangential_damping;
    b.elastic[q] = normal.elastic;
    b.limit[q] = coulomb_limit(friction, normal.load);
    b.rolls[q] = rolls;
    b.rolling_rule[q] = rolling_rule;
    b.rolling_limit[q] = rolling_torque_limit(rolling, r_star, normal.load);
  }
  return batch_worst;
}

}  // namespace


void Engine::cut_pairs() {
  const std::size_t threads = static_cast<std::size_t>(std::max(1, settings_.threads)), count = pairs_.size(), n = p_.size();
  pair_cut_.assign(threads + 1, count);
  owner_cut_.assign(threads + 1, n);
  pair_cut_[0] = owner_cut_[0] = 0;
  deferred_.assign(n, 0);
  near_pairs_.resize(threads);
  near_count_.assign(threads, 0);
  near_offset_.assign(threads, 0.0);
  near_close_.assign(threads, 0);
  near_x_.resize(n); near_y_.resize(n); near_z_.resize(n);
  near_stale_ = true;
  // Whether the near lists pay until the next build: per step they cost the pairs they hold, a take
  // (the whole list) every so many steps, and the drift's check; from the last take's share of
  // close pairs and the steps the last build lasted (a take comes about near_skin_fraction of that
  // apart: the drift is about steady between builds). In use while that is under 0.8 of the whole
  // list: the bed of 20 000 (0.70 + 0.05) 5-9 % faster with them, quick trial 9's flowing powder
  // (0.80 + 0.05) 1.3 % slower with them throughout (one pair of runs). The first period tries them.
  const double fraction = settings_.near_skin_fraction;
  const long lasted = step_ - last_build_step_;
  last_build_step_ = step_;
  near_on_ = fraction > 0.0 && fraction < 1.0;
  if (near_on_ && !settings_.near_lists_always && near_share_ >= 0.0 && lasted > 0) {
    near_on_ = near_share_ + 1.0 / (fraction * static_cast<double>(lasted)) < 0.8;
  }
  if (threads == 1) {
    part_work_.assign(1, 0.0);
    part_seconds_.assign(1, 0.0);
    return;
  }
  // Each thread's share of the work, in proportion to the speed it showed since the last cut (the
  // cores of a shared machine need not run alike); equal at first. The cut changes no result.
  std::vector<double> share(threads, 1.0);
  if (part_seconds_.size() == threads && part_work_.size() == threads) {
    for (std::size_t t = 0; t < threads; ++t) {
      if (part_seconds_[t] > 0.0 && part_work_[t] > 0.0) share[t] = part_work_[t] / part_seconds_[t];
    }
  }
  // The work a particle brings, estimated from the positions at the last build: ~3 for its own
  // loops (body forces, walls, integration), ~1 for each listed pair it is the i of (the distance
  // test) and ~4 more for one that touches (the forces); from the poured bed's profile.
  const bool built = built_x_.size() == n;
  std::vector<double> particle_work(n, 3.0);
  double total = 3.0 * static_cast<double>(n);
  for (const Contact& c : pairs_) {
    double w = 1.0;
    if (built) {
      const double dx = built_x_[c.j] - built_x_[c.i], dy = wrap_dy(built_y_[c.j] - built_y_[c.i]), dz = built_z_[c.j] - built_z_[c.i];
      const double sum = p_.radius[c.i] + p_.radius[c.j];
      if (dx * dx + dy * dy + dz * dz < sum * sum) w = 5.0;
    }
    particle_work[c.i] += w;
    total += w;
  }
  double share_total = 0.0;
  for (const double v : share) share_total += v;
  // Cut between particles (the list is in i order, so each thread's pairs have their i among its
  // particles) where the work done reaches each thread's share.
  part_work_.assign(threads, 0.0);
  part_seconds_.assign(threads, 0.0);
  std::size_t t = 0, k = 0;
  double done = 0.0, target = total * share[0] / share_total;
  for (std::size_t p = 0; p < n; ++p) {
    while (t + 1 < threads && done >= target) {
      ++t;
      owner_cut_[t] = p;
      pair_cut_[t] = k;
      target += total * share[t] / share_total;
    }
    while (k < count && pairs_[k].i == p) ++k;
    done += particle_work[p];
    part_work_[t] += particle_work[p];
  }
  for (std::size_t u = t + 1; u < threads; ++u) {
    owner_cut_[u] = n;
    pair_cut_[u] = count;
  }
  // A particle that an earlier thread's pair touches gets, in list order, those pairs' shares
  // before its own thread's: its owner defers its own until the earlier threads' have come.
  for (std::size_t u = 0; u < threads; ++u) {
    for (std::size_t q = pair_cut_[u]; q < pair_cut_[u + 1]; ++q) {
      if (pairs_[q].j >= owner_cut_[u + 1]) deferred_[pairs_[q].j] = 1;
    }
  }
}

const Engine::PairModel* Engine::plain_pair_model() const {
  if (shared_material_ < 0 || settings_.wake_speed > 0.0 || settings_.remove_crushed) return nullptr;
  const PairModel& m = model(shared_material_, shared_material_);
  return m.cohesion == Cohesion::jkr || m.cohesion == Cohesion::dmt ? nullptr : &m;
}

const Engine::PairModel* Engine::uniform_jkr_model() const {
  if (shared_material_ < 0) return nullptr;
  const PairModel& m = model(shared_material_, shared_material_);
  return m.cohesion == Cohesion::jkr ? &m : nullptr;
}

std::pair<long, long> Engine::owned_particles(int thread, int threads) const {
  const std::size_t n = p_.size(), t = static_cast<std::size_t>(thread);
  if (owner_cut_.size() == static_cast<std::size_t>(threads) + 1 && owner_cut_.back() == n) {
    return {static_cast<long>(owner_cut_[t]), static_cast<long>(owner_cut_[t + 1])};
  }
  const long count = static_cast<long>(n);
  return {count * thread / threads, count * (thread + 1) / threads};
}

void Engine::prepare_contact_forces() {
  const std::size_t threads = static_cast<std::size_t>(std::max(1, settings_.threads)), n = p_.size();
  spills_.resize(threads);  // the cut is made before the body forces (compute_forces)
  deferrals_.resize(threads);
  worst_of_.assign(threads, 0.0);
  worst_pair_of_.assign(threads, 0);
  if (settings_.wake_speed > 0.0) wake_.assign(n, 0);  // a scene without frozen particles skips the wake pass
  if (settings_.remove_crushed && crushed_.size() != n) crushed_.assign(n, 0);
  wall_failure_.clear();
}

void Engine::pair_forces_team() {
  const int threads = std::max(1, settings_.threads);
  for (const std::size_t thread : ThreadParts(threads)) {
    // Each thread adds into the particle arrays directly for the particles it owns (its pairs' i
    // all are), in list order. What it gives a later thread's particle goes to its spill list;
    // what it gives its own particles that an earlier thread's pairs touch, to its deferred list:
    // after the loop each particle gets them in list order too (add_deferred_shares), so every sum
    // is the one-thread sum, bit for bit, wherever the cut lies.
    const double part_start = omp_get_wtime();
    spills_[thread].items.clear();
    deferrals_[thread].items.clear();
    double worst = 0.0;
    std::size_t worst_pair = 0;
    if (near_stale_) take_near_pairs(thread);
    // From the near list where in use, else from the list itself (no index to read).
    const std::uint32_t* near = near_lists_used() ? near_pairs_[thread].data() : nullptr;
    const long last = near ? near_count_[thread] : static_cast<long>(pair_cut_[thread + 1]);
    PairBatch& b = pair_batch;
    const PairModel* plain = plain_pair_model();
    const PairModel* jkr = plain ? nullptr : uniform_jkr_model();
    for (long next = near ? 0 : static_cast<long>(pair_cut_[thread]); next < last;) {
      const int count = gather_touching(b, near, next, last, plain != nullptr || jkr != nullptr, jkr != nullptr);
      const int kept = plain ? plain_normals(b, count, *plain, worst, worst_pair)
                       : jkr ? jkr_normals(b, count, *jkr, worst, worst_pair)
                             : branching_normals(b, count, worst, worst_pair);
      batch_forces(b, kept);
      if (edem_rolling_any_) edem_rolling_torques(b, kept);
      add_batch(b, kept, thread);
    }
    worst_of_[thread] = worst;
    worst_pair_of_[thread] = worst_pair;
    part_seconds_[thread] += omp_get_wtime() - part_start;
  }
#pragma omp barrier
  add_deferred_shares(threads);
}

void Engine::forget_springs(Contact& c, PairHistory& h, bool spring) {
  if (c.tangential_loaded) {
    h.sx = h.sy = h.sz = 0.0;
    c.tangential_loaded = false;
  }
  if (spring && c.spring_loaded) {
    h.mx = h.my = h.mz = 0.0;
    c.spring_loaded = false;
  }
}

bool Engine::near_lists_used() const { return near_on_; }

// The near list of `thread`'s part of the cut, from the positions as they are (the step's first
// pass would see the same): the pairs closer than the near skin, the pairs JKR holds, and those of
// two frozen particles whose springs may be loaded (their history waits for a wake). What it leaves
// out is apart now: its springs are forgotten here, as the first pass would have done. The
// particles' positions are kept for the drift's check, with how far each then lay from where the
// neighbour build found it.
void Engine::take_near_pairs(std::size_t thread) {
  const long first = static_cast<long>(pair_cut_[thread]), last = static_cast<long>(pair_cut_[thread + 1]);
  const bool used = near_lists_used(), spring = spring_rolling_any_, periodic = settings_.periodic_y;
  std::vector<std::uint32_t>& near = near_pairs_[thread];
  near.resize(used ? static_cast<std::size_t>(last - first) : 0);
  std::uint32_t* out = near.data();
  const double reach = near_skin();
  const double period = settings_.period_high_y - settings_.period_low_y, half_period = 0.5 * period;
  const double *px = p_.x.data(), *py = p_.y.data(), *pz = p_.z.data(), *radius = p_.radius.data();
  const unsigned char* frozen = p_.frozen.data();
  Contact* pairs = pairs_.data();
  PairHistory* histories = histories_.data();
  long count = 0, close_count = 0;
  for (long k = first; k < last; ++k) {
    Contact& c = pairs[k];
    const std::uint32_t i = c.i, j = c.j;
    const double dx = px[j] - px[i], dz = pz[j] - pz[i];
    double dy = py[j] - py[i];
    if (periodic) dy = dy > half_period ? dy - period : dy < -half_period ? dy + period : dy;  // as wrap_dy
    const double sum = radius[i] + radius[j], dist2 = dx * dx + dy * dy + dz * dz;
    const bool moves = (frozen[i] & frozen[j]) == 0, loaded = c.tangential_loaded | (spring & c.spring_loaded);
    const bool close = (dist2 < (sum + reach) * (sum + reach)) | c.attached | (!moves & loaded);
    close_count += close;
    if (!used) continue;  // (only counted: the pair loop reads the list itself)
    out[count] = static_cast<std::uint32_t>(k);
    count += close;
    if (__builtin_expect(!close & loaded, 0)) forget_springs(c, histories[k], spring);
  }
  near_count_[thread] = count;
  near_close_[thread] = close_count;
  if (!used) return;
  const int threads = std::max(1, settings_.threads);
  const std::pair<long, long> owned = owned_particles(static_cast<int>(thread), threads);
  const double *bx = built_x_.data(), *by = built_y_.data(), *bz = built_z_.data();
  double *nx = near_x_.data(), *ny = near_y_.data(), *nz = near_z_.data();
  // (moved_beyond's loop with a max in place of its test: the drift's check written as this max
  // ran quick trial 9 0.8-1 % slower, twice in 3-4 interleaved pairs.)
  double farthest = 0.0;
#pragma omp simd reduction(max : farthest)
  for (long p = owned.first; p < owned.second; ++p) {
    nx[p] = px[p]; ny[p] = py[p]; nz[p] = pz[p];
    const double dx = px[p] - bx[p], dz = pz[p] - bz[p];
    double dy = py[p] - by[p];
    if (periodic) dy = dy > half_period ? dy - period : dy < -half_period ? dy + period : dy;
    farthest = std::max(farthest, dx * dx + dy * dy + dz * dz);
  }
  near_offset_[thread] = std::sqrt(farthest);
}

// The touching pairs' histories are asked for this many pairs ahead where they outgrow a
// second-level cache of 1 MB (16 384 pairs): the bed of 20 000 2-3 % faster (16 and 32 alike, 8
// less); in a small scene they are in the cache already (quick trial 9 0.6 % slower with).
constexpr int kHistoryPrefetch = 32;
constexpr std::size_t kHistoryPrefetchFrom = 16384;

// Pass 1: the touching (or JKR-attached) pairs from `next` (moved on) up to `last`, a batch at
// most: positions in the near list `near_pairs`, or (null) in the list itself.
[[gnu::always_inline]] inline int Engine::gather_touching(PairBatch& b, const std::uint32_t* near_pairs, long& next, long last, bool plain, bool jkr) {
  // Settings in locals: the stores might alias them, which would reload them for every pair.
  const bool spring = spring_rolling_any_;
  PairHistory* histories = histories_.data();
  Contact* pairs = pairs_.data();
  const double period = settings_.period_high_y - settings_.period_low_y, half_period = 0.5 * period;
  const unsigned char* frozen = p_.frozen.data();
  const double *px = p_.x.data(), *py = p_.y.data(), *pz = p_.z.data(), *radius = p_.radius.data();
  int count = 0;
  // The loop for each case of the periodic wrap and the plain pass (branches in it, even invariant
  // ones, cost the registers and the stores that keep their flags), the list position in a local.
  auto scan = [&]<bool kPeriodic, bool kPlain, bool kNear>() {
    long q = next;
    for (; q < last && count < kPairBatch; ++q) {
      long k = q;  // (a long index, as the list's own)
      if constexpr (kNear) k = near_pairs[q];
      Contact& c = pairs[k];
      const std::uint32_t i = c.i, j = c.j;
      const double dx = px[j] - px[i], dz = pz[j] - pz[i];
      double dy = py[j] - py[i];
      if constexpr (kPeriodic) dy = dy > half_period ? dy - period : dy < -half_period ? dy + period : dy;  // as wrap_dy
      const double sum = radius[i] + radius[j];
      const double dist2 = dx * dx + dy * dy + dz * dz;
      // Pairs of two frozen particles are skipped, their history kept.
      const bool moves = (frozen[i] & frozen[j]) == 0;
      const bool near = !(dist2 >= sum * sum) | c.attached;
      b.pair[count] = static_cast<std::uint32_t>(k);
      b.dx[count] = dx; b.dy[count] = dy; b.dz[count] = dz; b.dist[count] = dist2;
      if constexpr (kPlain) {  // what the plain second pass reads (the other reads the pair again)
        b.i[count] = i; b.j[count] = j;
        b.ri[count] = radius[i]; b.rj[count] = radius[j];
      }
      count += moves & near;
      // Apart: forget the springs where their flags say they may be loaded (the histories of the
      // many listed pairs that never touch are neither read nor written).
      if (__builtin_expect(moves & !near & (c.tangential_loaded | (spring & c.spring_loaded)), 0)) forget_springs(c, histories[k], spring);
    }
    next = q;
  };
  const bool indexed = near_pairs != nullptr;
  if (settings_.periodic_y) {
    if (plain) indexed ? scan.template operator()<true, true, true>() : scan.template operator()<true, true, false>();
    else indexed ? scan.template operator()<true, false, true>() : scan.template operator()<true, false, false>();
  } else if (plain) {
    indexed ? scan.template operator()<false, true, true>() : scan.template operator()<false, true, false>();
  } else {
    indexed ? scan.template operator()<false, false, true>() : scan.template operator()<false, false, false>();
  }
  if (plain) {  // the histories of the touching pairs only
    JkrBatch& lanes = thread_jkr_batch();
    const int ahead = histories_.size() >= kHistoryPrefetchFrom ? kHistoryPrefetch : kPairBatch;
    for (int q = 0; q < count; ++q) {
      // The line of the pair `ahead` places on asked for now (touching pairs lie scattered over a
      // history array larger than the second-level cache: each load otherwise waits on memory).
      if (q + ahead < count) __builtin_prefetch(&histories[b.pair[q + ahead]]);
      const PairHistory& h = histories[b.pair[q]];
      b.sx[q] = h.sx; b.sy[q] = h.sy; b.sz[q] = h.sz;
      if (spring) { b.mx[q] = h.mx; b.my[q] = h.my; b.mz[q] = h.mz; }
      if (jkr) {
        b.attached[q] = pairs[b.pair[q]].attached ? 1.0 : 0.0;
        b.tear_off[q] = static_cast<double>(h.tear_off);
        lanes.guess[q] = h.radius;
      }
    }
  }
  return count;
}

// Pass 2 where one pair model without JKR serves every pair (plain_pair_model): Hertz (and SJKR),
// nothing to branch on, vectorised; the same kernels as branching_normals, so the same bits. The
// worst overlap ratio of the batch is found after the loop (the ratios parked in b.fx, which pass
// 3 writes later). Every touching pair is kept.
int Engine::plain_normals(PairBatch& b, int count, const PairModel& m, double& worst, std::size_t& worst_pair) const {
  const double batch_worst = m.sjkr > 0.0 ? plain_normal_lanes<true>(b, count, m) : plain_normal_lanes<false>(b, count, m);
  if (batch_worst > worst) {
    worst = batch_worst;
    for (int q = 0; q < count; ++q) {
      if (b.fx[q] == batch_worst) {
        worst_pair = b.pair[q];
        break;
      }
    }
  }
  return count;
}

// A JKR contact torn off: its springs (the rolling one where a model has it, `spring`) and its last
// radius forgotten.
void Engine::forget_torn_contact(Contact& c, PairHistory& h, bool spring) {
  h.sx = h.sy = h.sz = 0.0;
  c.tangential_loaded = false;
  if (spring) h.mx = h.my = h.mz = 0.0;
  c.spring_loaded = false;
  h.radius = 0.0;
}

// Pass 2 for the rest: cohesion, tear-off, waking, crushing, the worst overlap; what the forces
// need of each kept pair (returns how many, moved to the batch's front). JKR's contacts are solved
// together after the loop (JkrBatch).
int Engine::branching_normals(PairBatch& b, int count, double& worst, std::size_t& worst_pair) {
  const bool remove_crushed = settings_.remove_crushed, spring = spring_rolling_any_;
  const double crush_ratio = settings_.crush_overlap_ratio, wake_speed = settings_.wake_speed;
  const double wake_overlap_ratio = settings_.wake_overlap_ratio;
  const unsigned char* frozen = p_.frozen.data();
  const double* radius = p_.radius.data();
  const double *ux = ux_.data(), *uy = uy_.data(), *uz = uz_.data();
  const int* material = p_.material.data();
  const std::size_t material_count = materials_.size();  // a local: the batch's stores might alias the member
  int kept = 0;
  JkrBatch& jb = thread_jkr_batch();
  jb.count = 0;
  for (int q = 0; q < count; ++q) {
    const std::size_t k = b.pair[q];
    Contact& c = pairs_[k];
    PairHistory& h = histories_[k];
    const std::size_t i = c.i, j = c.j;
    const double ri = radius[i], rj = radius[j];
    const double sum = ri + rj, dist2 = b.dist[q];
    const std::size_t pair_model = model_index(material[i], material[j], material_count);
    const PairModel& m = models_[pair_model];
    if (frozen[i] != frozen[j] && wake_speed > 0.0) {
      // A moving or pressing particle touches a resting one: wake it (only ever set to 1, so
      // threads agree).
      const std::size_t a = frozen[i] ? j : i;
      const double v2 = ux[a] * ux[a] + uy[a] * uy[a] + uz[a] * uz[a];
      const double pressed = sum - std::sqrt(dist2);
      if (v2 > wake_speed * wake_speed || pressed > wake_overlap_ratio * std::min(ri, rj)) {
        std::atomic_ref<unsigned char>(wake_[a == i ? j : i]).store(1, std::memory_order_relaxed);
      }
    }
    const double dist = std::sqrt(dist2);
    const double overlap = sum - dist;
    const double r_star = ri * rj / sum;
    const bool jkr = m.cohesion == Cohesion::jkr;
    if (jkr && !jkr_holds(overlap, static_cast<double>(h.tear_off), c.attached)) {
      forget_torn_contact(c, h, spring);
      continue;
    }
    // Overlap relative to the smaller radius, divided out only for a new worst.
    const double r_small = std::min(ri, rj);
    const bool crushed = remove_crushed && overlap > crush_ratio * r_small;
    if (jkr) {  // solved after the loop (a crushed contact too: its radius is the next step's start)
      const int n = jb.count++;
      jb.slot[n] = crushed ? -1 : kept;
      jb.model[n] = static_cast<int>(pair_model);
      jb.pair[n] = static_cast<std::uint32_t>(k);
      jb.overlap[n] = overlap; jb.r_star[n] = r_star; jb.guess[n] = h.radius;
      jb.e_star[n] = m.jkr.e_star; jb.c[n] = m.jkr.c;
    }
    if (crushed) {
      std::atomic_ref<unsigned char>(crushed_[ri < rj ? i : j]).store(1, std::memory_order_relaxed);
      continue;
    }
    if (overlap > worst * r_small) {
      worst = overlap / r_small;
      worst_pair = k;
    }
    b.pair[kept] = static_cast<std::uint32_t>(k);
    b.i[kept] = c.i; b.j[kept] = c.j;
    b.dx[kept] = b.dx[q]; b.dy[kept] = b.dy[q]; b.dz[kept] = b.dz[q]; b.dist[kept] = dist;
    b.ri[kept] = ri; b.rj[kept] = rj;
    b.zeta[kept] = m.zeta;
    b.tangential_damping[kept] = m.tangential_damping_factor;
    b.rolls[kept] = m.rolling > 0.0 ? 1.0 : 0.0;
    b.rolling_rule[kept] = rolling_rule_of(m.rolling_model);
    b.sx[kept] = h.sx; b.sy[kept] = h.sy; b.sz[kept] = h.sz;
    if (spring) { b.mx[kept] = h.mx; b.my[kept] = h.my; b.mz[kept] = h.mz; }
    if (!jkr) {
      NormalForce normal = hertz_normal(m.e_star, r_star, overlap);
      if (m.cohesion == Cohesion::sjkr) add_sjkr_attraction(normal, m.sjkr, sjkr_contact_area(overlap, dist, ri, rj));
      if (m.cohesion == Cohesion::dmt) add_dmt_attraction(normal, dmt_pull_off_force(r_star, m.gamma));
      store_normal(b, kept, m, r_star, normal);
    }
    ++kept;
  }
  solve_jkr_batch(b, nullptr);
  return kept;
}

// JKR's contacts of a batch (thread_jkr_batch, filled by the second pass) solved together: Newton's steps
// in vector lanes, the robust solver for the lanes they leave; each radius kept for the next step,
// the normal slot of each kept one stored (vectorised where `uniform`, the one pair model, serves
// them all and none was crushed, so that each entry's slot is its place).
void Engine::solve_jkr_batch(PairBatch& b, const PairModel* uniform) {
  JkrBatch& jb = thread_jkr_batch();
  const int count = jb.count;
  if (count == 0) return;
  solve_jkr_lanes(jb, [&](int n) { return jkr_contact_robust(jb.overlap[n], jb.r_star[n], models_[static_cast<std::size_t>(jb.model[n])].jkr); });
  bool in_place = uniform != nullptr;
  for (int n = 0; n < count; ++n) {
    histories_[jb.pair[n]].radius = jb.s[n];
    in_place &= jb.slot[n] == n;
  }
  if (in_place) {
    if (uniform->jkr_stiffness == JkrStiffness::overlap) jkr_normal_lanes<JkrStiffness::overlap>(b, jb, *uniform);
    else jkr_normal_lanes<JkrStiffness::contact_radius>(b, jb, *uniform);
    return;
  }
  for (int n = 0; n < count; ++n) {
    if (jb.slot[n] < 0) continue;
    const PairModel& m = models_[static_cast<std::size_t>(jb.model[n])];
    const double r_star = jb.r_star[n];
    store_normal(b, jb.slot[n], m, r_star,
                 jkr_normal_of(JkrContact{jb.s[n], jb.root[n]}, jkr_pull_off_force(r_star, m.gamma), m.jkr_load, m.e_star, r_star, m.jkr_stiffness,
                               jb.overlap[n]));
  }
}

// Pass 2 where one JKR pair model serves every pair (uniform_jkr_model): what decides each pair's
// fate (its overlap, JKR's hysteresis, crushing) vectorised; then in pair order the flags written
// back, the torn contacts' histories forgotten, the waking (where particles rest), the worst
// overlap, the batch closed over the pairs dropped; the Newton solve as branching_normals's, so the
// same bits. gather_touching left the pairs' ends, radii, springs, flags and last radii.
int Engine::jkr_normals(PairBatch& b, int count, const PairModel& m, double& worst, std::size_t& worst_pair) {
  const bool remove_crushed = settings_.remove_crushed, spring = spring_rolling_any_;
  const double crush_ratio = settings_.crush_overlap_ratio, wake_speed = settings_.wake_speed;
  const double wake_overlap_ratio = settings_.wake_overlap_ratio;
  const double e_star = m.jkr.e_star, c = m.jkr.c;
  JkrBatch& jb = thread_jkr_batch();
#pragma omp simd
  for (int q = 0; q < count; ++q) {
    const double ri = b.ri[q], rj = b.rj[q], sum = ri + rj;
    const double dist = std::sqrt(b.dist[q]);
    const double overlap = sum - dist;
    // jkr_holds, without its branches.
    const bool attached = overlap >= 0.0 || (b.attached[q] != 0.0 && !(overlap < -b.tear_off[q]));
    const bool crushed = remove_crushed && overlap > crush_ratio * std::min(ri, rj);
    b.attached[q] = attached ? 1.0 : 0.0;
    b.fate[q] = !attached ? kTorn : crushed ? kCrushed : kKept;
    b.dist[q] = dist;
    jb.overlap[q] = overlap;
    jb.r_star[q] = ri * rj / sum;
    jb.e_star[q] = e_star;
    jb.c[q] = c;
  }
  const unsigned char* frozen = p_.frozen.data();
  const double *ux = ux_.data(), *uy = uy_.data(), *uz = uz_.data();
  const int model_at = static_cast<int>(model_index(shared_material_, shared_material_, materials_.size()));
  int kept = 0, solved = 0;
  for (int q = 0; q < count; ++q) {
    const std::size_t k = b.pair[q];
    Contact& pair = pairs_[k];
    const std::size_t i = pair.i, j = pair.j;
    const double ri = b.ri[q], rj = b.rj[q], overlap = jb.overlap[q];
    if (wake_speed > 0.0 && frozen[i] != frozen[j]) {  // as branching_normals
      const std::size_t a = frozen[i] ? j : i;
      const double v2 = ux[a] * ux[a] + uy[a] * uy[a] + uz[a] * uz[a];
      if (v2 > wake_speed * wake_speed || overlap > wake_overlap_ratio * std::min(ri, rj)) {
        std::atomic_ref<unsigned char>(wake_[a == i ? j : i]).store(1, std::memory_order_relaxed);
      }
    }
    pair.attached = b.attached[q] != 0.0;
    if (b.fate[q] == kTorn) {
      forget_torn_contact(pair, histories_[k], spring);
      continue;
    }
    // Its place in the JKR batch (the same as in this one until a pair has been torn).
    const int n = solved++;
    const bool crushed = b.fate[q] == kCrushed;
    jb.slot[n] = crushed ? -1 : kept;
    jb.model[n] = model_at;
    jb.pair[n] = static_cast<std::uint32_t>(k);
    if (n != q) {
      jb.overlap[n] = overlap; jb.r_star[n] = jb.r_star[q]; jb.guess[n] = jb.guess[q];
    }
    if (crushed) {
      std::atomic_ref<unsigned char>(crushed_[ri < rj ? i : j]).store(1, std::memory_order_relaxed);
      continue;
    }
    const double r_small = std::min(ri, rj);
    if (overlap > worst * r_small) {
      worst = overlap / r_small;
      worst_pair = k;
    }
    if (kept != q) {
      b.pair[kept] = b.pair[q]; b.i[kept] = b.i[q]; b.j[kept] = b.j[q];
      b.dx[kept] = b.dx[q]; b.dy[kept] = b.dy[q]; b.dz[kept] = b.dz[q]; b.dist[kept] = b.dist[q];
      b.ri[kept] = ri; b.rj[kept] = rj;
      b.sx[kept] = b.sx[q]; b.sy[kept] = b.sy[q]; b.sz[kept] = b.sz[q];
      if (spring) { b.mx[kept] = b.mx[q]; b.my[kept] = b.my[q]; b.mz[kept] = b.mz[q]; }
    }
    ++kept;
  }
  jb.count = solved;
  const double zeta = m.zeta, tangential_damping = m.tangential_damping_factor, rolls = m.rolling > 0.0 ? 1.0 : 0.0;
  const double rolling_rule = rolling_rule_of(m.rolling_model);
#pragma omp simd
  for (int q = 0; q < kept; ++q) {
    b.zeta[q] = zeta;
    b.tangential_damping[q] = tangential_damping;
    b.rolls[q] = rolls;
    b.rolling_rule[q] = rolling_rule;
  }
  solve_jkr_batch(b, &m);
  return kept;
}

// Pass 3: the forces of the kept pairs of the batch.
void Engine::batch_forces(PairBatch& b, int kept) const {
  const double dt = settings_.time_step;
  const bool sync = settings_.integrator == Integrator::Synchronized;
  // The two particles' numbers: from the kinematics records in rows, loaded as vectors, where the
  // records are kept (records_in_use_); else from the particles' arrays, a load per lane.
  const bool rows = records_in_use_;
  if (rows) {
    records_to_rows<kPairBatch>(kinematics_.data()->number, b.i, kept, b.ki);
    records_to_rows<kPairBatch>(kinematics_.data()->number, b.j, kept, b.kj);
  }
  auto of_i = [&](int number, const std::vector<double>& array) { return rows ? b.ki[number] : array.data(); };
  auto of_j = [&](int number, const std::vector<double>& array) { return rows ? b.kj[number] : array.data(); };
  const double *inverse_mass_i = of_i(kInverseMass, p_.inverse_mass), *inverse_mass_j = of_j(kInverseMass, p_.inverse_mass);
  const double *inverse_inertia_i = of_i(kInverseInertia, p_.inverse_inertia);
  const double *inverse_inertia_j = of_j(kInverseInertia, p_.inverse_inertia);
  const double *ux_i = of_i(kUx, ux_), *uy_i = of_i(kUy, uy_), *uz_i = of_i(kUz, uz_);
  const double *ux_j = of_j(kUx, ux_), *uy_j = of_j(kUy, uy_), *uz_j = of_j(kUz, uz_);
  const double *ox_i = of_i(kOx, ox_), *oy_i = of_i(kOy, oy_), *oz_i = of_i(kOz, oz_);
  const double *ox_j = of_j(kOx, ox_), *oy_j = of_j(kOy, oy_), *oz_j = of_j(kOz, oz_);
  const double *vx_i = of_i(kVx, p_.vx), *vy_i = of_i(kVy, p_.vy), *vz_i = of_i(kVz, p_.vz);
  const double *vx_j = of_j(kVx, p_.vx), *vy_j = of_j(kVy, p_.vy), *vz_j = of_j(kVz, p_.vz);
  const double *wx_i = of_i(kWx, p_.wx), *wy_i = of_i(kWy, p_.wy), *wz_i = of_i(kWz, p_.wz);
  const double *wx_j = of_j(kWx, p_.wx), *wy_j = of_j(kWy, p_.wy), *wz_j = of_j(kWz, p_.wz);
  // Pass 3, vectorised: the forces of the batch, without branches (the integrator's choice is a
  // template argument: a branch in the loop, even an invariant one, keeps it scalar). Not inlined:
  // its eight instances inlined into this function ran quick trial 9 11 % slower.
  auto force_pass = [&]<bool kSync, bool kSpring, bool kRows>() __attribute__((noinline)) {
#pragma omp simd
    for (int q = 0; q < kept; ++q) {
      using Index = std::conditional_t<kRows, int, std::uint32_t>;  // into the rows, or the arrays
      const Index i = kRows ? static_cast<Index>(q) : static_cast<Index>(b.i[q]);
      const Index j = kRows ? static_cast<Index>(q) : static_cast<Index>(b.j[q]);
      const double ri = b.ri[q], rj = b.rj[q];
      const double inverse_dist = 1.0 / b.dist[q];
      const double nx = b.dx[q] * inverse_dist, ny = b.dy[q] * inverse_dist, nz = b.dz[q] * inverse_dist;
      const double m_star = 1.0 / (inverse_mass_i[i] + inverse_mass_j[j]);
      // Velocity of i's surface relative to j's at the contact point.
      const double vrx = ux_i[i] - ux_j[j] + (oy_i[i] * ri + oy_j[j] * rj) * nz - (oz_i[i] * ri + oz_j[j] * rj) * ny;
      const double vry = uy_i[i] - uy_j[j] + (oz_i[i] * ri + oz_j[j] * rj) * nx - (ox_i[i] * ri + ox_j[j] * rj) * nz;
      const double vrz = uz_i[i] - uz_j[j] + (ox_i[i] * ri + ox_j[j] * rj) * ny - (oy_i[i] * ri + oy_j[j] * rj) * nx;
      const double vn = vrx * nx + vry * ny + vrz * nz;  // > 0 while approaching
      const double cn = damping_coefficient(b.zeta[q], b.sn[q], m_star);
      const double ct = cn * b.tangential_damping[q];
      const double normal = b.elastic[q] + cn * vn;  // along -n on i
      // The slip over the step from the half-step velocities (p_.v* hold them while forces are
      // computed). They belong to the midpoint of the step, so the synchronised scheme measures
      // the slip about the mid-step normal, which lags the new one by half a step's turn (to
      // first order; its length differs from 1 by O(dt^2)). Plain velocity Verlet takes the new
      // normal, and a small sphere rolling between large ones then gains a spurious slip of order
      // omega r |dn| per step that wedges it in (Vyas et al. 2025; a test).
      double mx = nx, my = ny, mz = nz;
      if constexpr (kSync) {
        const double gx = vx_j[j] - vx_i[i], gy = vy_j[j] - vy_i[i], gz = vz_j[j] - vz_i[i];
        const double gn = gx * nx + gy * ny + gz * nz, turn = 0.5 * dt * inverse_dist;
        mx -= turn * (gx - gn * nx); my -= turn * (gy - gn * ny); mz -= turn * (gz - gn * nz);
      }
      const double hx = vx_i[i] - vx_j[j] + (wy_i[i] * ri + wy_j[j] * rj) * mz - (wz_i[i] * ri + wz_j[j] * rj) * my;
      const double hy = vy_i[i] - vy_j[j] + (wz_i[i] * ri + wz_j[j] * rj) * mx - (wx_i[i] * ri + wx_j[j] * rj) * mz;
      const double hz = vz_i[i] - vz_j[j] + (wx_i[i] * ri + wx_j[j] * rj) * my - (wy_i[i] * ri + wy_j[j] * rj) * mx;
      const double hm = hx * mx + hy * my + hz * mz;
      double slip_x = (hx - hm * mx) * dt, slip_y = (hy - hm * my) * dt, slip_z = (hz - hm * mz) * dt;
      if constexpr (kSync) {  // into the new tangent plane
        const double slip_n = slip_x * nx + slip_y * ny + slip_z * nz;
        slip_x -= slip_n * nx; slip_y -= slip_n * ny; slip_z -= slip_n * nz;
      }
      double sx = b.sx[q], sy = b.sy[q], sz = b.sz[q];
      const auto [ftx, fty, ftz] = tangential_force(sx, sy, sz, nx, ny, nz, slip_x, slip_y, slip_z, vrx - vn * nx, vry - vn * ny,
                                                    vrz - vn * nz, b.st[q], ct, b.limit[q]);
      b.sx[q] = sx; b.sy[q] = sy; b.sz[q] = sz;
      b.fx[q] = -normal * nx + ftx; b.fy[q] = -normal * ny + fty; b.fz[q] = -normal * nz + ftz;
      // Torques of the tangential force about each centre: r_i n x F_t and r_j n x F_t.
      const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
      b.tix[q] = ri * cx; b.tiy[q] = ri * cy; b.tiz[q] = ri * cz;
      b.tjx[q] = rj * cx; b.tjy[q] = rj * cy; b.tjz[q] = rj * cz;
      // Constant rolling torque against the relative rotation, capped so that it cannot reverse it
      // within one step (which would make it chatter).
      const double rwx = ox_i[i] - ox_j[j], rwy = oy_i[i] - oy_j[j], rwz = oz_i[i] - oz_j[j];
      const double w = std::sqrt(rwx * rwx + rwy * rwy + rwz * rwz);
      const double torque = rolling_torque_per_rate(b.rolling_limit[q], w, dt, inverse_inertia_i[i] + inverse_inertia_j[j]);
      b.rolls[q] = (b.rolls[q] > 0.0) & (w > 0.0) ? 1.0 : 0.0;  // w = 0 left its torque NaN
      b.rx[q] = torque * rwx; b.ry[q] = torque * rwy; b.rz[q] = torque * rwz;
      if constexpr (kSpring) {
        // epsd2's spring where the pair's model names it, in place of that torque: grown by the
        // rotation over the step (the half-step rates), about the normal.
        double mx = b.mx[q], my = b.my[q], mz = b.mz[q];
        rolling_spring_torque(mx, my, mz, nx, ny, nz, wx_i[i] - wx_j[j], wy_i[i] - wy_j[j], wz_i[i] - wz_j[j], b.st[q], ri * rj / (ri + rj),
                              dt, b.rolling_limit[q]);
        const bool springs = b.rolling_rule[q] == kSpringRolling;
        b.mx[q] = springs ? mx : b.mx[q]; b.my[q] = springs ? my : b.my[q]; b.mz[q] = springs ? mz : b.mz[q];
        b.rx[q] = springs ? mx : b.rx[q]; b.ry[q] = springs ? my : b.ry[q]; b.rz[q] = springs ? mz : b.rz[q];
        b.rolls[q] = springs ? 1.0 : b.rolls[q];
      }
    }
  };
  auto with_source = [&]<bool kSync, bool kSpring>() {
    if (rows) force_pass.template operator()<kSync, kSpring, true>();
    else force_pass.template operator()<kSync, kSpring, false>();
  };
  if (spring_rolling_any_) {
    if (sync) with_source.template operator()<true, true>();
    else with_source.template operator()<false, true>();
  } else if (sync) {
    with_source.template operator()<true, false>();
  } else {
    with_source.template operator()<false, false>();
  }
}

// After pass 3, where a pair model names edem: EDEM's rolling torques in place of the shared one
// against the relative rotation that pass 3 computed (kept for the others): each particle's own
// torque mu_r L R (its own radius) against its own rotation, capped to stop that rotation within a
// step. The torque taken from i goes to b.r*, the one added to j to b.q*.
void Engine::edem_rolling_torques(PairBatch& b, int kept) const {
  const double dt = settings_.time_step;
  const double *inverse_inertia = p_.inverse_inertia.data(), *ox = ox_.data(), *oy = oy_.data(), *oz = oz_.data();
  for (int q = 0; q < kept; ++q) {
    b.qx[q] = b.rx[q]; b.qy[q] = b.ry[q]; b.qz[q] = b.rz[q];
    if (b.rolling_rule[q] != kEdemRolling) continue;
    const std::uint32_t i = b.i[q], j = b.j[q];
    const double ri = b.ri[q], rj = b.rj[q];
    const double per_lever = b.rolling_limit[q] * (ri + rj) / (ri * rj);  // mu_r L (the limit held mu_r R* L)
    const double wi = std::sqrt(ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i]);
    const double wj = std::sqrt(ox[j] * ox[j] + oy[j] * oy[j] + oz[j] * oz[j]);
    const double ti = edem_rolling_torque_per_rate(per_lever, ri, wi, dt, inverse_inertia[i]);
    const double tj = edem_rolling_torque_per_rate(per_lever, rj, wj, dt, inverse_inertia[j]);
    b.rx[q] = ti * ox[i]; b.ry[q] = ti * oy[i]; b.rz[q] = ti * oz[i];     // taken from i
    b.qx[q] = -tj * ox[j]; b.qy[q] = -tj * oy[j]; b.qz[q] = -tj * oz[j];  // added to j
    b.rolls[q] = per_lever > 0.0 ? 1.0 : 0.0;
  }
}

// Pass 4: the batch's forces into the particles' sums, pair after pair (or into the spill and
// deferred lists, see pair_forces_team).
void Engine::add_batch(const PairBatch& b, int kept, std::size_t thread) {
  Contact* pairs = pairs_.data();
  PairHistory* histories = histories_.data();
  const bool spring = spring_rolling_any_;
  auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v) << 1; };  // the sign shifted out: -0 is no spring
  for (int q = 0; q < kept; ++q) {
    Contact& c = pairs[b.pair[q]];
    PairHistory& h = histories[b.pair[q]];
    h.sx = b.sx[q]; h.sy = b.sy[q]; h.sz = b.sz[q];
    c.tangential_loaded = (bits(b.sx[q]) | bits(b.sy[q]) | bits(b.sz[q])) != 0;
    if (spring) {
      h.mx = b.mx[q]; h.my = b.my[q]; h.mz = b.mz[q];
      c.spring_loaded = true;
    }
  }
  const ForceSums sums_of{p_.fx.data(), p_.fy.data(), p_.fz.data(), p_.tx.data(), p_.ty.data(), p_.tz.data()};
  std::vector<Spill>& spill = spills_[thread].items;
  std::vector<Spill>& deferral = deferrals_[thread].items;
  const unsigned char* deferred = deferred_.data();
  const std::uint32_t owned_end = static_cast<std::uint32_t>(owner_cut_[thread + 1]);
  const double *rjx = edem_rolling_any_ ? b.qx : b.rx, *rjy = edem_rolling_any_ ? b.qy : b.ry, *rjz = edem_rolling_any_ ? b.qz : b.rz;
  // The batch's numbers read into locals first (read between two updates of one sum, they might
  // alias it). One thread owns every particle and defers none: its loop tests neither.
  auto sums = [&]<bool kAlone>() {
    for (int q = 0; q < kept; ++q) {
      const std::uint32_t i = b.i[q], j = b.j[q];
      const bool rolls = b.rolls[q] != 0.0;
      const double force[3] = {b.fx[q], b.fy[q], b.fz[q]};
      const double torque_i[3] = {b.tix[q], b.tiy[q], b.tiz[q]}, torque_j[3] = {b.tjx[q], b.tjy[q], b.tjz[q]};
      const double rolling_i[3] = {b.rx[q], b.ry[q], b.rz[q]}, rolling_j[3] = {rjx[q], rjy[q], rjz[q]};
      if (kAlone || !deferred[i]) {
        add_share(sums_of, i, 1.0, force, torque_i, rolls, -1.0, rolling_i);
      } else {
        deferral.push_back({i, true, rolls, {force[0], force[1], force[2]}, {torque_i[0], torque_i[1], torque_i[2]},
                            {rolling_i[0], rolling_i[1], rolling_i[2]}});
      }
      if (kAlone || (j < owned_end && !deferred[j])) {
        add_share(sums_of, j, -1.0, force, torque_j, rolls, 1.0, rolling_j);
      } else {
        (j < owned_end ? deferral : spill)
            .push_back({j, false, rolls, {force[0], force[1], force[2]}, {torque_j[0], torque_j[1], torque_j[2]},
                        {rolling_j[0], rolling_j[1], rolling_j[2]}});
      }
    }
  };
  if (pair_cut_.size() == 2) sums.template operator()<true>();
  else sums.template operator()<false>();
}

// After the team's barrier: each thread's deferred particles get their shares in list order.
void Engine::add_deferred_shares(int threads) {
  const bool waking = settings_.wake_speed > 0.0;
  // Each thread's deferred particles: first what the earlier threads gave them (their pairs come
  // first in the list), thread after thread, then its own deferred shares, in list order.
  for (const std::size_t part : ThreadParts(threads)) {
    const std::uint32_t begin = static_cast<std::uint32_t>(owner_cut_[part]), end = static_cast<std::uint32_t>(owner_cut_[part + 1]);
    const ForceSums sums_of{p_.fx.data(), p_.fy.data(), p_.fz.data(), p_.tx.data(), p_.ty.data(), p_.tz.data()};
    auto apply = [&](const Spill& e) {
      add_share(sums_of, e.particle, e.as_i ? 1.0 : -1.0, e.force, e.torque, e.rolls, e.as_i ? -1.0 : 1.0, e.rolling);
    };
    for (std::size_t earlier = 0; earlier < part; ++earlier) {
      for (const Spill& e : spills_[earlier].items) {
        if (e.particle >= begin && e.particle < end) apply(e);
      }
    }
    for (const Spill& e : deferrals_[part].items) apply(e);
    // The frozen particles that a pair of any thread woke (set before the barrier).
    if (waking) {
      for (std::uint32_t i = begin; i < end; ++i) {
        if (wake_[i]) p_.frozen[i] = 0;
      }
    }
  }
}

void Engine::finish_contact_forces() {
  double worst = 0.0;
  std::size_t worst_pair = 0;
  for (std::size_t t = 0; t < worst_of_.size(); ++t) {
    if (worst_of_[t] > worst) {
      worst = worst_of_[t];
      worst_pair = worst_pair_of_[t];
    }
  }
  if (worst > settings_.max_overlap_ratio) {
    const Contact& c = pairs_[worst_pair];
    throw SimulationError(fmt::format("particles {} and {} overlap by {:.1f}% of the smaller radius at step {} (t = {:.6g} s): "
                                      "the time step is too large or the particles too soft",
                                      p_.id[c.i], p_.id[c.j], 100.0 * worst, step_, time_));
  }
  if (!wall_failure_.empty()) throw SimulationError(wall_failure_);
  if (settings_.remove_crushed && std::find(crushed_.begin(), crushed_.end(), 1) != crushed_.end()) built_x_.clear();  // remove them next step
}

}  // namespace ptdoe::dem
