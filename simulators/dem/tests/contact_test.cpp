#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/contact_laws.hpp"
#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/scene_parts.hpp"
#include "ptdoe/sim/schema.hpp"

namespace ptdoe::dem {
namespace {

constexpr double kPi = std::numbers::pi;
const Material kAlumina{3820.0, 2.6e7, 0.3};  // G = 1e7 Pa, E = 2 G (1 + nu)
const Material kSteel{8000.0, 193e9, 0.275};

TEST(Contact, EffectiveModuli) {
  // Same material: E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu)) = G / (2 (2 - nu)).
  EXPECT_NEAR(effective_youngs_modulus(kAlumina, kAlumina), 2.6e7 / (2.0 * 0.91), 1e-6);
  EXPECT_NEAR(effective_shear_modulus(kAlumina, kAlumina), 1e7 / (2.0 * 1.7), 1e-6);
  // A rigid-ish steel wall: E* tends to E / (1 - nu^2) of the soft sphere (steel adds 1e-4 of it).
  EXPECT_NEAR(effective_youngs_modulus(kAlumina, kSteel), 2.6e7 / 0.91, 2e-4 * 2.6e7 / 0.91);
}

TEST(Contact, HertzForceAndStiffness) {
  const double e = 1e7, r = 1e-5, d = 1e-7;
  EXPECT_NEAR(hertz_force(e, r, d), 4.0 / 3.0 * e * std::sqrt(r) * std::pow(d, 1.5), 1e-18);
  // The stiffness is the derivative of the force: central difference to 1e-6 relative.
  const double h = 1e-12;
  EXPECT_NEAR(normal_stiffness(e, r, d), (hertz_force(e, r, d + h) - hertz_force(e, r, d - h)) / (2 * h), 1e-6 * normal_stiffness(e, r, d));
  EXPECT_EQ(hertz_force(e, r, -1e-9), 0.0);
  EXPECT_NEAR(tangential_stiffness(2e6, r, d), 8.0 * 2e6 * std::sqrt(r * d), 1e-9);
}

TEST(Contact, DampingFromRestitutionIsExactForHertz) {
  EXPECT_EQ(damping_ratio_for_restitution(1.0), 0.0);
  for (double e : {0.1, 0.3, 0.5, 0.52, 0.8, 0.95}) {
    const double zeta = damping_ratio_for_restitution(e);
    EXPECT_NEAR(restitution_for_damping_ratio(zeta), e, 1e-6) << e;
  }
  // More damping, less rebound. With the 2 sqrt(5/6) scaling of the Hertz stiffness the rebound is
  // that of the linear-spring formula zeta = -ln e / sqrt(ln^2 e + pi^2) (the dimensionless
  // integration's own error, about 1e-6 of e at its step, is the tolerance's scale).
  EXPECT_GT(damping_ratio_for_restitution(0.3), damping_ratio_for_restitution(0.5));
  for (double e : {0.1, 0.3, 0.5, 0.8, 0.95}) {
    const double linear = -std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi);
    EXPECT_NEAR(damping_ratio_for_restitution(e), linear, 3e-5 * linear) << e;
  }
  EXPECT_THROW(damping_ratio_for_restitution(0.0), std::invalid_argument);
}

// A 1D two-body impact integrated with the forces above (velocity Verlet with the velocity used
// in the damping synchronised to the positions), at 1/200 of the contact time per step.
struct Impact {
  double restitution;
  double duration;
};

Impact simulate_impact(double r_star, double m_star, double e_star, double zeta, double speed) {
  const double tc = hertz_contact_duration(m_star, r_star, e_star, speed);
  const double dt = tc / 200.0;
  double overlap = 0.0, v = speed;  // v = d(overlap)/dt
  auto accel = [&](double d, double rate) {
    if (d <= 0.0) return 0.0;
    const double damping = damping_coefficient(zeta, normal_stiffness(e_star, r_star, d), m_star);
    return -(hertz_force(e_star, r_star, d) + damping * rate) / m_star;
  };
  double a = accel(overlap, v);
  double t = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double half = v + 0.5 * dt * a;
    const double next = overlap + dt * half;
    const double sync = half + 0.5 * dt * a;
    const double a_next = accel(next, sync);
    v = half + 0.5 * dt * a_next;
    if (next <= 0.0 && i > 0) {
      const double f = overlap / (overlap - next);
      return {-v / speed, t + f * dt};
    }
    overlap = next;
    a = a_next;
    t += dt;
  }
  return {0.0, t};
}

TEST(Impact, SphereOnWallAndTwoSpheresReproduceRestitutionAndHertzDuration) {
  const double radius = 20e-6;
  const double mass = 4.0 / 3.0 * kPi * radius * radius * radius * kAlumina.density;
  struct Case {
    double r_star, m_star, e_star;
  };
  const Case wall{radius, mass, effective_youngs_modulus(kAlumina, kSteel)};
  const Case pair{radius / 2.0, mass / 2.0, effective_youngs_modulus(kAlumina, kAlumina)};
  for (const Case& c : {wall, pair}) {
    for (double speed : {0.05, 0.5, 2.0}) {
      // Restitution 0.5 within 1%; the damped rebound is independent of speed.
      const Impact damped = simulate_impact(c.r_star, c.m_star, c.e_star, damping_ratio_for_restitution(0.5), speed);
      EXPECT_NEAR(damped.restitution, 0.5, 0.005) << speed;
      // Elastic: Hertz's contact duration within 2%.
      const Impact elastic = simulate_impact(c.r_star, c.m_star, c.e_star, 0.0, speed);
      const double tc = hertz_contact_duration(c.m_star, c.r_star, c.e_star, speed);
      EXPECT_NEAR(elastic.duration, tc, 0.02 * tc) << speed;
      EXPECT_NEAR(elastic.restitution, 1.0, 0.01) << speed;
    }
  }
}

TEST(Jkr, ClosedFormRelations) {
  const double r = 10e-6, e = 1.43e7, gamma = 0.05;
  const double f_po = jkr_pull_off_force(r, gamma);
  EXPECT_NEAR(f_po, 1.5 * kPi * r * gamma, 1e-18);
  // The force minimum -F_po lies at a_c = (9 pi Gamma R^2 / (8 E*))^(1/3).
  const double a_c = std::cbrt(9.0 * kPi * gamma * r * r / (8.0 * e));
  EXPECT_NEAR(jkr_force_of_radius(a_c, r, e, gamma), -f_po, 1e-9 * f_po);
  // The tear-off approach (eq. 5) is the least approach of eq. 7, reached at a_min.
  const double a_min = std::cbrt(kPi * gamma * r * r / (8.0 * e));
  EXPECT_NEAR(jkr_approach_of_radius(a_min, r, e, gamma), -jkr_tear_off_distance(r, e, gamma),
              1e-9 * jkr_tear_off_distance(r, e, gamma));
  // At zero force the approach follows from eq. 3 with F = 0: delta / delta_to = (2 + 2) / (3^(2/3) 4^(1/3)).
  double lo = a_min, hi = 10 * a_c;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (jkr_force_of_radius(mid, r, e, gamma) < 0.0 ? lo : hi) = mid;
  }
  const double ratio = jkr_approach_of_radius(lo, r, e, gamma) / jkr_tear_off_distance(r, e, gamma);
  EXPECT_NEAR(ratio, 4.0 / (std::pow(3.0, 2.0 / 3.0) * std::cbrt(4.0)), 1e-6);
  // The contact radius inverts the approach on the stable branch.
  for (double d : {-0.9 * jkr_tear_off_distance(r, e, gamma), 0.0, 1e-8, 1e-7}) {
    const double a = jkr_contact_radius(d, r, e, gamma);
    EXPECT_NEAR(jkr_approach_of_radius(a, r, e, gamma), d, 1e-9 * std::max(std::abs(d), 1e-9)) << d;
    EXPECT_GE(a, a_min);
  }
}

// Newton from the previous step's radius lands on the same root as the robust solver.
TEST(Jkr, WarmStartedRadiusEqualsTheRobustOne) {
  const double r = 8e-6, e = 1.4e7, gamma = 0.08;
  const double tear_off = jkr_tear_off_distance(r, e, gamma);
  for (double d : {-0.99 * tear_off, -0.5 * tear_off, 0.0, 0.3 * tear_off, 5.0 * tear_off}) {
    const double cold = jkr_contact_radius(d, r, e, gamma);
    for (double guess : {0.0, 0.5 * cold, 0.98 * cold, 1.02 * cold, 3.0 * cold}) {
      EXPECT_NEAR(jkr_contact_radius_from(d, r, e, gamma, guess), cold, 1e-10 * cold) << d << " " << guess;
    }
    // The hot-loop force with its precomputed constant is the textbook one, 4 E* a^3 / (3 R*) -
    // sqrt(8 pi E* Gamma a^3), to rounding.
    const double f = jkr_force_of_radius(cold, r, e, gamma);
    EXPECT_NEAR(jkr_force_fast(cold, r, JkrConstants(e, gamma)), f, 1e-12 * jkr_pull_off_force(r, gamma)) << d;
  }
}

// Quasi-static separation: the approach is lowered in small steps from compression to tear-off;
// the most tensile force met is the pull-off force, within 2%.
TEST(Jkr, QuasiStaticSeparationGivesThePullOffForce) {
  const double r = 10e-6 / 2.0, e = effective_youngs_modulus(kAlumina, kAlumina), gamma = 0.1;
  const double tear_off = jkr_tear_off_distance(r, e, gamma);
  double least = 0.0;
  const int steps = 2000;
  for (int i = 0; i <= steps; ++i) {
    const double overlap = 3.0 * tear_off - 4.0 * tear_off * i / steps;
    least = std::min(least, jkr_force(overlap, r, e, gamma));
  }
  EXPECT_NEAR(-least, jkr_pull_off_force(r, gamma), 0.02 * jkr_pull_off_force(r, gamma));
}

// The simplified JKR's area against the circle where the spheres cut, from the plane of the cut at
// x = (d^2 + ri^2 - rj^2) / (2 d) from i's centre: pi (ri^2 - x^2). That form loses ~r/delta of the
// digits to cancellation, hence 1e-9 (delta/r >= 1e-4 here).
TEST(Sjkr, ContactAreaIsTheCircleWhereTheSurfacesCut) {
  for (const auto& [ri, rj] : std::array<std::array<double, 2>, 3>{{{10e-6, 10e-6}, {2.5e-6, 37.5e-6}, {37.5e-6, 5e-6}}}) {
    for (const double relative : {1e-4, 1e-2, 0.2}) {
      const double overlap = relative * std::min(ri, rj), d = ri + rj - overlap;
      const double x = (d * d + ri * ri - rj * rj) / (2.0 * d);
      const double circle = kPi * (ri * ri - x * x);
      EXPECT_NEAR(sjkr_contact_area(overlap, d, ri, rj), circle, 1e-9 * circle) << ri << " " << rj << " " << relative;
    }
  }
  // A plane cut delta deep: pi (r^2 - (r - delta)^2), and the pair's area as rj grows without bound
  // (to ri / rj = 1e-6 relative).
  const double r = 10e-6, overlap = 1e-7;
  const double plane = kPi * (r * r - (r - overlap) * (r - overlap));
  EXPECT_NEAR(sjkr_wall_contact_area(overlap, r), plane, 1e-9 * plane);
  EXPECT_NEAR(sjkr_contact_area(overlap, r + 1e6 * r - overlap, r, 1e6 * r), plane, 2e-6 * plane);
}

// The slot kernels the engine's passes call (contact_laws.hpp), on hand-derived values.
TEST(ContactLaws, JkrHoldsFromTouchToTearOff) {
  const double tear_off = 2e-8;
  bool attached = false;
  EXPECT_FALSE(jkr_holds(-1e-8, tear_off, attached));  // approaching, not touched yet: no force
  EXPECT_TRUE(jkr_holds(0.0, tear_off, attached));     // touching attaches
  EXPECT_TRUE(jkr_holds(-1.9e-8, tear_off, attached));  // pulled apart short of the tear-off: holds
  EXPECT_FALSE(jkr_holds(-2.1e-8, tear_off, attached));  // beyond it: breaks
  EXPECT_FALSE(attached);
  EXPECT_FALSE(jkr_holds(-1e-8, tear_off, attached));  // and stays broken until the next touch
}

TEST(ContactLaws, JkrLoadIsTheForceFromThePullOffPoint) {
  // At the zero-load approach a0^2 / (3 R*) (a0^3 = 9 pi Gamma R*^2 / (2 E*)) the JKR force is 0
  // and the limits' load |F + 2 F_po| is 2 F_po; the contact radius is a0.
  const double e = 1e6, r = 1e-5, gamma = 2e-4;
  const double a0 = std::cbrt(9.0 * kPi * gamma * r * r / (2.0 * e));
  const double pull_off = jkr_pull_off_force(r, gamma);
  double radius = a0;
  const NormalForce n = jkr_normal(a0 * a0 / (3.0 * r), r, JkrConstants(e, gamma), pull_off, radius);
  EXPECT_NEAR(n.elastic, 0.0, 1e-9 * pull_off);
  EXPECT_NEAR(n.load, 2.0 * pull_off, 1e-9 * pull_off);
  EXPECT_NEAR(n.contact_radius, a0, 1e-9 * a0);
  EXPECT_EQ(radius, n.contact_radius);  // the history slot carries the radius to the next step
}

TEST(ContactLaws, JkrHertzianLoadIsTheForcesRepulsiveTerm) {
  // The hertzian load is the JKR force's repulsive term 4 E* a^3 / (3 R*) = F + sqrt(8 pi Gamma E* a^3):
  // at the zero-load approach 6 pi Gamma R* = 4 F_po; pressed to three times that approach, the
  // force plus its adhesive term. The repulsive load, max(F, 0), is 0 at the zero-load approach.
  const double e = 1e6, r = 1e-5, gamma = 2e-4;
  const double a0 = std::cbrt(9.0 * kPi * gamma * r * r / (2.0 * e));
  const double pull_off = jkr_pull_off_force(r, gamma);
  double radius = a0;
  const NormalForce rest = jkr_normal(a0 * a0 / (3.0 * r), r, JkrConstants(e, gamma), pull_off, radius, JkrLoad::hertzian);
  EXPECT_NEAR(rest.load, 4.0 * pull_off, 1e-9 * pull_off);
  const NormalForce pressed = jkr_normal(a0 * a0 / r, r, JkrConstants(e, gamma), pull_off, radius, JkrLoad::hertzian);
  const double a = pressed.contact_radius;
  ASSERT_GT(pressed.elastic, pull_off);
  EXPECT_NEAR(pressed.load, pressed.elastic + std::sqrt(8.0 * kPi * gamma * e * a * a * a), 1e-9 * pressed.load);
  radius = a0;
  EXPECT_NEAR(jkr_normal(a0 * a0 / (3.0 * r), r, JkrConstants(e, gamma), pull_off, radius, JkrLoad::repulsive).load, 0.0, 1e-9 * pull_off);
}

// EDEM's stiffness radius: Hertz-Mindlin's sqrt(R* delta) from the overlap. At the zero-load
// approach a0^2 / (3 R*) that is a0 / sqrt(3), where the JKR contact radius is a0; stretched beyond
// touching (delta = -tear-off / 2, still held) it is 0, where the JKR contact radius stays finite.
// The force, its load and the radius the history carries are the same either way.
TEST(ContactLaws, JkrStiffnessFromTheOverlapIsHertzMindlins) {
  const double e = 1e6, r = 1e-5, gamma = 2e-4;
  const double a0 = std::cbrt(9.0 * kPi * gamma * r * r / (2.0 * e));
  const double pull_off = jkr_pull_off_force(r, gamma);
  const JkrConstants constants(e, gamma);
  for (const double overlap : {a0 * a0 / (3.0 * r), -0.5 * jkr_tear_off_distance(r, e, gamma)}) {
    double own = a0, hertzian = a0;
    const NormalForce a = jkr_normal(overlap, r, constants, pull_off, own, JkrLoad::effective, JkrStiffness::contact_radius);
    const NormalForce b = jkr_normal(overlap, r, constants, pull_off, hertzian, JkrLoad::effective, JkrStiffness::overlap);
    EXPECT_EQ(a.elastic, b.elastic);
    EXPECT_EQ(a.load, b.load);
    EXPECT_EQ(own, hertzian);  // the JKR radius for the next step's solve
    EXPECT_EQ(a.contact_radius, own);
    if (overlap > 0.0) EXPECT_NEAR(b.contact_radius, a0 / std::sqrt(3.0), 1e-9 * a0);
    else {
      EXPECT_GT(a.contact_radius, 0.3 * a0);
      EXPECT_EQ(b.contact_radius, 0.0);
    }
  }
}

TEST(ContactLaws, SimplifiedJkrAttractsWithoutChangingTheLoad) {
  const double e = 1e7, r = 1e-5, d = 1e-7, k = 5e4, area = 2e-12;
  NormalForce n = hertz_normal(e, r, d);
  const double hertz = 4.0 / 3.0 * e * std::sqrt(r) * std::pow(d, 1.5);
  EXPECT_NEAR(n.elastic, hertz, 1e-12 * hertz);
  EXPECT_NEAR(n.contact_radius, std::sqrt(r * d), 1e-15);
  add_sjkr_attraction(n, k, area);
  EXPECT_NEAR(n.elastic, hertz - k * area, 1e-12 * hertz);
  EXPECT_NEAR(n.load, hertz, 1e-12 * hertz);  // the Coulomb and rolling limits see Hertz alone
}

TEST(ContactLaws, RollingTorqueIsCappedAtWhatStopsTheRotationInOneStep) {
  // Limit mu_r R* F = 0.05 * 1e-5 m * 1e-3 N = 5e-10 N m. A body of inverse inertia 1e9 /(kg m2)
  // turning at 2 rad/s needs 2 / (1e-7 * 1e9) = 2e-2 N m to stop within a 1e-7 s step, so the
  // limit acts; at 1e-12 rad/s that cap is 1e-14 N m and binds.
  const double limit = rolling_torque_limit(0.05, 1e-5, 1e-3);
  EXPECT_NEAR(limit, 5e-10, 1e-24);
  EXPECT_NEAR(rolling_torque_per_rate(limit, 2.0, 1e-7, 1e9) * 2.0, 5e-10, 1e-24);
  EXPECT_NEAR(rolling_torque_per_rate(limit, 1e-12, 1e-7, 1e9) * 1e-12, 1e-14, 1e-28);
  EXPECT_NEAR(coulomb_limit(0.34, 1e-3), 3.4e-4, 1e-18);
}

// epsd2's rolling spring: with k_t = 2e3 N/m, R* = 1e-5 m and dt = 1e-7 s it grows by
// k_t R*^2 dt w = 2e-14 N m s per rad/s of rolling each step. A rate of 3 rad/s about x plus a
// twist of 5 rad/s about the normal z gives 6e-14 N m along x per step (the twist adds nothing)
// until the limit 5e-13 N m; held there (direction kept) from the ninth step. A rate turned about
// y then turns the held torque toward y at the limit's length.
TEST(ContactLaws, RollingSpringGrowsWithTheRollingAndHoldsAtTheLimit) {
  const double kt = 2e3, r = 1e-5, dt = 1e-7, limit = 5e-13;
  double mx = 0.0, my = 0.0, mz = 0.0;
  for (int step = 1; step <= 8; ++step) {
    rolling_spring_torque(mx, my, mz, 0, 0, 1, 3.0, 0.0, 5.0, kt, r, dt, limit);
    EXPECT_NEAR(mx, 6e-14 * step, 1e-27) << step;
    EXPECT_EQ(my, 0.0);
    EXPECT_EQ(mz, 0.0);  // the twist about the normal is not rolling
  }
  rolling_spring_torque(mx, my, mz, 0, 0, 1, 3.0, 0.0, 5.0, kt, r, dt, limit);
  EXPECT_NEAR(mx, limit, 1e-27);
  rolling_spring_torque(mx, my, mz, 0, 0, 1, 0.0, 30.0, 0.0, kt, r, dt, limit);  // grows 6e-13 along y
  EXPECT_NEAR(std::hypot(mx, my), limit, 1e-27);
  EXPECT_NEAR(my / mx, 6e-13 / 5e-13, 1e-12);
  // About the normal x, a rate along z is rolling: it adds at right angles to a held 4e-13 N m,
  // below the limit, so nothing is cut.
  double ux = 4e-13, uy = 0.0, uz = 0.0;
  rolling_spring_torque(ux, uy, uz, 1, 0, 0, 0.0, 0.0, -10.0, kt, r, dt, limit);  // normal x: z is rolling
  EXPECT_NEAR(ux, 4e-13, 1e-27);
  EXPECT_NEAR(uz, -2e-13, 1e-27);
}

TEST(Drag, StokesLimitAndTerminalVelocity) {
  const double rho_air = 1.225, mu_air = 1.81e-5;
  // Re -> 0: Stokes's law; at Re = 7e-8 the correction 0.15 Re^0.687 is 2e-6, hence 1e-5.
  EXPECT_NEAR(schiller_naumann_drag(1e-6, 1e-6, rho_air, mu_air), 3.0 * kPi * mu_air * 1e-12, 1e-5 * 3.0 * kPi * mu_air * 1e-12);
  // A 75 um alumina sphere falling in still air: integrate m dv/dt = m g - F_drag(v) until steady and
  // compare with the root of the force balance, within 1%.
  const double d = 75e-6;
  const double m = kPi * d * d * d / 6.0 * kAlumina.density;
  const double g = 9.81;
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (schiller_naumann_drag(d, mid, rho_air, mu_air) < m * g ? lo : hi) = mid;
  }
  const double balance = lo;
  // Stokes alone would give rho_p g d^2 / (18 mu); Schiller-Naumann is slower at Re ~ 1.
  EXPECT_LT(balance, kAlumina.density * g * d * d / (18.0 * mu_air));
  double v = 0.0;
  const double tau = m / (3.0 * kPi * mu_air * d);  // Stokes relaxation time
  const double dt = tau / 100.0;
  for (double t = 0.0; t < 20.0 * tau; t += dt) {
    const double half = v + 0.5 * dt * (g - schiller_naumann_drag(d, v, rho_air, mu_air) / m);
    v = half + 0.5 * dt * (g - schiller_naumann_drag(d, half + 0.5 * dt * (g - schiller_naumann_drag(d, v, rho_air, mu_air) / m), rho_air, mu_air) / m);
  }
  EXPECT_NEAR(v, balance, 0.01 * balance);
  // terminal_speed is that steady speed (the integration's, 1 %); for the powder's smallest grain
  // (5 um, Re about 1e-3, so the correction 0.15 Re^0.687 is 0.13 %) Stokes's within 0.3 %, below it.
  EXPECT_NEAR(terminal_speed(d, kAlumina.density, g, rho_air, mu_air), v, 0.01 * v);
  const double stokes = kAlumina.density * g * 25e-12 / (18.0 * mu_air);
  const double small = terminal_speed(5e-6, kAlumina.density, g, rho_air, mu_air);
  EXPECT_LT(small, stokes);
  EXPECT_NEAR(small, stokes, 3e-3 * stokes);
}

TEST(TimeStep, RayleighTimeOfTheSeed) {
  // DESIGN section 7: 165.9 ns for r = 2.5 um alumina at G = 1e7 Pa.
  EXPECT_NEAR(rayleigh_time(2.5e-6, kAlumina), 165.9e-9, 0.05e-9);
}

// The synchronised step on x'' = -x - 2 zeta u maps (x, v + h a / 2, a) by a 3x3 matrix M; its
// eigenvalues (roots of the characteristic polynomial, found here by Durand-Kerner) lie inside the
// unit circle just below the stability limit and one leaves it just above. Without damping the
// limit is velocity Verlet's 2.
double spectral_radius(double zeta, double h) {
  const double m[3][3] = {{1.0, h, 0.0}, {-h, 1.0 - h * h - 2.0 * zeta * h, -zeta * h * h}, {-1.0, -(h + 2.0 * zeta), -zeta * h}};
  const double trace = m[0][0] + m[1][1] + m[2][2];
  const double minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] - m[0][2] * m[2][0] + m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  auto p = [&](std::complex<double> l) { return l * l * l - trace * l * l + minors * l - det; };
  std::array<std::complex<double>, 3> roots = {std::complex<double>(0.4, 0.9), std::complex<double>(0.4, 0.9) * std::complex<double>(0.4, 0.9),
                                               std::complex<double>(0.4, 0.9) * std::complex<double>(0.4, 0.9) * std::complex<double>(0.4, 0.9)};
  for (int it = 0; it < 500; ++it) {
    for (std::size_t i = 0; i < 3; ++i) {
      std::complex<double> denominator = 1.0;
      for (std::size_t j = 0; j < 3; ++j) {
        if (j != i) denominator *= roots[i] - roots[j];
      }
      roots[i] -= p(roots[i]) / denominator;
    }
  }
  double radius = 0.0;
  for (const auto& r : roots) radius = std::max(radius, std::abs(r));
  return radius;
}

TEST(Contact, SynchronizedStepStabilityLimit) {
  EXPECT_NEAR(synchronized_stability_limit(0.0), 2.0, 1e-6);
  double previous = 2.0;
  for (double zeta : {0.1, 0.2, 0.4, 0.7, 1.0}) {
    const double limit = synchronized_stability_limit(zeta);
    EXPECT_LT(limit, previous) << zeta;  // damping seen late narrows the stable range
    EXPECT_LT(spectral_radius(zeta, 0.99 * limit), 1.0 + 1e-9) << zeta;
    EXPECT_GT(spectral_radius(zeta, 1.01 * limit), 1.0 + 1e-4) << zeta;
    previous = limit;
  }
}

// The cohesive bound from its formula: a 7.5 um particle (G = 1 MPa) glued at 5 mJ/m2, six
// contacts; none without cohesion; a tenfold Gamma shortens it by 10^(1/6).
TEST(Contact, CohesiveTimeStepFollowsTheZeroLoadContact) {
  const Material soft{3820.0, 2.6e6, 0.3};
  const Interaction glue = jkr_interaction(0.5, 0.34, 0.05, 5e-3);
  const double r = 7.5e-6;
  const double e_star = effective_youngs_modulus(soft, soft), g_star = effective_shear_modulus(soft, soft);
  const double a0 = std::cbrt(9.0 * kPi * 5e-3 * r * r / (2.0 * e_star));
  const double omega = std::sqrt(6.0 * 3.5 * 8.0 * g_star * a0 / (4.0 / 3.0 * kPi * r * r * r * 3820.0));
  const double zeta_mode = std::sqrt(5.0 / 6.0) * std::sqrt(3.5) * damping_ratio_for_restitution(0.5);
  EXPECT_NEAR(cohesive_time_step(r, soft, soft, glue), synchronized_stability_limit(zeta_mode) / omega, 1e-12 / omega);
  EXPECT_TRUE(std::isinf(cohesive_time_step(r, soft, soft, hertz_interaction(0.5, 0.34, 0.05))));
  Interaction stronger = glue;
  stronger.work_of_adhesion = 5e-2;
  EXPECT_NEAR(cohesive_time_step(r, soft, soft, glue) / cohesive_time_step(r, soft, soft, stronger), std::pow(10.0, 1.0 / 6.0), 1e-9);
}

// A scene's `jkr_load` reaches the interaction by name: each of the three, and the default.
TEST(ContactLaws, SceneNamesTheJkrLoad) {
  const sim::Field schema = sim::object_field("scene", {interaction_fields("contact", 0.5, 0.34, 0.05, "contact", 2e-4)}, "scene");
  const std::pair<const char*, JkrLoad> cases[] = {
      {"effective", JkrLoad::effective}, {"repulsive", JkrLoad::repulsive}, {"hertzian", JkrLoad::hertzian}};
  for (const auto& [name, load] : cases) {
    const YAML::Node node = YAML::Load(std::string("contact: {jkr_load: ") + name + "}");
    EXPECT_EQ(interaction_of(sim::resolve_parameters(schema, node), "contact").jkr_load, load) << name;
  }
  EXPECT_EQ(interaction_of(sim::resolve_parameters(schema, YAML::Load("contact: {}")), "contact").jkr_load, JkrLoad::effective);
}

// A scene without rolling resistance (`rolling: none`) or without cohesion gives the engine no
// parameter of the model it left out: the engine accepts it (it refused rolling: none, whose
// rolling_friction stayed at Interaction's 0.05).
TEST(ContactLaws, SceneWithoutAModelGivesNoneOfItsParameter) {
  const sim::Field schema = sim::object_field("scene", {interaction_fields("contact", 0.5, 0.34, 0.05, "contact", 2e-4)}, "scene");
  const Interaction plain = interaction_of(sim::resolve_parameters(schema, YAML::Load("contact: {rolling: none, cohesion: none}")), "contact");
  EXPECT_EQ(plain.rolling, Rolling::none);
  EXPECT_EQ(plain.rolling_friction, 0.0);
  EXPECT_EQ(plain.work_of_adhesion, 0.0);
  EXPECT_NO_THROW(Engine({Material{3820.0, 2.6e7, 0.3}}, {{plain}}, EngineSettings{}));
}

// And `jkr_stiffness`, both and the default.
TEST(ContactLaws, SceneNamesTheJkrStiffness) {
  const sim::Field schema = sim::object_field("scene", {interaction_fields("contact", 0.5, 0.34, 0.05, "contact", 2e-4)}, "scene");
  auto named = [&](const char* text) { return interaction_of(sim::resolve_parameters(schema, YAML::Load(text)), "contact").jkr_stiffness; };
  EXPECT_EQ(named("contact: {jkr_stiffness: overlap}"), JkrStiffness::overlap);
  EXPECT_EQ(named("contact: {jkr_stiffness: contact_radius}"), JkrStiffness::contact_radius);
  EXPECT_EQ(named("contact: {}"), JkrStiffness::contact_radius);
}

// Coarse graining by k = 4: the powder's diameters and the skin grow by 4, the work of adhesion
// of each JKR or DMT contact by 4, so that a grain's pull-off (1.5 pi R* Gamma) over the area it
// stands for (d^2) is the powder's, while a grain's Bond number (pull-off / weight) falls by 4;
// friction, rolling friction and moduli are kept. The simplified JKR has no rule: refused at
// k != 1, accepted at 1. A rule that scaled Gamma by k^2 (the grain's Bond number kept) would
// make the strength 4 times the powder's.
TEST(ContactLaws, CoarseGrainsKeepThePowdersCohesiveStrength) {
  const sim::Field schema = sim::object_field("scene", {
      sim::object_field("particles", powder_size_fields(), "powder"),
      material_fields("material", 3820.0, 1e6, 0.3, "particles"),
      interaction_fields("contact", 0.5, 0.34, 0.05, "contact", 2e-4),
      interaction_fields("wall_contact", 0.52, 0.2, 0.05, "wall", 5e-5),
      sim::quantity_field("skin", sim::Dimension::Length, "um", "skin").above(0.0).def(2e-6),
      coarse_grain_field(),
  }, "scene");
  const sim::ParameterSet powder = sim::resolve_parameters(schema, YAML::Load(
      "contact: {cohesion: jkr, work_of_adhesion: 0.07 mJ/m2, rolling_friction: 0.2}\n"
      "wall_contact: {cohesion: dmt, work_of_adhesion: 0.01 mJ/m2}\n"));
  EXPECT_EQ(coarse_grained(powder, "particles", {"contact", "wall_contact"}).numbers(), powder.numbers());  // k = 1: unchanged
  sim::ParameterSet coarse_input = powder;
  coarse_input.set_number("coarse_grain", 4.0);
  const sim::ParameterSet coarse = coarse_grained(coarse_input, "particles", {"contact", "wall_contact"});
  for (const char* size : {"particles.d10", "particles.d50", "particles.d90", "particles.d_min", "particles.d_max", "skin"}) {
    EXPECT_DOUBLE_EQ(coarse.number(size), 4.0 * powder.number(size)) << size;
  }
  auto strength = [](const sim::ParameterSet& p) {
    const double d = p.number("particles.d50");
    return jkr_pull_off_force(0.25 * d, p.number("contact.work_of_adhesion")) / (d * d);
  };
  EXPECT_NEAR(strength(coarse), strength(powder), 1e-12 * strength(powder));
  EXPECT_DOUBLE_EQ(coarse.number("wall_contact.work_of_adhesion"), 4.0 * 1e-5);
  auto bond = [](const sim::ParameterSet& p) {
    const double d = p.number("particles.d50");
    return jkr_pull_off_force(0.25 * d, p.number("contact.work_of_adhesion")) / (kPi / 6.0 * d * d * d * 3820.0 * 9.81);
  };
  EXPECT_NEAR(bond(coarse), 0.25 * bond(powder), 1e-12 * bond(powder));
  for (const char* kept : {"contact.friction", "contact.rolling_friction", "contact.restitution", "material.shear_modulus", "wall_contact.friction"}) {
    EXPECT_EQ(coarse.number(kept), powder.number(kept)) << kept;
  }
  const sim::ParameterSet sjkr = sim::resolve_parameters(schema, YAML::Load(
      "contact: {cohesion: sjkr, cohesion_energy_density: 1e5 J/m3}\ncoarse_grain: 2\n"));
  EXPECT_THROW(coarse_grained(sjkr, "particles", {"contact", "wall_contact"}), sim::InvalidParameters);
  sim::ParameterSet sjkr_fine = sjkr;
  sjkr_fine.set_number("coarse_grain", 1.0);
  EXPECT_NO_THROW(coarse_grained(sjkr_fine, "particles", {"contact", "wall_contact"}));
}

}  // namespace
}  // namespace ptdoe::dem
