#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"

namespace ptdoe::dem {
namespace {

constexpr double kPi = std::numbers::pi;
const Material kAlumina{3820.0, 2.6e7, 0.3};
const Material kSteel{8000.0, 193e9, 0.275};

// Materials 0 (alumina) and 1 (steel) with the seed's pair properties.
Engine make_engine(EngineSettings settings, double gamma = 0.0, double friction = 0.34, double rolling = 0.05) {
  const Interaction pp = gamma > 0.0 ? jkr_interaction(0.5, friction, rolling, gamma) : hertz_interaction(0.5, friction, rolling);
  const Interaction pw = gamma > 0.0 ? jkr_interaction(0.52, friction, rolling, gamma) : hertz_interaction(0.52, friction, rolling);
  return Engine({kAlumina, kSteel}, {{pp, pw}, {pw, pw}}, settings);
}

double mass_of(double r) { return 4.0 / 3.0 * kPi * r * r * r * kAlumina.density; }

// Settings for a few particles in free space: no gravity, no diagnostics, the given step.
EngineSettings weightless(double time_step) {
  EngineSettings settings;
  settings.gravity = {};
  settings.time_step = time_step;
  settings.diagnostics_every = 0;
  return settings;
}

// Alumina over a steel floor at z = 0 (material 1), one interaction for every pair: the scene of
// the single-sphere contact tests; the caller adds the particles.
Engine on_steel_floor(const Interaction& contact, const EngineSettings& settings) {
  Engine engine({kAlumina, kSteel}, {{contact, contact}, {contact, contact}}, settings);
  Wall floor = Wall::plane({0, 0, 0}, {0, 0, 1});
  floor.material = 1;
  engine.add_wall(floor);
  return engine;
}

TEST(Engine, MultiLevelGridFindsExactlyTheBruteForcePairs) {
  EngineSettings settings;
  settings.gravity = {};
  settings.max_overlap_ratio = 1e9;  // random positions overlap; only the search is tested
  Engine engine = make_engine(settings);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> pos(0.0, 4e-4), size(0.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    const double r = 2.5e-6 * std::pow(15.0, size(random));  // 15:1 size ratio
    engine.add_particle({pos(random), pos(random), pos(random)}, r, 0);
  }
  engine.step();
  std::set<std::pair<std::size_t, std::size_t>> found;
  for (const auto& p : engine.candidate_pairs()) EXPECT_TRUE(found.insert(p).second) << "pair listed twice";
  const auto& p = engine.particles();
  std::size_t expected = 0;
  const double extra = settings.skin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = std::sqrt(std::pow(p.x[i] - p.x[j], 2) + std::pow(p.y[i] - p.y[j], 2) + std::pow(p.z[i] - p.z[j], 2));
      // Positions moved by at most one step since the build: far below the skin margin used.
      if (d < p.radius[i] + p.radius[j] + extra - 1e-9) {
        ++expected;
        EXPECT_TRUE(found.contains({i, j})) << i << " " << j;
      }
    }
  }
  EXPECT_GE(found.size(), expected);
  EXPECT_LE(found.size(), expected + expected / 100 + 5);
}

// The list is rebuilt once a particle has moved half the skin, so a pair that was out of reach at
// the build is listed before it can touch: a sphere flying at a resting one from seven skins
// (14 um) beyond reach meets it as a pair within reach at the start does, with the overlap of a
// 0.1 m/s Hertz impact (far under a tenth of the radius) and rebounding at the restitution's speed
// (1 %, the wall impact test's tolerance). A list kept over several skins of travel lets the two
// overlap unseen and fling apart.
TEST(Engine, TheListIsRebuiltBeforeAFarPairCanTouch) {
  const double r = 10e-6, speed = 0.1;
  EngineSettings settings = weightless(0.05 * rayleigh_time(r, kAlumina));
  Engine engine = make_engine(settings);
  const double start = 2 * r + 8 * settings.skin;
  engine.add_particle({0, 0, 0}, r, 0);
  engine.add_particle({start, 0, 0}, r, 0, {-speed, 0, 0});
  double deepest = 0.0;
  const auto& p = engine.particles();
  while (engine.steps() < 200000 && !(p.vx[1] > p.vx[0] && p.x[1] - p.x[0] > 2 * r)) {
    engine.step();
    deepest = std::max(deepest, 2 * r - std::abs(p.x[1] - p.x[0]));
  }
  ASSERT_GT(p.vx[1], p.vx[0]) << "no rebound";
  EXPECT_GT(deepest, 0.0);
  EXPECT_LT(deepest, 0.1 * r);
  // Equal spheres: the rebound splits the approach speed e v_rel between them (e = 0.5).
  EXPECT_NEAR(p.vx[1] - p.vx[0], 0.5 * speed, 0.01 * 0.5 * speed);
  EXPECT_GE(engine.diagnostics().neighbour_builds, 14);  // one per half skin of the 8 skins' approach
}

TEST(Engine, PeriodicBoundaryJoinsBothSides) {
  EngineSettings settings;
  settings.gravity = {};
  settings.periodic_y = true;
  settings.period_low_y = 0.0;
  settings.period_high_y = 1e-4;
  settings.max_overlap_ratio = 1e9;
  Engine engine = make_engine(settings, 0.0, 0.0, 0.0);
  // Two spheres 10 um apart through the boundary (y = 3 um and y = 93 um), radius 6 um: they touch.
  engine.add_particle({0, 3e-6, 0}, 6e-6, 0);
  engine.add_particle({0, 93e-6, 0}, 6e-6, 0);
  // A random cloud: every pair within reach under the minimum image is listed.
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> pos(0.0, 1e-4), size(0.0, 1.0);
  for (int i = 0; i < 400; ++i) engine.add_particle({pos(random) + 2e-4, pos(random), pos(random)}, 2.5e-6 * std::pow(4.0, size(random)), 0);
  engine.step();
  const auto pairs = engine.candidate_pairs();
  std::set<std::pair<std::size_t, std::size_t>> found(pairs.begin(), pairs.end());
  EXPECT_TRUE(found.contains({0, 1}));
  const auto& p = engine.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dy = p.y[j] - p.y[i];
      dy -= 1e-4 * std::nearbyint(dy / 1e-4);
      const double d = std::sqrt(std::pow(p.x[i] - p.x[j], 2) + dy * dy + std::pow(p.z[i] - p.z[j], 2));
      if (d < p.radius[i] + p.radius[j] + settings.skin - 1e-9) {
        EXPECT_TRUE(found.contains({i, j})) << i << " " << j;
      }
    }
  }
  // The touching pair pushes apart through the boundary: particle 0 moves to larger y, 1 to smaller.
  engine.run(50);
  EXPECT_GT(engine.particles().vy[0], 0.0);
  EXPECT_LT(engine.particles().vy[1], 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.y[i], 0.0);
    EXPECT_LT(p.y[i], 1e-4);
  }
}

// A sphere dropped onto the steel substrate rebounds with the pair's restitution (0.52, within 1%).
TEST(Engine, ImpactOnAWallGivesTheRestitution) {
  EngineSettings settings;
  settings.gravity = {};
  const double r = 20e-6;
  const double e_star = effective_youngs_modulus(kAlumina, kSteel);
  const double tc = hertz_contact_duration(mass_of(r), r, e_star, 0.5);
  settings.time_step = tc / 100.0;
  Engine engine = make_engine(settings, 0.0, 0.0, 0.0);
  engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  engine.add_particle({0, 0, r + 1e-7}, r, 0, {0, 0, -0.5});
  engine.run(static_cast<long>(3.0 * tc / settings.time_step));
  EXPECT_NEAR(engine.particles().vz[0] / 0.5, 0.52, 0.0052);
}

// A sphere launched sliding (no spin) on a plane: Coulomb deceleration mu g while it slides; the
// friction torque spins it up against the rolling torque, (mu - mu_r) m g r = I alpha, so pure
// rolling starts at t* = v0 / (g (3.5 mu - 2.5 mu_r)) with v* = v0 - mu g t*; then the constant
// rolling torque decelerates it at 5/7 mu_r g.
TEST(Engine, SlidingThenRollingDecelerations) {
  const double r = 30e-6, g = 9.81, mu = 0.34, mu_r = 0.05, v0 = 0.05;
  const double m = mass_of(r);
  const double e_star = effective_youngs_modulus(kAlumina, kSteel);
  EngineSettings settings;
  settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
  settings.diagnostics_every = 0;
  Engine engine = make_engine(settings, 0.0, mu, mu_r);
  engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  // Resting at the static Hertz overlap, so that no bounce disturbs the test.
  const double overlap = std::pow(3.0 * m * g / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  engine.add_particle({0, 0, r - overlap}, r, 0, {v0, 0, 0});
  const double slide_time = v0 / (g * (3.5 * mu - 2.5 * mu_r));
  const double roll_speed = v0 - mu * g * slide_time;
  engine.run(static_cast<long>(0.5 * slide_time / settings.time_step));
  const double t_half = engine.time();
  EXPECT_NEAR((v0 - engine.particles().vx[0]) / t_half, mu * g, 0.01 * mu * g);
  engine.run(static_cast<long>(1.0 * slide_time / settings.time_step));
  const double v_roll_start = engine.particles().vx[0] + 5.0 / 7.0 * mu_r * g * (engine.time() - slide_time);
  EXPECT_NEAR(v_roll_start, roll_speed, 0.01 * roll_speed);
  // Rolling: v and omega r agree, and the speed falls at 5/7 mu_r g.
  const double t1 = engine.time(), v1 = engine.particles().vx[0];
  engine.run(static_cast<long>(slide_time / settings.time_step));
  const double decel = (v1 - engine.particles().vx[0]) / (engine.time() - t1);
  EXPECT_NEAR(decel, 5.0 / 7.0 * mu_r * g, 0.02 * 5.0 / 7.0 * mu_r * g);
  EXPECT_NEAR(engine.particles().wy[0] * r, engine.particles().vx[0], 0.01 * engine.particles().vx[0]);
}

// Static friction across a large size ratio: a big sphere resting on two small spheres that stand
// on the floor. Each small sphere carries two contact forces (its weight is negligible), so they
// are collinear, along the line joining its floor and upper contact points; that line leans
// (45 deg - alpha/2) from the normals, alpha being the elevation of the big sphere's centre seen
// from the small one's. The pile stands if mu >= tan(45 deg - alpha/2) and the small spheres are
// squeezed out otherwise. Checked at size ratios 10, 30 and 100 with mu 8 % below and above the
// threshold (rolling friction off), with both integrators: the synchronised one and plain
// velocity Verlet (which, with a half-step-late velocity in the friction law, is reported to stick
// spuriously at large size ratios; in this quasi-static pile the two agree).
TEST(Engine, BigSphereOnTwoSmallOnesStandsOrSlidesAtTheStaticThreshold) {
  struct Case { double ratio, alpha_deg; };
  for (const Case c : {Case{10, 60}, Case{30, 72}, Case{100, 80}}) {
    const double alpha = c.alpha_deg * kPi / 180.0;
    const double threshold = std::tan(kPi / 4.0 - alpha / 2.0);
    for (Integrator integrator : {Integrator::Synchronized, Integrator::VelocityVerlet}) {
      for (double factor : {0.92, 1.08}) {
        const double r = 10e-6, big = c.ratio * r, mu = factor * threshold;
        EngineSettings settings;
        settings.time_step = 0.2 * rayleigh_time(r, kAlumina);
        settings.integrator = integrator;
        settings.diagnostics_every = 0;
        Engine engine = make_engine(settings, 0.0, mu, 0.0);
        engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
        const double d = (big + r) * std::cos(alpha), z_big = r + (big + r) * std::sin(alpha);
        ASSERT_GT(z_big, big);  // the big sphere clears the floor
        engine.add_particle({-d, 0, r}, r, 0);
        engine.add_particle({d, 0, r}, r, 0);
        engine.add_particle({0, 0, z_big}, big, 0);
        engine.run(std::lround(5e-3 / settings.time_step));
        const auto& p = engine.particles();
        double drop = 0.0, spread = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (p.radius[i] > 2.0 * r) drop = z_big - p.z[i];
          else spread = std::max(spread, std::abs(p.x[i]) - d);
        }
        const std::string label = "ratio " + std::to_string(c.ratio) + " mu/threshold " + std::to_string(factor) +
                                  (integrator == Integrator::Synchronized ? " synchronized" : " plain VV");
        if (factor < 1.0) {
          EXPECT_GT(spread, 2.0 * r) << label;  // squeezed out
        } else {
          EXPECT_LT(spread, 0.2 * r) << label;  // stands (elastic creep only)
          EXPECT_LT(drop, 0.1 * r) << label;
        }
      }
    }
  }
}

// The three-sphere case of Vyas et al. (2025): a small sphere (10 um) in the groove between two
// touching large ones (200 um, held still), nudged off the groove's crest. It rolls without
// slipping round the ring of points touching both (radius z0 = sqrt((R + r)^2 - R^2) about the
// line of centres; each contact normal leans beta from that line, sin beta = z0 / (R + r)).
// With mu = 0.5 > tan beta the groove is a self-locking wedge: the pre-load N0 that the first
// settling leaves stays, and the sphere is held until the friction the rolling needs (the share
// of the spin-up along the ring, 0.2 m a / sin^2 beta per contact, and the radial share that
// balances gravity, the centrifugal force and 2 N0 sin beta) reaches mu N0; then it slides out
// and falls. Plain velocity Verlet measures the slip of the half-step velocities about the new
// normal, which the fast spin (omega r = v / sin beta) turns into a spurious slip that wedges the
// sphere deeper: at 0.2 of the Rayleigh time it circles the ring and never leaves. The
// synchronised scheme measures it about the mid-step normal and lets the sphere go.
TEST(Engine, SmallSphereRollsOutOfTheGrooveBetweenTwoLargeOnes) {
  const double r = 10e-6, big = 20 * r, mu = 0.5, g = 9.81;
  const Material soft{2500.0, 2.6e7, 0.3};
  const double z0 = std::sqrt((big + r) * (big + r) - big * big), sin_beta = z0 / (big + r);
  const double cos_beta = std::sqrt(1.0 - sin_beta * sin_beta);
  ASSERT_GT(mu, sin_beta / cos_beta);  // self-locking
  struct Outcome { double settled_overlap, leaving_angle, leaving_time; };
  auto run = [&](Integrator integrator, double step_fraction, double duration) {
    EngineSettings settings;
    settings.time_step = step_fraction * rayleigh_time(r, soft);
    settings.integrator = integrator;
    settings.diagnostics_every = 0;
    Engine engine({soft}, {{hertz_interaction(0.5, mu, 0.0)}}, settings);
    const double y = 0.02 * z0;  // off the crest
    engine.add_particle({big, y, std::sqrt(z0 * z0 - y * y)}, r, 0);
    engine.add_particle({0, 0, 0}, big, 0);
    engine.add_particle({2 * big, 0, 0}, big, 0);
    engine.set_frozen({0, 1, 1});  // wake_speed 0: they never wake
    Outcome out{0.0, -1.0, -1.0};
    const auto& p = engine.particles();
    const long steps = std::lround(duration / settings.time_step);
    for (long k = 0; k < steps; ++k) {
      engine.step();
      const double gap = std::sqrt(p.x[0] * p.x[0] + p.y[0] * p.y[0] + p.z[0] * p.z[0]) - big - r;
      if (engine.time() < 1e-4) out.settled_overlap = -gap;  // settled within 0.1 ms (contact time ~1 us)
      else if (gap > 0.0) {
        out.leaving_angle = std::atan2(std::abs(p.y[0]), p.z[0]) * 180.0 / kPi;
        out.leaving_time = engine.time();
        break;
      }
    }
    return out;
  };
  const Outcome sync = run(Integrator::Synchronized, 0.2, 0.06);
  ASSERT_GT(sync.leaving_angle, 0.0) << "the synchronised scheme kept the sphere in the groove";
  // The closed form: N0 from the settled overlap (Hertz), rolling on the ring from energy.
  const double mass = 2500.0 * 4.0 / 3.0 * kPi * r * r * r, weight = mass * g;
  const double r_star = r * big / (r + big), e_star = effective_youngs_modulus(soft, soft);
  const double preload = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(sync.settled_overlap, 1.5) / weight;  // N0 / m g
  const double inertia_factor = 1.0 + 0.4 / (sin_beta * sin_beta);  // kinetic energy / (m v^2 / 2) when rolling
  double predicted = -1.0;
  for (double deg = 0.0; deg < 180.0; deg += 0.01) {
    const double c = std::cos(deg * kPi / 180.0), s = std::sin(deg * kPi / 180.0);
    const double centrifugal = 2.0 * (1.0 - c) / inertia_factor;  // m v^2 / z0 over m g
    const double radial = (c - centrifugal - 2.0 * preload * sin_beta) / (2.0 * cos_beta);
    const double along = 0.5 * s * (inertia_factor - 1.0) / inertia_factor;
    if (radial * radial + along * along > mu * mu * preload * preload) {
      predicted = deg;
      break;
    }
  }
  ASSERT_GT(predicted, 0.0);
  // 2.5 deg: the closed form holds N0 fixed, while the elastic contacts let the sphere ease out of
  // the wedge as the friction turns inwards (the overlap is only a fraction of a nanometre).
  EXPECT_NEAR(sync.leaving_angle, predicted, 2.5) << "pre-load " << preload << " m g";
  const Outcome finer = run(Integrator::Synchronized, 0.1, 0.06);
  EXPECT_NEAR(finer.leaving_angle, sync.leaving_angle, 0.2);  // converged in the step
  // Plain velocity Verlet at the same step: still in the groove well after the other has left.
  const Outcome plain = run(Integrator::VelocityVerlet, 0.2, sync.leaving_time + 0.01);
  EXPECT_LT(plain.leaving_angle, 0.0) << "plain velocity Verlet let the sphere go at " << plain.leaving_angle << " deg";
}

// A sphere rolling over a prism's square edge from (nearly) its top, with friction high enough
// that it does not slip: energy, 7/10 m v^2 = m g r (cos theta0 - cos theta), and the normal
// force m g cos theta - m v^2 / r vanish together at cos theta = 10/17 cos theta0 (54 deg).
TEST(Engine, SphereRollsOffAnEdgeAtTheClosedFormAngle) {
  const double r = 10e-6, start = 0.02;
  const Material soft{2500.0, 2.6e7, 0.3};
  for (Integrator integrator : {Integrator::Synchronized, Integrator::VelocityVerlet}) {
    EngineSettings settings;
    settings.time_step = 0.2 * rayleigh_time(r, soft);
    settings.integrator = integrator;
    settings.diagnostics_every = 0;
    const Interaction grip = hertz_interaction(0.5, 10.0, 0.0);
    Engine engine({soft, soft}, {{grip, grip}, {grip, grip}}, settings);
    // The table: (x, z) in [-1 mm, 0]^2, extruded along y; its edge is the y axis.
    engine.add_wall(Wall::prism({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {{-1e-3, -1e-3}, {0, -1e-3}, {0, 0}, {-1e-3, 0}}, -1e-3, 1e-3));
    engine.add_particle({r * std::sin(start), 0, r * std::cos(start)}, r, 0);
    const auto& p = engine.particles();
    double angle = -1.0;
    for (long k = 0; k < std::lround(0.02 / settings.time_step) && angle < 0.0; ++k) {
      engine.step();
      if (engine.time() > 1e-4 && std::hypot(p.x[0], p.z[0]) > r) angle = std::atan2(p.x[0], p.z[0]) * 180.0 / kPi;
    }
    // 0.5 deg: the elastic contact lets go a little after the rigid one would.
    EXPECT_NEAR(angle, std::acos(10.0 / 17.0 * std::cos(start)) * 180.0 / kPi, 0.5)
        << (integrator == Integrator::Synchronized ? "synchronized" : "plain VV");
  }
}

// Free fall in still air reaches the Schiller-Naumann terminal velocity (within 1%).
TEST(Engine, FreeFallInAirReachesTerminalVelocity) {
  const double r = 37.5e-6, g = 9.81;
  const double m = mass_of(r);
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (schiller_naumann_drag(2 * r, mid, 1.225, 1.81e-5) < m * g ? lo : hi) = mid;
  }
  EngineSettings settings;
  settings.air_drag = true;
  settings.time_step = 1e-5;
  settings.skin = 1.0;  // a lone particle: no rebuilds needed
  Engine engine = make_engine(settings);
  engine.add_particle({0, 0, 0}, r, 0);
  engine.run(100000);  // 1 s, over 30 relaxation times
  EXPECT_NEAR(-engine.particles().vz[0], lo, 0.01 * lo);
}

TEST(Engine, PrismWallTouchesOnlyWithinItsFaces) {
  // A 1 mm x 100 um plate profile in (x, z), extruded along u x v = -y over 1 mm (y from -1 mm to 0).
  Wall plate = Wall::prism({0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {{0, 0}, {1e-3, 0}, {1e-3, 1e-4}, {0, 1e-4}}, 0.0, 1e-3);
  const double r = 10e-6;
  // Above the top face: normal +z, overlap 2 um.
  auto top = plate.touch({5e-4, -5e-4, 1e-4 + 8e-6}, r, 0.0);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->overlap, 2e-6, 1e-12);
  EXPECT_NEAR(top->normal.z, 1.0, 1e-12);
  // Beyond the plate's end along x, level with its top face: no contact with an infinite extension.
  EXPECT_FALSE(plate.touch({1e-3 + 12e-6, -5e-4, 1e-4 + 8e-6}, r, 0.0));
  // Near the edge: the contact normal points from the edge to the centre.
  auto edge = plate.touch({1e-3 + 6e-6, -5e-4, 1e-4 + 6e-6}, r, 0.0);
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->overlap, r - std::sqrt(72.0) * 1e-6, 1e-12);
  EXPECT_NEAR(edge->normal.x, std::sqrt(0.5), 1e-9);
  // Grazing touches survive the test that rejects spheres beyond a face's plane first: 1e-12 m
  // deep on the top face and on the end face at y = 0 (w = 0), 1e-12 m beyond them none.
  for (const double depth : {1e-12, -1e-12}) {
    const auto graze_top = plate.touch({5e-4, -5e-4, 1e-4 + r - depth}, r, 0.0);
    const auto graze_end = plate.touch({5e-4, r - depth, 5e-5}, r, 0.0);
    ASSERT_EQ(graze_top.has_value(), depth > 0.0);
    ASSERT_EQ(graze_end.has_value(), depth > 0.0);
    if (depth > 0.0) {
      EXPECT_NEAR(graze_top->overlap, depth, 1e-17);
      EXPECT_NEAR(graze_end->overlap, depth, 1e-17);
      EXPECT_NEAR(graze_end->normal.y, 1.0, 1e-12);
    }
  }
  EXPECT_THROW(Wall::prism({}, {1, 0, 0}, {0, 0, 1}, {{0, 0}, {0, 1}, {1, 0}}, 0, 1), std::invalid_argument);  // clockwise
}

TEST(Engine, MovingWallVelocityEntersTheContact) {
  // A wall moving up at 0.2 m/s hits a resting sphere: with e = 0.52 the sphere leaves at
  // (1 + e) 0.2 m/s (the wall is infinitely heavy).
  EngineSettings settings;
  settings.gravity = {};
  const double r = 20e-6;
  settings.time_step = hertz_contact_duration(mass_of(r), r, effective_youngs_modulus(kAlumina, kSteel), 0.2) / 100.0;
  Engine engine = make_engine(settings, 0.0, 0.0, 0.0);
  Wall floor = Wall::plane({0, 0, 0}, {0, 0, 1});
  floor.motion().velocity = {0, 0, 0.2};
  engine.add_wall(floor);
  engine.add_particle({0, 0, r + 1e-8}, r, 0);
  engine.run(300);
  EXPECT_NEAR(engine.particles().vz[0], 1.52 * 0.2, 0.01 * 1.52 * 0.2);
}

// A ramped translation: from rest at a constant acceleration v / T over the ramp time T, then at v;
// the oscillation is added as without a ramp. Offset and speed by their closed forms, the speed the
// offset's derivative (central differences, exact for a quadratic; the oscillation's error ~1e-9),
// both continuous where the ramp ends, and nothing moves before the start.
TEST(Walls, RampedMotionSpeedsUpFromRest) {
  WallMotion m;
  m.velocity = {0.1, 0.0, 0.0};
  m.amplitude = {0.0, 0.0, 2e-6};
  m.frequency = 1000.0;
  m.start = 1e-3;
  m.ramp = 2e-3;
  const double v = 0.1, ramp = 2e-3, w = 2.0 * std::numbers::pi * 1000.0;
  EXPECT_EQ(m.offset(0.5e-3).x, 0.0);
  EXPECT_EQ(m.speed(0.5e-3).x, 0.0);
  for (const double s : {0.0, 0.5e-3, 1e-3, 2e-3, 3e-3}) {
    const double t = 1e-3 + s;
    const double x = s < ramp ? 0.5 * v * s * s / ramp : v * (s - 0.5 * ramp);
    EXPECT_NEAR(m.offset(t).x, x, 1e-18) << s;
    EXPECT_NEAR(m.offset(t).z, 2e-6 * std::sin(w * s), 1e-18) << s;
    EXPECT_NEAR(m.speed(t).x, v * std::min(1.0, s / ramp), 1e-15) << s;
    if (s > 0.0 && s != ramp) {  // (at the ramp's end the offset has a kink in its second derivative)
      const double h = 1e-7;
      EXPECT_NEAR((m.offset(t + h).x - m.offset(t - h).x) / (2 * h), m.speed(t).x, 1e-9) << s;
      EXPECT_NEAR((m.offset(t + h).z - m.offset(t - h).z) / (2 * h), m.speed(t).z, 1e-6) << s;
    }
  }
  EXPECT_NEAR(m.offset(1e-3 + ramp).x, 0.5 * v * ramp, 1e-18);  // half the distance of full speed
}

TEST(Engine, CohesiveContactStaysStableAndBound) {
  // Two cohesive spheres touching without gravity settle at the zero-force JKR approach; a third
  // slides over a cohesive wall. Nothing turns NaN, the pair stays bound.
  EngineSettings settings;
  settings.gravity = {0, 0, -9.81};
  const double r = 5e-6, gamma = 0.2;
  settings.time_step = 0.1 * rayleigh_time(r, kAlumina);
  Engine engine = make_engine(settings, gamma);
  engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  engine.add_particle({0, 0, 2e-4}, r, 0);
  engine.add_particle({2 * r - 1e-8, 0, 2e-4}, r, 0);
  engine.add_particle({1e-4, 0, r}, r, 0, {0.01, 0, 0});
  engine.run(20000);
  const auto& p = engine.particles();
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(std::isfinite(p.x[i] + p.vx[i] + p.wx[i]));
  const double separation = std::hypot(p.x[1] - p.x[0], p.z[1] - p.z[0]);
  EXPECT_LT(separation, 2 * r + jkr_tear_off_distance(r / 2, effective_youngs_modulus(kAlumina, kAlumina), gamma));
  EXPECT_GE(engine.diagnostics().contacts, 1u);
  EXPECT_GE(engine.diagnostics().wall_contacts, 1u);
}

// Stress test of the step with strong cohesion: a pile of 15-25 um particles (G = 1 MPa, Gamma =
// 5 mJ/m2, friction 10 so that no contact slides) dropped into a box. At 0.3 of the Rayleigh time
// the glued contacts' tangential-rotational mode is unstable (omega dt beyond the synchronised
// step's limit): the pile never settles, its energy stays a thousand times the settled one's, or
// the mode grows until the diagnostics stop the run.
// At cohesive_time_step it comes to rest. The bound is asserted to lie below the unstable step.
TEST(Engine, StronglyCohesivePileSettlesAtTheCohesiveStepOnly) {
  const Material soft{3820.0, 2.6e6, 0.3};
  const Interaction glue = jkr_interaction(0.5, 10.0, 0.0, 5e-3);
  const double r_min = 7.5e-6;
  const double rayleigh = 0.3 * rayleigh_time(r_min, soft);
  const double bound = std::min(cohesive_time_step(r_min, soft, soft, glue), cohesive_time_step(r_min, soft, kSteel, glue));
  ASSERT_LT(bound, 0.7 * rayleigh);
  auto settle = [&](double dt) {
    EngineSettings settings;
    settings.time_step = dt;
    Engine engine({soft, kSteel}, {{glue, glue}, {glue, glue}}, settings);
    for (auto [point, normal] : std::vector<std::pair<Vec3, Vec3>>{
             {{0, 0, 0}, {0, 0, 1}}, {{0, 0, 0}, {1, 0, 0}}, {{1.5e-4, 0, 0}, {-1, 0, 0}}, {{0, 0, 0}, {0, 1, 0}}, {{0, 1.5e-4, 0}, {0, -1, 0}}}) {
      Wall w = Wall::plane(point, normal);
      w.material = 1;
      engine.add_wall(w);
    }
    std::mt19937_64 random(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> radii;
    for (int i = 0; i < 120; ++i) radii.push_back(7.5e-6 + 5e-6 * unit(random));
    for (const auto& q : insert_without_overlap(radii, {0, 0, 0}, {1.5e-4, 1.5e-4, 4e-4}, random)) engine.add_particle(q.centre, q.radius, 0);
    try {
      engine.run(std::lround(15e-3 / dt));
    } catch (const SimulationError&) {
      // The unstable mode may also grow until a particle is driven through a wall.
      return std::pair{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    double fastest = 0.0;
    for (std::size_t i = 0; i < engine.particles().size(); ++i) fastest = std::max(fastest, engine.particles().velocity(i).norm());
    return std::pair{engine.diagnostics().kinetic_energy, fastest};
  };
  const auto [unstable_energy, unstable_speed] = settle(rayleigh);
  const auto [settled_energy, settled_speed] = settle(bound);
  // Seen here: at the bound the fastest particle (one jiggling in its cage, with either
  // integrator) at 2-11 mm/s from 10 ms on, against 130 mm/s above it.
  EXPECT_LT(settled_speed, 2e-2);
  EXPECT_GT(unstable_speed, 5e-2);
  EXPECT_LT(settled_energy, 1e-2 * unstable_energy) << settled_energy << " J against " << unstable_energy << " J";
}

// Quasi-static pull-off through the engine: a sphere hangs from a cohesive ceiling while its weight
// is raised slowly; it lets go when the load reaches the JKR pull-off force 1.5 pi R* Gamma
// (R* = r against a wall), within 2%.
TEST(Engine, SphereHangingFromACeilingLetsGoAtThePullOffForce) {
  const double r = 10e-6, gamma = 1e-4;
  const double m = mass_of(r);
  const double pull_off = jkr_pull_off_force(r, gamma);
  const double g_critical = pull_off / m;
  EngineSettings settings;
  settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
  settings.gravity = {0, 0, -0.5 * g_critical};
  settings.diagnostics_every = 0;
  const Interaction pp = jkr_interaction(0.5, 0.34, 0.0, gamma);
  Engine engine({kAlumina, kSteel}, {{pp, pp}, {pp, pp}}, settings);
  Wall ceiling = Wall::plane({0, 0, 0}, {0, 0, -1});
  ceiling.material = 1;
  engine.add_wall(ceiling);
  engine.add_particle({0, 0, -r + 1e-9}, r, 0);  // just touching: the contact attaches
  double released_at = 0.0;
  // Raise the load in 0.25% steps, each held long enough for the damped contact to settle.
  for (double load = 0.5; load < 1.2 && released_at == 0.0; load += 0.0025) {
    engine.set_gravity({0, 0, -load * g_critical});
    engine.run(400);
    if (engine.particles().z[0] < -r - jkr_tear_off_distance(r, effective_youngs_modulus(kAlumina, kSteel), gamma)) released_at = load;
  }
  ASSERT_GT(released_at, 0.0) << "never let go";
  EXPECT_NEAR(released_at, 1.0, 0.02);
}

// Simplified JKR (LIGGGHTS's sjkr, cohesion energy density k): two equal spheres without gravity
// pull each other in and settle where Hertz balances the attraction k A, A = pi (r^2 - (d/2)^2) at
// centre distance d = 2 r - delta; the balance is found here by bisection on those closed forms.
// After 40 000 steps (about 130 periods of the damped pair) the overlap is the balance's to 1e-6
// (seen: 1e-13; the positions' rounding is 1e-21 m against an overlap of 1.4e-9 m).
TEST(Engine, SjkrPairSettlesWhereHertzBalancesTheAttraction) {
  const double r = 10e-6, k = 5e4;
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  const Interaction pp = sjkr_interaction(0.5, 0.34, 0.05, k);
  Engine engine({kAlumina}, {{pp}}, settings);
  engine.add_particle({0, 0, 0}, r, 0);
  engine.add_particle({2 * r - 1e-12, 0, 0}, r, 0);  // just overlapping: the attraction acts
  engine.run(40000);
  const double e_star = effective_youngs_modulus(kAlumina, kAlumina), r_star = r / 2;
  auto net = [&](double delta) {
    const double d = 2 * r - delta;
    return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5) - k * kPi * (r * r - d * d / 4);
  };
  double lo = 1e-14, hi = 1e-7;  // attraction wins at lo, Hertz at hi
  ASSERT_LT(net(lo), 0.0);
  ASSERT_GT(net(hi), 0.0);
  for (int i = 0; i < 200; ++i) (net(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const auto& p = engine.particles();
  const double overlap = 2 * r - std::abs(p.x[1] - p.x[0]);
  EXPECT_NEAR(overlap, lo, 1e-6 * lo);
  EXPECT_EQ(engine.diagnostics().contacts, 1u);
}

// A sphere hangs from a ceiling by the simplified JKR's attraction k pi (2 r delta - delta^2) less
// Hertz 4/3 E* sqrt(r) delta^1.5; it lets go where the load passes that difference's maximum over
// delta (found here by golden-section search on the closed form). Settled at half that load, the
// load then rises from 90 % in 0.25 % steps, each held 4000 steps: within 1 % (two load steps; near
// the limit the hold's stiffness vanishes and the sphere leaves slowly).
TEST(Engine, SjkrSphereHangingFromACeilingLetsGoAtTheLargestAttraction) {
  const double r = 10e-6, k = 5e4;
  const double m = mass_of(r), e_star = effective_youngs_modulus(kAlumina, kSteel);
  auto hold = [&](double delta) { return k * kPi * (2 * r * delta - delta * delta) - 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5); };
  double lo = 0.0, hi = 1e-8;
  for (int i = 0; i < 200; ++i) {
    const double a = lo + 0.382 * (hi - lo), b = lo + 0.618 * (hi - lo);
    if (hold(a) < hold(b)) lo = a;  // the maximum lies right of a
    else hi = b;
  }
  const double strongest = hold(0.5 * (lo + hi));
  ASSERT_GT(strongest, 0.0);
  const double g_critical = strongest / m;
  EngineSettings settings;
  settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
  settings.diagnostics_every = 0;
  const Interaction pw = sjkr_interaction(0.5, 0.34, 0.0, k);
  Engine engine({kAlumina, kSteel}, {{pw, pw}, {pw, pw}}, settings);
  Wall ceiling = Wall::plane({0, 0, 0}, {0, 0, -1});
  ceiling.material = 1;
  engine.add_wall(ceiling);
  engine.add_particle({0, 0, -r + 1e-10}, r, 0);  // just touching
  double released_at = 0.0;
  engine.set_gravity({0, 0, -0.5 * g_critical});
  engine.run(20000);  // settled at half the load, then close to the limit in small steps
  for (double load = 0.9; load < 1.2 && released_at == 0.0; load += 0.0025) {
    engine.set_gravity({0, 0, -load * g_critical});
    engine.run(4000);
    if (engine.particles().z[0] < -r - 1e-9) released_at = load;
  }
  ASSERT_GT(released_at, 0.0) << "never let go";
  EXPECT_NEAR(released_at, 1.0, 0.01);
}

// With the simplified JKR the Coulomb limit is taken on the Hertz force alone, as LIGGGHTS 3.8
// does by default (its tangential_reduce off): a sphere resting on a wall presses it with
// F_H = m g + k A at the balance, so it slides to a stop at mu F_H / m, here about 15 g, where a
// limit on the net load |F_H - k A| = m g would give mu g. The balance is found by bisection on the
// closed forms; the first half of the slide (until v = omega r) within 1 %, as for the test without
// cohesion above.
TEST(Engine, SjkrSlidingSphereFeelsTheHertzLoad) {
  const double r = 10e-6, k = 5e4, g = 9.81, mu = 0.34, v0 = 0.05;
  const double m = mass_of(r), e_star = effective_youngs_modulus(kAlumina, kSteel);
  auto hertz = [&](double delta) { return 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5); };
  auto attraction = [&](double delta) { return k * kPi * (2 * r * delta - delta * delta); };
  double lo = 1e-13, hi = 1e-7;  // attraction and weight win at lo, Hertz at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (hertz(mid) - attraction(mid) < m * g ? lo : hi) = mid;
  }
  const double press = hertz(lo);
  ASSERT_GT(press, 10.0 * m * g);
  EngineSettings settings;
  settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
  settings.diagnostics_every = 0;
  const Interaction contact = sjkr_interaction(0.5, mu, 0.0, k);
  Engine engine = on_steel_floor(contact, settings);
  engine.add_particle({0, 0, r - lo}, r, 0, {v0, 0, 0});
  const double slide_time = v0 / (3.5 * mu * press / m);
  engine.run(static_cast<long>(0.5 * slide_time / settings.time_step));
  const double decel = (v0 - engine.particles().vx[0]) / engine.time();
  EXPECT_NEAR(decel, mu * press / m, 0.01 * mu * press / m);
}

// JKR's zero-load state, from Johnson, Kendall and Roberts' relations with the work of adhesion w:
// a0^3 = 9 pi w R*^2 / (2 E*) and delta = a^2 / R* - sqrt(2 pi w a / E*), which at a0 is
// a0^2 / (3 R*). Written out here, not taken from the engine's kernels.
double jkr_zero_load_approach(double r_star, double e_star, double work_of_adhesion) {
  const double a0 = std::cbrt(9.0 * kPi * work_of_adhesion * r_star * r_star / (2.0 * e_star));
  return a0 * a0 / r_star - std::sqrt(2.0 * kPi * work_of_adhesion * a0 / e_star);
}

double hand_effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

// Two JKR pairs without gravity snap together from first touch and, damped, come to rest at the
// zero-load approach: an alumina pair (R* = r / 2, the pair's own Gamma) and a mixed pair of an
// alumina and a smaller glass-like sphere (R* = r1 r2 / (r1 + r2), E* from both materials, the
// mixed entry's Gamma; each material's own Gamma differs, so taking the wrong entry of the table,
// the wrong radius or one material's modulus moves the rest state by 10 % or more). Tolerance
// 1e-6 of the approach: the Newton solve's and the settling's residue.
TEST(Engine, JkrPairsComeToRestAtTheZeroLoadApproach) {
  const Material glass{2500.0, 6.0e7, 0.22};
  const double r = 10e-6, r_glass = 6e-6;
  const double gamma_alumina = 2e-3, gamma_mixed = 0.8e-3, gamma_glass = 4e-3;
  EngineSettings settings = weightless(0.1 * rayleigh_time(r_glass, glass));
  const Interaction alumina_pair = jkr_interaction(0.5, 0.34, 0.05, gamma_alumina), mixed = jkr_interaction(0.5, 0.34, 0.05, gamma_mixed),
                    glass_pair = jkr_interaction(0.5, 0.34, 0.05, gamma_glass);
  Engine engine({kAlumina, glass}, {{alumina_pair, mixed}, {mixed, glass_pair}}, settings);
  engine.add_particle({0, 0, 0}, r, 0);
  engine.add_particle({2 * r - 1e-12, 0, 0}, r, 0);  // touching: the contact attaches
  engine.add_particle({0, 1e-4, 0}, r, 0);
  engine.add_particle({r + r_glass - 1e-12, 1e-4, 0}, r_glass, 1);
  engine.run(60000);
  const auto& p = engine.particles();
  const double same = jkr_zero_load_approach(r / 2, hand_effective_modulus(kAlumina, kAlumina), gamma_alumina);
  const double both = jkr_zero_load_approach(r * r_glass / (r + r_glass), hand_effective_modulus(kAlumina, glass), gamma_mixed);
  ASSERT_GT(same, 1e-9);
  EXPECT_NEAR(2 * r - (p.x[1] - p.x[0]), same, 1e-6 * same);
  EXPECT_NEAR(r + r_glass - (p.x[3] - p.x[2]), both, 1e-6 * both);
  EXPECT_EQ(engine.diagnostics().contacts, 2u);
}

// A JKR contact whose approach jumps far between two steps (here: one sphere moved from the
// zero-load approach to an overlap of a fifth of its radius) has a contact radius Newton's steps
// from the last one do not reach within their budget: the robust solver must take over, and the
// force is the closed-form JKR force at the new approach (1e-9: both solve to 1e-14 of the
// radius). Without damping (restitution 1) and sliding, the pair force along the line is JKR's alone.
TEST(Engine, JkrContactAfterAJumpInApproachTakesTheRobustSolution) {
  const double r = 10e-6, gamma = 2e-3;
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  const Interaction contact = jkr_interaction(1.0, 0.34, 0.0, gamma);
  Engine engine({kAlumina}, {{contact}}, settings);
  const double e_star = hand_effective_modulus(kAlumina, kAlumina);
  const double rest = jkr_zero_load_approach(r / 2, e_star, gamma);
  engine.add_particle({0, 0, 0}, r, 0);
  engine.add_particle({2 * r - rest, 0, 0}, r, 0);
  engine.run(3);  // attached, its radius the zero-load one
  auto& p = engine.particles();
  p.x[1] = p.x[0] + 2 * r - 0.2 * r;
  for (std::size_t i = 0; i < 2; ++i) p.vx[i] = p.vy[i] = p.vz[i] = p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
  engine.step();
  const double overlap = 2 * r - (p.x[1] - p.x[0]);
  ASSERT_GT(overlap, 0.19 * r);
  const double expected = jkr_force(overlap, r / 2, e_star, gamma);  // repulsive: pushes particle 1 along +x
  EXPECT_NEAR(p.fx[1], expected, 1e-9 * expected);
  EXPECT_NEAR(p.fx[0], -expected, 1e-9 * expected);
}

// DMT cohesion: a pair at rest (no gravity) settles where Hertz balances the constant attraction
// 2 pi R* Gamma, 4/3 E* sqrt(R*) delta^1.5 = 2 pi R* Gamma, so delta = (3 pi Gamma sqrt(R*) /
// (2 E*))^(2/3) (1e-6: the damped approach has died out); a sphere at rest on a wall (R* = r) at
// (3 pi Gamma sqrt(r) / (2 E*))^(2/3) with E* against steel. JKR at the same Gamma rests nearer
// (its zero-load radius is 3^(1/3) times DMT's resting one, its approach a^2 / (3 R*) instead of
// a^2 / R*: 3^(-1/3) of DMT's), which tells the two models apart.
TEST(Engine, DmtPairAndWallContactRestWhereHertzBalancesThePullOff) {
  const double r = 10e-6, gamma = 2e-3;
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  const Interaction contact = dmt_interaction(0.5, 0.34, 0.05, gamma);
  Engine engine({kAlumina, kSteel}, {{contact, contact}, {contact, contact}}, settings);
  engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
  engine.add_particle({0, 0, 5 * r}, r, 0);
  engine.add_particle({2 * r - 1e-12, 0, 5 * r}, r, 0);  // just touching: the attraction acts
  engine.add_particle({0, 1e-4, r - 1e-12}, r, 0);          // just touching the wall
  engine.run(60000);
  const auto& p = engine.particles();
  const double pair = std::pow(3.0 * kPi * gamma * std::sqrt(r / 2) / (2.0 * hand_effective_modulus(kAlumina, kAlumina)), 2.0 / 3.0);
  const double wall = std::pow(3.0 * kPi * gamma * std::sqrt(r) / (2.0 * hand_effective_modulus(kAlumina, kSteel)), 2.0 / 3.0);
  EXPECT_NEAR(2 * r - (p.x[1] - p.x[0]), pair, 1e-6 * pair);
  EXPECT_NEAR(r - p.z[2], wall, 1e-6 * wall);
  EXPECT_NEAR(jkr_zero_load_approach(r / 2, hand_effective_modulus(kAlumina, kAlumina), gamma) / pair, std::cbrt(1.0 / 3.0), 1e-9);
}

// The wall pass works through a wall's candidates in batches of 256 (with JKR's contacts solved
// together in vector lanes): 300 spheres of 300 radii (8-12 um), apart from each other, each set down
// just touching a floor without gravity, each come to rest at its own closed form, with DMT where
// Hertz balances the pull-off, with JKR at the zero-load approach. A contact's result given to
// another's slot, or one lost where a batch ends, puts some sphere off its radius's rest (to 1e-6).
TEST(Engine, MoreFloorContactsThanABatchEachRestAtTheirClosedForm) {
  const double gamma = 2e-3, r_min = 8e-6;
  const int count = 300;
  const double e_star = hand_effective_modulus(kAlumina, kSteel);
  for (const bool jkr : {false, true}) {
    SCOPED_TRACE(jkr ? "jkr" : "dmt");
    EngineSettings settings = weightless(0.1 * rayleigh_time(r_min, kAlumina));
    const Interaction contact = jkr ? jkr_interaction(0.5, 0.34, 0.05, gamma) : dmt_interaction(0.5, 0.34, 0.05, gamma);
    Engine engine = on_steel_floor(contact, settings);
    std::vector<double> radius(count);
    for (int k = 0; k < count; ++k) {
      radius[k] = r_min * (1.0 + 0.5 * k / count);
      engine.add_particle({30e-6 * (k % 20), 30e-6 * (k / 20), radius[k] - 1e-12}, radius[k], 0);
    }
    engine.run(60000);
    const auto& p = engine.particles();
    ASSERT_EQ(p.size(), static_cast<std::size_t>(count));
    int off = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = p.radius[i];
      const double rest = jkr ? jkr_zero_load_approach(r, e_star, gamma) : std::pow(3.0 * kPi * gamma * std::sqrt(r) / (2.0 * e_star), 2.0 / 3.0);
      off += std::abs(r - p.z[i] - rest) > 1e-6 * rest;
    }
    EXPECT_EQ(off, 0);
  }
}

// Friction under JKR: the Coulomb limit takes the effective load |F_JKR + 2 F_po| (Thornton and
// Yin), so a sphere held to a wall by adhesion alone (no gravity, resting at the zero-load approach,
// F_JKR = 0) slides at mu 2 F_po / m = mu 3 pi r Gamma / m, 24 g here, where the Hertz part alone
// would give nothing. Rolling friction off; the first half of the slide (it rolls once
// v = omega r) within 1 %, as for the slides above. With the repulsive load, max(F_JKR, 0), the
// same sphere feels no friction at all: under 1 % of that deceleration; with the hertzian load, the
// JKR force's repulsive term (4 F_po at zero load), twice that deceleration, within 1 %.
TEST(Engine, JkrSphereSlidesOnTheEffectiveLoad) {
  const double r = 10e-6, gamma = 2e-4, mu = 0.34, v0 = 0.05;
  const double m = mass_of(r), load = 2.0 * 1.5 * kPi * r * gamma;
  const double rest = jkr_zero_load_approach(r, hand_effective_modulus(kAlumina, kSteel), gamma);
  EngineSettings settings = weightless(0.05 * rayleigh_time(r, kAlumina));
  const double decel = mu * load / m;
  ASSERT_GT(decel, 20.0 * 9.81);
  const double slide_time = v0 / (3.5 * decel);
  for (const JkrLoad model : {JkrLoad::effective, JkrLoad::repulsive, JkrLoad::hertzian}) {
    Interaction contact = jkr_interaction(0.5, mu, 0.0, gamma);
    contact.jkr_load = model;
    Engine engine = on_steel_floor(contact, settings);
    engine.add_particle({0, 0, r - rest}, r, 0, {v0, 0, 0});
    const double load_factor = model == JkrLoad::hertzian ? 2.0 : 1.0;  // the hertzian slide is half as long
    engine.run(static_cast<long>(0.5 * slide_time / load_factor / settings.time_step));
    const double measured = (v0 - engine.particles().vx[0]) / engine.time();
    if (model == JkrLoad::effective) EXPECT_NEAR(measured, decel, 0.01 * decel);
    else if (model == JkrLoad::hertzian) EXPECT_NEAR(measured, 2.0 * decel, 0.02 * decel);
    else EXPECT_LT(std::abs(measured), 0.01 * decel);
    EXPECT_NEAR(r - engine.particles().z[0], rest, 0.01 * rest);  // still at rest normally
  }
}

// The radius of JKR's stiffnesses: a sphere held to a floor by adhesion alone (no gravity, at the
// zero-load approach a0^2 / (3 R*)) nudged sideways rocks on its tangential spring while its centre
// rolls on, the contact point's displacement u obeying u'' = -3.5 k_t u / m (the spring at the
// bottom turns the sphere too: 1 / m + r^2 / I = 3.5 / m), k_t = 8 G* rho. With the JKR contact
// radius (rho = a0) and with Hertz-Mindlin's from the overlap (rho = sqrt(R* delta) = a0 / sqrt(3),
// EDEM's), the periods (from the zero crossings of the contact point's velocity over three periods)
// are each within 2 % of their closed form (the damping at restitution 0.9 lengthens them by well
// under 1 %, alike for both), and their ratio 3^(1/4) within 1 %.
TEST(Engine, JkrStiffnessRadiusSetsTheTangentialRocking) {
  const double r = 10e-6, gamma = 2e-4, v0 = 1e-5;
  const double m = mass_of(r);
  const double e_star = hand_effective_modulus(kAlumina, kSteel), g_star = effective_shear_modulus(kAlumina, kSteel);
  const double a0 = std::cbrt(9.0 * kPi * gamma * r * r / (2.0 * e_star));
  const double rest = jkr_zero_load_approach(r, e_star, gamma);
  EngineSettings settings = weightless(0.05 * rayleigh_time(r, kAlumina));
  double period[2] = {0.0, 0.0};
  for (const JkrStiffness stiffness : {JkrStiffness::contact_radius, JkrStiffness::overlap}) {
    SCOPED_TRACE(stiffness == JkrStiffness::overlap ? "overlap" : "contact_radius");
    Interaction contact = jkr_interaction(0.9, 0.34, 0.0, gamma);
    contact.jkr_stiffness = stiffness;
    Engine engine = on_steel_floor(contact, settings);
    engine.add_particle({0, 0, r - rest}, r, 0, {v0, 0, 0});
    const double rho = stiffness == JkrStiffness::overlap ? a0 / std::sqrt(3.0) : a0;
    const double expected = 2.0 * kPi / std::sqrt(3.5 * 8.0 * g_star * rho / m);
    ASSERT_GT(expected, 40.0 * settings.time_step);
    // The times at which the contact point's velocity (vx - z wy: the sphere rolls on as it rocks)
    // falls through zero, linearly interpolated between steps.
    auto slip = [&] { return engine.particles().vx[0] - engine.particles().z[0] * engine.particles().wy[0]; };
    std::vector<double> crossings;
    double before = slip();
    while (crossings.size() < 4 && engine.time() < 10.0 * expected) {
      engine.step();
      const double now = slip();
      if (before > 0.0 && now <= 0.0) crossings.push_back(engine.time() - settings.time_step * now / (now - before));
      before = now;
    }
    ASSERT_EQ(crossings.size(), 4u);
    const double measured = (crossings[3] - crossings[0]) / 3.0;
    EXPECT_NEAR(measured, expected, 0.02 * expected);
    EXPECT_NEAR(r - engine.particles().z[0], rest, 0.01 * rest);  // it rocks without sliding or lifting
    period[stiffness == JkrStiffness::overlap ? 1 : 0] = measured;
  }
  EXPECT_NEAR(period[1] / period[0], std::pow(3.0, 0.25), 0.01 * std::pow(3.0, 0.25));
}

// Rolling friction between two particles: a JKR pair at rest (no gravity) spun in opposite senses
// about the same axis, so that the surfaces roll on each other without slipping. The constant
// rolling torque mu_r R* L (R* = r / 2, L = 2 F_po = 3 pi R* Gamma) spins each down at
// mu_r R* L / I, I = 2/5 m r^2, and stops both at the same time. At half that time each spins at
// half its start (within 1 %: the cap that stops the torque from reversing acts only in the last
// step); the centres do not move (no tangential force without slip).
TEST(Engine, CounterRotatingPairRollsToAStopAtTheRollingTorque) {
  const double r = 10e-6, gamma = 2e-4, mu_r = 0.05, spin = 2000.0;
  const double r_star = r / 2, load = 3.0 * kPi * r_star * gamma, inertia = 0.4 * mass_of(r) * r * r;
  const double rate = mu_r * r_star * load / inertia, stop = spin / rate;
  const double rest = jkr_zero_load_approach(r_star, hand_effective_modulus(kAlumina, kAlumina), gamma);
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  ASSERT_GT(stop, 1000.0 * settings.time_step);
  const Interaction contact = jkr_interaction(0.5, 0.34, mu_r, gamma);
  Engine engine({kAlumina}, {{contact}}, settings);
  engine.add_particle({0, 0, 0}, r, 0, {}, {0, 0, spin});
  engine.add_particle({2 * r - rest, 0, 0}, r, 0, {}, {0, 0, -spin});
  engine.run(std::lround(0.5 * stop / settings.time_step));
  const auto& p = engine.particles();
  const double expected = spin - rate * engine.time();
  EXPECT_NEAR(p.wz[0], expected, 0.01 * expected);
  EXPECT_NEAR(p.wz[1], -expected, 0.01 * expected);
  engine.run(std::lround(0.6 * stop / settings.time_step));
  EXPECT_NEAR(p.wz[0], 0.0, 1e-3 * spin);
  EXPECT_NEAR(p.wz[1], 0.0, 1e-3 * spin);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(std::hypot(p.vx[i], p.vy[i], p.vz[i]), 1e-3 * spin * r) << i;
}

// EDEM's rolling friction (rolling: edem) against LIGGGHTS's cdt on a JKR pair of radii r and 2r
// at rest, both spun at S about their centre line (a twist: no slip, so no tangential force). The
// pair does not turn relative to itself, so cdt's torque against the relative rotation is zero and
// both keep S. EDEM's acts on each particle's own rotation with its own radius: mu_r L R_k with
// L = 2 F_po = 3 pi R* Gamma (R* = 2r/3), spinning each down at mu_r L R_k / I_k, the small one 16
// times faster (torque ~ R, I ~ R^5). At half the small one's stop time it spins at S/2 and the
// large one at S (1 - 1/32) (to 1 % of S/2: the cap acts only in the last step).
TEST(Engine, EdemRollingActsOnEachParticlesOwnRotation) {
  const double r = 10e-6, gamma = 2e-4, mu_r = 0.05, spin = 2000.0;
  const double r_star = 2.0 * r / 3.0, load = 3.0 * kPi * r_star * gamma;
  const double inertia_small = 0.4 * mass_of(r) * r * r, inertia_large = 0.4 * mass_of(2.0 * r) * 4.0 * r * r;
  const double rate_small = mu_r * load * r / inertia_small, rate_large = mu_r * load * 2.0 * r / inertia_large;
  const double stop = spin / rate_small;
  const double rest = jkr_zero_load_approach(r_star, hand_effective_modulus(kAlumina, kAlumina), gamma);
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  ASSERT_GT(stop, 1000.0 * settings.time_step);
  for (const Rolling model : {Rolling::cdt, Rolling::edem}) {
    Interaction contact = jkr_interaction(0.5, 0.34, mu_r, gamma);
    contact.rolling = model;
    Engine engine({kAlumina}, {{contact}}, settings);
    engine.add_particle({0, 0, 0}, r, 0, {}, {spin, 0, 0});
    engine.add_particle({3 * r - rest, 0, 0}, 2 * r, 0, {}, {spin, 0, 0});
    engine.run(std::lround(0.5 * stop / settings.time_step));
    const auto& p = engine.particles();
    if (model == Rolling::cdt) {
      EXPECT_NEAR(p.wx[0], spin, 1e-9 * spin);
      EXPECT_NEAR(p.wx[1], spin, 1e-9 * spin);
    } else {
      EXPECT_NEAR(p.wx[0], spin - rate_small * engine.time(), 0.01 * spin / 2);
      EXPECT_NEAR(p.wx[1], spin - rate_large * engine.time(), 0.01 * spin / 2);
      engine.run(std::lround(0.6 * stop / settings.time_step));
      EXPECT_NEAR(p.wx[0], 0.0, 1e-3 * spin);  // stopped, not reversed
    }
  }
}

// LIGGGHTS's rolling spring (rolling: epsd2) on the counter-rotating JKR pair above (no slip, so
// no tangential force; R* = r / 2, L = 2 F_po). Elastic: spun gently (S = 1 rad/s, the spring's
// torque peaking at 15 % of its limit mu_r R* L) the relative rotation D = w_i - w_j obeys
// D'' = -(2 k_r / I) D with k_r = k_t R*^2, k_t = 8 G* a0 (a0 JKR's zero-load radius), so each
// sphere's spin swings to -S after half a period pi sqrt(I / (2 k_r)) (1 %; the step resolves the
// period in 170 steps) and is near 0 at a quarter (5 % of S: the spring starts half a step late,
// a phase of 0.02). Plastic: spun at 2000 rad/s the spring reaches its limit within a step and
// then acts as cdt's constant torque: half the spin left at half the stop time (1 %). After the
// stop the spring, released from its limit, rocks the pair elastically: D at most
// limit sqrt(2 / (k_r I)), each spin half that, plus one step's kick of the limit torque (5 %).
TEST(Engine, RollingSpringRocksElasticallyAndSlipsAtItsLimit) {
  const double r = 10e-6, gamma = 2e-4, mu_r = 0.05;
  const double r_star = r / 2, inertia = 0.4 * mass_of(r) * r * r;
  const double e_star = hand_effective_modulus(kAlumina, kAlumina);
  const double g_star = 1.0 / (2.0 * 2.0 * (2.0 - kAlumina.poisson_ratio) * (1.0 + kAlumina.poisson_ratio) / kAlumina.youngs_modulus);
  const double a0 = std::cbrt(9.0 * kPi * gamma * r_star * r_star / (2.0 * e_star));
  const double k_roll = 8.0 * g_star * a0 * r_star * r_star;
  const double half_period = kPi * std::sqrt(inertia / (2.0 * k_roll));
  const double limit = mu_r * r_star * 3.0 * kPi * r_star * gamma;
  const double rest = jkr_zero_load_approach(r_star, e_star, gamma);
  EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
  Interaction contact = jkr_interaction(0.5, 0.34, mu_r, gamma);
  contact.rolling = Rolling::epsd2;
  auto pair_spun = [&](double spin) {
    Engine engine({kAlumina}, {{contact}}, settings);
    engine.add_particle({0, 0, 0}, r, 0, {}, {0, 0, spin});
    engine.add_particle({2 * r - rest, 0, 0}, r, 0, {}, {0, 0, -spin});
    return engine;
  };
  {
    const double spin = 1.0;
    ASSERT_LT(k_roll * 2.0 * spin * std::sqrt(inertia / (2.0 * k_roll)), 0.2 * limit);  // elastic all the way
    Engine engine = pair_spun(spin);
    const auto& p = engine.particles();
    engine.run(std::lround(0.5 * half_period / settings.time_step));
    EXPECT_NEAR(p.wz[0], 0.0, 0.05 * spin);
    engine.run(std::lround(half_period / settings.time_step) - engine.steps());
    EXPECT_NEAR(p.wz[0], -spin, 0.01 * spin);
    EXPECT_NEAR(p.wz[1], spin, 0.01 * spin);
  }
  {
    const double spin = 2000.0, rate = limit / inertia, stop = spin / rate;
    Engine engine = pair_spun(spin);
    const auto& p = engine.particles();
    engine.run(std::lround(0.5 * stop / settings.time_step));
    const double expected = spin - rate * engine.time();
    EXPECT_NEAR(p.wz[0], expected, 0.01 * expected);
    EXPECT_NEAR(p.wz[1], -expected, 0.01 * expected);
    const double rocking = 0.5 * limit * std::sqrt(2.0 / (k_roll * inertia)) + rate * settings.time_step;
    ASSERT_LT(rocking, 0.01 * spin);
    double largest = 0.0;
    for (long step = engine.steps(), end = std::lround(1.1 * stop / settings.time_step); step < end; ++step) {
      engine.step();
      if (engine.time() > stop) largest = std::max({largest, std::abs(p.wz[0]), std::abs(p.wz[1])});
    }
    EXPECT_LT(largest, 1.05 * rocking);
    EXPECT_GT(largest, 0.5 * rocking);  // it does rock: the spring holds its torque at the stop
  }
}

// The spring against a wall and against a twist. A sphere resting on a floor under gravity (no
// friction, so no tangential force; Hertz overlap of its weight, a = sqrt(r delta)) spun gently
// about y rocks with the wall's k_r = 8 G* a r^2 alone: its spin is -S after half a period
// pi sqrt(I / k_r) (1 %). A JKR pair twisted in opposite senses about its line of centres turns
// relative to itself only about the normal, which epsd2 leaves alone: both keep their spins (to
// 1e-9), where cdt's torque against the whole relative rotation spins them down.
TEST(Engine, RollingSpringActsAgainstAWallAndIgnoresTwist) {
  const double r = 10e-6, mu_r = 0.05, g = 9.81;
  const double inertia = 0.4 * mass_of(r) * r * r;
  {
    const double e_star = hand_effective_modulus(kAlumina, kSteel);
    auto shear_compliance = [](const Material& m) { return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus; };
    const double g_star = 1.0 / (shear_compliance(kAlumina) + shear_compliance(kSteel));
    const double overlap = std::pow(3.0 * mass_of(r) * g / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
    const double k_roll = 8.0 * g_star * std::sqrt(r * overlap) * r * r;
    const double half_period = kPi * std::sqrt(inertia / k_roll), spin = 0.05;
    ASSERT_LT(k_roll * spin * std::sqrt(inertia / k_roll), 0.5 * mu_r * r * mass_of(r) * g);  // elastic
    EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
    settings.gravity = {0, 0, -g};
    Interaction contact = hertz_interaction(0.5, 0.0, mu_r);
    contact.rolling = Rolling::epsd2;
    Engine engine = on_steel_floor(contact, settings);
    engine.add_particle({0, 0, r - overlap}, r, 0, {}, {0, spin, 0});
    engine.run(std::lround(half_period / settings.time_step));
    EXPECT_NEAR(engine.particles().wy[0], -spin, 0.01 * spin);
    EXPECT_NEAR(r - engine.particles().z[0], overlap, 1e-3 * overlap);  // still resting on its weight
  }
  {
    const double gamma = 2e-4, spin = 2000.0;
    const double rest = jkr_zero_load_approach(r / 2, hand_effective_modulus(kAlumina, kAlumina), gamma);
    EngineSettings settings = weightless(0.1 * rayleigh_time(r, kAlumina));
    for (const Rolling model : {Rolling::epsd2, Rolling::cdt}) {
      Interaction contact = jkr_interaction(0.5, 0.34, mu_r, gamma);
      contact.rolling = model;
      Engine engine({kAlumina}, {{contact}}, settings);
      engine.add_particle({0, 0, 0}, r, 0, {}, {spin, 0, 0});
      engine.add_particle({2 * r - rest, 0, 0}, r, 0, {}, {-spin, 0, 0});
      engine.run(2000);
      const auto& p = engine.particles();
      if (model == Rolling::epsd2) {
        EXPECT_NEAR(p.wx[0], spin, 1e-9 * spin);
        EXPECT_NEAR(p.wx[1], -spin, 1e-9 * spin);
      } else {
        EXPECT_LT(p.wx[0], 0.99 * spin);
      }
    }
  }
}

TEST(Engine, ParticlesLeavingTheDomainAreRemoved) {
  EngineSettings settings;
  settings.remove_outside = true;
  settings.domain_low = {-1e-3, -1e-3, -1e-3};
  settings.domain_high = {1e-3, 1e-3, 1e-3};
  settings.time_step = 1e-6;
  settings.skin = 1e-5;
  Engine engine = make_engine(settings);
  engine.add_particle({0, 0, 0}, 10e-6, 0, {0, 0, -1.0});  // leaves after 1 ms
  engine.add_particle({5e-4, 0, 5e-4}, 10e-6, 0);
  engine.run(2000);
  EXPECT_EQ(engine.particles().size(), 1u);
  EXPECT_EQ(engine.particles().id[0], 1);
}

// Seen from a frame turning at W about +y, free particles keep their inertial motion: a particle
// at rest and one moving straight while spinning about x appear at R(-W t) of their inertial
// positions, with spins R(-W t) w - W. Over 1.5 rad the Coriolis, centrifugal and gyroscopic terms
// must reproduce that to 1e-6 of the path (Verlet's error here is ~(W dt)^2 ~ 1e-9).
TEST(Engine, TurningFrameKeepsTheInertialMotion) {
  EngineSettings settings;
  settings.gravity = {};
  settings.time_step = 1e-6;
  const Vec3 spin{0.0, 30.0, 0.0};
  settings.frame_spin = spin;
  Engine engine = make_engine(settings);
  const Vec3 at_rest{1e-3, 0.0, 0.5e-3}, moving{-1e-3, 2e-4, -1e-3}, velocity{0.0, 0.0, 0.02}, inertial_spin{1000.0, 0.0, 0.0};
  engine.add_particle(at_rest, 10e-6, 0, Vec3{} - spin.cross(at_rest), Vec3{} - spin);
  engine.add_particle(moving, 10e-6, 0, velocity - spin.cross(moving), inertial_spin - spin);
  const long steps = 50000;
  engine.run(steps);
  const double angle = -spin.y * steps * settings.time_step;  // the inertial frame seen turning back
  auto turned = [&](Vec3 v) {
    return Vec3{v.x * std::cos(angle) + v.z * std::sin(angle), v.y, -v.x * std::sin(angle) + v.z * std::cos(angle)};
  };
  const double t = steps * settings.time_step;
  const Vec3 expected[2] = {turned(at_rest), turned(moving + velocity * t)};
  const Vec3 expected_spin[2] = {Vec3{} - spin, turned(inertial_spin) - spin};
  const auto& p = engine.particles();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((p.position(i) - expected[i]).norm(), 1e-6 * 1.5e-3) << i;
    EXPECT_LT((p.spin(i) - expected_spin[i]).norm(), 1e-6 * 1000.0) << i;
  }
  // Without the frame's forces the particle at rest would drift off along its initial velocity.
  settings.frame_spin = {};
  Engine plain = make_engine(settings);
  plain.add_particle(at_rest, 10e-6, 0, Vec3{} - spin.cross(at_rest));
  plain.run(steps);
  EXPECT_GT((plain.particles().position(0) - expected[0]).norm(), 1e-4);
}

TEST(Engine, RunawayEnergyStopsTheTrial) {
  // A time step far beyond the contact duration: two elastic spheres interpenetrate in one step
  // and fly apart with far more energy than they had (the overlap bound is lifted to isolate this).
  EngineSettings settings;
  settings.gravity = {};
  settings.diagnostics_every = 1;
  settings.max_overlap_ratio = 1e9;
  const double r = 10e-6;
  settings.time_step = 0.3 * r / 0.2;  // 0.3 radius of closing per step at 0.2 m/s
  Engine engine({kAlumina}, {{hertz_interaction(1.0, 0.0, 0.0)}}, settings);
  engine.add_particle({0, 0, 0}, r, 0, {0.1, 0, 0});
  engine.add_particle({2.2 * r, 0, 0}, r, 0, {-0.1, 0, 0});
  try {
    engine.run(20);
    FAIL() << "no stop";
  } catch (const SimulationError& error) {
    EXPECT_NE(std::string(error.what()).find("runaway energy"), std::string::npos) << error.what();
  }
}

TEST(Engine, ExcessiveOverlapStopsTheTrialNamingTheParticles) {
  EngineSettings settings;
  settings.gravity = {};
  Engine engine = make_engine(settings);
  engine.add_particle({0, 0, 0}, 10e-6, 0);
  engine.add_particle({5e-6, 0, 0}, 10e-6, 0);  // overlapping by half the radius already
  try {
    engine.step();
    FAIL() << "no error";
  } catch (const SimulationError& error) {
    EXPECT_NE(std::string(error.what()).find("particles 0 and 1 overlap"), std::string::npos) << error.what();
  }
}

// A frozen particle neither falls nor moves when pushed unless waking is on; with waking, a
// moving particle that touches it sets it free and momentum passes on as in a normal impact.
TEST(Engine, FrozenParticlesRestUntilAMovingOneTouchesThem) {
  const double r = 10e-6;
  for (const double wake : {0.0, 1e-3}) {
    EngineSettings settings;
    settings.gravity = {0.0, 0.0, -9.81};
    settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
    settings.wake_speed = wake;
    Engine engine = make_engine(settings, 0.0, 0.34, 0.0);
    engine.add_particle({0.0, 0.0, 0.0}, r, 0);                    // frozen target
    engine.add_particle({-2.2 * r, 0.0, 0.0}, r, 0, {0.1, 0.0, 0.0});  // projectile along x
    engine.set_frozen({1, 0});
    engine.set_gravity({});
    for (int s = 0; s < 4000; ++s) engine.step();
    const auto& p = engine.particles();
    if (wake == 0.0) {
      EXPECT_EQ(p.x[0], 0.0);
      EXPECT_EQ(p.frozen[0], 1);
      EXPECT_LT(p.vx[1], 0.0);  // it bounced off a fixed sphere
    } else {
      EXPECT_EQ(p.frozen[0], 0);
      // Equal masses, restitution 0.5: the target leaves at (1 + e) / 2 of the approach speed.
      EXPECT_NEAR(p.vx[0], 0.075, 0.075 * 0.02);
    }
  }
  // Under gravity a frozen particle stays where it is.
  EngineSettings settings;
  settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
  Engine engine = make_engine(settings);
  engine.add_particle({0.0, 0.0, 1e-3}, r, 0);
  engine.set_frozen({1});
  for (int s = 0; s < 1000; ++s) engine.step();
  EXPECT_EQ(engine.particles().z[0], 1e-3);
  EXPECT_EQ(engine.frozen_count(), 1u);
}

// A wall that only moves rebuilds its own candidate list (the pair list stays): a sphere resting
// under a plate that slides over it at speed keeps its contact throughout, with the overlap of
// its weight on the plate (Hertz: F = 4/3 E* sqrt(R) delta^1.5).
TEST(Engine, MovingWallKeepsItsCandidatesWithoutPairRebuilds) {
  const double r = 20e-6;
  EngineSettings settings;
  settings.gravity = {0.0, 0.0, 9.81};  // pressed up against a ceiling
  settings.time_step = 0.1 * rayleigh_time(r, kAlumina);
  settings.wall_skin = 3e-6;
  Engine engine = make_engine(settings, 0.0, 0.0, 0.0);  // frictionless: the plate slides freely over it
  Wall ceiling = Wall::prism({0, 0, r}, {1, 0, 0}, {0, 0, 1}, {{-1e-3, 0.0}, {1e-3, 0.0}, {1e-3, 1e-4}, {-1e-3, 1e-4}}, -1e-3, 1e-3);
  ceiling.motion().velocity = {0.5, 0.0, 0.0};
  engine.add_wall(ceiling);
  engine.add_particle({0.0, 0.0, 0.0}, r, 0);
  const long steps = std::lround(1e-3 / 0.5 / settings.time_step);  // the plate moves 1 mm
  double worst = 0.0;
  for (long s = 0; s < steps / 2; ++s) engine.step();
  const double e_star = effective_youngs_modulus(kAlumina, kSteel);
  const double weight = mass_of(r) * 9.81;
  const double expected = std::pow(3.0 * weight / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  for (long s = steps / 2; s < steps - 10; ++s) {
    engine.step();
    worst = std::max(worst, std::abs(engine.particles().z[0] - expected) / expected);  // the overlap is z
  }
  EXPECT_LT(worst, 0.05);  // the damped oscillation about equilibrium has died down to a few percent
  EXPECT_LE(engine.diagnostics().neighbour_builds, 2);  // the sphere never moved half a skin
}

// A sphere squeezed between the floor and a descending plate: the trial stops at the overlap
// bound, or, with remove_crushed, the sphere is removed (and counted) once pressed 10 % deep while
// a free sphere beside the plate is kept.
TEST(Engine, CrushedParticlesStopTheTrialOrAreRemoved) {
  const double r = 10e-6;
  for (const bool remove : {false, true}) {
    EngineSettings settings;
    settings.gravity = {};
    settings.time_step = 0.05 * rayleigh_time(r, kAlumina);
    settings.remove_crushed = remove;
    Engine engine = make_engine(settings, 0.0, 0.34, 0.0);
    engine.add_wall(Wall::plane({0, 0, 0}, {0, 0, 1}));
    Wall plate = Wall::prism({0, 0, 2 * r}, {1, 0, 0}, {0, 0, 1}, {{-2 * r, 0.0}, {2 * r, 0.0}, {2 * r, r}, {-2 * r, r}}, -2 * r, 2 * r);
    plate.motion().velocity = {0.0, 0.0, -1.0};  // closes the gap at 1 m/s
    engine.add_wall(plate);
    engine.add_particle({0.0, 0.0, r}, r, 0);
    engine.add_particle({10 * r, 0.0, r}, r, 0);  // out of the plate's way
    auto squeeze = [&] {
      for (int s = 0; s < 20000; ++s) engine.step();
    };
    if (!remove) {
      EXPECT_THROW(squeeze(), SimulationError);
      continue;
    }
    for (int s = 0; s < 20000 && engine.particles().size() == 2; ++s) engine.step();
    ASSERT_EQ(engine.particles().size(), 1u);
    EXPECT_EQ(engine.particles().id[0], 1);
    EXPECT_EQ(engine.diagnostics().crushed, 1);
  }
}

}  // namespace
}  // namespace ptdoe::dem
