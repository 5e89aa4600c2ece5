// Cost against size of the lattice engine: regular arrays from seed 001's 8 x 8 upward, the time
// to build, to factorise the free stiffness (sparse LDL^T), to solve one right-hand side (what a
// redistribution pass costs) and an elastic shear stage; against a dense LDL^T of the same matrix
// where it fits. Prints a table and the scaling exponents (least squares of log time on log nodes).
//
//   lattice_bench [LARGEST_SIDE] [DENSE_LIMIT_DOFS]     (defaults 560, about a million nodes, and 4000)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <Eigen/Dense>

#include "ptdoe/lattice/lattice_model.hpp"

using namespace ptdoe::lattice;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The dense LDL^T of the free stiffness (assembled here from the bars, as the truss does).
double dense_factorise_seconds(const Truss& truss) {
  std::vector<long> index(2 * truss.nodes(), -1);
  long free = 0;
  for (std::size_t n = 0; n < truss.nodes(); ++n) {
    for (int d = 0; d < 2; ++d) {
      if (!truss.prescribed(n, d)) index[2 * n + static_cast<std::size_t>(d)] = free++;
    }
  }
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(free, free);
  for (std::size_t b = 0; b < truss.bars().size(); ++b) {
    const Vec2 e = truss.direction(b);
    const double s = truss.axial_stiffness(b), ee[2] = {e.x, e.y};
    const std::size_t dofs[4] = {2 * truss.bars()[b].first, 2 * truss.bars()[b].first + 1, 2 * truss.bars()[b].second,
                                 2 * truss.bars()[b].second + 1};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (index[dofs[r]] >= 0 && index[dofs[c]] >= 0) k(index[dofs[r]], index[dofs[c]]) += s * ee[r % 2] * ee[c % 2] * ((r < 2) == (c < 2) ? 1 : -1);
      }
    }
  }
  const auto t = std::chrono::steady_clock::now();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(k);
  const double elapsed = seconds_since(t);
  if (ldlt.info() != Eigen::Success) std::printf("dense LDLT failed\n");
  return elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  const int largest = argc > 1 ? std::atoi(argv[1]) : 560;
  const long dense_limit = argc > 2 ? std::atol(argv[2]) : 4000;
  LatticeSettings settings;
  std::printf("%6s %9s %9s %9s %11s %11s %11s %11s %11s\n", "side", "nodes", "free_dofs", "build_s", "factorise_s", "solve_s", "stage_s",
              "dense_fac_s", "pivot_ratio");
  std::vector<double> log_nodes, log_factorise, log_solve;
  std::vector<int> sides;
  for (int side = 8; side < largest; side = side < 64 ? side * 2 : static_cast<int>(side * 1.5)) sides.push_back(side);
  sides.push_back(largest);
  for (const int side : sides) {
    auto t = std::chrono::steady_clock::now();
    LatticeModel m = LatticeModel::regular_array(side, side, 0.0254, settings);  // factorises once
    const double build = seconds_since(t);
    t = std::chrono::steady_clock::now();
    m.load(4.5);  // one solve, the area update and a factorisation
    const double load_stage = seconds_since(t);
    t = std::chrono::steady_clock::now();
    const StageReport r = m.shear(0.0005);  // elastic at this strain: one solve and a factorisation, no redistribution
    const double stage = seconds_since(t);
    // A solve alone: what one redistribution pass costs (plus the contact evaluation).
    Truss& truss = const_cast<Truss&>(m.truss());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * truss.nodes()));
    t = std::chrono::steady_clock::now();
    int solves = 0;
    while (seconds_since(t) < 0.2 || solves < 3) {
      (void)truss.solve(zero, zero);
      ++solves;
    }
    const double solve = seconds_since(t) / solves;
    t = std::chrono::steady_clock::now();
    truss.factorise();
    const double factorise = seconds_since(t);
    const double dense = static_cast<long>(truss.free_dofs()) <= dense_limit ? dense_factorise_seconds(truss) : NAN;
    std::printf("%6d %9zu %9zu %9.3g %11.3g %11.3g %11.3g %11.3g %11.3g\n", side, truss.nodes(), truss.free_dofs(), build, factorise, solve,
                stage, dense, r.pivot_ratio);
    std::fflush(stdout);
    (void)load_stage;
    if (truss.nodes() >= 10000) {
      log_nodes.push_back(std::log(static_cast<double>(truss.nodes())));
      log_factorise.push_back(std::log(factorise));
      log_solve.push_back(std::log(solve));
    }
  }
  auto slope = [&](const std::vector<double>& y) {
    const double n = static_cast<double>(y.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < y.size(); ++i) sx += log_nodes[i], sy += y[i], sxx += log_nodes[i] * log_nodes[i], sxy += log_nodes[i] * y[i];
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  if (log_nodes.size() >= 2) {
    std::printf("scaling exponent (10^4 nodes and up): factorise %.2f, solve %.2f\n", slope(log_factorise), slope(log_solve));
  }
  return 0;
}
