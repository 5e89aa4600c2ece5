#include "ptdoe/dem/contact.hpp"

#include "ptdoe/dem/contact_laws.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>

namespace ptdoe::dem {

constexpr double kPi = std::numbers::pi;
const double kDampingScale = 2.0 * std::sqrt(5.0 / 6.0);

double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

// The engine's kernels (contact_laws.hpp), zero out of contact.
double hertz_force(double e_star, double r_star, double overlap) { return overlap > 0.0 ? hertz_normal(e_star, r_star, overlap).elastic : 0.0; }

double normal_stiffness(double e_star, double r_star, double overlap) {
  return overlap > 0.0 ? mindlin_normal_stiffness(e_star, hertz_normal(e_star, r_star, overlap).contact_radius) : 0.0;
}

double tangential_stiffness(double g_star, double r_star, double overlap) {
  return overlap > 0.0 ? mindlin_tangential_stiffness(g_star, std::sqrt(r_star * overlap)) : 0.0;
}

double restitution_for_damping_ratio(double zeta) {
  // Dimensionless impact: delta = x L, t = s T with k = 4/3 E* sqrt(R*), L = (m v^2 / k)^(2/5),
  // T = L / v. Then x'' = -x^(3/2) - c x^(1/4) x' with c = 2 sqrt(5/6) zeta sqrt(3/2) (from
  // S_n = 3/2 k sqrt(delta)), x(0) = 0, x'(0) = 1; the rebound speed -x' when x returns to 0 is e.
  const double c = kDampingScale * zeta * std::sqrt(1.5);
  auto accel = [c](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  double x = 0.0, v = 1.0;
  const double h = 2e-4;
  for (int step = 0; step < 200000; ++step) {
    // Classical Runge-Kutta; the step is 1/10000 of the dimensionless contact time (about 3.2).
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double nx = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double nv = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (nx <= 0.0 && step > 0) {
      // Interpolate the crossing linearly inside the last step.
      const double f = x / (x - nx);
      return -(v + f * (nv - v));
    }
    x = nx;
    v = nv;
    if (v < 0.0 && x <= 0.0) return -v;
  }
  return 0.0;  // over-damped: no rebound
}

namespace {
double bisect_damping_ratio(double restitution) {
  double lo = 0.0, hi = 1.0;
  while (restitution_for_damping_ratio(hi) > restitution) hi *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (restitution_for_damping_ratio(mid) > restitution) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double damping_ratio_for_restitution(double restitution) {
  if (!(restitution > 0.0) || restitution > 1.0) throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1.0) return 0.0;
  // Some 60 impacts integrated (a few ms); every engine of a trial (heap, blade, each material pair)
  // asks it again for the same few restitutions, so the answers are kept.
  static std::mutex mutex;
  static std::map<double, double> known;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto found = known.find(restitution); found != known.end()) return found->second;
  }
  const double zeta = bisect_damping_ratio(restitution);
  const std::lock_guard<std::mutex> lock(mutex);
  known.emplace(restitution, zeta);
  return zeta;
}

double hertz_contact_duration(double reduced_mass, double r_star, double e_star, double speed) {
  // 2 (5/4)^(2/5) B(2/5, 1/2) / (5/2) (3/4)^(2/5) = 2.868266 from the energy integral of x'' = -x^(3/2).
  return 2.868266 * std::pow(reduced_mass * reduced_mass / (r_star * e_star * e_star * speed), 0.2);
}

double jkr_tear_off_distance(double r_star, double e_star, double gamma) {
  const double f = jkr_pull_off_force(r_star, gamma);
  return std::cbrt(3.0 * f * f / (16.0 * r_star * e_star * e_star));
}

double jkr_force_of_radius(double a, double r_star, double e_star, double gamma) {
  return 4.0 * e_star * a * a * a / (3.0 * r_star) - std::sqrt(8.0 * kPi * e_star * gamma * a * a * a);
}

double jkr_approach_of_radius(double a, double r_star, double e_star, double gamma) {
  return a * a / r_star - std::sqrt(2.0 * kPi * gamma * a / e_star);
}

double jkr_contact_radius(double overlap, double r_star, double e_star, double gamma) {
  // delta(a) has its minimum -delta_to at a_min = (pi Gamma R*^2 / (8 E*))^(1/3); the stable branch
  // is a > a_min, where delta grows monotonically. Newton from above converges there.
  const double a_min = std::cbrt(kPi * gamma * r_star * r_star / (8.0 * e_star));
  double a = std::max(std::sqrt(r_star * std::max(overlap, 0.0)), 2.0 * a_min);
  // Start to the right of the root: raise a until delta(a) exceeds the target.
  while (jkr_approach_of_radius(a, r_star, e_star, gamma) < overlap) a *= 1.5;
  for (int i = 0; i < 60; ++i) {
    const double f = jkr_approach_of_radius(a, r_star, e_star, gamma) - overlap;
    const double df = 2.0 * a / r_star - 0.5 * std::sqrt(2.0 * kPi * gamma / (e_star * a));
    if (df <= 0.0) break;
    const double next = std::max(a - f / df, a_min);
    if (std::abs(next - a) <= 1e-14 * a) {
      a = next;
      break;
    }
    a = next;
  }
  return a;
}

JkrConstants::JkrConstants(double e_star_, double gamma_) : e_star(e_star_), gamma(gamma_), c(std::sqrt(2.0 * kPi * gamma_ / e_star_)) {}

double jkr_contact_radius_from(double overlap, double r_star, double e_star, double gamma, double guess) {
  return jkr_contact_fast(overlap, r_star, JkrConstants(e_star, gamma), guess).radius;
}

double jkr_force(double overlap, double r_star, double e_star, double gamma) {
  return jkr_force_of_radius(jkr_contact_radius(overlap, r_star, e_star, gamma), r_star, e_star, gamma);
}

double schiller_naumann_drag(double diameter, double speed, double fluid_density, double fluid_viscosity) {
  const double reynolds = fluid_density * diameter * speed / fluid_viscosity;
  return 3.0 * kPi * fluid_viscosity * diameter * speed * (1.0 + 0.15 * std::pow(reynolds, 0.687));
}

double terminal_speed(double diameter, double density, double gravity, double fluid_density, double fluid_viscosity) {
  const double weight = density * kPi / 6.0 * diameter * diameter * diameter * gravity;
  // The drag grows monotonically with speed: bisect from Stokes's speed, an upper bound.
  double low = 0.0, high = density * gravity * diameter * diameter / (18.0 * fluid_viscosity);
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (schiller_naumann_drag(diameter, mid, fluid_density, fluid_viscosity) < weight ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double rayleigh_time(double radius, const Material& m) {
  const double shear = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return kPi * radius / (0.8766 + 0.163 * m.poisson_ratio) * std::sqrt(m.density / shear);
}

double synchronized_stability_limit(double zeta) {
  // The step maps (x, v, a) linearly; it is stable while its powers stay bounded. Bisect omega dt
  // on the growth over many steps (the map's spectral radius crosses 1 once on (0, 2]).
  auto bounded = [zeta](double h) {
    double x = 1.0, v = 0.0, a = -1.0;
    for (int n = 0; n < 20000; ++n) {
      const double half = v + 0.5 * h * a;
      x += h * half;
      const double seen = half + 0.5 * h * a;
      a = -x - 2.0 * zeta * seen;
      v = half + 0.5 * h * a;
      if (std::abs(x) + std::abs(v) > 1e6) return false;
    }
    return true;
  };
  double lo = 0.0, hi = 2.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (bounded(mid) ? lo : hi) = mid;
  }
  return lo;
}

double cohesive_time_step(double radius, const Material& particle, const Material& other, const Interaction& contact, double coordination) {
  const double gamma = contact.work_of_adhesion;
  if (!(gamma > 0.0)) return std::numeric_limits<double>::infinity();
  const double e_star = effective_youngs_modulus(particle, other), g_star = effective_shear_modulus(particle, other);
  const double a0 = std::cbrt(9.0 * kPi * gamma * radius * radius / (2.0 * e_star));
  const double stiffness = 8.0 * g_star * a0;
  const double mass = 4.0 / 3.0 * kPi * radius * radius * radius * particle.density;
  const double omega = std::sqrt(coordination * 3.5 * stiffness / mass);
  // The mode's damping: the contact's c = 2 sqrt(5/6) zeta sqrt(k m*) (m* = m against a larger
  // body) on the mode's mass m / 3.5.
  const double zeta_mode = kDampingScale * damping_ratio_for_restitution(contact.restitution) * std::sqrt(3.5) / 2.0;
  return synchronized_stability_limit(zeta_mode) / omega;
}

}  // namespace ptdoe::dem
