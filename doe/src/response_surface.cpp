#include "ptdoe/doe/response_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace ptdoe::doe {

std::vector<std::vector<double>> face_centred_design(int factors) {
  if (factors < 1 || factors > 10) throw std::invalid_argument("a central composite design needs 1 to 10 factors");
  const auto k = static_cast<std::size_t>(factors);
  std::vector<std::vector<double>> points;
  for (unsigned corner = 0; corner < (1u << k); ++corner) {
    std::vector<double> p(k);
    for (std::size_t i = 0; i < k; ++i) p[i] = (corner >> i) & 1u ? 1.0 : -1.0;
    points.push_back(p);
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (const double side : {-1.0, 1.0}) {
      std::vector<double> p(k, 0.0);
      p[i] = side;
      points.push_back(p);
    }
  }
  points.emplace_back(k, 0.0);
  return points;
}

std::vector<double> design_point(const std::vector<double>& coded, const std::vector<double>& low, const std::vector<double>& high) {
  std::vector<double> x(coded.size());
  for (std::size_t i = 0; i < coded.size(); ++i) {
    // The ends exactly (no rounding from the midpoint formula), so that a corner is the bound itself.
    x[i] = coded[i] <= -1.0 ? low[i] : coded[i] >= 1.0 ? high[i] : 0.5 * (low[i] + high[i]) + 0.5 * coded[i] * (high[i] - low[i]);
  }
  return x;
}

namespace {

std::vector<stats::Term> quadratic_terms(int k) {
  std::vector<stats::Term> terms;
  auto name = [](int i) { return fmt::format("x{}", i + 1); };
  for (int i = 0; i < k; ++i) terms.push_back({{i}, name(i)});
  for (int i = 0; i < k; ++i) terms.push_back({{i, i}, name(i) + "*" + name(i)});
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) terms.push_back({{i, j}, name(i) + "*" + name(j)});
  }
  return terms;
}

}  // namespace

QuadraticSurface::QuadraticSurface(const std::vector<std::vector<double>>& points, const std::vector<double>& values) {
  if (points.empty() || points.size() != values.size()) throw std::invalid_argument("a surface needs one value per point");
  const auto n = static_cast<Eigen::Index>(points.size());
  const auto k = static_cast<Eigen::Index>(points.front().size());
  Eigen::MatrixXd x(n, k);
  Eigen::VectorXd y(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < k; ++c) x(r, c) = points[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    y(r) = values[static_cast<std::size_t>(r)];
  }
  fit_ = stats::regression_anova(x, y, quadratic_terms(static_cast<int>(k)), true);
}

namespace {

struct Evaluation {
  Eigen::VectorXd residual;  // scaled
  double cost = 0.0;
};

Evaluation evaluate(const std::vector<QuadraticSurface>& surfaces, const std::vector<double>& targets, const std::vector<double>& scales,
                    const std::vector<double>& x) {
  Evaluation e;
  e.residual.resize(static_cast<Eigen::Index>(surfaces.size()));
  for (std::size_t r = 0; r < surfaces.size(); ++r) e.residual(static_cast<Eigen::Index>(r)) = (surfaces[r](x) - targets[r]) / scales[r];
  e.cost = e.residual.squaredNorm();
  return e;
}

// d f_r / d x_i by central differences (the surfaces are quadratics: exact but for round-off),
// one-sided where x sits at a bound.
Eigen::MatrixXd jacobian_of(const std::vector<QuadraticSurface>& surfaces, const std::vector<double>& x, const std::vector<double>& low,
                            const std::vector<double>& high) {
  Eigen::MatrixXd j(static_cast<Eigen::Index>(surfaces.size()), static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-5 * (high[i] - low[i]);
    std::vector<double> up = x, down = x;
    up[i] = std::min(high[i], x[i] + h);
    down[i] = std::max(low[i], x[i] - h);
    for (std::size_t r = 0; r < surfaces.size(); ++r) j(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = (surfaces[r](up) - surfaces[r](down)) / (up[i] - down[i]);
  }
  return j;
}

}  // namespace

TargetSolution solve_targets(const std::vector<QuadraticSurface>& surfaces, const std::vector<double>& targets,
                             const std::vector<double>& scales, const std::vector<double>& low, const std::vector<double>& high) {
  const std::size_t k = low.size();
  if (surfaces.size() != targets.size() || targets.size() != scales.size() || high.size() != k || surfaces.size() < k) {
    throw std::invalid_argument("solve_targets: as many targets and scales as surfaces, at least as many surfaces as parameters");
  }
  auto project = [&](std::vector<double>& x) {
    for (std::size_t i = 0; i < k; ++i) x[i] = std::clamp(x[i], low[i], high[i]);
  };
  std::vector<double> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const auto& start : face_centred_design(static_cast<int>(k))) {
    std::vector<double> x = design_point(start, low, high);
    Evaluation e = evaluate(surfaces, targets, scales, x);
    double lambda = 1e-3;
    bool settled = false;  // a step that moved less than 1e-13 of the box, or none that helps
    for (int iteration = 0; iteration < 200 && e.cost > 0.0 && !settled; ++iteration) {
      const Eigen::MatrixXd j = jacobian_of(surfaces, x, low, high);
      Eigen::MatrixXd scaled = j;
      for (Eigen::Index r = 0; r < scaled.rows(); ++r) scaled.row(r) /= scales[static_cast<std::size_t>(r)];
      const Eigen::MatrixXd normal = scaled.transpose() * scaled;
      const Eigen::VectorXd gradient = scaled.transpose() * e.residual;
      bool accepted = false;
      for (int tries = 0; tries < 30 && !accepted; ++tries) {
        Eigen::MatrixXd damped = normal;
        for (Eigen::Index i = 0; i < damped.rows(); ++i) damped(i, i) += lambda * std::max(normal(i, i), 1e-30);
        const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
        std::vector<double> next = x;
        for (std::size_t i = 0; i < k; ++i) next[i] += step(static_cast<Eigen::Index>(i));
        project(next);
        const Evaluation f = evaluate(surfaces, targets, scales, next);
        if (f.cost < e.cost) {
          double moved = 0.0;
          for (std::size_t i = 0; i < k; ++i) moved = std::max(moved, std::abs(next[i] - x[i]) / (high[i] - low[i]));
          x = next;
          e = f;
          lambda = std::max(lambda * 0.3, 1e-12);
          accepted = true;
          settled = moved < 1e-13;
        } else {
          lambda *= 10.0;
        }
      }
      settled = settled || !accepted;
    }
    if (e.cost < best_cost) {
      best_cost = e.cost;
      best = x;
    }
  }
  TargetSolution solution;
  solution.x = best;
  for (const auto& s : surfaces) solution.predicted.push_back(s(best));
  solution.misfit = std::sqrt(best_cost);
  for (std::size_t i = 0; i < k; ++i) {
    const double edge = 1e-9 * (high[i] - low[i]);
    solution.on_bound = solution.on_bound || best[i] <= low[i] + edge || best[i] >= high[i] - edge;
  }
  solution.jacobian = jacobian_of(surfaces, best, low, high);
  return solution;
}

}  // namespace ptdoe::doe
