#include <gtest/gtest.h>

#include <cmath>

#include "ptdoe/lattice/truss.hpp"

namespace {

using ptdoe::lattice::Mechanism;
using ptdoe::lattice::Truss;
using ptdoe::lattice::Vec2;

constexpr double kE = 200e9, kA = 1e-4;

Eigen::VectorXd zeros(const Truss& t) { return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * t.nodes())); }

// A 2 m bar along x, its first end fixed, its second held across the bar where asked.
Truss bar_along_x(bool held_across) {
  Truss t;
  t.add_node({0.0, 0.0});
  t.add_node({2.0, 0.0});
  t.add_bar(0, 1, kE, kA);
  t.prescribe(0, 0);
  t.prescribe(0, 1);
  if (held_across) t.prescribe(1, 1);
  return t;
}

// One bar along x, fixed at one end, pulled at the other: u = F L / (E A), the force F (exact but
// for round-off: 1e-12 relative).
TEST(Truss, SingleBarStretchesByFLOverEA) {
  Truss t = bar_along_x(true);
  t.factorise();
  Eigen::VectorXd loads = zeros(t);
  loads(2) = 1000.0;
  const Eigen::VectorXd du = t.solve(loads, zeros(t));
  EXPECT_NEAR(du(2), 1000.0 * 2.0 / (kE * kA), 1e-12 * du(2));
  t.add_elastic_forces(du);
  EXPECT_NEAR(t.bars()[0].force, 1000.0, 1e-9);
}

// Without its end held across the bar the same truss is a mechanism: named, not a NaN.
TEST(Truss, MechanismIsNamed) {
  Truss t = bar_along_x(false);
  try {
    t.factorise();
    FAIL() << "a bar free to swing must be refused";
  } catch (const Mechanism& m) {
    EXPECT_EQ(m.node(), 1u);
    EXPECT_NE(std::string(m.what()).find("node 1 can move along y"), std::string::npos) << m.what();
  }
}

// Two bars from fixed supports at (+-b, 0) to a node at (0, -h) carrying P downward: each bar in
// tension P / (2 sin theta) and the node's drop P L / (2 E A sin^2 theta), sin theta = h / L.
TEST(Truss, TwoBarTrussMatchesItsClosedForm) {
  const double b = 3.0, h = 4.0, length = 5.0, load = 12e3, sin_theta = h / length;
  Truss t;
  t.add_node({-b, 0.0});
  t.add_node({b, 0.0});
  t.add_node({0.0, -h});
  t.add_bar(0, 2, kE, kA);
  t.add_bar(1, 2, kE, kA);
  for (int n = 0; n < 2; ++n) {
    t.prescribe(static_cast<std::size_t>(n), 0);
    t.prescribe(static_cast<std::size_t>(n), 1);
  }
  t.factorise();
  Eigen::VectorXd loads = zeros(t);
  loads(5) = -load;
  const Eigen::VectorXd du = t.solve(loads, zeros(t));
  EXPECT_NEAR(du(4), 0.0, 1e-18);
  EXPECT_NEAR(du(5), -load * length / (2.0 * kE * kA * sin_theta * sin_theta), 1e-12 * std::abs(du(5)));
  t.add_elastic_forces(du);
  for (int bar = 0; bar < 2; ++bar) EXPECT_NEAR(t.bars()[static_cast<std::size_t>(bar)].force, load / (2.0 * sin_theta), 1e-8);
  // Equilibrium of every free node to round-off: the bars' forces balance the load.
  const Eigen::VectorXd residual = loads + t.bar_forces_on_nodes();
  EXPECT_LT(std::abs(residual(4)) + std::abs(residual(5)), 1e-9 * load);
}

// A braced square whose nodes are all moved by a small rigid rotation and translation strains no
// bar (to first order the rotation field is orthogonal to every bar).
TEST(Truss, RigidBodyMotionGivesNoForce) {
  Truss t;
  const Vec2 corners[4] = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  for (const Vec2 c : corners) t.add_node(c);
  for (auto [i, j] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{2, 3}, std::pair{3, 0}, std::pair{0, 2}, std::pair{1, 3}}) {
    t.add_bar(static_cast<std::size_t>(i), static_cast<std::size_t>(j), kE, kA);
  }
  for (std::size_t n = 0; n < 4; ++n) {
    t.prescribe(n, 0);
    t.prescribe(n, 1);
  }
  t.factorise();
  const double omega = 1e-6, tx = 3e-5, ty = -2e-5;
  Eigen::VectorXd motion = zeros(t);
  for (std::size_t n = 0; n < 4; ++n) {
    motion(static_cast<Eigen::Index>(2 * n)) = tx - omega * corners[n].y;
    motion(static_cast<Eigen::Index>(2 * n + 1)) = ty + omega * corners[n].x;
  }
  const Eigen::VectorXd du = t.solve(zeros(t), motion);
  t.add_elastic_forces(du);
  for (const auto& bar : t.bars()) EXPECT_NEAR(bar.force, 0.0, 1e-9 * kE * kA * omega);
}

// Maxwell-Betti: the displacement at A under a unit load at B equals the one at B under a unit load
// at A, which holds exactly when the assembled stiffness is symmetric (round-off: 1e-12).
TEST(Truss, StiffnessIsSymmetric) {
  Truss t;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) t.add_node({1.0 * i + 0.1 * j, 0.8 * j});
  }
  auto id = [](int i, int j) { return static_cast<std::size_t>(3 * j + i); };
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      if (i < 2) t.add_bar(id(i, j), id(i + 1, j), kE, kA * (1.0 + 0.1 * i));
      if (j < 2) t.add_bar(id(i, j), id(i, j + 1), kE, kA * (1.3 - 0.2 * j));
      if (i < 2 && j < 2) t.add_bar(id(i, j), id(i + 1, j + 1), kE, 0.4 * kA);
      if (i > 0 && j < 2) t.add_bar(id(i, j), id(i - 1, j + 1), kE, 0.7 * kA);
    }
  }
  for (int i = 0; i < 3; ++i) {
    t.prescribe(id(i, 0), 0);
    t.prescribe(id(i, 0), 1);
  }
  t.factorise();
  const Eigen::Index a = 2 * static_cast<Eigen::Index>(id(2, 2)), b = 2 * static_cast<Eigen::Index>(id(0, 1)) + 1;
  Eigen::VectorXd at_a = zeros(t), at_b = zeros(t);
  at_a(a) = 1.0;
  at_b(b) = 1.0;
  const double ab = t.solve(at_b, zeros(t))(a), ba = t.solve(at_a, zeros(t))(b);
  EXPECT_NEAR(ab, ba, 1e-12 * std::abs(ab));
  EXPECT_GT(t.pivot_ratio(), 1.0);
}

// The condition estimate against the dense eigenvalues of the same free stiffness (assembled here
// from unit loads: column j of K^-1 is the displacement under a unit load on unknown j): within 1 %
// after the default iterations (power iterations converge with the eigenvalue gaps, ample here).
TEST(Truss, ConditionEstimateMatchesTheEigenvalues) {
  Truss t;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) t.add_node({1.0 * i, 1.0 * j});
  }
  auto id = [](int i, int j) { return static_cast<std::size_t>(4 * j + i); };
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      if (i < 3) t.add_bar(id(i, j), id(i + 1, j), kE, kA);
      if (j < 3) t.add_bar(id(i, j), id(i, j + 1), kE, kA);
      if (i < 3 && j < 3) t.add_bar(id(i, j), id(i + 1, j + 1), kE, 0.05 * kA);
    }
  }
  for (int i = 0; i < 4; ++i) {
    t.prescribe(id(i, 0), 0);
    t.prescribe(id(i, 0), 1);
  }
  t.factorise();
  std::vector<Eigen::Index> free;
  for (std::size_t n = 0; n < t.nodes(); ++n) {
    for (int d = 0; d < 2; ++d) {
      if (!t.prescribed(n, d)) free.push_back(static_cast<Eigen::Index>(2 * n + static_cast<std::size_t>(d)));
    }
  }
  Eigen::MatrixXd flexibility(free.size(), free.size());
  for (std::size_t c = 0; c < free.size(); ++c) {
    Eigen::VectorXd load = zeros(t);
    load(free[c]) = 1.0;
    const Eigen::VectorXd du = t.solve(load, zeros(t));
    for (std::size_t r = 0; r < free.size(); ++r) flexibility(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = du(free[r]);
  }
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (flexibility + flexibility.transpose())).eigenvalues();
  const double exact = eig.maxCoeff() / eig.minCoeff();
  EXPECT_NEAR(t.condition_estimate(), exact, 0.01 * exact);
  EXPECT_GT(exact, 10.0 * t.pivot_ratio());  // the pivots miss most of it on this lattice
}

// A regular grid of square cells, each braced by both diagonals, every node held in x (uniaxial
// strain) and the top pressed down by epsilon H: the state is uniform (every node's diagonals come
// in pairs whose vertical pulls cancel), the vertical bars strain by epsilon and the diagonals by
// epsilon / 2, so the bottom carries ((nx + 1) A_v + nx A_d / sqrt 2) E epsilon. (With one
// diagonal a cell the edge columns' nodes are unbalanced and carry less: the test saw 0.6 % less.)
TEST(Truss, RegularLatticeUnderUniaxialStrainHasItsEffectiveModulus) {
  const int nx = 6, ny = 5;
  const double a = 0.01, av = 2e-5, ad = 7e-6, epsilon = 1e-4;
  Truss t;
  auto id = [&](int i, int j) { return static_cast<std::size_t>((nx + 1) * j + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) t.add_node({a * i, a * j});
  }
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      if (i < nx) t.add_bar(id(i, j), id(i + 1, j), kE, av);
      if (j < ny) t.add_bar(id(i, j), id(i, j + 1), kE, av);
      if (i < nx && j < ny) t.add_bar(id(i, j), id(i + 1, j + 1), kE, ad);
      if (i > 0 && j < ny) t.add_bar(id(i, j), id(i - 1, j + 1), kE, ad);
    }
  }
  Eigen::VectorXd motion = zeros(t);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      t.prescribe(id(i, j), 0);
      if (j == 0 || j == ny) t.prescribe(id(i, j), 1);
      if (j == ny) motion(static_cast<Eigen::Index>(2 * id(i, j) + 1)) = -epsilon * a * ny;
    }
  }
  t.factorise();
  const Eigen::VectorXd du = t.solve(zeros(t), motion);
  t.add_elastic_forces(du);
  const Eigen::VectorXd on_nodes = t.bar_forces_on_nodes();
  double reaction = 0.0;
  for (int i = 0; i <= nx; ++i) reaction += on_nodes(static_cast<Eigen::Index>(2 * id(i, 0) + 1));
  const double expected = -((nx + 1) * av + nx * ad / std::sqrt(2.0)) * kE * epsilon;
  EXPECT_NEAR(reaction, expected, 1e-9 * std::abs(expected));
}

}  // namespace
