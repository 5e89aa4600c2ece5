#include "ptdoe/lattice/truss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace ptdoe::lattice {

double length(Vec2 a) { return std::hypot(a.x, a.y); }

std::size_t Truss::add_node(Vec2 position) {
  position_.push_back(position);
  fixed_.push_back(0);
  fixed_.push_back(0);
  analysed_ = false;
  return position_.size() - 1;
}

std::size_t Truss::add_bar(std::size_t first, std::size_t second, double modulus, double area) {
  if (first >= nodes() || second >= nodes() || first == second) throw std::invalid_argument("a bar joins two distinct nodes of the truss");
  bars_.push_back({first, second, modulus, area});
  analysed_ = false;
  return bars_.size() - 1;
}

void Truss::prescribe(std::size_t node, int dof) {
  fixed_.at(2 * node + static_cast<std::size_t>(dof)) = 1;
  analysed_ = false;
}

void Truss::release(std::size_t node, int dof) {
  fixed_.at(2 * node + static_cast<std::size_t>(dof)) = 0;
  analysed_ = false;
}

void Truss::reattach(std::size_t b, std::size_t from, std::size_t to) {
  Bar& bar = bars_.at(b);
  if (to >= nodes()) throw std::invalid_argument("a bar is reattached to a node of the truss");
  if (bar.first == from) bar.first = to;
  else if (bar.second == from) bar.second = to;
  else throw std::invalid_argument(fmt::format("bar {} does not end at node {}", b, from));
  if (bar.first == bar.second) throw std::invalid_argument("a bar joins two distinct nodes of the truss");
  analysed_ = false;
}

Vec2 Truss::direction(std::size_t b) const {
  const Vec2 d = position_[bars_[b].second] - position_[bars_[b].first];
  return (1.0 / length(d)) * d;
}

double Truss::bar_length(std::size_t b) const { return length(position_[bars_[b].second] - position_[bars_[b].first]); }

void Truss::number_dofs() {
  free_index_.assign(fixed_.size(), 0);
  free_count_ = prescribed_count_ = 0;
  for (std::size_t d = 0; d < fixed_.size(); ++d) {
    free_index_[d] = fixed_[d] ? -1 - static_cast<long>(prescribed_count_++) : static_cast<long>(free_count_++);
  }
}

void Truss::factorise() {
  if (!analysed_) number_dofs();
  // Element stiffness k e e^T in the four degrees of freedom of a bar, split into the free block
  // and its coupling to the prescribed degrees of freedom.
  std::vector<Eigen::Triplet<double>> free_entries, coupling_entries;
  free_entries.reserve(bars_.size() * 16);
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    const Vec2 e = direction(b);
    const double k = axial_stiffness(b);
    const double ee[2] = {e.x, e.y};
    const std::size_t dofs[4] = {2 * bars_[b].first, 2 * bars_[b].first + 1, 2 * bars_[b].second, 2 * bars_[b].second + 1};
    for (int r = 0; r < 4; ++r) {
      const long row = free_index_[dofs[r]];
      if (row < 0) continue;
      for (int c = 0; c < 4; ++c) {
        const double value = k * ee[r % 2] * ee[c % 2] * ((r < 2) == (c < 2) ? 1.0 : -1.0);
        const long column = free_index_[dofs[c]];
        if (column >= 0) free_entries.emplace_back(row, column, value);
        else coupling_entries.emplace_back(row, -1 - column, value);
      }
    }
  }
  const auto n = static_cast<Eigen::Index>(free_count_);
  Eigen::SparseMatrix<double> stiffness(n, n);
  stiffness.setFromTriplets(free_entries.begin(), free_entries.end());
  coupling_.resize(n, static_cast<Eigen::Index>(prescribed_count_));
  coupling_.setFromTriplets(coupling_entries.begin(), coupling_entries.end());
  if (n == 0) {  // everything prescribed: nothing to factorise
    pivot_ratio_ = 1.0;
    analysed_ = true;
    return;
  }
  if (!analysed_) {
    solver_->analyzePattern(stiffness);
    analysed_ = true;
  }
  solver_->factorize(stiffness);
  stiffness_ = std::move(stiffness);
  const Eigen::VectorXd pivots = solver_->vectorD();
  const double largest = n > 0 ? pivots.cwiseAbs().maxCoeff() : 0.0;
  Eigen::Index weakest = 0;
  const double smallest = n > 0 ? pivots.minCoeff(&weakest) : 0.0;
  if (solver_->info() != Eigen::Success || !(smallest > 1e-13 * largest)) {
    // The permuted pivot back to its degree of freedom and node.
    const Eigen::Index free_dof = n > 0 ? solver_->permutationPinv().indices()(weakest) : 0;
    std::size_t dof = 0;
    for (std::size_t d = 0; d < free_index_.size(); ++d) {
      if (free_index_[d] == free_dof) dof = d;
    }
    throw Mechanism(fmt::format("the truss is a mechanism: node {} can move along {} without straining a bar (pivot {:.3g} of the "
                                "largest {:.3g})",
                                dof / 2, dof % 2 == 0 ? "x" : "y", smallest, largest),
                    dof / 2);
  }
  pivot_ratio_ = largest / smallest;
}

double Truss::condition_estimate(int iterations) const {
  const auto n = static_cast<Eigen::Index>(free_count_);
  if (n == 0) return 1.0;
  // A fixed start with some weight on every unknown (a constant vector could miss a mode).
  Eigen::VectorXd start(n);
  for (Eigen::Index i = 0; i < n; ++i) start(i) = 1.0 + 0.5 * std::sin(1.7 * static_cast<double>(i) + 0.3);
  start.normalize();
  Eigen::VectorXd x = start;
  double largest = 0.0;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd y = stiffness_ * x;
    largest = x.dot(y);
    x = y.normalized();
  }
  x = start;
  double smallest = 0.0;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd y = solver_->solve(x);
    smallest = 1.0 / x.dot(y);
    x = y.normalized();
  }
  return largest / smallest;
}

Eigen::VectorXd Truss::solve(const Eigen::VectorXd& loads, const Eigen::VectorXd& prescribed) const {
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(free_count_)), fixed(static_cast<Eigen::Index>(prescribed_count_));
  for (std::size_t d = 0; d < free_index_.size(); ++d) {
    const long i = free_index_[d];
    if (i >= 0) rhs(i) = loads(static_cast<Eigen::Index>(d));
    else fixed(-1 - i) = prescribed(static_cast<Eigen::Index>(d));
  }
  // Partitioning: K_ff u_f = f_f - K_fp u_p.
  if (prescribed_count_ > 0) rhs -= coupling_ * fixed;
  const Eigen::VectorXd free = free_count_ > 0 ? Eigen::VectorXd(solver_->solve(rhs)) : Eigen::VectorXd();
  Eigen::VectorXd du(static_cast<Eigen::Index>(free_index_.size()));
  for (std::size_t d = 0; d < free_index_.size(); ++d) {
    const long i = free_index_[d];
    du(static_cast<Eigen::Index>(d)) = i >= 0 ? free(i) : fixed(-1 - i);
  }
  return du;
}

void Truss::add_elastic_forces(const Eigen::VectorXd& du) {
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    const Vec2 e = direction(b);
    const std::size_t i = 2 * bars_[b].first, j = 2 * bars_[b].second;
    const double elongation = e.x * (du(static_cast<Eigen::Index>(j)) - du(static_cast<Eigen::Index>(i))) +
                              e.y * (du(static_cast<Eigen::Index>(j + 1)) - du(static_cast<Eigen::Index>(i + 1)));
    bars_[b].force += axial_stiffness(b) * elongation;
  }
}

Eigen::VectorXd Truss::internal_force_loads(const std::vector<double>& internal) const {
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * nodes()));
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    if (internal[b] == 0.0) continue;
    const Vec2 e = direction(b);
    const auto i = static_cast<Eigen::Index>(2 * bars_[b].first), j = static_cast<Eigen::Index>(2 * bars_[b].second);
    loads(i) += internal[b] * e.x;
    loads(i + 1) += internal[b] * e.y;
    loads(j) -= internal[b] * e.x;
    loads(j + 1) -= internal[b] * e.y;
  }
  return loads;
}

Eigen::VectorXd Truss::bar_forces_on_nodes() const {
  Eigen::VectorXd forces = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * nodes()));
  for (std::size_t b = 0; b < bars_.size(); ++b) {
    const Vec2 e = direction(b);
    const auto i = static_cast<Eigen::Index>(2 * bars_[b].first), j = static_cast<Eigen::Index>(2 * bars_[b].second);
    // A bar in tension pulls its first node toward the second, and the second toward the first.
    forces(i) += bars_[b].force * e.x;
    forces(i + 1) += bars_[b].force * e.y;
    forces(j) -= bars_[b].force * e.x;
    forces(j + 1) -= bars_[b].force * e.y;
  }
  return forces;
}

}  // namespace ptdoe::lattice
