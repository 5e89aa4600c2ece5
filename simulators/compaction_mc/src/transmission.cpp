#include "ptdoe/compaction_mc/transmission.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>
#include <omp.h>
#include <sys/mman.h>

namespace ptdoe::compaction_mc {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// A uniformly distributed direction in the plane, by rejection from the square (no trigonometry).
Eigen::Vector2d unit_circle(Random& random) {
  for (;;) {
    const double x = 2.0 * random.uniform() - 1.0;
    const double y = 2.0 * random.uniform() - 1.0;
    const double r2 = x * x + y * y;
    if (r2 > 1e-12 && r2 <= 1.0) {
      const double inv = 1.0 / std::sqrt(r2);
      return {x * inv, y * inv};
    }
  }
}

// Isotropic over the hemisphere around +z: cos(theta) uniform (the polar CDF 1 - cos theta).
Vec3 forward_hemisphere(Random& random) {
  const double c = random.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const Eigen::Vector2d azimuth = unit_circle(random);
  return {s * azimuth.x(), s * azimuth.y(), c};
}

// Gaussian elimination with partial pivoting on a fixed-size system (the compiler unrolls it);
// returns the smallest-to-largest pivot ratio, 0 for an exactly singular matrix.
template <int N>
double solve_pivoting(double (&a)[N][N], double (&b)[N]) {
  double smallest = HUGE_VAL, largest = 0.0;
  for (int k = 0; k < N; ++k) {
    int pivot = k;
    for (int i = k + 1; i < N; ++i) {
      if (std::abs(a[i][k]) > std::abs(a[pivot][k])) pivot = i;
    }
    if (pivot != k) {
      for (int j = k; j < N; ++j) std::swap(a[k][j], a[pivot][j]);
      std::swap(b[k], b[pivot]);
    }
    const double p = a[k][k];
    smallest = std::min(smallest, std::abs(p));
    largest = std::max(largest, std::abs(p));
    if (p == 0.0) return 0.0;
    const double inv = 1.0 / p;
    for (int i = k + 1; i < N; ++i) {
      const double m = a[i][k] * inv;
      for (int j = k + 1; j < N; ++j) a[i][j] -= m * a[k][j];
      b[i] -= m * b[k];
    }
  }
  for (int k = N - 1; k >= 0; --k) {
    double sum = b[k];
    for (int j = k + 1; j < N; ++j) sum -= a[k][j] * b[j];
    b[k] = sum / a[k][k];
  }
  return largest > 0.0 ? smallest / largest : 0.0;
}

}  // namespace

void* allocate_huge(std::size_t bytes) {
  constexpr std::size_t kHuge = 2u << 20;
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  void* p = std::aligned_alloc(kHuge, std::max(rounded, kHuge));
  if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, rounded, MADV_HUGEPAGE);  // a hint; without it the table still works
#endif
  return p;
}

Random::Random(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  for (auto& word : s_) word = splitmix64(x);
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

ContactSet sphere_contacts(double radius, Random& random) {
  ContactSet set;
  set.count = 3;
  for (int j = 0; j < 3; ++j) {
    set.normal[j] = forward_hemisphere(random);
    // The input contact is the pole at -R e_z from the centre.
    set.position[j] = radius * (set.normal[j] + Vec3::UnitZ());
  }
  return set;
}

ContactSet irregular_contacts(const SectionSampler& sampler, Random& random) {
  ContactSet set;
  set.count = 6;
  for (int j = 0; j < 6; ++j) {
    double axial = 0.0;
    double radial = 0.0;
    do {  // the thesis's GENERATOR redraws until 0 < alpha <= 45 degrees
      axial = sampler.axial(random.uniform(), random.uniform());
      radial = sampler.radial(random.uniform(), random.uniform());
    } while (!(axial > 0.0) || radial > axial);
    const Eigen::Vector2d beta = unit_circle(random);  // azimuth uniform
    set.position[j] = Vec3(radial * beta.x(), radial * beta.y(), axial);
    set.normal[j] = forward_hemisphere(random);
  }
  return set;
}

Balance solve_balance(ContactSet& contacts, TensileContacts tensile, double singular_below) {
  Balance balance;
  if (contacts.count == 3) {
    double a[3][3];
    double b[3] = {0.0, 0.0, 1.0};
    for (int j = 0; j < 3; ++j) {
      for (int i = 0; i < 3; ++i) a[i][j] = contacts.normal[j][i];
    }
    balance.reciprocal_condition = solve_pivoting<3>(a, b);
    if (!(balance.reciprocal_condition >= singular_below)) return balance;
    for (int j = 0; j < 3; ++j) balance.force[j] = b[j];
  } else if (contacts.count == 6) {
    double a[6][6];
    double b[6] = {0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
    for (int j = 0; j < 6; ++j) {
      const Vec3& n = contacts.normal[j];
      const Vec3 m = contacts.position[j].cross(n);
      for (int i = 0; i < 3; ++i) {
        a[i][j] = n[i];
        a[i + 3][j] = m[i];
      }
    }
    balance.reciprocal_condition = solve_pivoting<6>(a, b);
    if (!(balance.reciprocal_condition >= singular_below)) return balance;
    for (int j = 0; j < 6; ++j) balance.force[j] = b[j];
  } else {
    throw std::invalid_argument("a contact set has 3 or 6 contacts");
  }
  balance.solved = true;
  for (int j = 0; j < contacts.count; ++j) {
    if (balance.force[j] < 0.0) {
      balance.tensile = true;
      if (tensile == TensileContacts::Reverse) {
        balance.force[j] = -balance.force[j];
        contacts.normal[j] = -contacts.normal[j];
      }
    }
  }
  return balance;
}

namespace {

// gamma = polar angle of the direction, psi = its azimuth (section 3.4): their sines and cosines
// follow from the direction's components without trigonometric calls.
struct FrameAngles {
  double cg, sg, cp, sp;
};

inline FrameAngles frame_angles(const Vec3& d) {
  const double rho2 = d.x() * d.x() + d.y() * d.y();
  FrameAngles f{d.z(), 0.0, 1.0, 0.0};
  if (rho2 > 0.0) {
    f.sg = std::sqrt(rho2);
    const double inv = 1.0 / f.sg;
    f.cp = d.x() * inv;
    f.sp = d.y() * inv;
  }
  return f;
}

// The frame's columns x', y', z' applied to a local vector.
template <typename Scalar>
inline Vec3 rotate(const FrameAngles& f, const Scalar* v) {
  const double x = v[0], y = v[1], z = v[2];
  return Vec3(f.cg * f.cp * x - f.sp * y + f.sg * f.cp * z, f.cg * f.sp * x + f.cp * y + f.sg * f.sp * z,
              -f.sg * x + f.cg * z);
}

}  // namespace

Eigen::Matrix3d particle_frame(const Vec3& direction) {
  FrameAngles f = frame_angles(direction);
  f.cg = std::clamp(f.cg, -1.0, 1.0);
  Eigen::Matrix3d frame;
  frame << f.cg * f.cp, -f.sp, f.sg * f.cp,
           f.cg * f.sp,  f.cp, f.sg * f.sp,
           -f.sg,        0.0,  f.cg;
  return frame;
}

double wall_hold_probability(double wall_friction, const Vec3& direction, const Eigen::Vector2d& outward) {
  const double axial = std::abs(direction.z());
  if (!(axial > 0.0)) return 1.0;  // nothing to carry along the wall
  const double normal = std::abs(direction.x() * outward.x() + direction.y() * outward.y());
  return std::min(1.0, wall_friction * normal / axial);
}

Vec3 slid_off_wall(const Vec3& direction, const Eigen::Vector2d& outward) {
  const double normal = direction.x() * outward.x() + direction.y() * outward.y();
  if (!(normal > 0.0)) return direction;  // already heading back inside
  return {direction.x() - 2.0 * normal * outward.x(), direction.y() - 2.0 * normal * outward.y(), direction.z()};
}

int force_share_choice(const double* force, int count, double u) {
  double total = 0.0;
  for (int j = 0; j < count; ++j) total += force[j];
  double left = u * total;
  int chosen = 0;
  for (; chosen < count - 1; ++chosen) {
    left -= force[chosen];
    if (left < 0.0) break;
  }
  return chosen;
}

double surface_spacing(double mean_diameter, double voidage) {
  if (!(voidage >= 0.0 && voidage < 1.0)) throw std::invalid_argument("voidage must lie in [0, 1)");
  return mean_diameter / (1.0 - voidage);  // 2 r / (1 - e), appendix 3.3
}

std::vector<Eigen::Vector2d> surface_particles(double diameter, double spacing) {
  std::vector<Eigen::Vector2d> sites;
  const double radius = 0.5 * diameter;
  const int n = static_cast<int>(std::floor(radius / spacing));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector2d site(i * spacing, j * spacing);
      if (site.norm() < radius) sites.push_back(site);
    }
  }
  if (sites.empty()) sites.emplace_back(0.0, 0.0);
  return sites;
}

namespace {

// A line count, capped so that an absurd grid fails the engine's cell limit instead of overflowing.
int lines_over(double length, double spacing) {
  return std::max(1, static_cast<int>(std::min(std::ceil(length / spacing - 1e-9), 1e9)));
}

}  // namespace

int WalkSettings::grid_radial_lines() const { return lines_over(0.5 * diameter, grid_dr); }
int WalkSettings::grid_axial_lines() const { return lines_over(height, grid_dz); }

void Tally::resize(const WalkSettings& settings, int batches) {
  const auto slices = static_cast<std::size_t>(settings.profile_slices);
  wall_absorbed.assign(slices, 0.0);
  wall_normal.assign(slices, 0.0);
  plane_net_crossings.assign(slices, 0.0);
  grid_nr = settings.grid_radial_lines();
  grid_nz = settings.grid_axial_lines();
  const std::size_t cells = settings.grid_cells();
  vertical_r.assign(cells, 0.0);
  vertical_z.assign(cells, 0.0);
  horizontal_r.assign(cells, 0.0);
  horizontal_z.assign(cells, 0.0);
  batch_walks.assign(static_cast<std::size_t>(batches), 0.0);
  batch_bottom.assign(static_cast<std::size_t>(batches), 0.0);
  batch_wall.assign(static_cast<std::size_t>(batches), 0.0);
  smallest_force = HUGE_VAL;
}

void Tally::add(const Tally& o) {
  auto add_all = [](std::vector<double>& a, const std::vector<double>& b) {
    if (a.empty()) a.assign(b.size(), 0.0);
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) a[i] += b[i];
  };
  walks += o.walks;
  steps += o.steps;
  bottom += o.bottom;
  wall += o.wall;
  top += o.top;
  abandoned += o.abandoned;
  top_returns += o.top_returns;
  deposited += o.deposited;
  injected += o.injected;
  rejected_sets += o.rejected_sets;
  singular_sets += o.singular_sets;
  tensile_contacts += o.tensile_contacts;
  bottom_load += o.bottom_load;
  top_load += o.top_load;
  add_all(wall_absorbed, o.wall_absorbed);
  add_all(wall_normal, o.wall_normal);
  add_all(plane_net_crossings, o.plane_net_crossings);
  grid_nr = o.grid_nr;
  grid_nz = o.grid_nz;
  add_all(vertical_r, o.vertical_r);
  add_all(vertical_z, o.vertical_z);
  add_all(horizontal_r, o.horizontal_r);
  add_all(horizontal_z, o.horizontal_z);
  spread_sq += o.spread_sq;
  underflowed += o.underflowed;
  underflow_depth_sum += o.underflow_depth_sum;
  underflow_steps_sum += o.underflow_steps_sum;
  smallest_force = std::min(smallest_force, o.smallest_force);
  add_all(batch_walks, o.batch_walks);
  add_all(batch_bottom, o.batch_bottom);
  add_all(batch_wall, o.batch_wall);
}

namespace {

// One particle passed: where the followed contact lies from the input contact, the direction of
// the force it transmits, and (faithful mode) that force per unit input.
struct Transmission {
  Vec3 offset;
  Vec3 direction;
  double force = 1.0;
};

// The response of one particle in its own frame (offset of the followed contact from the input
// contact, the direction of its force, that force per unit input).
struct LocalResponse {
  Vec3 offset;
  Vec3 direction;
  double force = 1.0;
};

LocalResponse draw_response(const WalkSettings& settings, const SectionSampler* sampler, Random& random, Tally& t);

// Picks pool entries a few particles ahead, so that their cache lines are on the way from memory
// while the current particles are handled (a pool of 2^20 responses is 32 MB).
class PoolCursor {
 public:
  PoolCursor(const ParticlePool* pool, Random& random) : pool_(pool) {
    if (pool_ == nullptr) return;
    for (auto& k : upcoming_) {
      k = pick(random);
      __builtin_prefetch(&pool_->responses[k]);
    }
  }
  const ParticlePool::Response& next(Random& random) {
    const std::size_t k = upcoming_[head_];
    upcoming_[head_] = pick(random);
    __builtin_prefetch(&pool_->responses[upcoming_[head_]]);
    head_ = (head_ + 1) % kAhead;
    return pool_->responses[k];
  }

 private:
  static constexpr std::size_t kAhead = 8;
  std::size_t pick(Random& random) const {
    const auto n = pool_->size();
    return std::min(n - 1, static_cast<std::size_t>(random.uniform() * static_cast<double>(n)));
  }
  const ParticlePool* pool_;
  std::array<std::size_t, kAhead> upcoming_{};
  std::size_t head_ = 0;
};

Transmission transmit(const WalkSettings& settings, const SectionSampler* sampler, const ParticlePool* pool,
                      PoolCursor& cursor, const Vec3& direction, Random& random, Tally& t, bool renormalise = true) {
  // The innermost operation of every walk: the particle's response turned into the die frame.
  const FrameAngles frame = frame_angles(direction);
  if (pool != nullptr) {
    const ParticlePool::Response& r = cursor.next(random);
    const Vec3 turned = rotate(frame, r.direction);
    // The table holds unit vectors in single precision, so the length drifts by about 1e-7 a
    // particle; renormalising every few particles keeps it at 1 to 1e-6 off the critical path.
    return {rotate(frame, r.offset), renormalise ? Vec3(turned * (1.0 / std::sqrt(turned.squaredNorm()))) : turned, r.force};
  }
  const LocalResponse r = draw_response(settings, sampler, random, t);
  return {rotate(frame, r.offset.data()), rotate(frame, r.direction.data()).normalized(), r.force};
}

LocalResponse draw_response(const WalkSettings& settings, const SectionSampler* sampler, Random& random, Tally& t) {
  ContactSet contacts;
  Balance balance;
  for (int attempt = 0;; ++attempt) {
    if (attempt > 100000) throw std::runtime_error("no admissible contact set in 100000 draws");
    if (settings.model == ContactModel::Sphere) {
      const double d = settings.d_min + (settings.d_max - settings.d_min) * random.uniform();
      contacts = sphere_contacts(0.5 * d, random);
    } else {
      contacts = irregular_contacts(*sampler, random);
    }
    balance = solve_balance(contacts, settings.tensile);
    if (!balance.solved) {
      t.singular_sets += 1;
      t.rejected_sets += 1;
      continue;
    }
    if (balance.tensile) {
      t.tensile_contacts += 1;
      if (settings.tensile == TensileContacts::Resample) {
        t.rejected_sets += 1;
        continue;
      }
    }
    break;
  }
  int chosen = contacts.count - 1;  // faithful: the thesis always follows the last one
  if (settings.mode == Mode::Stable) {
    // Stable: a contact is followed with probability equal to its share of the transmitted force,
    // so the quantum keeps its weight.
    chosen = force_share_choice(balance.force.data(), contacts.count, random.uniform());
  }
  return {contacts.position[chosen], contacts.normal[chosen], balance.force[chosen]};
}

struct Walker {
  const WalkSettings& settings;
  const SectionSampler* sampler;
  const ParticlePool* pool;
  const std::vector<Eigen::Vector2d>& sites;
  std::uint64_t seed;
  int batches;

  int slice_of(double z) const {
    const int k = static_cast<int>(z / settings.height * settings.profile_slices);
    return std::clamp(k, 0, settings.profile_slices - 1);
  }

  // Crossings of the force-diagram grid lines and of the profile planes between two points.
  // Crossings of the force-diagram grid lines and of the profile planes between two points at
  // radii r0 and r1. Most steps cross nothing, so the directions are worked out only on a crossing.
  void record_crossings(const Vec3& from, const Vec3& to, double r0, double r1, const Vec3& force, double weight,
                        Tally& t) const {
    const int nr = t.grid_nr, nz = t.grid_nz;
    const double inv_dr = 1.0 / settings.grid_dr, inv_dz = 1.0 / settings.grid_dz;
    auto clamp_r = [&](double r) { return std::min(static_cast<int>(r * inv_dr), nr); };
    auto clamp_z = [&](double z) { return std::clamp(static_cast<int>(std::floor(z * inv_dz)), -1, nz); };
    const int i0 = clamp_r(r0), i1 = clamp_r(r1);
    const int k0 = clamp_z(from.z()), k1 = clamp_z(to.z());
    if (i1 != i0 || k1 != k0) {
      const double fr = r1 > 0.0 ? (force.x() * to.x() + force.y() * to.y()) / r1 : force.x();
      const double fz = force.z();
      const Vec3 mid = 0.5 * (from + to);
      const int k_mid = std::clamp(static_cast<int>(mid.z() * inv_dz), 0, nz);
      const int i_mid = std::min(static_cast<int>(std::sqrt(mid.x() * mid.x() + mid.y() * mid.y()) * inv_dr), nr);
      const int stride = nz + 1;
      if (i1 != i0) {  // cylinders r = i dr crossed, outward positive
        const int sign = i1 > i0 ? 1 : -1;
        for (int i = std::min(i0, i1) + 1; i <= std::max(i0, i1); ++i) {
          t.vertical_r[static_cast<std::size_t>(i * stride + k_mid)] += sign * weight * fr;
          t.vertical_z[static_cast<std::size_t>(i * stride + k_mid)] += sign * weight * fz;
        }
      }
      if (k1 != k0) {  // planes z = k dz crossed, downward positive
        const int sign = k1 > k0 ? 1 : -1;
        for (int k = std::max(0, std::min(k0, k1) + 1); k <= std::min(nz, std::max(k0, k1)); ++k) {
          t.horizontal_r[static_cast<std::size_t>(i_mid * stride + k)] += sign * weight * fr;
          t.horizontal_z[static_cast<std::size_t>(i_mid * stride + k)] += sign * weight * fz;
        }
      }
    }
    // Profile planes k = 1..slices at z = k H / slices.
    const double per = settings.profile_slices / settings.height;
    const int p0 = static_cast<int>(std::floor(from.z() * per));
    const int p1 = static_cast<int>(std::floor(to.z() * per));
    if (p1 != p0) {
      const int sign = p1 > p0 ? 1 : -1;
      for (int k = std::max(1, std::min(p0, p1) + 1); k <= std::min(settings.profile_slices, std::max(p0, p1)); ++k) {
        t.plane_net_crossings[static_cast<std::size_t>(k - 1)] += sign * weight;
      }
    }
  }


  // One walk as a state that advances a particle at a time, so that a thread can keep two walks
  // in flight: their dependency chains (rotation, square roots, divisions) then overlap.
  class Walk {
   public:
    Walk(const Walker& w, long index, Tally& t)
        : w_(w), random_(w.seed, static_cast<std::uint64_t>(index)), cursor_(w.pool, random_),
          start_(w.sites[static_cast<std::size_t>(index % static_cast<long>(w.sites.size()))]),
          position_(start_.x(), start_.y(), 0.0), r_here_(start_.norm()),
          faithful_(w.settings.mode == Mode::Faithful),
          magnitude_(faithful_ ? w.settings.faithful_start : 1.0),
          batch_(static_cast<std::size_t>(index % w.batches)) {
      t.walks += 1;
      t.injected += magnitude_;
      t.batch_walks[batch_] += 1.0;
    }

    // Passes one particle; false once the quantum has ended at a boundary (or was abandoned).
    bool advance(Tally& t) {
      const WalkSettings& settings = w_.settings;
      if (step_ >= settings.max_steps) {
        t.abandoned += 1;
        return false;
      }
      const Transmission step_out =
          transmit(settings, w_.sampler, w_.pool, cursor_, direction_, random_, t, step_ % 8 == 0);
      if (faithful_) {
        magnitude_ *= step_out.force;
        t.smallest_force = std::min(t.smallest_force, magnitude_);
      }
      const Vec3 next = position_ + step_out.offset;
      direction_ = step_out.direction;
      t.steps += 1;
      ++step_;
      if (faithful_ && !underflowed_ && magnitude_ < DBL_MIN) {
        underflowed_ = true;
        t.underflowed += 1;
        t.underflow_depth_sum += std::clamp(next.z(), 0.0, settings.height);
        t.underflow_steps_sum += step_;
      }
      const double r_next = std::sqrt(next.x() * next.x() + next.y() * next.y());
      w_.record_crossings(position_, next, r_here_, r_next, direction_, magnitude_, t);
      position_ = next;
      r_here_ = r_next;
      if (position_.z() >= settings.height) {
        t.bottom += 1;
        t.batch_bottom[batch_] += 1.0;
        t.bottom_load += magnitude_;
        t.deposited += magnitude_;
        t.spread_sq += (position_.head<2>() - start_).squaredNorm();
        return false;
      }
      if (position_.z() <= 0.0 && settings.top_reflects) {
        t.top_returns += 1;
        position_.z() = 0.0;  // re-enters where it arrived (no crossing goes unrecorded)
        direction_ = Vec3::UnitZ();
      } else if (position_.z() <= 0.0) {
        t.top += 1;
        t.top_load += magnitude_;
        t.deposited += magnitude_;
        return false;
      }
      const double r = r_here_;
      if (r >= 0.5 * settings.diameter) {
        const double radius = 0.5 * settings.diameter;
        const Eigen::Vector2d out(position_.x() / r, position_.y() / r);
        const double normal = direction_.x() * out.x() + direction_.y() * out.y();
        const int slice = w_.slice_of(position_.z());
        t.wall_normal[static_cast<std::size_t>(slice)] += magnitude_ * std::abs(normal);
        if (random_.uniform() < wall_hold_probability(settings.wall_friction, direction_, out)) {
          t.wall += 1;
          t.batch_wall[batch_] += 1.0;
          t.wall_absorbed[static_cast<std::size_t>(slice)] += magnitude_;
          t.deposited += magnitude_;
          return false;
        }
        // Not held: it slides off the wall back into the powder, mirrored inside.
        const double mirrored = std::max(0.0, 2.0 * radius - r);
        position_.x() = out.x() * mirrored;
        position_.y() = out.y() * mirrored;
        r_here_ = mirrored;
        direction_ = slid_off_wall(direction_, out);
      }
      return true;
    }

   private:
    const Walker& w_;
    Random random_;
    PoolCursor cursor_;
    Eigen::Vector2d start_;
    Vec3 position_;
    double r_here_;
    Vec3 direction_ = Vec3::UnitZ();
    bool faithful_;
    double magnitude_;
    bool underflowed_ = false;
    std::size_t batch_;
    long step_ = 0;
  };

  // Walks [begin, end) of a chunk, two at a time; each new walk starts when a lane frees up, so the
  // order of the tally's additions depends only on the walks themselves.
  void walk_range(long begin, long end, Tally& t) const {
    std::optional<Walk> lanes[2];
    long next = begin;
    for (;;) {
      bool active = false;
      for (auto& lane : lanes) {
        if (!lane && next < end) lane.emplace(*this, next++, t);
        active = active || lane.has_value();
      }
      if (!active) return;
      for (auto& lane : lanes) {
        if (lane && !lane->advance(t)) lane.reset();
      }
    }
  }
};

// Runs body(c) for chunks c = 0 .. chunks-1 on `threads` threads (dynamic schedule) and rethrows
// the first failure once all have stopped: an exception must not leave an OpenMP region.
template <typename Body>
void for_each_chunk(long chunks, int threads, Body&& body) {
  std::exception_ptr failure;
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1)
  for (long c = 0; c < chunks; ++c) {
    try {
      body(c);
    } catch (...) {
#pragma omp critical(ptdoe_compaction_mc_failure)
      failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

void require_sampler(const WalkSettings& settings, const SectionSampler* sampler) {
  if (settings.model == ContactModel::Irregular && sampler == nullptr) {
    throw std::invalid_argument("the irregular contact model needs a section sampler");
  }
}

}  // namespace

ParticlePool draw_particle_pool(const WalkSettings& settings, const SectionSampler* sampler, std::uint64_t seed,
                                long size, int threads) {
  require_sampler(settings, sampler);
  ParticlePool pool;
  const auto n = static_cast<std::size_t>(std::max(1L, size));
  pool.responses.resize(n);
  constexpr long kChunk = 4096;
  const long chunks = (static_cast<long>(n) + kChunk - 1) / kChunk;
  std::vector<Tally> counters(static_cast<std::size_t>(chunks));
  // Streams far from the walks' (which use the walk index).
  constexpr std::uint64_t kPoolStreams = 1ULL << 62;
  for_each_chunk(chunks, threads, [&](long c) {
    Random random(seed, kPoolStreams + static_cast<std::uint64_t>(c));
    for (long i = c * kChunk; i < std::min(static_cast<long>(n), (c + 1) * kChunk); ++i) {
      const LocalResponse r = draw_response(settings, sampler, random, counters[static_cast<std::size_t>(c)]);
      auto& e = pool.responses[static_cast<std::size_t>(i)];
      for (int d = 0; d < 3; ++d) {
        e.offset[d] = static_cast<float>(r.offset[d]);
        e.direction[d] = static_cast<float>(r.direction[d]);
      }
      e.force = static_cast<float>(r.force);
    }
  });
  for (const Tally& t : counters) {
    pool.rejected_sets += t.rejected_sets;
    pool.singular_sets += t.singular_sets;
    pool.tensile_contacts += t.tensile_contacts;
  }
  return pool;
}

Tally run_walks(const WalkSettings& settings, const SectionSampler* sampler, std::uint64_t seed, long first,
                long count, int threads, int batches, const ParticlePool* pool) {
  require_sampler(settings, sampler);
  const double spacing = settings.surface_spacing > 0.0 ? settings.surface_spacing : settings.mean_diameter;
  const std::vector<Eigen::Vector2d> sites = surface_particles(settings.diameter, spacing);
  const Walker walker{settings, sampler, pool, sites, seed, batches};

  // Fixed chunks reduced in order, a block at a time: the sums are the same for any thread count.
  constexpr long kChunk = 512;
  const long chunks = (count + kChunk - 1) / kChunk;
  threads = std::max(1, threads);
  // Partial tallies held at once: enough chunks per parallel region that walks of very different
  // lengths even out between the threads, but within 256 MB (each tally carries the force diagram).
  const double tally_bytes =
      8.0 * (4.0 * static_cast<double>(settings.grid_cells()) + 4.0 * settings.profile_slices + 3.0 * batches);
  const long block = std::clamp(static_cast<long>(256e6 / tally_bytes), 2L * threads, 64L * threads);
  Tally total;
  total.resize(settings, batches);
  std::vector<Tally> partial(static_cast<std::size_t>(block));
  for (long block_start = 0; block_start < chunks; block_start += block) {
    const long in_block = std::min(block, chunks - block_start);
    for_each_chunk(in_block, threads, [&](long c) {
      Tally& t = partial[static_cast<std::size_t>(c)];
      t = Tally{};
      t.resize(settings, batches);
      const long begin = (block_start + c) * kChunk;
      const long end = std::min(count, begin + kChunk);
      walker.walk_range(first + begin, first + end, t);
    });
    for (long c = 0; c < in_block; ++c) total.add(partial[static_cast<std::size_t>(c)]);
  }
  return total;
}

SubsystemDiagram run_point_load(const WalkSettings& settings, const SectionSampler* sampler, int nr, int nz,
                                std::uint64_t seed, long walks, int threads, const ParticlePool* pool) {
  require_sampler(settings, sampler);
  if (nr < 1 || nz < 1) throw std::invalid_argument("a sub-system diagram needs nr, nz >= 1");
  SubsystemDiagram diagram;
  diagram.nr = nr;
  diagram.nz = nz;
  diagram.dr = settings.grid_dr;
  diagram.dz = settings.grid_dz;
  diagram.walks = walks;
  const auto cells = static_cast<std::size_t>(nr * nz);
  constexpr long kChunk = 256;
  const long chunks = (walks + kChunk - 1) / kChunk;
  std::vector<std::vector<double>> bottom(static_cast<std::size_t>(chunks), std::vector<double>(cells, 0.0));
  std::vector<std::vector<double>> side(static_cast<std::size_t>(chunks), std::vector<double>(cells, 0.0));
  std::vector<long> unfinished(static_cast<std::size_t>(chunks), 0);
  for_each_chunk(chunks, threads, [&](long c) {
    Tally counters;  // contact-set counters only
    auto& b_out = bottom[static_cast<std::size_t>(c)];
    auto& s_out = side[static_cast<std::size_t>(c)];
    for (long i = c * kChunk; i < std::min(walks, (c + 1) * kChunk); ++i) {
      Random random(seed, static_cast<std::uint64_t>(i));
      PoolCursor cursor(pool, random);
      Vec3 position = Vec3::Zero();
      Vec3 direction = Vec3::UnitZ();
      int ir = 0, iz = 0;  // furthest radial and depth line reached so far
      long step = 0;
      for (; step < settings.max_steps && ir < nr && iz < nz; ++step) {
        const Transmission t = transmit(settings, sampler, pool, cursor, direction, random, counters, step % 8 == 0);
        Vec3 next = position + t.offset;
        direction = t.direction;
        if (next.z() <= 0.0) {  // the top punch sends it down again
          next.z() = 0.0;
          direction = Vec3::UnitZ();
        }
        const double r0 = std::sqrt(position.x() * position.x() + position.y() * position.y());
        const double r1 = std::sqrt(next.x() * next.x() + next.y() * next.y());
        const int ir_new = std::max(ir, std::min(nr, static_cast<int>(r1 / diagram.dr)));
        const int iz_new = std::max(iz, std::min(nz, static_cast<int>(next.z() / diagram.dz)));
        if (ir_new > ir || iz_new > iz) {
          // Sub-systems (a, b) not left before (a > ir, b > iz) and left now (a <= ir_new or
          // b <= iz_new); when both lines are passed in this step, the earlier along it decides.
          for (int a = ir + 1; a <= nr; ++a) {
            const bool past_r = a <= ir_new;
            const int b_last = past_r ? nz : iz_new;
            for (int b = iz + 1; b <= b_last; ++b) {
              const bool past_z = b <= iz_new;
              bool through_side = past_r;
              if (past_r && past_z) {
                const double tr = (a * diagram.dr - r0) / (r1 - r0);
                const double tz = (b * diagram.dz - position.z()) / (next.z() - position.z());
                through_side = tr < tz;
              }
              (through_side ? s_out : b_out)[static_cast<std::size_t>((a - 1) * nz + (b - 1))] += 1.0;
            }
          }
          ir = ir_new;
          iz = iz_new;
        }
        position = next;
      }
      if (ir < nr && iz < nz) unfinished[static_cast<std::size_t>(c)] += 1;
    }
  });
  diagram.bottom_exit.assign(cells, 0.0);
  diagram.side_exit.assign(cells, 0.0);
  for (long c = 0; c < chunks; ++c) {
    for (std::size_t k = 0; k < cells; ++k) {
      diagram.bottom_exit[k] += bottom[static_cast<std::size_t>(c)][k];
      diagram.side_exit[k] += side[static_cast<std::size_t>(c)][k];
    }
    diagram.unfinished += unfinished[static_cast<std::size_t>(c)];
  }
  for (std::size_t k = 0; k < cells; ++k) {
    diagram.bottom_exit[k] /= static_cast<double>(walks);
    diagram.side_exit[k] /= static_cast<double>(walks);
  }
  return diagram;
}

}  // namespace ptdoe::compaction_mc
