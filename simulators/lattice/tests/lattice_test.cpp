#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ptdoe/lattice/lattice_model.hpp"

namespace {

using namespace ptdoe::lattice;

constexpr double kRadius = 0.0254, kLoad = 4.5;

// Eq. 3.1-3.2 for seed 001's case (4.5 N on 1-inch quartz, nu 0.25, G 2758 MPa), worked by hand:
// a^3 = 3 * 0.75 * 4.5 * 0.0254 / (8 * 2758e6) = 1.1657e-11 m3, a = 0.22675 mm, pi a^2 = 0.16153
// mm2 (to the hand calculation's 4 digits). The seed prints 0.132297 mm2, 0.819 of it.
TEST(Lattice, HertzAreaOfTheSeedCase) {
  const double area = hertz_bar_area(kLoad, kRadius, 2758e6, 0.25);
  EXPECT_NEAR(area * 1e6, 0.16153, 0.00005);
  EXPECT_NEAR(0.132297e-6 / area, 0.819, 0.001);
}

LatticeSettings seed_settings(double area_factor = 1.0) {
  LatticeSettings s;
  s.area_factor = area_factor;
  return s;
}

double wall_force(const LatticeModel& m, Boundary side, int row) {
  for (const auto& c : m.contacts()) {
    if (c.boundary == side && m.grains()[c.grain_a].row == row) return c.normal_force;
  }
  return NAN;
}

// One grain between rigid walls (seed 001's Fig 3.2b-c) against the cell's closed form: each wall
// takes rho / (sqrt 2 + rho) of the load, the bottom all of it, K0 the cube root of the ratio; to
// round-off (1e-12), for three diagonal area ratios.
TEST(Lattice, SingleGrainBetweenWallsMatchesTheCellClosedForm) {
  for (const double rho : {0.05, 0.1, 0.3}) {
    LatticeSettings s = seed_settings();
    s.diagonal_area_ratio = rho;
    LatticeModel m = LatticeModel::regular_array(1, 1, kRadius, s);
    const StageReport r = m.load(kLoad);
    const double ratio = rho / (std::sqrt(2.0) + rho);
    EXPECT_NEAR(cell_wall_force_ratio(rho), ratio, 1e-15);
    EXPECT_NEAR(wall_force(m, Boundary::left_wall, 0), ratio * kLoad, 1e-12 * kLoad) << rho;
    EXPECT_NEAR(wall_force(m, Boundary::right_wall, 0), ratio * kLoad, 1e-12 * kLoad) << rho;
    for (const auto& c : m.contacts()) {
      if (c.boundary == Boundary::bottom) {
        EXPECT_NEAR(c.normal_force, kLoad, 1e-12 * kLoad);
      }
    }
    EXPECT_NEAR(m.wall_stress_ratio(), std::cbrt(ratio), 1e-12) << rho;
    EXPECT_LT(r.equilibrium_residual, 1e-12);
  }
}

// The seed's 8 x 8 array under its vertical load between fixed walls: the state is the cell's in
// every grain (the horizontal contact nodes do not move sideways by symmetry), so every wall
// contact carries the cell's ratio of 4.5 N and every bottom contact 4.5 N (1e-9 relative).
// K0 = 0.4042 at rho = 0.1: Poisson's ratio K0 / (1 + K0) = 0.288 for quartz's 0.25.
TEST(Lattice, ConfinedArrayCarriesTheCellStateInEveryGrain) {
  LatticeModel m = LatticeModel::regular_array(8, 8, kRadius, seed_settings());
  m.load(kLoad);
  for (int row = 0; row < 8; ++row) {
    EXPECT_NEAR(wall_force(m, Boundary::left_wall, row), cell_wall_force_ratio(0.1) * kLoad, 1e-9 * kLoad) << row;
    EXPECT_NEAR(wall_force(m, Boundary::right_wall, row), cell_wall_force_ratio(0.1) * kLoad, 1e-9 * kLoad) << row;
  }
  for (const auto& c : m.contacts()) {
    if (c.boundary == Boundary::bottom) {
      EXPECT_NEAR(c.normal_force, kLoad, 1e-9 * kLoad);
    }
    if (c.vertical_plane()) {
      EXPECT_NEAR(c.normal_force, cell_wall_force_ratio(0.1) * kLoad, 1e-9 * kLoad);
    }
  }
  EXPECT_NEAR(m.wall_stress_ratio(), 0.4042, 0.0001);
}

// The largest ratio on vertical planes, with its grain's row and column.
struct Peak {
  double ratio = 0.0;
  int row = -1, column = -1;
};
Peak vertical_peak(const LatticeModel& m) {
  Peak p;
  for (const auto& c : m.contacts()) {
    if (c.vertical_plane() && c.ratio() > p.ratio) p = {c.ratio(), m.grains()[c.grain_a].row, m.grains()[c.grain_a].column};
  }
  return p;
}

// Seed 001's simple shear (its section 4.2.1) at the bar area it prints (area_factor 0.819): at
// gamma = 0.001 the largest ratio on vertical planes is "0.2 ... concentrated in a zone near the
// bottom" (here 0.205, rows 0-2: within 0.02 of 0.2); the contacts "at the center of the bottom"
// reach mu = 0.5 at gamma = 0.00245 (here on that very stage: at 0.0024 none, at 0.00245 one, in
// the middle columns of the lowest rows). Along the way the invariants hold: no ratio above mu once
// a stage's redistribution is done, every node balanced to round-off, no contact parted.
TEST(Lattice, SimpleShearReproducesTheSeedsOnset) {
  const double mu = 0.5;
  LatticeModel m = LatticeModel::regular_array(8, 8, kRadius, seed_settings(0.819));
  m.load(kLoad);
  double gamma = 0.0005;
  StageReport r = m.shear(gamma);
  double first_critical = NAN;
  Peak at_critical;
  while (gamma < 0.0025 - 1e-12) {
    r = m.shear(0.00005);
    gamma += 0.00005;
    EXPECT_LT(r.equilibrium_residual, 1e-12) << gamma;
    EXPECT_TRUE(r.converged);
    // The seed's array never pulls a contact and its friction is always satisfied: what the
    // machinery for random packings does (parting, leaving a contact unresolved) stays idle here.
    EXPECT_EQ(r.contact_changes, 0) << gamma;
    EXPECT_EQ(r.unresolved_contacts, 0) << gamma;
    for (const auto& c : m.contacts()) {
      if (c.boundary == Boundary::none) {
        EXPECT_LE(c.ratio(), mu * (1.0 + 1e-9)) << gamma;
      }
    }
    if (std::abs(gamma - 0.001) < 1e-12) {
      const Peak p = vertical_peak(m);
      EXPECT_NEAR(p.ratio, 0.2, 0.02);
      EXPECT_LE(p.row, 2);
    }
    if (std::isnan(first_critical) && r.max_vertical_ratio >= mu * (1.0 - 1e-9)) {
      first_critical = gamma;
      at_critical = vertical_peak(m);
    }
  }
  EXPECT_NEAR(first_critical, 0.00245, 1e-9);
  EXPECT_LE(at_critical.row, 2);
  EXPECT_GE(at_critical.column, 2);
  EXPECT_LE(at_critical.column, 4);
}

// The boundary stresses of seed 001's section 4.2.3 under shear: the bottom's normal stress falls
// toward the left wall and rises toward the right; the left wall's distribution mirrors the right's
// (at the top the left wall presses harder, at the bottom less); the right wall's top contact loses
// load stage after stage (tending to lose contact), and the middle third of the bottom stays more
// uniform than the outer thirds.
TEST(Lattice, SimpleShearBoundaryStressesHaveTheSeedsShape) {
  LatticeModel m = LatticeModel::regular_array(8, 8, kRadius, seed_settings(0.819));
  m.load(kLoad);
  double right_top = wall_force(m, Boundary::right_wall, 7);
  m.shear(0.0005);
  for (int stage = 0; stage < 20; ++stage) {
    m.shear(0.00005);
    const double now = wall_force(m, Boundary::right_wall, 7);
    EXPECT_LT(now, right_top) << stage;
    right_top = now;
  }
  std::vector<double> bottom(8);
  for (const auto& c : m.contacts()) {
    if (c.boundary == Boundary::bottom) bottom[static_cast<std::size_t>(m.grains()[c.grain_a].column)] = c.normal_force;
  }
  EXPECT_LT(bottom.front(), kLoad);
  EXPECT_GT(bottom.back(), kLoad);
  EXPECT_TRUE(std::is_sorted(bottom.begin(), bottom.end()));
  const double middle = std::abs(bottom[4] - bottom[3]);
  EXPECT_LT(middle, std::abs(bottom[1] - bottom[0]));
  EXPECT_LT(middle, std::abs(bottom[7] - bottom[6]));
  EXPECT_GT(wall_force(m, Boundary::left_wall, 7), wall_force(m, Boundary::right_wall, 7));
  EXPECT_LT(wall_force(m, Boundary::left_wall, 0), wall_force(m, Boundary::right_wall, 0));
}

// The same lattice twice gives the same forces to the last bit (no thread, no unordered sum).
TEST(Lattice, RunsAreBitIdentical) {
  auto run = [] {
    LatticeModel m = LatticeModel::regular_array(8, 8, kRadius, seed_settings(0.819));
    m.load(kLoad);
    m.shear(0.0005);
    for (int k = 0; k < 45; ++k) m.shear(0.00005);
    std::vector<double> forces;
    for (const auto& bar : m.truss().bars()) forces.push_back(bar.force);
    return forces;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
