#pragma once
// Response surfaces for calibrating several parameters against several targets: the face-centred
// central composite design (the planner's), a full quadratic fitted to each response by the
// statistics module's least squares, and the point of a box where the fitted surfaces come nearest
// their targets.

#include <vector>

#include <Eigen/Dense>

#include "ptdoe/stats/regression.hpp"

namespace ptdoe::doe {

// The face-centred central composite design in `factors` coded factors (levels -1, 0, 1): the
// 2^k corners, the 2k face centres and the centre, 2^k + 2k + 1 points, enough for a full
// quadratic with error degrees of freedom left for k = 2 to 4.
std::vector<std::vector<double>> face_centred_design(int factors);

// A design point of [low, high] for coded levels `coded` (-1 the low end, 1 the high end).
std::vector<double> design_point(const std::vector<double>& coded, const std::vector<double>& low, const std::vector<double>& high);

// A full quadratic in k parameters (intercept, linear terms, squares and products), fitted by
// least squares on coded predictors; points in the parameters' own units.
class QuadraticSurface {
 public:
  QuadraticSurface(const std::vector<std::vector<double>>& points, const std::vector<double>& values);
  double operator()(const std::vector<double>& x) const { return fit_.predict(x); }
  double r2() const { return fit_.r2; }
  // The residual standard deviation (the fit's error mean square, square-rooted).
  double residual_sd() const { return fit_.s; }

 private:
  stats::RegressionResult fit_;
};

// Where surfaces f_r come nearest their targets t_r in the box [low, high]: least squares of
// (f_r(x) - t_r) / scale_r, by Levenberg-Marquardt steps projected onto the box, from every point
// of the box's face-centred design and its centre; the best end point wins (deterministic).
struct TargetSolution {
  std::vector<double> x;
  std::vector<double> predicted;  // f_r(x)
  double misfit = 0.0;            // sqrt of the sum of squared scaled residuals
  bool on_bound = false;          // some x_i at the box's end
  Eigen::MatrixXd jacobian;       // d f_r / d x_i at x (rows responses), by central differences
};
TargetSolution solve_targets(const std::vector<QuadraticSurface>& surfaces, const std::vector<double>& targets,
                             const std::vector<double>& scales, const std::vector<double>& low, const std::vector<double>& high);

}  // namespace ptdoe::doe
