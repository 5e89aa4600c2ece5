#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <omp.h>

namespace ptdoe::dem {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = std::numbers::pi;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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

}  // namespace

// The pair loop goes through the listed pairs in batches. A scalar pass keeps the touching pairs
// (without a branch per pair: whether a listed pair touches is a coin toss the branch predictor
// loses); a second scalar pass does what must branch (the JKR Newton solve, tear-off, waking,
// crushing, the worst overlap); a vectorised pass computes the forces of the whole batch; a last
// scalar pass adds them to the particles in pair order, so every sum, and every bit of the result,
// is that of one pair after another.
constexpr int kPairBatch = 256;
constexpr double kEdemRolling = 1.0, kSpringRolling = 2.0;  // PairBatch::rolling_rule
double rolling_rule_of(Rolling model) { return model == Rolling::edem ? kEdemRolling : model == Rolling::epsd2 ? kSpringRolling : 0.0; }
struct PairBatch {
  // In: the pair (its list index and particles), centre offset j - i, distance, radii, stiffnesses,
  // damping ratio, elastic force, Coulomb and rolling limits, the spring before the step.
  std::uint32_t pair[kPairBatch], i[kPairBatch], j[kPairBatch];
  alignas(64) double dx[kPairBatch], dy[kPairBatch], dz[kPairBatch], dist[kPairBatch], ri[kPairBatch], rj[kPairBatch];
  alignas(64) double sn[kPairBatch], st[kPairBatch], zeta[kPairBatch], tangential_damping[kPairBatch];
  alignas(64) double elastic[kPairBatch], limit[kPairBatch], rolling_limit[kPairBatch], rolls[kPairBatch];
  // The pair model's rolling rule where the vectorised pass does not apply it (rolling_after_forces):
  // 0 cdt (or none), else kEdemRolling or kSpringRolling.
  alignas(64) double rolling_rule[kPairBatch];
  // Out: the force on i, the torques of the tangential force on i and j, the rolling torque on i
  // (applied where `rolls`), the spring after the step (in place of the one before).
  alignas(64) double fx[kPairBatch], fy[kPairBatch], fz[kPairBatch];
  alignas(64) double tix[kPairBatch], tiy[kPairBatch], tiz[kPairBatch], tjx[kPairBatch], tjy[kPairBatch], tjz[kPairBatch];
  alignas(64) double rx[kPairBatch], ry[kPairBatch], rz[kPairBatch];
  alignas(64) double qx[kPairBatch], qy[kPairBatch], qz[kPairBatch];  // edem's and epsd2's rolling: the torque added on j
  alignas(64) double sx[kPairBatch], sy[kPairBatch], sz[kPairBatch];
};
namespace {

// One per thread (OpenMP's threads persist), so engines on different threads never share one.
thread_local PairBatch pair_batch;

// The JKR contacts of a batch, gathered by the branching pass and solved together: Newton's steps
// (jkr_newton_step) run over all of them in vector lanes while any still moves; the few it leaves
// (state -1 or 0) go to the robust solver one by one. Each lane does what the scalar
// jkr_contact_fast does for it, so the bits are the same.
struct JkrBatch {
  int count = 0;
  int slot[kPairBatch];    // the pair's place in the batch's kept list (-1: crushed, solved for its radius only)
  int model[kPairBatch];   // its pair model's index
  int state[kPairBatch];   // jkr_newton_step's: 1 converged, 0 going on, -1 for the robust solver
  std::uint32_t pair[kPairBatch];
  alignas(64) double overlap[kPairBatch], r_star[kPairBatch], inverse_r[kPairBatch], e_star[kPairBatch], c[kPairBatch];
  alignas(64) double guess[kPairBatch], s[kPairBatch], root[kPairBatch];
};
thread_local JkrBatch jkr_batch;

// Newton's steps from each contact's last radius (`guess`; none: state -1 for the robust solver),
// until every lane has converged or failed, or kJkrNewtonSteps.
void run_jkr_newton(JkrBatch& jb) {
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

}  // namespace

Engine::Engine(std::vector<Material> materials, std::vector<std::vector<Interaction>> interactions, EngineSettings settings)
    : materials_(std::move(materials)), settings_(settings) {
  const std::size_t n = materials_.size();
  if (interactions.size() != n) throw std::invalid_argument("one row of interactions per material is needed");
  models_.resize(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    if (interactions[a].size() != n) throw std::invalid_argument("one interaction per pair of materials is needed");
    for (std::size_t b = 0; b < n; ++b) {
      const Interaction& i = interactions[a][b];
      PairModel m;
      m.e_star = effective_youngs_modulus(materials_[a], materials_[b]);
      m.g_star = effective_shear_modulus(materials_[a], materials_[b]);
      m.zeta = damping_ratio_for_restitution(i.restitution);
      m.friction = i.friction;
      m.rolling = i.rolling == Rolling::none ? 0.0 : i.rolling_friction;
      m.rolling_model = i.rolling;
      m.jkr_repulsive_load = i.jkr_load == JkrLoad::repulsive;
      rolling_pass_any_ = rolling_pass_any_ || i.rolling == Rolling::edem || i.rolling == Rolling::epsd2;
      m.gamma = i.work_of_adhesion;
      m.sjkr = i.cohesion_energy_density;
      if (!(m.sjkr >= 0.0) || !(m.gamma >= 0.0)) throw std::invalid_argument("cohesion parameters must not be negative");
      // The model is the one named; its parameter set and the others' zero (nothing is guessed).
      const bool takes_gamma = i.cohesion == Cohesion::jkr || i.cohesion == Cohesion::dmt;
      if (takes_gamma ? !(m.gamma > 0.0) || m.sjkr != 0.0
                      : i.cohesion == Cohesion::sjkr ? !(m.sjkr > 0.0) || m.gamma != 0.0 : m.gamma != 0.0 || m.sjkr != 0.0) {
        throw std::invalid_argument(
            "the cohesion model and its parameter disagree: jkr and dmt take work_of_adhesion > 0, sjkr cohesion_energy_density > 0, "
            "none neither");
      }
      if (i.rolling == Rolling::none && i.rolling_friction != 0.0) throw std::invalid_argument("rolling_friction is set without a rolling model");
      // Tear-off distance = factor * cbrt(R*), from eq. 5 with F_po = 1.5 pi R* Gamma.
      // (JKR's alone: DMT's attraction ends where the surfaces part.)
      m.tear_off_factor = i.cohesion == Cohesion::jkr ? std::cbrt(27.0 * kPi * kPi * m.gamma * m.gamma / (64.0 * m.e_star * m.e_star)) : 0.0;
      m.tangential_damping_factor = std::sqrt(4.0 * m.g_star / m.e_star);
      if (i.cohesion == Cohesion::jkr) m.jkr = JkrConstants(m.e_star, m.gamma);
      m.cohesion = i.cohesion;
      models_[a * n + b] = m;
    }
  }
}

std::size_t Engine::add_particle(Vec3 position, double radius, int material, Vec3 velocity, Vec3 spin) {
  if (!(radius > 0.0)) throw std::invalid_argument("particle radius must be positive");
  if (material < 0 || static_cast<std::size_t>(material) >= materials_.size()) throw std::invalid_argument("unknown material");
  const double mass = 4.0 / 3.0 * kPi * radius * radius * radius * materials_[static_cast<std::size_t>(material)].density;
  if (settings_.periodic_y) {  // into the period once; the steps then wrap by one length at most
    const double length = settings_.period_high_y - settings_.period_low_y;
    position.y -= length * std::floor((position.y - settings_.period_low_y) / length);
  }
  p_.x.push_back(position.x); p_.y.push_back(position.y); p_.z.push_back(position.z);
  p_.vx.push_back(velocity.x); p_.vy.push_back(velocity.y); p_.vz.push_back(velocity.z);
  p_.wx.push_back(spin.x); p_.wy.push_back(spin.y); p_.wz.push_back(spin.z);
  for (auto* f : {&p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz}) f->push_back(0.0);
  p_.radius.push_back(radius);
  p_.mass.push_back(mass);
  p_.inverse_mass.push_back(1.0 / mass);
  p_.inverse_inertia.push_back(1.0 / (0.4 * mass * radius * radius));
  p_.material.push_back(material);
  p_.id.push_back(next_id_++);
  p_.frozen.push_back(0);
  for (auto& states : wall_states_) states.emplace_back();
  forces_valid_ = false;
  built_x_.clear();  // force a neighbour build
  return p_.size() - 1;
}

void Engine::replace_wall(std::size_t wall, Wall replacement) {
  walls_.at(wall) = std::move(replacement);
  built_x_.clear();  // force a neighbour build: the wall's candidates may differ
}

void Engine::set_frozen(const std::vector<unsigned char>& frozen) {
  if (frozen.size() != p_.size()) throw std::invalid_argument("one frozen flag per particle is needed");
  for (std::size_t i = 0; i < frozen.size(); ++i) {
    p_.frozen[i] = frozen[i] ? 1 : 0;
    if (!p_.frozen[i]) continue;
    p_.vx[i] = p_.vy[i] = p_.vz[i] = p_.wx[i] = p_.wy[i] = p_.wz[i] = 0.0;
    if (i < ux_.size()) ux_[i] = uy_[i] = uz_[i] = ox_[i] = oy_[i] = oz_[i] = 0.0;
  }
}

std::size_t Engine::frozen_count() const {
  std::size_t count = 0;
  for (unsigned char f : p_.frozen) count += f;
  return count;
}

std::size_t Engine::add_wall(Wall wall) {
  walls_.push_back(std::move(wall));
  wall_states_.emplace_back(p_.size());
  forces_valid_ = false;
  return walls_.size() - 1;
}

void Engine::remove_outside() {
  const Vec3& lo = settings_.domain_low;
  const Vec3& hi = settings_.domain_high;
  std::size_t kept = 0;
  const std::size_t n = p_.size();
  survivors_.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside = p_.x[i] >= lo.x && p_.x[i] <= hi.x && p_.y[i] >= lo.y && p_.y[i] <= hi.y && p_.z[i] >= lo.z && p_.z[i] <= hi.z;
    if (!inside) continue;
    if (i < crushed_.size() && crushed_[i]) {
      ++crushed_count_;
      continue;
    }
    survivors_[i] = true;
    if (kept != i) {
      for (auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz, &p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty,
                      &p_.tz, &p_.radius, &p_.mass, &p_.inverse_mass, &p_.inverse_inertia}) {
        (*v)[kept] = (*v)[i];
      }
      p_.material[kept] = p_.material[i];
      p_.id[kept] = p_.id[i];
      p_.frozen[kept] = p_.frozen[i];
      for (auto& states : wall_states_) states[kept] = states[i];
    }
    ++kept;
  }
  if (kept == n) return;
  for (auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz, &p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz,
                  &p_.radius, &p_.mass, &p_.inverse_mass, &p_.inverse_inertia}) {
    v->resize(kept);
  }
  p_.material.resize(kept);
  p_.id.resize(kept);
  p_.frozen.resize(kept);
  for (auto& states : wall_states_) states.resize(kept);
  // Pair histories refer to old indices; renumber those whose particles both survive.
  std::vector<std::int64_t> new_index(n, -1);
  for (std::size_t i = 0, k = 0; i < n; ++i) {
    if (k < kept && survivors_[i]) new_index[i] = static_cast<std::int64_t>(k++);
  }
  std::vector<Contact> renumbered;
  for (const auto& c : pairs_) {
    if (new_index[c.i] < 0 || new_index[c.j] < 0) continue;
    Contact moved = c;
    moved.i = static_cast<std::uint32_t>(new_index[c.i]);
    moved.j = static_cast<std::uint32_t>(new_index[c.j]);
    renumbered.push_back(moved);
  }
  pairs_.swap(renumbered);
  pair_cut_.clear();
  crushed_.clear();
}

std::vector<std::pair<std::size_t, std::size_t>> Engine::candidate_pairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& c : pairs_) out.emplace_back(c.i, c.j);
  return out;
}

double Engine::largest_tear_off(double r_max) const {
  double tear_off = 0.0;
  for (const auto& m : models_) tear_off = std::max(tear_off, m.tear_off_factor * std::cbrt(r_max));
  return tear_off;
}

namespace {

// The bits of v (< 2^21) spread to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

void Engine::sort_spatially(double cell, double reach) {
  const std::size_t n = p_.size();
  if (n < 2 || !(cell > 0.0)) return;
  double lo_x = p_.x[0], lo_y = p_.y[0], lo_z = p_.z[0], hi_x = lo_x, hi_y = lo_y, hi_z = lo_z;
  for (std::size_t i = 1; i < n; ++i) {
    lo_x = std::min(lo_x, p_.x[i]); lo_y = std::min(lo_y, p_.y[i]); lo_z = std::min(lo_z, p_.z[i]);
    hi_x = std::max(hi_x, p_.x[i]); hi_y = std::max(hi_y, p_.y[i]); hi_z = std::max(hi_z, p_.z[i]);
  }
  // Slabs across the axis along which the particles spread widest (a periodic axis's spread
  // counted half: a cut across it meets the wrap too), that is across the smallest cross-section:
  // threads own consecutive stretches of the order, so their cuts are planes of that section.
  // Slabs about a pair's reach thick keep the particles that a cut's far side lends to the near
  // side's pairs in a short stretch after the cut; in Morton order alone they were spread over the
  // whole far side, whose owner then had to take back a cache line of each state array for each of
  // them every step. (Poured bed, 3.9 um cells: slabs of 31 um, the reach of two median particles,
  // lent lines 105 an array; of 124 um, the largest pair's reach, 185; one thread as fast with
  // either.) The order does not depend on the thread count, so neither do the results.
  // The spread: the span of the middle half of the particles (the box's extent follows a few stray
  // particles: a settled bed with some still falling spans as much height as width, yet a cut
  // across its height meets its whole floor area).
  auto middle_half = [&](const std::vector<double>& v) {
    std::vector<double> c(v);
    const auto quarter = c.begin() + static_cast<long>(n / 4), three_quarters = c.begin() + static_cast<long>(3 * n / 4);
    std::nth_element(c.begin(), quarter, c.end());
    const double low = *quarter;
    std::nth_element(quarter, three_quarters, c.end());
    return *three_quarters - low;
  };
  const double extents[3] = {hi_x - lo_x, hi_y - lo_y, hi_z - lo_z};
  const double across[3] = {middle_half(p_.x), settings_.periodic_y ? 0.5 * middle_half(p_.y) : middle_half(p_.y), middle_half(p_.z)};
  const int widest = across[0] >= across[1] && across[0] >= across[2] ? 0 : across[1] >= across[2] ? 1 : 2;
  // Cells a little smaller than `cell`, so that the extent across the slabs spans a power of two of
  // them, and that axis's bit highest in each triple of the Morton key within a slab.
  double levels = std::ceil(std::log2(std::max(extents[widest] / cell, 1.0)));
  levels = std::min(levels, 21.0);
  const double fine = extents[widest] > 0.0 ? extents[widest] * (1.0 + 1e-12) / std::exp2(levels) : cell;
  const int slab_shift = static_cast<int>(std::ceil(std::log2(std::max(reach / fine, 1.0))));  // slab = 2^shift cells
  auto bin = [fine](double v, double lo) {
    const double b = (v - lo) / fine;
    return b > 0.0 ? static_cast<std::uint64_t>(std::min(b, 2097151.0)) : std::uint64_t{0};  // 21 bits a coordinate
  };
  // The slab axis in the top place of each triple, the others below in x, y, z order.
  int place[3];
  for (int d = 0, below = 1; d < 3; ++d) place[d] = d == widest ? 2 : below--;
  struct Keyed {
    std::uint64_t slab, key;
    std::uint32_t index;  // the last key: ties keep the old order
    bool operator<(const Keyed& o) const { return slab != o.slab ? slab < o.slab : key != o.key ? key < o.key : index < o.index; }
  };
  std::vector<Keyed> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t b[3] = {bin(p_.x[i], lo_x), bin(p_.y[i], lo_y), bin(p_.z[i], lo_z)};
    const std::uint64_t key = spread_bits(b[0]) << place[0] | spread_bits(b[1]) << place[1] | spread_bits(b[2]) << place[2];
    keyed[i] = {slab_shift < 64 ? b[widest] >> slab_shift : 0, key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  bool unchanged = true;
  for (std::size_t k = 0; k < n && unchanged; ++k) unchanged = keyed[k].index == k;
  if (unchanged) return;
  std::vector<std::uint32_t> where(n);  // old index -> new
  for (std::size_t k = 0; k < n; ++k) where[keyed[k].index] = static_cast<std::uint32_t>(k);
  auto permute = [&](auto& v) {
    if (v.size() != n) return;  // not in use
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[keyed[k].index];
  };
  for (auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz, &p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz,
                  &p_.radius, &p_.mass, &p_.inverse_mass, &p_.inverse_inertia, &ux_, &uy_, &uz_, &ox_, &oy_, &oz_, &built_x_, &built_y_,
                  &built_z_}) {
    permute(*v);
  }
  permute(p_.material);
  permute(p_.id);
  permute(p_.frozen);
  permute(crushed_);
  for (auto& states : wall_states_) permute(states);
  // Pairs keep i < j: a swapped pair's springs, of the slip and the rotation of i relative to j,
  // turn round.
  for (auto& c : pairs_) {
    c.i = where[c.i];
    c.j = where[c.j];
    if (c.i > c.j) {
      std::swap(c.i, c.j);
      c.sx = -c.sx; c.sy = -c.sy; c.sz = -c.sz;
      c.mx = -c.mx; c.my = -c.my; c.mz = -c.mz;
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
}

namespace {

// The multi-level grid of a neighbour build. Levels by radius: level k holds radii in
// [r_min 2^k, r_min 2^(k+1)), each with its own grid of cells one largest-diameter-plus-reach
// wide, so small particles search small cells; y split into whole cells of the period when it is
// periodic.
struct Grid {
  double h = 1.0;
  double hy = 1.0;  // the y cell size (the period split into whole cells when y is periodic)
  long nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> start, items;  // each cell's particles: items[start[c] .. start[c + 1])
};
struct LevelGrids {
  std::vector<int> level;  // each particle's
  int levels = 1;
  std::vector<double> level_r_max;
  Vec3 lo, hi;
  bool periodic = false;
  std::vector<Grid> grid;  // one per level

  LevelGrids(const Particles& p, double r_min, double extra, bool periodic_y, double low_y, double high_y);
  // Calls visit(q) for every particle q in the cells that particle `i` reaches on its own level
  // and the larger ones (on its own level only q > i: each pair once), `extra` beyond touching.
  template <class Visit>
  void visit_near(const Particles& p, std::size_t i, double extra, Visit&& visit) const;
  long cell_x(const Grid& g, double x) const { return std::clamp(static_cast<long>(std::floor((x - lo.x) / g.h)), 0L, g.nx - 1); }
  long cell_z(const Grid& g, double z) const { return std::clamp(static_cast<long>(std::floor((z - lo.z) / g.h)), 0L, g.nz - 1); }
  long cell_y(const Grid& g, double y) const {
    const long c = static_cast<long>(std::floor((y - lo.y) / g.hy));
    if (!periodic) return std::clamp(c, 0L, g.ny - 1);
    return ((c % g.ny) + g.ny) % g.ny;
  }
};

LevelGrids::LevelGrids(const Particles& p, double r_min, double extra, bool periodic_y, double low_y, double high_y)
    : periodic(periodic_y) {
  const std::size_t n = p.size();
  level.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    level[i] = std::max(0, static_cast<int>(std::floor(std::log2(p.radius[i] / r_min))));
    levels = std::max(levels, level[i] + 1);
  }
  level_r_max.assign(static_cast<std::size_t>(levels), 0.0);
  for (std::size_t i = 0; i < n; ++i) level_r_max[static_cast<std::size_t>(level[i])] = std::max(level_r_max[static_cast<std::size_t>(level[i])], p.radius[i]);
  lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  hi = {-lo.x, -lo.y, -lo.z};
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min(lo.x, p.x[i]), std::min(lo.y, p.y[i]), std::min(lo.z, p.z[i])};
    hi = {std::max(hi.x, p.x[i]), std::max(hi.y, p.y[i]), std::max(hi.z, p.z[i])};
  }
  if (periodic) {
    lo.y = low_y;
    hi.y = high_y;
  }
  grid.resize(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels; ++l) {
    Grid& g = grid[static_cast<std::size_t>(l)];
    if (level_r_max[static_cast<std::size_t>(l)] == 0.0) continue;
    g.h = 2.0 * level_r_max[static_cast<std::size_t>(l)] + extra;
    // Cap the cell count: a sparse cloud spread over a large box uses bigger cells.
    for (;;) {
      g.nx = static_cast<long>((hi.x - lo.x) / g.h) + 1;
      g.ny = periodic ? std::max(1L, static_cast<long>((hi.y - lo.y) / g.h)) : static_cast<long>((hi.y - lo.y) / g.h) + 1;
      g.hy = periodic ? (hi.y - lo.y) / static_cast<double>(g.ny) : g.h;
      g.nz = static_cast<long>((hi.z - lo.z) / g.h) + 1;
      if (g.nx * g.ny * g.nz <= std::max<long>(64, 8 * static_cast<long>(n))) break;
      g.h *= 1.5;
    }
    const std::size_t cells = static_cast<std::size_t>(g.nx * g.ny * g.nz);
    g.start.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (level[i] != l) continue;
      const long c = cell_x(g, p.x[i]) + g.nx * (cell_y(g, p.y[i]) + g.ny * cell_z(g, p.z[i]));
      cell[i] = static_cast<std::uint32_t>(c);
      ++g.start[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
    g.items.resize(g.start[cells]);
    std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (level[i] == l) g.items[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
  }
}


template <class Visit>
void LevelGrids::visit_near(const Particles& p, std::size_t i, double extra, Visit&& visit) const {
  for (int l = level[i]; l < levels; ++l) {
    const Grid& g = grid[static_cast<std::size_t>(l)];
    if (g.start.empty()) continue;
    const double reach = p.radius[i] + level_r_max[static_cast<std::size_t>(l)] + extra;
    const long x0 = cell_x(g, p.x[i] - reach), x1 = cell_x(g, p.x[i] + reach);
    long y0 = 0, y1 = 0;
    if (periodic) {
      // Cells by unwrapped index; each wrapped cell is visited once even when the reach spans the period.
      y0 = static_cast<long>(std::floor((p.y[i] - reach - lo.y) / g.hy));
      y1 = static_cast<long>(std::floor((p.y[i] + reach - lo.y) / g.hy));
      if (y1 - y0 + 1 >= g.ny) {
        y0 = 0;
        y1 = g.ny - 1;
      }
    } else {
      y0 = cell_y(g, p.y[i] - reach);
      y1 = cell_y(g, p.y[i] + reach);
    }
    const long z0 = cell_z(g, p.z[i] - reach), z1 = cell_z(g, p.z[i] + reach);
    for (long cz = z0; cz <= z1; ++cz) {
      for (long cyu = y0; cyu <= y1; ++cyu) {
        const long cy = periodic ? ((cyu % g.ny) + g.ny) % g.ny : cyu;
        for (long cx = x0; cx <= x1; ++cx) {
          const std::size_t c = static_cast<std::size_t>(cx + g.nx * (cy + g.ny * cz));
          for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
            const std::uint32_t q = g.items[k];
            if (l == level[i] && q <= i) continue;
            visit(q);
          }
        }
      }
    }
  }
}

}  // namespace

void Engine::build_neighbours() {
  const auto start = Clock::now();
  const std::size_t n = p_.size();
  // Reach beyond touching: the skin, plus the JKR tear-off distance of the largest pair.
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (double r : p_.radius) {
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  const double extra = settings_.skin + largest_tear_off(r_max);
  shared_material_ = n > 0 ? p_.material[0] : -1;
  for (std::size_t i = 1; i < n && shared_material_ >= 0; ++i) {
    if (p_.material[i] != shared_material_) shared_material_ = -1;
  }
  if (settings_.sort_every > 0 && builds_ % settings_.sort_every == 0 && n > 1) {
    std::vector<double> radii(p_.radius);
    std::nth_element(radii.begin(), radii.begin() + static_cast<long>(n / 2), radii.end());
    sort_spatially(2.0 * r_min + extra, 2.0 * radii[n / 2] + extra);
  }

  const LevelGrids grids(p_, r_min, extra, settings_.periodic_y, settings_.period_low_y, settings_.period_high_y);
  // Each thread searches a static share of the particles and sorts what it finds by the thread
  // whose range of i (an even share) the pair falls in; each thread then joins the pairs of its
  // range into the list in (i, j) order, caches their tear-off distances and carries their
  // histories over. The list does not depend on which thread found a pair.
  const int threads = std::max(1, settings_.threads);
  const std::size_t parts = static_cast<std::size_t>(threads);
  struct Ends {
    std::uint32_t i, j;
  };
  std::vector<std::vector<std::vector<Ends>>> found_by(parts, std::vector<std::vector<Ends>>(parts));
  std::vector<std::size_t> range_start(parts + 1), range_pairs(parts + 1, 0);
  for (std::size_t u = 0; u <= parts; ++u) range_start[u] = n * u / parts;
  std::vector<std::vector<std::size_t>> first_of(parts);  // per range: where each i's pairs start
  std::vector<Contact> found;
  const std::vector<Contact>& old = pairs_;
  const long count = static_cast<long>(n);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
  auto& mine = found_by[static_cast<std::size_t>(omp_get_thread_num())];
  for (auto& part : mine) part.reserve(2 * (old.size() + n) / (parts * parts) + 16);
#pragma omp for schedule(static)
  for (long pp = 0; pp < count; ++pp) {
    const std::size_t p = static_cast<std::size_t>(pp);
    grids.visit_near(p_, p, extra, [&](std::uint32_t q) {
      const double dx = p_.x[q] - p_.x[p], dy = wrap_dy(p_.y[q] - p_.y[p]), dz = p_.z[q] - p_.z[p];
      const double cut = p_.radius[p] + p_.radius[q] + extra;
      if (dx * dx + dy * dy + dz * dz < cut * cut) {
        const std::size_t i = std::min<std::size_t>(p, q);
        std::size_t u = 0;
        while (i >= range_start[u + 1]) ++u;
        mine[u].push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(std::max<std::size_t>(p, q))});
      }
    });
  }
  // (The loop's end waits for every thread.) Counted into one bucket per i of the range, each
  // bucket (a few pairs) then sorted by j: linear where a comparison sort of the whole list took
  // a tenth of the build.
  for (const std::size_t u : ThreadParts(threads)) {
    const std::size_t begin = range_start[u], end = range_start[u + 1];
    std::vector<std::size_t>& first = first_of[u];
    first.assign(end - begin + 1, 0);
    for (std::size_t t = 0; t < parts; ++t) {
      for (const Ends& e : found_by[t][u]) ++first[e.i - begin + 1];
    }
    for (std::size_t i = begin; i < end; ++i) first[i - begin + 1] += first[i - begin];
    range_pairs[u + 1] = first[end - begin];
  }
#pragma omp barrier
#pragma omp single
  {
    for (std::size_t v = 0; v < parts; ++v) range_pairs[v + 1] += range_pairs[v];
    found.resize(range_pairs[parts]);
  }
  for (const std::size_t u : ThreadParts(threads)) {
    const std::size_t begin = range_start[u];
    std::vector<std::size_t>& first = first_of[u];
    Contact* out = found.data() + range_pairs[u];
    for (std::size_t t = 0; t < parts; ++t) {
      for (const Ends& e : found_by[t][u]) {
        Contact& c = out[first[e.i - begin]++];
        c.i = e.i;
        c.j = e.j;
      }
    }
    const std::size_t size = range_pairs[u + 1] - range_pairs[u];
    for (std::size_t a = 0, b = 0; a < size; a = b) {
      for (b = a + 1; b < size && out[b].i == out[a].i; ++b) {}
      std::sort(out + a, out + b, [](const Contact& x, const Contact& y) { return x.j < y.j; });
    }
    const std::span<Contact> range(out, size);
    cache_tear_off(range);
    // Carry every surviving pair's history over (both lists are sorted).
    std::size_t k = static_cast<std::size_t>(std::lower_bound(old.begin(), old.end(), begin, [](const Contact& c, std::size_t i) { return c.i < i; }) - old.begin());
    for (Contact& c : range) {
      while (k < old.size() && (old[k].i < c.i || (old[k].i == c.i && old[k].j < c.j))) ++k;
      if (k < old.size() && old[k].i == c.i && old[k].j == c.j) c = old[k];
    }
  }
  }
  pairs_.swap(found);
  pair_cut_.clear();
  built_x_ = p_.x;
  built_y_ = p_.y;
  built_z_ = p_.z;
  ++builds_;
  timings_.neighbour_s += seconds_since(start);
  build_wall_candidates();
}

void Engine::cache_tear_off(std::span<Contact> pairs) const {
  // The tear-off distance of each cohesive pair, once per build rather than every step.
  for (auto& c : pairs) {
    const PairModel& m = model(p_.material[c.i], p_.material[c.j]);
    if (m.cohesion == Cohesion::jkr) c.tear_off = static_cast<float>(m.tear_off_factor * std::cbrt(p_.radius[c.i] * p_.radius[c.j] / (p_.radius[c.i] + p_.radius[c.j])));
  }
}

void Engine::build_wall_candidates() {
  const auto start = Clock::now();
  // Within reach: radius + skin + wall skin + the largest tear-off distance. A particle moves at
  // most half the skin from the pair build, so at most the skin from this build; the wall may move
  // the wall skin before the next one: the list stays complete in between.
  double r_max = 0.0;
  for (double r : p_.radius) r_max = std::max(r_max, r);
  const double extra = settings_.skin + settings_.wall_skin + largest_tear_off(r_max);
  const std::size_t n = p_.size();
  wall_candidates_.assign(walls_.size(), {});
  built_wall_offset_.clear();
  // Each thread tests a contiguous share of the particles (static schedule: shares in thread
  // order), so the joined list is in particle order, as a serial pass leaves it.
  const int threads = std::max(1, settings_.threads);
  std::vector<std::vector<std::uint32_t>> share(static_cast<std::size_t>(threads));
  const long count = static_cast<long>(n);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    std::vector<std::uint32_t>& mine = share[static_cast<std::size_t>(omp_get_thread_num())];
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const Wall& wall = walls_[w];
      const Vec3 origin = wall.origin_at(time_);
      auto& states = wall_states_[w];
      mine.clear();
#pragma omp for schedule(static)
      for (long ii = 0; ii < count; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (wall.touch_from(origin, p_.position(i), p_.radius[i] + extra)) mine.push_back(static_cast<std::uint32_t>(i));
        else states[i] = WallState{};
      }
#pragma omp single
      {
        for (const auto& part : share) wall_candidates_[w].insert(wall_candidates_[w].end(), part.begin(), part.end());
        built_wall_offset_.push_back(wall.motion().offset(time_));
      }
    }
  }
  timings_.neighbour_s += seconds_since(start);
}

void Engine::cut_pairs() {
  const std::size_t threads = static_cast<std::size_t>(std::max(1, settings_.threads)), count = pairs_.size(), n = p_.size();
  pair_cut_.assign(threads + 1, count);
  owner_cut_.assign(threads + 1, n);
  pair_cut_[0] = owner_cut_[0] = 0;
  deferred_.assign(n, 0);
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
    const long first = static_cast<long>(pair_cut_[thread]), last = static_cast<long>(pair_cut_[thread + 1]);
    PairBatch& b = pair_batch;
    const PairModel* plain = plain_pair_model();
    for (long next = first; next < last;) {
      const int count = gather_touching(b, next, last, plain != nullptr);
      const int kept = plain ? plain_normals(b, count, *plain, worst, worst_pair) : branching_normals(b, count, worst, worst_pair);
      batch_forces(b, kept);
      if (rolling_pass_any_) rolling_after_forces(b, kept);
      add_batch(b, kept, thread);
    }
    worst_of_[thread] = worst;
    worst_pair_of_[thread] = worst_pair;
    part_seconds_[thread] += omp_get_wtime() - part_start;
  }
#pragma omp barrier
  add_deferred_shares(threads);
}

// Pass 1: the touching (or JKR-attached) pairs of the list from `next` (moved on) up to `last`, a
// batch at most.
int Engine::gather_touching(PairBatch& b, long& next, long last, bool plain) {
  // Settings in locals: the stores might alias them, which would reload them for every pair.
  const bool periodic = settings_.periodic_y;
  const double period = settings_.period_high_y - settings_.period_low_y, half_period = 0.5 * period;
  const unsigned char* frozen = p_.frozen.data();
  const double *px = p_.x.data(), *py = p_.y.data(), *pz = p_.z.data(), *radius = p_.radius.data();
  int count = 0;
  for (; next < last && count < kPairBatch; ++next) {
    const std::size_t k = static_cast<std::size_t>(next);
    Contact& c = pairs_[k];
    const std::size_t i = c.i, j = c.j;
    const double dx = px[j] - px[i], dz = pz[j] - pz[i];
    double dy = py[j] - py[i];
    if (periodic) dy = dy > half_period ? dy - period : dy < -half_period ? dy + period : dy;  // as wrap_dy
    const double sum = radius[i] + radius[j];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    // Pairs of two frozen particles are skipped, their history kept.
    const bool moves = (frozen[i] & frozen[j]) == 0;
    const bool near = !(dist2 >= sum * sum) | c.attached;
    b.pair[count] = static_cast<std::uint32_t>(k);
    b.dx[count] = dx; b.dy[count] = dy; b.dz[count] = dz; b.dist[count] = dist2;
    if (plain) {  // what the plain second pass reads (the other reads the pair again)
      b.i[count] = c.i; b.j[count] = c.j;
      b.ri[count] = radius[i]; b.rj[count] = radius[j];
      b.sx[count] = c.sx; b.sy[count] = c.sy; b.sz[count] = c.sz;
    }
    count += moves & near;
    // Apart: forget the springs, tangential and rolling (written only when there is one, to spare
    // the memory traffic of the many listed pairs that never touch). Tested on the bits, so that
    // the compiler makes one rarely taken branch of it instead of one that follows whether the pair
    // touches (the sign bit is shifted out: -0 counts as no spring, as it would for c.sx != 0.0).
    auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
    const bool spring = ((bits(c.sx) | bits(c.sy) | bits(c.sz) | bits(c.mx) | bits(c.my) | bits(c.mz)) << 1) != 0;
    if (__builtin_expect(moves & !near & spring, 0)) c.sx = c.sy = c.sz = c.mx = c.my = c.mz = 0.0;
  }
  return count;
}

// Pass 2 where one pair model without JKR serves every pair (plain_pair_model): Hertz (and SJKR),
// nothing to branch on, vectorised; the same kernels as branching_normals, so the same bits. The
// worst overlap ratio of the batch is found after the loop (the ratios parked in b.fx, which pass
// 3 writes later). Every touching pair is kept.
int Engine::plain_normals(PairBatch& b, int count, const PairModel& m, double& worst, std::size_t& worst_pair) const {
  const double e_star = m.e_star, g_star = m.g_star, k_sjkr = m.sjkr, friction = m.friction, rolling = m.rolling;
  const double zeta = m.zeta, tangential_damping = m.tangential_damping_factor, rolls = m.rolling > 0.0 ? 1.0 : 0.0;
  const double rolling_rule = rolling_rule_of(m.rolling_model);
  double batch_worst = 0.0;
  auto plain_pass = [&]<bool kSjkr>() {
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
  };
  if (k_sjkr > 0.0) plain_pass.template operator()<true>();
  else plain_pass.template operator()<false>();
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

// Pass 2 for the rest: cohesion, tear-off, waking, crushing, the worst overlap; what the forces
// need of each kept pair (returns how many, moved to the batch's front). JKR's contacts are solved
// together after the loop (JkrBatch).
int Engine::branching_normals(PairBatch& b, int count, double& worst, std::size_t& worst_pair) {
  const bool remove_crushed = settings_.remove_crushed;
  const double crush_ratio = settings_.crush_overlap_ratio, wake_speed = settings_.wake_speed;
  const double wake_overlap_ratio = settings_.wake_overlap_ratio;
  const unsigned char* frozen = p_.frozen.data();
  const double* radius = p_.radius.data();
  const double *ux = ux_.data(), *uy = uy_.data(), *uz = uz_.data();
  const int* material = p_.material.data();
  const std::size_t material_count = materials_.size();  // a local: the batch's stores might alias the member
  // What the forces need of a kept pair's normal slot.
  auto store_normal = [](PairBatch& b, int slot, const PairModel& m, double r_star, const NormalForce& normal) {
    b.sn[slot] = mindlin_normal_stiffness(m.e_star, normal.contact_radius);
    b.st[slot] = mindlin_tangential_stiffness(m.g_star, normal.contact_radius);
    b.elastic[slot] = normal.elastic;
    b.limit[slot] = coulomb_limit(m.friction, normal.load);
    b.rolling_limit[slot] = rolling_torque_limit(m.rolling, r_star, normal.load);
  };
  int kept = 0;
  JkrBatch& jb = jkr_batch;
  jb.count = 0;
  for (int q = 0; q < count; ++q) {
    const std::size_t k = b.pair[q];
    Contact& c = pairs_[k];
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
    if (jkr && !jkr_holds(overlap, static_cast<double>(c.tear_off), c.attached)) {
      c.sx = c.sy = c.sz = 0.0;
      c.mx = c.my = c.mz = 0.0;
      c.radius = 0.0;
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
      jb.overlap[n] = overlap; jb.r_star[n] = r_star; jb.guess[n] = c.radius;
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
    b.sx[kept] = c.sx; b.sy[kept] = c.sy; b.sz[kept] = c.sz;
    if (!jkr) {
      NormalForce normal = hertz_normal(m.e_star, r_star, overlap);
      if (m.cohesion == Cohesion::sjkr) add_sjkr_attraction(normal, m.sjkr, sjkr_contact_area(overlap, dist, ri, rj));
      if (m.cohesion == Cohesion::dmt) add_dmt_attraction(normal, dmt_pull_off_force(r_star, m.gamma));
      store_normal(b, kept, m, r_star, normal);
    }
    ++kept;
  }
  if (jb.count > 0) {
    run_jkr_newton(jb);
    for (int n = 0; n < jb.count; ++n) {
      const PairModel& m = models_[static_cast<std::size_t>(jb.model[n])];
      const JkrContact solved = jb.state[n] > 0 ? jkr_contact_of_root(jb.root[n], jb.inverse_r[n], jb.e_star[n], jb.c[n])
                                                : jkr_contact_robust(jb.overlap[n], jb.r_star[n], m.jkr);
      pairs_[jb.pair[n]].radius = solved.radius;
      if (jb.slot[n] < 0) continue;
      store_normal(b, jb.slot[n], m, jb.r_star[n], jkr_normal_of(solved, jkr_pull_off_force(jb.r_star[n], m.gamma), m.jkr_repulsive_load));
    }
  }
  return kept;
}

// Pass 3: the forces of the kept pairs of the batch.
void Engine::batch_forces(PairBatch& b, int kept) const {
  const double dt = settings_.time_step;
  const bool sync = settings_.integrator == Integrator::Synchronized;
  const double *inverse_mass = p_.inverse_mass.data(), *inverse_inertia = p_.inverse_inertia.data();
  const double *ux = ux_.data(), *uy = uy_.data(), *uz = uz_.data(), *ox = ox_.data(), *oy = oy_.data(), *oz = oz_.data();
  const double *vx = p_.vx.data(), *vy = p_.vy.data(), *vz = p_.vz.data(), *wx = p_.wx.data(), *wy = p_.wy.data(), *wz = p_.wz.data();
  // Pass 3, vectorised: the forces of the batch, without branches (the integrator's choice is a
  // template argument: a branch in the loop, even an invariant one, keeps it scalar).
  auto force_pass = [&]<bool kSync>() {
#pragma omp simd
    for (int q = 0; q < kept; ++q) {
      const std::uint32_t i = b.i[q], j = b.j[q];
      const double ri = b.ri[q], rj = b.rj[q];
      const double inverse_dist = 1.0 / b.dist[q];
      const double nx = b.dx[q] * inverse_dist, ny = b.dy[q] * inverse_dist, nz = b.dz[q] * inverse_dist;
      const double m_star = 1.0 / (inverse_mass[i] + inverse_mass[j]);
      // Velocity of i's surface relative to j's at the contact point.
      const double vrx = ux[i] - ux[j] + (oy[i] * ri + oy[j] * rj) * nz - (oz[i] * ri + oz[j] * rj) * ny;
      const double vry = uy[i] - uy[j] + (oz[i] * ri + oz[j] * rj) * nx - (ox[i] * ri + ox[j] * rj) * nz;
      const double vrz = uz[i] - uz[j] + (ox[i] * ri + ox[j] * rj) * ny - (oy[i] * ri + oy[j] * rj) * nx;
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
        const double gx = vx[j] - vx[i], gy = vy[j] - vy[i], gz = vz[j] - vz[i];
        const double gn = gx * nx + gy * ny + gz * nz, turn = 0.5 * dt * inverse_dist;
        mx -= turn * (gx - gn * nx); my -= turn * (gy - gn * ny); mz -= turn * (gz - gn * nz);
      }
      const double hx = vx[i] - vx[j] + (wy[i] * ri + wy[j] * rj) * mz - (wz[i] * ri + wz[j] * rj) * my;
      const double hy = vy[i] - vy[j] + (wz[i] * ri + wz[j] * rj) * mx - (wx[i] * ri + wx[j] * rj) * mz;
      const double hz = vz[i] - vz[j] + (wx[i] * ri + wx[j] * rj) * my - (wy[i] * ri + wy[j] * rj) * mx;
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
      const double rwx = ox[i] - ox[j], rwy = oy[i] - oy[j], rwz = oz[i] - oz[j];
      const double w = std::sqrt(rwx * rwx + rwy * rwy + rwz * rwz);
      const double torque = rolling_torque_per_rate(b.rolling_limit[q], w, dt, inverse_inertia[i] + inverse_inertia[j]);
      b.rolls[q] = (b.rolls[q] > 0.0) & (w > 0.0) ? 1.0 : 0.0;  // w = 0 left its torque NaN
      b.rx[q] = torque * rwx; b.ry[q] = torque * rwy; b.rz[q] = torque * rwz;
    }
  };
  if (sync) force_pass.template operator()<true>();
  else force_pass.template operator()<false>();
}

// After pass 3, where a pair model names edem or epsd2: their rolling torques in place of the
// shared one against the relative rotation that pass 3 computed (kept for the others). The torque
// taken from i goes to b.r*, the one added to j to b.q*.
void Engine::rolling_after_forces(PairBatch& b, int kept) {
  const double dt = settings_.time_step;
  const double *inverse_inertia = p_.inverse_inertia.data(), *ox = ox_.data(), *oy = oy_.data(), *oz = oz_.data();
  const double *wx = p_.wx.data(), *wy = p_.wy.data(), *wz = p_.wz.data();
  for (int q = 0; q < kept; ++q) {
    b.qx[q] = b.rx[q]; b.qy[q] = b.ry[q]; b.qz[q] = b.rz[q];
    const double rule = b.rolling_rule[q];
    if (rule == 0.0) continue;
    const std::uint32_t i = b.i[q], j = b.j[q];
    const double ri = b.ri[q], rj = b.rj[q];
    if (rule == kSpringRolling) {
      // epsd2: the spring grows by the rotation over the step (half-step rates), about the normal.
      Contact& c = pairs_[b.pair[q]];
      const double inverse_dist = 1.0 / b.dist[q];
      rolling_spring_torque(c.mx, c.my, c.mz, b.dx[q] * inverse_dist, b.dy[q] * inverse_dist, b.dz[q] * inverse_dist, wx[i] - wx[j],
                            wy[i] - wy[j], wz[i] - wz[j], b.st[q], ri * rj / (ri + rj), dt, b.rolling_limit[q]);
      b.rx[q] = b.qx[q] = c.mx; b.ry[q] = b.qy[q] = c.my; b.rz[q] = b.qz[q] = c.mz;
      b.rolls[q] = 1.0;
      continue;
    }
    // EDEM's: each particle's own torque mu_r L R (its own radius) against its own rotation, capped
    // to stop that rotation within a step.
    const double per_lever = b.rolling_limit[q] * (ri + rj) / (ri * rj);  // mu_r L (the limit held mu_r R* L)
    const double wi = std::sqrt(ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i]);
    const double wj = std::sqrt(ox[j] * ox[j] + oy[j] * oy[j] + oz[j] * oz[j]);
    const double ti = wi > 0.0 ? rolling_torque_per_rate(per_lever * ri, wi, dt, inverse_inertia[i]) : 0.0;
    const double tj = wj > 0.0 ? rolling_torque_per_rate(per_lever * rj, wj, dt, inverse_inertia[j]) : 0.0;
    b.rx[q] = ti * ox[i]; b.ry[q] = ti * oy[i]; b.rz[q] = ti * oz[i];     // taken from i
    b.qx[q] = -tj * ox[j]; b.qy[q] = -tj * oy[j]; b.qz[q] = -tj * oz[j];  // added to j
    b.rolls[q] = per_lever > 0.0 ? 1.0 : 0.0;
  }
}

// Pass 4: the batch's forces into the particles' sums, pair after pair (or into the spill and
// deferred lists, see pair_forces_team).
void Engine::add_batch(const PairBatch& b, int kept, std::size_t thread) {
  double *fx = p_.fx.data(), *fy = p_.fy.data(), *fz = p_.fz.data();
  double *tx = p_.tx.data(), *ty = p_.ty.data(), *tz = p_.tz.data();
  std::vector<Spill>& spill = spills_[thread].items;
  std::vector<Spill>& deferral = deferrals_[thread].items;
  const unsigned char* deferred = deferred_.data();
  const std::uint32_t owned_end = static_cast<std::uint32_t>(owner_cut_[thread + 1]);
  const double *rjx = rolling_pass_any_ ? b.qx : b.rx, *rjy = rolling_pass_any_ ? b.qy : b.ry, *rjz = rolling_pass_any_ ? b.qz : b.rz;
  for (int q = 0; q < kept; ++q) {
    Contact& c = pairs_[b.pair[q]];
    c.sx = b.sx[q]; c.sy = b.sy[q]; c.sz = b.sz[q];
    const std::size_t i = b.i[q], j = b.j[q];
    const bool rolls = b.rolls[q] != 0.0;
    if (!deferred[i]) {
      fx[i] += b.fx[q]; fy[i] += b.fy[q]; fz[i] += b.fz[q];
      tx[i] += b.tix[q]; ty[i] += b.tiy[q]; tz[i] += b.tiz[q];
      if (rolls) { tx[i] -= b.rx[q]; ty[i] -= b.ry[q]; tz[i] -= b.rz[q]; }
    } else {
      deferral.push_back({static_cast<std::uint32_t>(i), true, rolls, {b.fx[q], b.fy[q], b.fz[q]}, {b.tix[q], b.tiy[q], b.tiz[q]},
                          {b.rx[q], b.ry[q], b.rz[q]}});
    }
    if (j < owned_end && !deferred[j]) {
      fx[j] -= b.fx[q]; fy[j] -= b.fy[q]; fz[j] -= b.fz[q];
      tx[j] += b.tjx[q]; ty[j] += b.tjy[q]; tz[j] += b.tjz[q];
      if (rolls) { tx[j] += rjx[q]; ty[j] += rjy[q]; tz[j] += rjz[q]; }
    } else {
      (j < owned_end ? deferral : spill)
          .push_back({static_cast<std::uint32_t>(j), false, rolls, {b.fx[q], b.fy[q], b.fz[q]}, {b.tjx[q], b.tjy[q], b.tjz[q]},
                      {rjx[q], rjy[q], rjz[q]}});
    }
  }
}

// After the team's barrier: each thread's deferred particles get their shares in list order.
void Engine::add_deferred_shares(int threads) {
  const bool waking = settings_.wake_speed > 0.0;
  // Each thread's deferred particles: first what the earlier threads gave them (their pairs come
  // first in the list), thread after thread, then its own deferred shares, in list order.
  for (const std::size_t part : ThreadParts(threads)) {
    const std::uint32_t begin = static_cast<std::uint32_t>(owner_cut_[part]), end = static_cast<std::uint32_t>(owner_cut_[part + 1]);
    auto apply = [&](const Spill& e) {
      const std::uint32_t p = e.particle;
      if (e.as_i) {
        p_.fx[p] += e.force[0]; p_.fy[p] += e.force[1]; p_.fz[p] += e.force[2];
        p_.tx[p] += e.torque[0]; p_.ty[p] += e.torque[1]; p_.tz[p] += e.torque[2];
        if (e.rolls) { p_.tx[p] -= e.rolling[0]; p_.ty[p] -= e.rolling[1]; p_.tz[p] -= e.rolling[2]; }
      } else {
        p_.fx[p] -= e.force[0]; p_.fy[p] -= e.force[1]; p_.fz[p] -= e.force[2];
        p_.tx[p] += e.torque[0]; p_.ty[p] += e.torque[1]; p_.tz[p] += e.torque[2];
        if (e.rolls) { p_.tx[p] += e.rolling[0]; p_.ty[p] += e.rolling[1]; p_.tz[p] += e.rolling[2]; }
      }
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

void Engine::wall_forces_team() {
  const double dt = settings_.time_step;
  const double half_dt = 0.5 * dt;
  const bool sync = settings_.integrator == Integrator::Synchronized;
  // Settings in locals (the force stores might alias them) and the overlap checks without a division.
  const bool remove_crushed = settings_.remove_crushed;
  const double crush_ratio = settings_.crush_overlap_ratio, max_overlap_ratio = settings_.max_overlap_ratio;
  // Each thread takes the candidates among the particles it owns (see owned_particles), so that a
  // particle touching two walls is one thread's and the walls need no barrier between them.
  const int threads = std::max(1, settings_.threads);
  for (const int part : ThreadParts(threads)) {
  const auto [own_begin, own_end] = owned_particles(part, threads);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    const Vec3 wall_velocity = wall.motion().speed(time_);
    const Vec3 wall_half = wall.motion().speed(time_ - 0.5 * dt);  // for the slip over the step
    const Vec3 wall_origin = wall.origin_at(time_), wall_origin_half = wall.origin_at(time_ - half_dt);
    auto& states = wall_states_[w];
    const auto& candidates = wall_candidates_[w];  // in particle order
    const long first = std::lower_bound(candidates.begin(), candidates.end(), static_cast<std::uint32_t>(own_begin)) - candidates.begin();
    const long last = std::lower_bound(candidates.begin(), candidates.end(), static_cast<std::uint32_t>(own_end)) - candidates.begin();
    for (long kk = first; kk < last; ++kk) {
      const std::uint32_t i = candidates[static_cast<std::size_t>(kk)];
      if (p_.frozen[i]) continue;
      const PairModel& m = model(p_.material[i], wall.material);
      const bool cohesive = m.cohesion == Cohesion::jkr;
      const double ri = p_.radius[i];
      WallState& s = states[i];
      if (cohesive && !(s.reach > 0.0)) s.reach = m.tear_off_factor * std::cbrt(ri);
      const double reach = cohesive ? s.reach : 0.0;
      const auto hit = wall.touch_from(wall_origin, p_.position(i), ri + reach);
      if (!hit) {
        s = WallState{};
        continue;
      }
      const double overlap = hit->overlap - reach;  // >= -reach: the tear-off distance is the reach
      NormalForce normal;
      if (cohesive) {
        if (!jkr_holds(overlap, reach, s.active)) continue;
        normal = jkr_normal(overlap, ri, m.jkr, jkr_pull_off_force(ri, m.gamma), s.radius, m.jkr_repulsive_load);
      } else {
        if (overlap <= 0.0) {
          s = WallState{};
          continue;
        }
        s.active = true;
        normal = hertz_normal(m.e_star, ri, overlap);
        if (m.cohesion == Cohesion::sjkr) add_sjkr_attraction(normal, m.sjkr, sjkr_wall_contact_area(overlap, ri));
        if (m.cohesion == Cohesion::dmt) add_dmt_attraction(normal, dmt_pull_off_force(ri, m.gamma));
      }
      if (remove_crushed && overlap > crush_ratio * ri) {
        std::atomic_ref<unsigned char>(crushed_[i]).store(1, std::memory_order_relaxed);
        continue;
      }
      if (overlap > max_overlap_ratio * ri) {
#pragma omp critical(ptdoe_dem_wall_failure)
        wall_failure_ = fmt::format("particle {} overlaps wall {} by {:.1f}% of its radius at step {} (t = {:.6g} s)", p_.id[i], w,
                              100.0 * overlap / ri, step_, time_);
        continue;
      }
      const Vec3 nrm = hit->normal;  // wall -> sphere
      // Surface velocity of the sphere at the contact point (-r n from its centre) minus the wall's.
      const double vrx = ux_[i] - wall_velocity.x + (oy_[i] * -ri * nrm.z - oz_[i] * -ri * nrm.y);
      const double vry = uy_[i] - wall_velocity.y + (oz_[i] * -ri * nrm.x - ox_[i] * -ri * nrm.z);
      const double vrz = uz_[i] - wall_velocity.z + (ox_[i] * -ri * nrm.y - oy_[i] * -ri * nrm.x);
      const double vn = -(vrx * nrm.x + vry * nrm.y + vrz * nrm.z);  // > 0 while approaching
      const double mass = p_.mass[i];
      const double sn = mindlin_normal_stiffness(m.e_star, normal.contact_radius), st = mindlin_tangential_stiffness(m.g_star, normal.contact_radius);
      const double normal_force = normal.elastic + damping_coefficient(m.zeta, sn, mass) * vn;  // along +n
      const double ct = damping_coefficient(m.zeta, st, mass);
      // The slip over the step, about the mid-step normal in the synchronised scheme (as for pairs):
      // a prism's edge turns the normal as the sphere rolls round it.
      Vec3 mid = nrm;
      if (sync && !wall.is_plane()) {
        const Vec3 centre{p_.x[i] - half_dt * p_.vx[i], p_.y[i] - half_dt * p_.vy[i], p_.z[i] - half_dt * p_.vz[i]};
        if (const auto then = wall.touch_from(wall_origin_half, centre, ri + reach)) mid = then->normal;
      }
      const double hx = p_.vx[i] - wall_half.x + (p_.wy[i] * -ri * mid.z - p_.wz[i] * -ri * mid.y);
      const double hy = p_.vy[i] - wall_half.y + (p_.wz[i] * -ri * mid.x - p_.wx[i] * -ri * mid.z);
      const double hz = p_.vz[i] - wall_half.z + (p_.wx[i] * -ri * mid.y - p_.wy[i] * -ri * mid.x);
      const double hm = hx * mid.x + hy * mid.y + hz * mid.z;
      double slip_x = (hx - hm * mid.x) * dt, slip_y = (hy - hm * mid.y) * dt, slip_z = (hz - hm * mid.z) * dt;
      const double slip_n = slip_x * nrm.x + slip_y * nrm.y + slip_z * nrm.z;  // 0 unless the normal turned
      slip_x -= slip_n * nrm.x; slip_y -= slip_n * nrm.y; slip_z -= slip_n * nrm.z;
      double sx = s.sx, sy = s.sy, sz = s.sz;
      const auto [ftx, fty, ftz] = tangential_force(sx, sy, sz, nrm.x, nrm.y, nrm.z, slip_x, slip_y, slip_z,
                                                    vrx + vn * nrm.x, vry + vn * nrm.y, vrz + vn * nrm.z, st,
                                                    ct, coulomb_limit(m.friction, normal.load));
      s.sx = sx; s.sy = sy; s.sz = sz;
      p_.fx[i] += normal_force * nrm.x + ftx;
      p_.fy[i] += normal_force * nrm.y + fty;
      p_.fz[i] += normal_force * nrm.z + ftz;
      // Torque (-r n) x F_t.
      p_.tx[i] += -ri * (nrm.y * ftz - nrm.z * fty);
      p_.ty[i] += -ri * (nrm.z * ftx - nrm.x * ftz);
      p_.tz[i] += -ri * (nrm.x * fty - nrm.y * ftx);
      if (m.rolling_model == Rolling::epsd2) {  // the spring, on the sphere's rotation over the step (the wall's is none)
        rolling_spring_torque(s.mx, s.my, s.mz, nrm.x, nrm.y, nrm.z, p_.wx[i], p_.wy[i], p_.wz[i], st, ri, dt,
                              rolling_torque_limit(m.rolling, ri, normal.load));
        p_.tx[i] -= s.mx; p_.ty[i] -= s.my; p_.tz[i] -= s.mz;
      } else if (m.rolling > 0.0) {  // cdt and edem alike: against a wall both are the sphere's own torque
        const double w2 = ox_[i] * ox_[i] + oy_[i] * oy_[i] + oz_[i] * oz_[i];
        if (w2 > 0.0) {
          const double w = std::sqrt(w2);
          const double torque = rolling_torque_per_rate(rolling_torque_limit(m.rolling, ri, normal.load), w, dt, p_.inverse_inertia[i]);
          p_.tx[i] -= torque * ox_[i]; p_.ty[i] -= torque * oy_[i]; p_.tz[i] -= torque * oz_[i];
        }
      }
    }
  }
  }
}

bool Engine::moved_half_skin(long begin, long end) const {
  const double limit = 0.25 * settings_.skin * settings_.skin;
  bool moved = false;
  for (long ii = begin; ii < end; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double dx = p_.x[i] - built_x_[i], dy = wrap_dy(p_.y[i] - built_y_[i]), dz = p_.z[i] - built_z_[i];
    moved |= dx * dx + dy * dy + dz * dz > limit;
  }
  return moved;
}

void Engine::compute_forces(bool kick, int moved_known) {
  const std::size_t n = p_.size();
  // Rebuild the neighbour list once any particle has moved half the skin.
  const int threads = std::max(1, settings_.threads);
  bool rebuild = built_x_.size() != n;
  if (!rebuild && moved_known >= 0) {
    rebuild = moved_known != 0;
  } else if (!rebuild) {
    int moved = 0;
#pragma omp parallel num_threads(threads) reduction(| : moved) if (threads > 1)
    {
    for (const int part : ThreadParts(threads)) {
      // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
      const std::pair<long, long> owned = owned_particles(part, threads);
      const long begin = owned.first, end = owned.second;
      moved |= moved_half_skin(begin, end);
    }
    }
    rebuild = moved != 0;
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
  if (pair_cut_.size() != static_cast<std::size_t>(threads) + 1) cut_pairs();
  const Vec3 spin = settings_.frame_spin;
  const bool turning = spin.dot(spin) > 0.0, drag = settings_.air_drag;
  prepare_contact_forces();
  const StepArrays a = step_arrays();
  const double half_dt = 0.5 * settings_.time_step;
  Clock::time_point contacts_end, walls_end;  // as thread 0 saw them
  // One team for the forces and the kick that follows: body forces, pairs (a barrier before the
  // shares that cross between threads are added), walls, the kick, each thread on the particles
  // it owns (see owned_particles), so that only the pair loop waits for the other threads.
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
  // Body forces: gravity; in a turning frame its inertial forces, with the velocities the other
  // forces see; the air's drag.
  for (const int part : ThreadParts(threads)) {
    // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
    const std::pair<long, long> owned = owned_particles(part, threads);
    const long begin = owned.first, end = owned.second;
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
  pair_forces_team();
  if (omp_get_thread_num() == 0) contacts_end = Clock::now();
  wall_forces_team();
  if (omp_get_thread_num() == 0) walls_end = Clock::now();
  // The second half kick of the step, with the new forces.
  if (kick) {
    for (const int part : ThreadParts(threads)) {
    // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
    const std::pair<long, long> owned = owned_particles(part, threads);
    const long begin = owned.first, end = owned.second;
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
  }
  }
  timings_.contacts_s += std::chrono::duration<double>(contacts_end - start).count();
  timings_.walls_s += std::chrono::duration<double>(walls_end - contacts_end).count();
  if (kick) timings_.integration_s += seconds_since(walls_end);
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
  const bool sync = settings_.integrator == Integrator::Synchronized;
  ux_.resize(n); uy_.resize(n); uz_.resize(n); ox_.resize(n); oy_.resize(n); oz_.resize(n);
  const int threads = std::max(1, settings_.threads);
  const bool check_moved = built_x_.size() == n;
  int moved = 0;
  // Both loops on raw pointers with selects for the frozen particles, so that they vectorise (over
  // the vectors with branches they did not, and took 13 % of a bed's run without gaining from a
  // second thread). A frozen particle keeps its state; its force-velocities are zero. (Pointers
  // taken afresh for each loop: the force computation between them may remove particles.)
  {
    const StepArrays a = step_arrays();
    const bool periodic = settings_.periodic_y;
    const double low = settings_.period_low_y, high = settings_.period_high_y, length = high - low;
#pragma omp parallel num_threads(threads) reduction(| : moved) if (threads > 1)
    {
    for (const int part : ThreadParts(threads)) {
    // Plain locals, not a structured binding: clang 14 cannot use those inside OpenMP loops.
    const std::pair<long, long> owned = owned_particles(part, threads);
    const long begin = owned.first, end = owned.second;
#pragma omp simd
    for (long i = begin; i < end; ++i) {
      const bool live = a.frozen[i] == 0;
      // Half a kick of the current forces, the drift, and (synchronised) the velocities the forces
      // of the new positions see: the other half kick with the same forces.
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
    // Whether any particle has moved half the skin since the list was built (for compute_forces,
    // in the same team: one region fewer a step).
    if (check_moved) moved |= moved_half_skin(begin, end);
    }
    }
  }
  time_ += dt;
  timings_.integration_s += seconds_since(start);
  compute_forces(true, check_moved ? moved : -1);  // with the second half kick
  ++step_;
  if (settings_.diagnostics_every > 0 && step_ % settings_.diagnostics_every == 0) check();
}

void Engine::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

void Engine::check() {
  const double g = std::sqrt(settings_.gravity.dot(settings_.gravity));
  double energy = 0.0, fastest = -1.0, z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo, mass = 0.0;
  std::size_t fastest_particle = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!std::isfinite(p_.x[i] + p_.y[i] + p_.z[i] + p_.vx[i] + p_.vy[i] + p_.vz[i])) {
      throw SimulationError(fmt::format("particle {} has a non-finite position or velocity at step {} (t = {:.6g} s)", p_.id[i], step_, time_));
    }
    const double e = 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]) +
                     0.5 * (p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i]) / p_.inverse_inertia[i];
    energy += e;
    if (e > fastest) {
      fastest = e;
      fastest_particle = i;
    }
    z_lo = std::min(z_lo, p_.z[i] - p_.radius[i]);
    z_hi = std::max(z_hi, p_.z[i] + p_.radius[i]);
    mass += p_.mass[i];
  }
  if (p_.size() == 0) return;
  if (reference_energy_ < 0.0) {
    // Taken from the state before the first step (see step()).
    reference_energy_ = energy + mass * g * (z_hi - z_lo);
    return;
  }
  if (reference_energy_ > 0.0 && energy > settings_.runaway_factor * reference_energy_) {
    throw SimulationError(fmt::format("runaway energy at step {} (t = {:.6g} s): kinetic energy {:.3g} J is over {:g} times the "
                                      "reference {:.3g} J; particle {} carries the most",
                                      step_, time_, energy, settings_.runaway_factor, reference_energy_, p_.id[fastest_particle]));
  }
}

Diagnostics Engine::diagnostics() const {
  Diagnostics d;
  d.step = step_;
  d.time = time_;
  d.particles = p_.size();
  d.neighbour_builds = builds_;
  d.crushed = crushed_count_;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
    const double w2 = p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i];
    d.kinetic_energy += 0.5 * p_.mass[i] * v2 + 0.5 * w2 / p_.inverse_inertia[i];
  }
  for (const auto& c : pairs_) {
    const double dx = p_.x[c.j] - p_.x[c.i], dy = wrap_dy(p_.y[c.j] - p_.y[c.i]), dz = p_.z[c.j] - p_.z[c.i];
    const double overlap = p_.radius[c.i] + p_.radius[c.j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    if (overlap > 0.0 || c.attached) {
      ++d.contacts;
      d.max_overlap_ratio = std::max(d.max_overlap_ratio, overlap / std::min(p_.radius[c.i], p_.radius[c.j]));
    }
  }
  for (const auto& states : wall_states_) {
    for (const auto& s : states) d.wall_contacts += s.active;
  }
  return d;
}

}  // namespace ptdoe::dem
