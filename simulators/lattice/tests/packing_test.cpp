#include <gtest/gtest.h>

#include <cmath>

#include "ptdoe/lattice/lattice_model.hpp"
#include "ptdoe/lattice/packing.hpp"

namespace {

using namespace ptdoe::lattice;

constexpr double kRadius = 0.0254, kWidth = 16 * 2 * kRadius;

// Whether the upward reaction lies in the cone of two contact normals of disc i (or it stands on
// the bottom): written here independently of the generator's own test.
bool is_held(const std::vector<Disc>& discs, std::size_t i) {
  const Disc& d = discs[i];
  const double tolerance = 1e-9 * d.radius;
  if (d.centre.y - d.radius <= tolerance) return true;
  std::vector<Vec2> normals;
  if (d.centre.x - d.radius <= tolerance) normals.push_back({1.0, 0.0});
  if (kWidth - d.centre.x - d.radius <= tolerance) normals.push_back({-1.0, 0.0});
  for (std::size_t j = 0; j < discs.size(); ++j) {
    const Vec2 gap = d.centre - discs[j].centre;
    if (j != i && std::abs(length(gap) - d.radius - discs[j].radius) <= tolerance) normals.push_back((1.0 / length(gap)) * gap);
  }
  for (std::size_t a = 0; a < normals.size(); ++a) {
    for (std::size_t b = a + 1; b < normals.size(); ++b) {
      const double det = normals[a].x * normals[b].y - normals[a].y * normals[b].x;
      if (std::abs(det) < 1e-12) continue;
      const double ca = -normals[b].x / det, cb = normals[a].x / det;  // (0, 1) = ca n_a + cb n_b
      if (ca >= -1e-12 && cb >= -1e-12) return true;
    }
  }
  return false;
}

// Deposited discs: none overlaps another (1e-12 of a radius), none leaves the box, every one is
// held against gravity by what it touches, the radii stay in their range; the same seed gives the
// same packing bit for bit and another seed another.
TEST(Packing, DepositedDiscsTouchWithoutOverlapAndAreHeld) {
  const auto discs = deposit_discs(400, kWidth, kRadius, 0.25, 11);
  ASSERT_EQ(discs.size(), 400u);
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const Disc& d = discs[i];
    EXPECT_GE(d.radius, 0.75 * kRadius);
    EXPECT_LE(d.radius, 1.25 * kRadius);
    EXPECT_GE(d.centre.x - d.radius, -1e-12 * kRadius);
    EXPECT_LE(d.centre.x + d.radius, kWidth + 1e-12 * kRadius);
    EXPECT_GE(d.centre.y - d.radius, -1e-12 * kRadius);
    for (std::size_t j = i + 1; j < discs.size(); ++j) {
      EXPECT_GE(length(d.centre - discs[j].centre) - d.radius - discs[j].radius, -1e-12 * kRadius) << i << " " << j;
    }
    EXPECT_TRUE(is_held(discs, i)) << "disc " << i;
  }
  const auto again = deposit_discs(400, kWidth, kRadius, 0.25, 11), other = deposit_discs(400, kWidth, kRadius, 0.25, 12);
  EXPECT_EQ(again.back().centre.x, discs.back().centre.x);
  EXPECT_EQ(again.back().centre.y, discs.back().centre.y);
  EXPECT_NE(other.back().centre.x, discs.back().centre.x);
  EXPECT_THROW(deposit_discs(3, 0.04, kRadius, 0.1, 1), std::invalid_argument);  // a disc wider than the box
}

// A lattice on a deposited packing: built (loose grains taken out and listed), it balances every
// node to round-off under the load on its top grains, and globally its bottom carries exactly the
// load (the walls are frictionless: 1e-9 of it).
TEST(Packing, LatticeOnADepositedPackingBalancesItsLoad) {
  const auto discs = deposit_discs(256, kWidth, kRadius, 0.2, 5);
  std::vector<std::size_t> removed;
  LatticeSettings settings;
  LatticeModel m = LatticeModel::from_packing(discs, kWidth, settings, removed);
  EXPECT_EQ(m.grains().size() + removed.size(), discs.size());
  const StageReport r = m.load(4.5);
  EXPECT_LT(r.equilibrium_residual, 1e-12);
  double load = 0.0, bottom = 0.0;
  for (const auto& c : m.contacts()) {
    if (c.boundary == Boundary::top) load += 4.5;
    if (c.boundary == Boundary::bottom) bottom += c.normal_force;
  }
  EXPECT_GT(load, 0.0);
  EXPECT_NEAR(bottom, load, 1e-9 * load);
}

// A grain the lattice cannot hold is taken out and listed: a disc standing on the bottom alone, its
// only contact, would spin about it. Here two discs side by side on the bottom (the first against
// the left wall), a third in their pocket, a fourth alone mid-box and a fifth against the right
// wall: the fourth goes, the rest is built and balances its load.
TEST(Packing, LooseGrainIsTakenOut) {
  const double r = kRadius, width = 10 * r;
  const std::vector<Disc> discs = {{{r, r}, r}, {{3 * r, r}, r}, {{5.5 * r, r}, r}, {{9 * r, r}, r}, {{2 * r, r + std::sqrt(3.0) * r}, r}};
  std::vector<std::size_t> removed;
  LatticeModel m = LatticeModel::from_packing(discs, width, LatticeSettings{}, removed);
  EXPECT_EQ(removed, (std::vector<std::size_t>{2}));
  EXPECT_EQ(m.grains().size(), 4u);
  EXPECT_LT(m.load(4.5).equilibrium_residual, 1e-12);
}

}  // namespace
