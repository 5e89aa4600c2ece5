// The wall contacts: each thread takes the candidates among the particles it owns.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <fmt/format.h>

#include "engine_threads.hpp"

namespace ptdoe::dem {

using namespace detail;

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
        s.reach = reach;  // the particle's, kept while it stays a candidate (a cube root otherwise each step)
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

}  // namespace ptdoe::dem
