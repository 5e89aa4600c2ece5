#include "ptdoe/compaction_mc/transmission.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "ptdoe/compaction_mc/profiles.hpp"

namespace ptdoe::compaction_mc {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The equilibrium residual of a solved set: sum f n - e_z and sum f (r x n).
double residual(const ContactSet& c, const Balance& b) {
  Vec3 force = -Vec3::UnitZ();
  Vec3 moment = Vec3::Zero();
  for (int j = 0; j < c.count; ++j) {
    force += b.force[j] * c.normal[j];
    moment += b.force[j] * c.position[j].cross(c.normal[j]);
  }
  return std::max(force.norm(), c.count == 6 ? moment.norm() / 250e-6 : 0.0);
}

// Three contacts at polar angle theta, 120 degrees apart: each carries 1 / (3 cos theta).
TEST(Balance, SymmetricTripodOfASphere) {
  const double theta = 0.6;
  ContactSet set;
  set.count = 3;
  for (int j = 0; j < 3; ++j) {
    const double phi = 2.0 * kPi * j / 3.0;
    set.normal[j] = Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    set.position[j] = 1e-4 * (set.normal[j] + Vec3::UnitZ());
  }
  const Balance b = solve_balance(set, TensileContacts::Resample);
  ASSERT_TRUE(b.solved);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(b.force[j], 1.0 / (3.0 * std::cos(theta)), 1e-14);
}

// Random irregular sets: force and moment balance hold to round-off after the solve and after
// reversing tensile contacts (f n is unchanged when both signs flip); all forces end compressive.
TEST(Balance, RandomSetsAreInEquilibriumAndCompressive) {
  const CumulativeCurve feret = uniform_size_curve(200e-6, 300e-6);
  const SectionSampler sampler(feret, sphere_chord_curve(feret));
  Random random(7, 0);
  int tensile = 0;
  for (int i = 0; i < 2000; ++i) {
    ContactSet set = irregular_contacts(sampler, random);
    const Balance b = solve_balance(set, TensileContacts::Reverse);
    if (!b.solved) continue;
    tensile += b.tensile ? 1 : 0;
    // 1e-9: the systems are solved with partial pivoting; pivot ratios down to 1e-12 are admitted.
    EXPECT_LT(residual(set, b), 1e-9);
    for (int j = 0; j < 6; ++j) EXPECT_GE(b.force[j], 0.0);
  }
  EXPECT_GT(tensile, 1000);  // most random sets need a tensile contact (about 97 % of them)
}

TEST(Balance, SingularSetIsReported) {
  ContactSet set;
  set.count = 3;
  for (int j = 0; j < 3; ++j) {
    set.normal[j] = Vec3(0.6, 0.0, 0.8);  // three parallel normals
    set.position[j] = Vec3::Zero();
  }
  EXPECT_FALSE(solve_balance(set, TensileContacts::Reverse).solved);
}

// The frame is a rotation taking e_z to the direction, with its y axis in the die's XY plane and
// the thesis's combined formulas (section 3.4) for x', y', z'.
TEST(ParticleFrame, MatchesTheThesisRotations) {
  for (double gamma : {0.0, 0.3, 1.2, 2.5, kPi}) {
    for (double psi : {-2.0, 0.0, 0.7, 3.0}) {
      const Vec3 d(std::sin(gamma) * std::cos(psi), std::sin(gamma) * std::sin(psi), std::cos(gamma));
      const Eigen::Matrix3d f = particle_frame(d);
      EXPECT_NEAR((f * Vec3::UnitZ() - d).norm(), 0.0, 1e-12);
      EXPECT_NEAR((f.transpose() * f - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
      EXPECT_NEAR(f(2, 1), 0.0, 1e-15);
      if (std::sin(gamma) > 1e-9) {
        const Vec3 p(0.3, -0.2, 0.5);  // x2, y2, z2
        const Vec3 expected(
            p.x() * std::cos(gamma) * std::cos(psi) - p.y() * std::sin(psi) + p.z() * std::sin(gamma) * std::cos(psi),
            p.x() * std::cos(gamma) * std::sin(psi) + p.y() * std::cos(psi) + p.z() * std::sin(gamma) * std::sin(psi),
            -p.x() * std::sin(gamma) + p.z() * std::cos(gamma));
        EXPECT_NEAR((f * p - expected).norm(), 0.0, 1e-12);
      }
    }
  }
}

// Six contacts whose equilibrium follows from statics by hand: three push straight down at (a, 0),
// (-b, c) and (-b, -c) (all at depth h), three push tangentially (around the axis) at radius R'.
// Force x, y and the moment about z involve only the tangential three, and their three equations
// are independent, so those carry nothing; the vertical three then share the load by the lever
// rule: f1 = b / (a + b), f2 = f3 = a / (2 (a + b)).
TEST(Balance, LeverRuleOfSixContacts) {
  const double a = 60e-6, b = 30e-6, c = 50e-6, h = 120e-6, rt = 80e-6;
  ContactSet set;
  set.count = 6;
  set.position[0] = Vec3(a, 0.0, h);
  set.position[1] = Vec3(-b, c, h);
  set.position[2] = Vec3(-b, -c, h);
  for (int j = 0; j < 3; ++j) set.normal[j] = Vec3::UnitZ();
  for (int j = 0; j < 3; ++j) {
    const double phi = 2.0 * kPi * j / 3.0 + 0.4;
    set.position[3 + j] = Vec3(rt * std::cos(phi), rt * std::sin(phi), 0.5 * h);
    set.normal[3 + j] = Vec3(-std::sin(phi), std::cos(phi), 0.0);
  }
  const Balance balance = solve_balance(set, TensileContacts::Reverse);
  ASSERT_TRUE(balance.solved);
  EXPECT_NEAR(balance.force[0], b / (a + b), 1e-12);
  EXPECT_NEAR(balance.force[1], a / (2.0 * (a + b)), 1e-12);
  EXPECT_NEAR(balance.force[2], a / (2.0 * (a + b)), 1e-12);
  for (int j = 3; j < 6; ++j) EXPECT_NEAR(balance.force[j], 0.0, 1e-12);
}

// The wall rule by hand: a quantum 30 degrees off the axis heading straight at the wall has
// |d . n| / |d_z| = tan 30; at 60 degrees of azimuth from the wall's normal only cos 60 of its
// radial part presses; the hold is capped at 1, is 1 for a quantum moving flat along the wall
// and 0 without friction.
TEST(WallRule, HoldProbabilityHandDerived) {
  const double g = 30.0 * kPi / 180.0;
  const Eigen::Vector2d out(1.0, 0.0);
  const Vec3 straight(std::sin(g), 0.0, std::cos(g));
  EXPECT_NEAR(wall_hold_probability(0.5, straight, out), 0.5 * std::tan(g), 1e-15);
  EXPECT_NEAR(wall_hold_probability(0.5, Vec3(-straight.x(), 0.0, -straight.z()), out), 0.5 * std::tan(g), 1e-15);  // up and inward: magnitudes count
  const Vec3 slanted(std::sin(g) * std::cos(kPi / 3.0), std::sin(g) * std::sin(kPi / 3.0), std::cos(g));
  EXPECT_NEAR(wall_hold_probability(0.5, slanted, out), 0.5 * 0.5 * std::tan(g), 1e-15);
  EXPECT_EQ(wall_hold_probability(3.0, straight, out), 1.0);  // 3 tan 30 > 1
  EXPECT_EQ(wall_hold_probability(0.1, Vec3(1.0, 0.0, 0.0), out), 1.0);
  EXPECT_EQ(wall_hold_probability(0.0, straight, out), 0.0);
  // Sliding off reverses the outward part only.
  const Vec3 back = slid_off_wall(slanted, out);
  EXPECT_NEAR(back.x(), -slanted.x(), 1e-15);
  EXPECT_EQ(back.y(), slanted.y());
  EXPECT_EQ(back.z(), slanted.z());
  const Vec3 inward(-0.3, 0.1, 0.9);
  EXPECT_EQ(slid_off_wall(inward, out), inward);
}

// A pool of one response: every particle passes the quantum along `direction` (unit, local frame)
// and moves it by `offset`, carrying the whole force.
ParticlePool one_response(const double (&direction)[3], const double (&offset)[3]) {
  ParticlePool pool;
  pool.responses.resize(1);
  for (int d = 0; d < 3; ++d) {
    pool.responses[0].direction[d] = static_cast<float>(direction[d]);
    pool.responses[0].offset[d] = static_cast<float>(offset[d]);
  }
  pool.responses[0].force = 1.0f;
  return pool;
}

// The column of the two tests below: 20 um wide, 3.2 particles of 250 um tall, every particle
// turning the force `theta` further from the axis.
struct Column {
  ParticlePool pool;
  WalkSettings settings;
};

Column one_particle_column(double theta, double step, double mu) {
  const double local[3] = {std::sin(theta), 0.0, std::cos(theta)};
  const double offset[3] = {step * local[0], step * local[1], step * local[2]};
  Column c{one_response(local, offset), {}};
  c.settings.diameter = 20e-6;
  c.settings.height = 3.2 * step;
  c.settings.wall_friction = mu;
  c.settings.model = ContactModel::Sphere;
  c.settings.profile_slices = 40;
  return c;
}

// A whole walk with a closed form: a column one particle wide (D = 20 um against 250 um particles),
// every particle turning the force 10 degrees further from the axis (a pool of one response). From
// the axis each particle carries the quantum to r = l sin(k theta) > D / 2, so it meets the wall at
// every particle, is held with probability mu tan(k theta), else slides back onto the axis with its
// radial part reversed. With H = 3.2 l the fourth particle reaches the bottom (l (cos 10 + cos 20 +
// cos 30) < H < l (... + cos 40)), so the bottom gets prod_k (1 - mu tan k theta), k = 1..3, the
// wall the rest at the depths l (cos 10 + ... + cos k theta), and the quanta that arrive have moved
// l sin 40 sideways. Tolerance: 4 binomial standard errors of 40 000 walks (0.01); the frame
// rotation, the wall rule and the depth of each hold all enter.
TEST(Walks, OneParticleWideColumnFollowsTheClosedForm) {
  const double theta = 10.0 * kPi / 180.0, step = 250e-6, mu = 0.5;
  const Column column = one_particle_column(theta, step, mu);
  const WalkSettings& s = column.settings;
  const long walks = 40000;
  const Tally t = run_walks(s, nullptr, 5, 0, walks, 1, 16, &column.pool);
  double through = 1.0, depth = 0.0, expected_steps = 0.0;
  std::vector<double> held(static_cast<std::size_t>(s.profile_slices), 0.0);
  for (int k = 1; k <= 3; ++k) {
    const double hold = mu * std::tan(k * theta);
    depth += step * std::cos(k * theta);
    held[static_cast<std::size_t>(depth / s.height * s.profile_slices)] += through * hold;
    expected_steps += k * through * hold;
    through *= 1.0 - hold;
  }
  expected_steps += 4.0 * through;
  ASSERT_NEAR(through, 0.5306, 1e-4);  // the arithmetic above, done by hand
  EXPECT_EQ(t.walks, walks);
  EXPECT_EQ(t.bottom + t.wall, walks);
  EXPECT_NEAR(static_cast<double>(t.bottom) / walks, through, 0.01);
  for (std::size_t k = 0; k < held.size(); ++k) EXPECT_NEAR(t.wall_absorbed[k] / walks, held[k], 0.01) << "slice " << k;
  EXPECT_NEAR(static_cast<double>(t.steps) / walks, expected_steps, 0.02);
  EXPECT_NEAR(t.spread_sq / static_cast<double>(t.bottom), std::pow(step * std::sin(4.0 * theta), 2), 1e-6 * step * step);
}

// The wall pressure of the same column: every quantum that reaches the k-th particle meets the
// wall travelling at k theta from the axis, so slice(depth_k) records a normal force through_(k-1)
// sin(k theta) per unit load, and p_wall / p0 = (N / (pi D dz)) / (F / (pi D^2 / 4)) = N / F D /
// (4 dz). Tolerance: 4 binomial standard errors of the fraction reaching each depth (0.01), times
// D / (4 dz) sin(k theta).
TEST(Walks, OneParticleWideColumnWallPressureFollowsTheClosedForm) {
  const double theta = 10.0 * kPi / 180.0, step = 250e-6, mu = 0.5;
  const Column column = one_particle_column(theta, step, mu);
  const WalkSettings& s = column.settings;
  const Summary m = summarise(run_walks(s, nullptr, 9, 0, 40000, 1, 16, &column.pool), s);
  const double dz = s.height / s.profile_slices, scale = s.diameter / (4.0 * dz);
  std::vector<double> expected(static_cast<std::size_t>(s.profile_slices), 0.0);
  double reaching = 1.0, depth = 0.0;
  for (int k = 1; k <= 3; ++k) {
    depth += step * std::cos(k * theta);
    expected[static_cast<std::size_t>(depth / dz)] += reaching * std::sin(k * theta) * scale;
    reaching *= 1.0 - mu * std::tan(k * theta);
  }
  ASSERT_EQ(m.profile.wall_pressure.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(m.profile.wall_pressure[k], expected[k], 0.01 * scale) << "slice " << k;
  }
}

// A quantum that slides off the wall re-enters as far inside the wall as it had gone past it
// (r -> 2R - r, same azimuth). A pool of one response that carries the force straight down but
// shifts it 0.4 R sideways each particle: from the axis it goes 0.4 R, 0.8 R, 1.2 R (mirrored to
// 0.8 R; a straight-down force has no normal part, so it is never held), 1.2 R (0.8 R), and the
// fifth particle reaches the bottom (H = 4.5 layers) at 1.2 R along its azimuth, every walk alike.
TEST(Walks, QuantumSlidingOffTheWallIsMirroredInside) {
  const double radius = 10e-6, layer = 50e-6, azimuth = 30.0 * kPi / 180.0;
  const double down[3] = {0.0, 0.0, 1.0};
  const double offset[3] = {0.4 * radius * std::cos(azimuth), 0.4 * radius * std::sin(azimuth), layer};
  const ParticlePool pool = one_response(down, offset);
  WalkSettings s;
  s.diameter = 2.0 * radius;
  s.surface_spacing = s.diameter;  // one starting site, on the axis
  s.height = 4.5 * layer;
  s.wall_friction = 0.5;
  s.model = ContactModel::Sphere;
  s.profile_slices = 9;
  const long walks = 16;
  const Tally t = run_walks(s, nullptr, 1, 0, walks, 1, 4, &pool);
  EXPECT_EQ(t.bottom, walks);
  EXPECT_EQ(t.wall, 0);
  EXPECT_EQ(t.steps, 5 * walks);
  // float offsets: 1.2 R to a relative 1e-7, squared 2e-7.
  EXPECT_NEAR(t.spread_sq / walks, std::pow(1.2 * radius, 2), 1e-6 * radius * radius);
}

// The stable scheme follows contact j with probability f_j / sum f: for shares 1 : 2 : 3 the
// cumulative bounds are 1/6 and 1/2.
TEST(StableScheme, FollowsAContactWithItsForceShare) {
  const double force[3] = {1.0, 2.0, 3.0};
  EXPECT_EQ(force_share_choice(force, 3, 0.0), 0);
  EXPECT_EQ(force_share_choice(force, 3, 0.16), 0);
  EXPECT_EQ(force_share_choice(force, 3, 0.17), 1);
  EXPECT_EQ(force_share_choice(force, 3, 0.49), 1);
  EXPECT_EQ(force_share_choice(force, 3, 0.51), 2);
  EXPECT_EQ(force_share_choice(force, 3, 0.999999), 2);
  const double carried_by_one[4] = {0.0, 0.0, 5.0, 0.0};  // zero shares are never chosen
  for (double u : {0.0, 0.3, 0.7, 0.999}) EXPECT_EQ(force_share_choice(carried_by_one, 4, u), 2);
  const double single[1] = {0.7};
  EXPECT_EQ(force_share_choice(single, 1, 0.5), 0);
}

TEST(SurfaceParticles, SpacingFromVoidage) {
  EXPECT_NEAR(surface_spacing(250e-6, 0.5), 500e-6, 1e-18);
  // A 1 inch punch with 0.5 mm spacing: about pi R^2 / s^2 = 2027 sites.
  const auto sites = surface_particles(0.0254, 500e-6);
  EXPECT_NEAR(static_cast<double>(sites.size()), kPi * 0.0127 * 0.0127 / (500e-6 * 500e-6), 40.0);
}

WalkSettings small_die(double height_to_diameter, double mu) {
  WalkSettings s;
  s.diameter = 0.005;
  s.height = height_to_diameter * s.diameter;
  s.wall_friction = mu;
  s.model = ContactModel::Sphere;
  s.tensile = TensileContacts::Resample;
  s.surface_spacing = surface_spacing(250e-6, 0.5);
  s.profile_slices = 10;
  return s;
}

// Every quantum ends at the bottom or the wall, each with its whole weight: the boundary sums
// equal the input exactly, and for every depth the net crossings equal the quanta ending below.
TEST(Walks, StableModeConservesTheLoadExactly) {
  for (double hd : {0.1, 0.5, 1.0}) {
    const WalkSettings s = small_die(hd, 0.3);
    const Tally t = run_walks(s, nullptr, 11, 0, 3000, 1);
    const Summary m = summarise(t, s);
    EXPECT_EQ(t.bottom + t.wall + t.top + t.abandoned, t.walks);
    EXPECT_EQ(t.abandoned, 0);
    EXPECT_LE(m.conservation_error, 1e-12) << hd;
    EXPECT_LE(m.subsystem_balance_error, 1e-12) << hd;
    EXPECT_NEAR(m.bottom_fraction + m.friction_loss_fraction, 1.0, 1e-12);
  }
}

// Without wall friction nothing can hold load at the wall: all of it reaches the bottom punch,
// as Janssen's p(H) = p0 exp(-4 mu beta H / D) gives for mu = 0.
TEST(Walks, FrictionlessWallPassesTheWholeLoad) {
  const WalkSettings s = small_die(0.3, 0.0);
  const Summary m = summarise(run_walks(s, nullptr, 3, 0, 2000, 1), s);
  EXPECT_DOUBLE_EQ(m.bottom_fraction, 1.0);
  EXPECT_DOUBLE_EQ(m.friction_loss_fraction, 0.0);
}

// The trends the thesis reports (section 7.1): more wall friction and a taller compact transmit
// less. Differences are many standard errors apart (checked in the assertion).
TEST(Walks, LessTransmittedWithFrictionAndHeight) {
  auto bottom = [](double hd, double mu) {
    const WalkSettings s = small_die(hd, mu);
    return summarise(run_walks(s, nullptr, 5, 0, 4000, 1), s);
  };
  const Summary low = bottom(0.3, 0.1), high = bottom(0.3, 0.5), tall = bottom(0.9, 0.1);
  EXPECT_GT(low.bottom_fraction - high.bottom_fraction, 5.0 * std::hypot(low.bottom_fraction_error, high.bottom_fraction_error));
  EXPECT_GT(low.bottom_fraction - tall.bottom_fraction, 5.0 * std::hypot(low.bottom_fraction_error, tall.bottom_fraction_error));
}

// The batch standard error agrees with the binomial sqrt(p (1 - p) / N): 16 batches estimate a
// standard deviation to about 18 %, so 40 % is a 2-sigma band.
TEST(Walks, BatchErrorMatchesBinomial) {
  const WalkSettings s = small_die(0.5, 0.3);
  const Tally t = run_walks(s, nullptr, 9, 0, 8000, 1);
  const Summary m = summarise(t, s);
  const double binomial = std::sqrt(m.bottom_fraction * (1.0 - m.bottom_fraction) / static_cast<double>(t.walks));
  EXPECT_NEAR(m.bottom_fraction_error, binomial, 0.4 * binomial);
}

// Walk i draws from its own stream: 1 and 2 threads give the same bits, and a run split in two
// (walks 0..n/2 then n/2..n) adds up to the whole.
TEST(Walks, IndependentOfThreadsAndSplitting) {
  WalkSettings s = small_die(0.5, 0.2);
  s.model = ContactModel::Irregular;
  s.tensile = TensileContacts::Reverse;
  const CumulativeCurve feret = uniform_size_curve(200e-6, 300e-6);
  const SectionSampler sampler(feret, sphere_chord_curve(feret));
  const Tally one = run_walks(s, &sampler, 21, 0, 3000, 1);
  const Tally two = run_walks(s, &sampler, 21, 0, 3000, 2);
  Tally split = run_walks(s, &sampler, 21, 0, 1536, 2);
  split.add(run_walks(s, &sampler, 21, 1536, 1464, 1));
  EXPECT_EQ(two.steps, one.steps);
  EXPECT_EQ(two.bottom, one.bottom);
  EXPECT_EQ(two.wall_normal, one.wall_normal);  // bit for bit: the same chunks summed in the same order
  EXPECT_EQ(two.vertical_r, one.vertical_r);
  // Split runs visit the same walks; their float sums are grouped differently (1e-12 relative).
  EXPECT_EQ(split.steps, one.steps);
  EXPECT_EQ(split.bottom, one.bottom);
  for (std::size_t i = 0; i < one.wall_normal.size(); ++i) {
    EXPECT_NEAR(split.wall_normal[i], one.wall_normal[i], 1e-12 * std::abs(one.wall_normal[i]));
  }
}

// The thesis's scheme carries the followed force in plain numbers: it decays along the walk
// (1e50 to 1e-70 in about 350 particles in the thesis) and, in a deep enough die, underflows, so
// the boundaries receive almost nothing of what was put in.
TEST(Walks, FaithfulModeLosesTheForce) {
  WalkSettings s = small_die(3.0, 0.0);  // frictionless walls: every walk runs to the bottom
  s.mode = Mode::Faithful;
  const Tally t = run_walks(s, nullptr, 4, 0, 300, 1);
  const Summary m = summarise(t, s);
  EXPECT_GT(m.underflow_fraction, 0.1);
  EXPECT_GT(m.underflow_depth, 0.0);
  EXPECT_GT(m.conservation_error, 0.5);
  EXPECT_LT(t.smallest_force, 1e-300);
}

}  // namespace
}  // namespace ptdoe::compaction_mc

namespace ptdoe::compaction_mc {
namespace {

// Every walk leaves every sub-system, through its bottom or its side; a wider system passes more
// to its bottom, a deeper one less. And one sub-system is the same die as run_walks with a wall
// that holds every quantum touching it (same walks, same streams): the two bottom fractions agree
// but for walks passing both lines in one step, decided differently (1 % allowed).
TEST(PointLoad, SubsystemsFromOneSetOfWalks) {
  WalkSettings s;
  s.model = ContactModel::Sphere;
  s.tensile = TensileContacts::Resample;
  s.grid_dr = 0.5e-3;
  s.grid_dz = 0.5e-3;
  const int nr = 6, nz = 6;
  const SubsystemDiagram d = run_point_load(s, nullptr, nr, nz, 13, 4000, 2);
  EXPECT_EQ(d.unfinished, 0);
  for (int a = 1; a <= nr; ++a) {
    for (int b = 1; b <= nz; ++b) {
      EXPECT_NEAR(d.bottom(a, b) + d.side(a, b), 1.0, 1e-12);
      if (a > 1) { EXPECT_GE(d.bottom(a, b), d.bottom(a - 1, b)); }
      if (b > 1) { EXPECT_LE(d.bottom(a, b), d.bottom(a, b - 1)); }
    }
  }
  WalkSettings die = s;
  die.diameter = 2.0 * 4 * s.grid_dr;
  die.height = 3 * s.grid_dz;
  die.wall_friction = 1e12;
  die.surface_spacing = die.diameter;  // one surface particle, on the axis
  const Summary m = summarise(run_walks(die, nullptr, 13, 0, 4000, 2), die);
  EXPECT_NEAR(m.bottom_fraction, d.bottom(4, 3), 0.01);
}

}  // namespace
}  // namespace ptdoe::compaction_mc

namespace ptdoe::compaction_mc {
namespace {

// Walks picking particle responses from a pool agree with walks drawing every particle, within
// the statistical error (4 combined standard errors), for both contact models; the pool's draw
// is the same function a walk uses, so this checks the sampling, not a second model.
TEST(ParticlePool, AgreesWithDrawingEveryParticle) {
  const CumulativeCurve feret = uniform_size_curve(200e-6, 300e-6);
  const SectionSampler sampler(feret, sphere_chord_curve(feret));
  for (ContactModel model : {ContactModel::Sphere, ContactModel::Irregular}) {
    WalkSettings s;
    s.diameter = 3e-3;
    s.height = 1e-3;
    s.wall_friction = 0.2;
    s.model = model;
    s.tensile = model == ContactModel::Sphere ? TensileContacts::Resample : TensileContacts::Reverse;
    s.surface_spacing = surface_spacing(250e-6, 0.5);
    const ParticlePool pool = draw_particle_pool(s, &sampler, 2, 1 << 18, 2);
    EXPECT_EQ(pool.size(), 1u << 18);
    if (model == ContactModel::Irregular) { EXPECT_GT(pool.tensile_contacts, (1 << 18) / 2); }
    const Summary direct = summarise(run_walks(s, &sampler, 40, 0, 20000, 2), s);
    const Summary pooled = summarise(run_walks(s, &sampler, 41, 0, 20000, 2, 16, &pool), s);
    const double sigma = std::hypot(direct.bottom_fraction_error, pooled.bottom_fraction_error);
    EXPECT_NEAR(pooled.bottom_fraction, direct.bottom_fraction, 4.0 * sigma);
    EXPECT_NEAR(pooled.mean_steps, direct.mean_steps, 0.05 * direct.mean_steps);
    EXPECT_LE(pooled.conservation_error, 1e-12);
  }
}

// The pool is drawn in fixed chunks with one stream each: any thread count gives the same table,
// and walks on it the same bits.
TEST(ParticlePool, IndependentOfThreads) {
  const CumulativeCurve feret = uniform_size_curve(200e-6, 300e-6);
  const SectionSampler sampler(feret, sphere_chord_curve(feret));
  WalkSettings s;
  s.diameter = 3e-3;
  s.height = 1e-3;
  s.wall_friction = 0.2;
  s.surface_spacing = surface_spacing(250e-6, 0.5);
  const ParticlePool one = draw_particle_pool(s, &sampler, 6, 50000, 1);
  const ParticlePool two = draw_particle_pool(s, &sampler, 6, 50000, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one.responses[i].force, two.responses[i].force) << i;
    ASSERT_EQ(one.responses[i].offset[2], two.responses[i].offset[2]) << i;
  }
  const Tally a = run_walks(s, &sampler, 8, 0, 4000, 1, 16, &one);
  const Tally b = run_walks(s, &sampler, 8, 0, 4000, 2, 16, &two);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.wall_normal, b.wall_normal);
}

}  // namespace
}  // namespace ptdoe::compaction_mc
