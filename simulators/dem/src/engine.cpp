// The engine's state: its pair models, the particles and walls added and removed, its checks and
// diagnostics. The neighbour search, the contact forces (pairs, walls) and the time step have
// files of their own.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "engine_threads.hpp"

namespace ptdoe::dem {

using namespace detail;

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
      m.jkr_load = i.jkr_load;
      m.jkr_stiffness = i.jkr_stiffness;
      edem_rolling_any_ = edem_rolling_any_ || i.rolling == Rolling::edem;
      spring_rolling_any_ = spring_rolling_any_ || i.rolling == Rolling::epsd2;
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
  std::vector<PairHistory> renumbered_histories;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const Contact& c = pairs_[k];
    if (new_index[c.i] < 0 || new_index[c.j] < 0) continue;
    Contact moved = c;
    moved.i = static_cast<std::uint32_t>(new_index[c.i]);
    moved.j = static_cast<std::uint32_t>(new_index[c.j]);
    renumbered.push_back(moved);
    renumbered_histories.push_back(histories_[k]);
  }
  pairs_.swap(renumbered);
  histories_.swap(renumbered_histories);
  pair_cut_.clear();
  crushed_.clear();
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
  d.near_takes = near_takes_;
  for (const long count : near_count_) d.near_pairs += static_cast<std::size_t>(count);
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
