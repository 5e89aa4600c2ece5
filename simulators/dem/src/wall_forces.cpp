// The wall contacts: each thread takes the candidates among the particles it owns.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <fmt/format.h>

#include "engine_threads.hpp"
#include "jkr_lanes.hpp"

namespace ptdoe::dem {

using namespace detail;

namespace {

// A batch of one wall's contacts between the passes of wall_forces_team: what the forces need of
// each (its particle, the normal and the mid-step normal, the normal slot, the pair model's
// parameters), and what they give (force, torques, the springs after the step).
struct WallBatch {
  std::uint32_t particle[kContactBatch];
  alignas(64) double nx[kContactBatch], ny[kContactBatch], nz[kContactBatch], mx[kContactBatch], my[kContactBatch], mz[kContactBatch];
  alignas(64) double ri[kContactBatch], elastic[kContactBatch], contact_radius[kContactBatch], load[kContactBatch];
  alignas(64) double e_star[kContactBatch], g_star[kContactBatch], zeta[kContactBatch], friction[kContactBatch], rolling[kContactBatch];
  // The rolling slot: torque_rule 1 where the torque against the sphere's own rotation applies
  // (cdt, edem), spring_rule 1 where the spring does (epsd2); the springs in and out.
  alignas(64) double torque_rule[kContactBatch], spring_rule[kContactBatch];
  alignas(64) double sx[kContactBatch], sy[kContactBatch], sz[kContactBatch], qx[kContactBatch], qy[kContactBatch], qz[kContactBatch];
  alignas(64) double fx[kContactBatch], fy[kContactBatch], fz[kContactBatch], tx[kContactBatch], ty[kContactBatch], tz[kContactBatch];
  alignas(64) double rx[kContactBatch], ry[kContactBatch], rz[kContactBatch], rolls[kContactBatch];
};
thread_local WallBatch wall_batch;

}  // namespace

// Each thread takes the candidates among the particles it owns (see owned_particles), so that a
// particle touching two walls is one thread's and the walls need no barrier between them. A wall's
// candidates go in batches through the passes of the pair loop: which touch and their normal
// slots (scalar: the closest point, JKR's hysteresis, crushing), JKR's contacts solved in vector
// lanes, the forces vectorised, the sums in candidate order (a particle meets each wall once, so
// its sum is the one of the walls in turn, as before the batches).
void Engine::wall_forces_team() {
  const int threads = std::max(1, settings_.threads);
  for (const int part : ThreadParts(threads)) {
    const auto [own_begin, own_end] = owned_particles(part, threads);
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const auto& candidates = wall_candidates_[w];  // in particle order
      const long first = std::lower_bound(candidates.begin(), candidates.end(), static_cast<std::uint32_t>(own_begin)) - candidates.begin();
      const long last = std::lower_bound(candidates.begin(), candidates.end(), static_cast<std::uint32_t>(own_end)) - candidates.begin();
      for (long next = first; next < last;) {
        const int kept = gather_wall_contacts(w, next, last);
        wall_batch_forces(w, kept);
        add_wall_batch(w, kept);
      }
    }
  }
}

// The touching candidates of wall w from `next` (moved on) up to `last`, a batch at most, with
// their normal slots (JKR's solved together after the loop; returns how many kept).
int Engine::gather_wall_contacts(std::size_t w, long& next, long last) {
  const double half_dt = 0.5 * settings_.time_step;
  const bool sync = settings_.integrator == Integrator::Synchronized;
  // Settings in locals (the stores might alias them) and the overlap checks without a division.
  const bool remove_crushed = settings_.remove_crushed;
  const double crush_ratio = settings_.crush_overlap_ratio, max_overlap_ratio = settings_.max_overlap_ratio;
  const Wall& wall = walls_[w];
  const bool plane = wall.is_plane();
  const Vec3 wall_origin = wall.origin_at(time_), wall_origin_half = wall.origin_at(time_ - half_dt);
  auto& states = wall_states_[w];
  const auto& candidates = wall_candidates_[w];
  const std::size_t material_count = materials_.size();
  WallBatch& b = wall_batch;
  JkrBatch& jb = thread_jkr_batch();
  jb.count = 0;
  int kept = 0;
  for (; next < last && kept < kContactBatch && jb.count < kContactBatch; ++next) {
    const std::uint32_t i = candidates[static_cast<std::size_t>(next)];
    if (p_.frozen[i]) continue;
    const std::size_t pair_model = model_index(p_.material[i], wall.material, material_count);
    const PairModel& m = models_[pair_model];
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
    if (cohesive) {
      if (!jkr_holds(overlap, reach, s.active)) continue;
    } else {
      if (overlap <= 0.0) {
        s = WallState{};
        continue;
      }
      s.active = true;
    }
    const bool crushed = remove_crushed && overlap > crush_ratio * ri;
    const bool failed = !crushed && overlap > max_overlap_ratio * ri;
    if (cohesive) {  // solved after the loop (a crushed contact too: its radius is the next step's start)
      const int n = jb.count++;
      jb.slot[n] = crushed || failed ? -1 : kept;
      jb.model[n] = static_cast<int>(pair_model);
      jb.pair[n] = i;
      jb.overlap[n] = overlap; jb.r_star[n] = ri; jb.guess[n] = s.radius;
      jb.e_star[n] = m.jkr.e_star; jb.c[n] = m.jkr.c;
    }
    if (crushed) {
      std::atomic_ref<unsigned char>(crushed_[i]).store(1, std::memory_order_relaxed);
      continue;
    }
    if (failed) {
#pragma omp critical(ptdoe_dem_wall_failure)
      wall_failure_ = fmt::format("particle {} overlaps wall {} by {:.1f}% of its radius at step {} (t = {:.6g} s)", p_.id[i], w,
                                  100.0 * overlap / ri, step_, time_);
      continue;
    }
    if (!cohesive) {
      NormalForce normal = hertz_normal(m.e_star, ri, overlap);
      if (m.cohesion == Cohesion::sjkr) add_sjkr_attraction(normal, m.sjkr, sjkr_wall_contact_area(overlap, ri));
      if (m.cohesion == Cohesion::dmt) add_dmt_attraction(normal, dmt_pull_off_force(ri, m.gamma));
      b.elastic[kept] = normal.elastic; b.contact_radius[kept] = normal.contact_radius; b.load[kept] = normal.load;
    }
    const Vec3 nrm = hit->normal;  // wall -> sphere
    // The slip over the step is taken about the mid-step normal in the synchronised scheme (as for
    // pairs): a prism's edge turns the normal as the sphere rolls round it.
    Vec3 mid = nrm;
    if (sync && !plane) {
      const Vec3 centre{p_.x[i] - half_dt * p_.vx[i], p_.y[i] - half_dt * p_.vy[i], p_.z[i] - half_dt * p_.vz[i]};
      if (const auto then = wall.touch_from(wall_origin_half, centre, ri + reach)) mid = then->normal;
    }
    b.particle[kept] = i;
    b.nx[kept] = nrm.x; b.ny[kept] = nrm.y; b.nz[kept] = nrm.z; b.mx[kept] = mid.x; b.my[kept] = mid.y; b.mz[kept] = mid.z;
    b.ri[kept] = ri;
    b.e_star[kept] = m.e_star; b.g_star[kept] = m.g_star; b.zeta[kept] = m.zeta; b.friction[kept] = m.friction; b.rolling[kept] = m.rolling;
    const bool spring = m.rolling_model == Rolling::epsd2;
    b.spring_rule[kept] = spring ? 1.0 : 0.0;
    b.torque_rule[kept] = !spring && m.rolling > 0.0 ? 1.0 : 0.0;  // cdt and edem alike: against a wall both are the sphere's own torque
    b.sx[kept] = s.sx; b.sy[kept] = s.sy; b.sz[kept] = s.sz;
    b.qx[kept] = s.mx; b.qy[kept] = s.my; b.qz[kept] = s.mz;
    ++kept;
  }
  if (jb.count > 0) {
    solve_jkr_lanes(jb, [&](int n) { return jkr_contact_robust(jb.overlap[n], jb.r_star[n], models_[static_cast<std::size_t>(jb.model[n])].jkr); });
    for (int n = 0; n < jb.count; ++n) {
      states[jb.pair[n]].radius = jb.s[n];
      const int slot = jb.slot[n];
      if (slot < 0) continue;
      const PairModel& m = models_[static_cast<std::size_t>(jb.model[n])];
      const NormalForce normal =
          jkr_normal_of(JkrContact{jb.s[n], jb.root[n]}, jkr_pull_off_force(jb.r_star[n], m.gamma), m.jkr_load, m.e_star, jb.r_star[n],
                        m.jkr_stiffness, jb.overlap[n]);
      b.elastic[slot] = normal.elastic; b.contact_radius[slot] = normal.contact_radius; b.load[slot] = normal.load;
    }
  }
  return kept;
}

// The forces of a batch of wall w's contacts, vectorised.
void Engine::wall_batch_forces(std::size_t w, int kept) const {
  const double dt = settings_.time_step;
  const Wall& wall = walls_[w];
  const Vec3 wall_velocity = wall.motion().speed(time_);
  const Vec3 wall_half = wall.motion().speed(time_ - 0.5 * dt);  // for the slip over the step
  const double *mass = p_.mass.data(), *inverse_inertia = p_.inverse_inertia.data();
  const double *ux = ux_.data(), *uy = uy_.data(), *uz = uz_.data(), *ox = ox_.data(), *oy = oy_.data(), *oz = oz_.data();
  const double *vx = p_.vx.data(), *vy = p_.vy.data(), *vz = p_.vz.data(), *wx = p_.wx.data(), *wy = p_.wy.data(), *wz = p_.wz.data();
  WallBatch& b = wall_batch;
  auto force_pass = [&]<bool kSpring>() {
#pragma omp simd
    for (int q = 0; q < kept; ++q) {
      const std::uint32_t i = b.particle[q];
      const double ri = b.ri[q], nx = b.nx[q], ny = b.ny[q], nz = b.nz[q], mx = b.mx[q], my = b.my[q], mz = b.mz[q];
      // Surface velocity of the sphere at the contact point (-r n from its centre) minus the wall's.
      const double vrx = ux[i] - wall_velocity.x + (oy[i] * -ri * nz - oz[i] * -ri * ny);
      const double vry = uy[i] - wall_velocity.y + (oz[i] * -ri * nx - ox[i] * -ri * nz);
      const double vrz = uz[i] - wall_velocity.z + (ox[i] * -ri * ny - oy[i] * -ri * nx);
      const double vn = -(vrx * nx + vry * ny + vrz * nz);  // > 0 while approaching
      const double sn = mindlin_normal_stiffness(b.e_star[q], b.contact_radius[q]), st = mindlin_tangential_stiffness(b.g_star[q], b.contact_radius[q]);
      const double normal_force = b.elastic[q] + damping_coefficient(b.zeta[q], sn, mass[i]) * vn;  // along +n
      const double ct = damping_coefficient(b.zeta[q], st, mass[i]);
      const double hx = vx[i] - wall_half.x + (wy[i] * -ri * mz - wz[i] * -ri * my);
      const double hy = vy[i] - wall_half.y + (wz[i] * -ri * mx - wx[i] * -ri * mz);
      const double hz = vz[i] - wall_half.z + (wx[i] * -ri * my - wy[i] * -ri * mx);
      const double hm = hx * mx + hy * my + hz * mz;
      double slip_x = (hx - hm * mx) * dt, slip_y = (hy - hm * my) * dt, slip_z = (hz - hm * mz) * dt;
      const double slip_n = slip_x * nx + slip_y * ny + slip_z * nz;  // 0 unless the normal turned
      slip_x -= slip_n * nx; slip_y -= slip_n * ny; slip_z -= slip_n * nz;
      double sx = b.sx[q], sy = b.sy[q], sz = b.sz[q];
      const auto [ftx, fty, ftz] = tangential_force(sx, sy, sz, nx, ny, nz, slip_x, slip_y, slip_z, vrx + vn * nx, vry + vn * ny,
                                                    vrz + vn * nz, st, ct, coulomb_limit(b.friction[q], b.load[q]));
      b.sx[q] = sx; b.sy[q] = sy; b.sz[q] = sz;
      b.fx[q] = normal_force * nx + ftx; b.fy[q] = normal_force * ny + fty; b.fz[q] = normal_force * nz + ftz;
      // Torque (-r n) x F_t.
      b.tx[q] = -ri * (ny * ftz - nz * fty); b.ty[q] = -ri * (nz * ftx - nx * ftz); b.tz[q] = -ri * (nx * fty - ny * ftx);
      const double limit = rolling_torque_limit(b.rolling[q], ri, b.load[q]);
      const double w2 = ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i];
      const double torque = rolling_torque_per_rate(limit, std::sqrt(w2), dt, inverse_inertia[i]);
      b.rolls[q] = (b.torque_rule[q] > 0.0) & (w2 > 0.0) ? 1.0 : 0.0;  // w = 0 left its torque NaN
      b.rx[q] = torque * ox[i]; b.ry[q] = torque * oy[i]; b.rz[q] = torque * oz[i];
      if constexpr (kSpring) {  // the spring, on the sphere's rotation over the step (the wall's is none)
        double qx = b.qx[q], qy = b.qy[q], qz = b.qz[q];
        rolling_spring_torque(qx, qy, qz, nx, ny, nz, wx[i], wy[i], wz[i], st, ri, dt, limit);
        const bool springs = b.spring_rule[q] > 0.0;
        b.qx[q] = springs ? qx : b.qx[q]; b.qy[q] = springs ? qy : b.qy[q]; b.qz[q] = springs ? qz : b.qz[q];
      }
    }
  };
  if (spring_rolling_any_) force_pass.template operator()<true>();
  else force_pass.template operator()<false>();
}

// A batch's forces into the particles' sums, and the springs into the contacts' states.
void Engine::add_wall_batch(std::size_t w, int kept) {
  const WallBatch& b = wall_batch;
  auto& states = wall_states_[w];
  const ForceSums sums_of{p_.fx.data(), p_.fy.data(), p_.fz.data(), p_.tx.data(), p_.ty.data(), p_.tz.data()};
  for (int q = 0; q < kept; ++q) {
    const std::uint32_t i = b.particle[q];
    WallState& s = states[i];
    s.sx = b.sx[q]; s.sy = b.sy[q]; s.sz = b.sz[q];
    const bool spring = b.spring_rule[q] > 0.0;
    if (spring) { s.mx = b.qx[q]; s.my = b.qy[q]; s.mz = b.qz[q]; }
    // The rolling torque taken from the sphere: the spring's, or the one against its rotation.
    const double rolling[3] = {spring ? b.qx[q] : b.rx[q], spring ? b.qy[q] : b.ry[q], spring ? b.qz[q] : b.rz[q]};
    add_share(sums_of, i, 1.0, {b.fx[q], b.fy[q], b.fz[q]}, {b.tx[q], b.ty[q], b.tz[q]}, spring || b.rolls[q] > 0.0, -1.0, rolling);
  }
}

}  // namespace ptdoe::dem
