#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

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

// A packing whose discs overlap (as a DEM bed's do): two discs pressed into the bottom and into each
// other, the first against the left wall, a third pressed into their pocket. Each pair's contact node
// lies in the middle of its overlap (grain a's centre plus r - delta / 2 along the normal), a
// bottom's on the bottom's face; the lattice balances the load on the top disc and the bottom
// carries all of it. An overlap of a fifth of a radius is no packing and is refused.
TEST(Packing, OverlappingDiscsTouchAtTheOverlapsMiddle) {
  const double r = kRadius, delta = 0.01 * r, sink = 0.004 * r, width = 10 * r;
  const Vec2 a{r, r - sink}, b{a.x + 2 * r - delta, r - sink};
  const double half = 0.5 * (b.x - a.x), reach = 2 * r - delta;
  const Vec2 c{a.x + half, a.y + std::sqrt(reach * reach - half * half)};
  const std::vector<Disc> discs = {{a, r}, {b, r}, {c, r}};
  LatticeModel m = LatticeModel::from_discs(discs, width, LatticeSettings{});
  int pairs = 0, bottoms = 0;
  for (const auto& contact : m.contacts()) {
    const Vec2 node = m.truss().position(contact.node);
    if (contact.boundary == Boundary::none) {
      const Vec2 expected = discs[contact.grain_a].centre + (r - 0.5 * delta) * contact.normal;
      EXPECT_NEAR(node.x, expected.x, 1e-12 * r);
      EXPECT_NEAR(node.y, expected.y, 1e-12 * r);
      ++pairs;
    }
    if (contact.boundary == Boundary::bottom) {
      EXPECT_NEAR(node.y, 0.0, 1e-12 * r);
      ++bottoms;
    }
  }
  EXPECT_EQ(pairs, 3);
  EXPECT_EQ(bottoms, 2);
  const StageReport loaded = m.load(4.5);
  EXPECT_LT(loaded.equilibrium_residual, 1e-12);
  double bottom = 0.0;
  for (const auto& contact : m.contacts()) bottom += contact.boundary == Boundary::bottom ? contact.normal_force : 0.0;
  EXPECT_NEAR(bottom, 4.5, 1e-9 * 4.5);
  const std::vector<Disc> crushed = {{a, r}, {{a.x + 1.8 * r, a.y}, r}};
  EXPECT_THROW(LatticeModel::from_discs(crushed, width, LatticeSettings{}), std::invalid_argument);
}

// A bed settled by the DEM engine (frictionless spheres of quartz in one plane): every sphere inside
// its box, the bed at rest, and in equilibrium by a closed form: with frictionless walls the bottom
// carries the whole weight (times the compaction), and each bottom contact's force is Hertz's
// 4/3 E* sqrt(R) delta^1.5 of its overlap (E* = E / (2 (1 - nu^2)) for quartz on quartz), so the
// bottom overlaps' Hertz forces add up to N m g times the compaction (to 0.5 %, for the bed's
// leftover motion; 0.08 % and 0.008 % here). The same seed gives the same bed, another seed another;
// a bed given too little time to come to rest is refused.
TEST(Packing, SettledBedIsAtRestInItsBoxAndCarriesItsWeightOnTheBottom) {
  const double width = 8 * 2 * kRadius;
  for (const double compaction : {1.0, 30.0}) {
    SCOPED_TRACE(compaction);
    SettleSettings settings;
    settings.compaction = compaction;
    const SettledBed bed = settle_discs(64, width, kRadius, 0.2, 3, settings);
    ASSERT_EQ(bed.discs.size(), 64u);
    EXPECT_LT(bed.kinetic_energy_ratio, 1e-6);
    EXPECT_GT(bed.max_overlap_ratio, 0.0);
    EXPECT_LT(bed.max_overlap_ratio, 0.05);
    const double e_star = settings.youngs_modulus / (2.0 * (1.0 - settings.poisson_ratio * settings.poisson_ratio));
    double weight = 0.0, carried = 0.0;
    for (const Disc& d : bed.discs) {
      EXPECT_GT(d.centre.x - d.radius, -0.05 * d.radius);
      EXPECT_LT(d.centre.x + d.radius, width + 0.05 * d.radius);
      weight += settings.density * 4.0 / 3.0 * std::numbers::pi * std::pow(d.radius, 3) * 9.81 * compaction;
      const double overlap = d.radius - d.centre.y;
      if (overlap > 0.0) carried += 4.0 / 3.0 * e_star * std::sqrt(d.radius) * std::pow(overlap, 1.5);
    }
    EXPECT_NEAR(carried, weight, 0.005 * weight);
  }
  const SettledBed once = settle_discs(32, width, kRadius, 0.2, 4, SettleSettings{}), again = settle_discs(32, width, kRadius, 0.2, 4, SettleSettings{}),
                   other = settle_discs(32, width, kRadius, 0.2, 5, SettleSettings{});
  EXPECT_EQ(once.discs.back().centre.x, again.discs.back().centre.x);
  EXPECT_EQ(once.discs.back().centre.y, again.discs.back().centre.y);
  EXPECT_NE(once.discs.back().centre.x, other.discs.back().centre.x);
  // Given a hundredth of a second to settle after landing, the bed is still moving: refused.
  SettleSettings hurried;
  hurried.phase_duration = 0.01;
  EXPECT_THROW(settle_discs(32, width, kRadius, 0.2, 4, hurried), std::runtime_error);
}

}  // namespace

namespace {

using namespace ptdoe::lattice;

// A disc resting in the pocket of two discs side by side on the bottom, the left one against the
// left wall, the right one clear of the right wall: the upper disc's load wedges them apart, so
// the seed's lattice, held at the bottom contacts, pulls their side contact. Opened, the right
// disc keeps only its bottom contact and the upper disc's: a two-force body, its force along the
// line between those points, 15 degrees from the vertical; by the upper disc's symmetry the left
// disc's force mirrors it and its wall carries nothing. So both upper contacts carry N = P / 2
// along their 30-degree normals and S = (P / 2) tan 15 degrees across them, and both bottom contacts
// P / 2 up and (P / 2) tan 15 degrees outward. To round-off of the load (1e-9).
TEST(OpeningContacts, AWedgedPairPartsIntoTwoForceBodies) {
  const double r = kRadius, width = 4.2 * r, load = 4.5;
  const std::vector<Disc> discs = {{{r, r}, r}, {{3 * r, r}, r}, {{2 * r, r + std::sqrt(3.0) * r}, r}};
  const auto side_contact = [](const LatticeModel& m) {
    for (const auto& c : m.contacts()) {
      if (c.boundary == Boundary::none && c.grain_a == 0 && c.grain_b == 1) return c;
    }
    throw std::logic_error("no side contact");
  };
  LatticeSettings kept;
  kept.contacts_open = false;
  kept.update_areas = false;
  LatticeModel closed = LatticeModel::from_discs(discs, width, kept);
  closed.load(load);
  ASSERT_LT(side_contact(closed).normal_force, -0.1 * load);  // the seed's lattice pulls it

  LatticeSettings opening = kept;
  opening.contacts_open = true;
  LatticeModel m = LatticeModel::from_discs(discs, width, opening);
  const StageReport report = m.load(load);
  EXPECT_EQ(report.contact_changes, 1);
  EXPECT_EQ(report.open_contacts, 1);
  EXPECT_EQ(report.tensile_contacts, 0);
  EXPECT_LT(report.equilibrium_residual, 1e-12);
  const Contact side = side_contact(m);
  EXPECT_TRUE(side.open);
  EXPECT_EQ(side.normal_force, 0.0);
  EXPECT_GT(side.gap, 0.0);  // the discs part
  const double tan15 = std::tan(std::numbers::pi / 12.0);
  int upper = 0, bottoms = 0;
  for (const auto& c : m.contacts()) {
    if (c.boundary == Boundary::none && c.grain_b == 2) ++upper;
    if (c.boundary == Boundary::bottom) ++bottoms;
    if ((c.boundary == Boundary::none && c.grain_b == 2) || c.boundary == Boundary::bottom) {
      EXPECT_NEAR(c.normal_force, load / 2, 1e-9 * load);
      EXPECT_NEAR(std::abs(c.shear_force), load / 2 * tan15, 1e-9 * load);
    }
    if (c.boundary == Boundary::left_wall) {
      EXPECT_NEAR(c.normal_force, 0.0, 1e-9 * load);
    }
  }
  EXPECT_EQ(upper, 2);
  EXPECT_EQ(bottoms, 2);
}

// The same pocket with both lower discs clear of the walls: parted, the three discs would be a
// four-bar linkage (two discs pivoting on their bottom contacts, the upper one coupling them), free
// to move. The contact stays closed, in tension, flagged, and every node still balances.
TEST(OpeningContacts, AContactWhoseOpeningWouldFreeAGrainStaysClosed) {
  const double r = kRadius, load = 4.5;
  const std::vector<Disc> discs = {{{2 * r, r}, r}, {{4 * r, r}, r}, {{3 * r, r + std::sqrt(3.0) * r}, r}};
  LatticeModel m = LatticeModel::from_discs(discs, 8 * r, LatticeSettings{});
  const StageReport report = m.load(load);
  EXPECT_EQ(report.open_contacts, 0);
  EXPECT_EQ(report.tensile_contacts, 1);
  EXPECT_LT(report.equilibrium_residual, 1e-12);
  int held = 0;
  for (const auto& c : m.contacts()) held += c.held_in_tension;
  EXPECT_EQ(held, 1);
}

// Two grains side by side between the walls, loaded; the walls then move right by the shear times
// the grains' height. The right wall leaves its grain: its contact opens (nothing pulls, a gap as
// wide as the wall's lead on the grain); moved back, the contact closes at the next stage's start
// and, the areas held and no contact sliding (mu 10), every bar's force is again what the load
// alone gave (1e-9 of the load: the forces are the same linear function of the same displacements).
TEST(OpeningContacts, AWallContactOpensAndClosesAgainReversibly) {
  LatticeSettings s;
  s.update_areas = false;
  s.material.friction = 10.0;
  LatticeModel m = LatticeModel::regular_array(2, 1, kRadius, s);
  const StageReport loaded = m.load(4.5);
  EXPECT_EQ(loaded.open_contacts, 0);
  std::vector<double> after_load;
  for (const auto& bar : m.truss().bars()) after_load.push_back(bar.force);
  const auto right_wall = [&] {
    for (const auto& c : m.contacts()) {
      if (c.boundary == Boundary::right_wall) return c;
    }
    throw std::logic_error("no right wall contact");
  };
  ASSERT_GT(right_wall().normal_force, 0.0);

  const StageReport out = m.shear(0.02);
  EXPECT_EQ(out.contact_changes, 1);
  EXPECT_EQ(out.tensile_contacts, 0);
  EXPECT_LT(out.equilibrium_residual, 1e-12);
  EXPECT_TRUE(right_wall().open);
  EXPECT_EQ(right_wall().normal_force, 0.0);
  EXPECT_GT(right_wall().gap, 0.0);
  EXPECT_LT(right_wall().gap, 0.02 * kRadius);  // no more than the wall moved

  const StageReport back = m.shear(-0.02);
  EXPECT_EQ(back.contact_changes, 1);
  EXPECT_EQ(back.open_contacts, 0);
  EXPECT_LT(back.equilibrium_residual, 1e-12);
  EXPECT_FALSE(right_wall().open);
  ASSERT_EQ(m.truss().bars().size(), after_load.size());
  for (std::size_t b = 0; b < after_load.size(); ++b) EXPECT_NEAR(m.truss().bars()[b].force, after_load[b], 1e-9 * 4.5) << "bar " << b;
}

}  // namespace
