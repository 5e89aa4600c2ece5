#include "ptdoe/dem_spreading/surface_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace ptdoe::dem_spreading {
namespace {

long nodes_along(double side, double grid) {
  const double cells = side / grid;
  const long n = std::lround(cells);
  if (n < 1 || std::abs(cells - static_cast<double>(n)) > 1e-6 * cells) {
    throw std::invalid_argument("the grid step must divide the sides of the sample");
  }
  return n + 1;
}

// Trapezoid weight of node (i, j): 1 at corners, 2 on edges, 4 inside (times dx dy / 4).
double weight(long i, long j, const GridShape& g) {
  const bool edge_i = i == 0 || i == g.nx - 1;
  const bool edge_j = j == 0 || j == g.ny - 1;
  return (edge_i ? 1.0 : 2.0) * (edge_j ? 1.0 : 2.0);
}

}  // namespace

double metrics_memory_bytes(const MetricSettings& s) {
  const double nodes = (std::floor(s.square / s.grid + 0.5) + 1.0) * (std::floor(s.side_y() / s.grid + 0.5) + 1.0);
  return nodes * static_cast<double>(sizeof(double) + sizeof(unsigned char));
}

GridShape grid_shape(const MetricSettings& s) {
  if (!(s.grid > 0.0) || !(s.square > 0.0) || s.width < 0.0 || !std::isfinite(s.square) || !std::isfinite(s.width)) {
    throw std::invalid_argument("the grid step and the sample's sides must be positive");
  }
  const double nodes = (std::floor(s.square / s.grid + 0.5) + 1.0) * (std::floor(s.side_y() / s.grid + 0.5) + 1.0);
  if (!(nodes <= kMostGridNodes)) {
    throw std::invalid_argument(fmt::format("a {:g} um grid over {:g} x {:g} um has {:.3g} nodes ({:.3g} GB): too fine; use a coarser grid",
                                            s.grid * 1e6, s.square * 1e6, s.side_y() * 1e6, nodes, metrics_memory_bytes(s) * 1e-9));
  }
  return {nodes_along(s.square, s.grid), nodes_along(s.side_y(), s.grid)};
}

LayerSelection select_layer(const std::vector<LayerRow>& rows, const MetricSettings& s) {
  constexpr double kLargestDiameter = 0.01;  // m: no powder particle is larger
  constexpr double kFarthest = 1.0;          // m from the sample's centre
  const double half_x = 0.5 * s.square, half_y = 0.5 * s.side_y();
  LayerSelection out;
  double all_volume = 0.0, outside_volume = 0.0;
  for (const auto& row : rows) {
    const LayerParticle& p = row.particle;
    if (!(p.diameter > 0.0)) throw LayerError(row.line, fmt::format("diameter {:g} m is not a positive diameter", p.diameter));
    if (p.diameter > kLargestDiameter) {
      throw LayerError(row.line, fmt::format("diameter {:g} m is not a powder particle: the table's lengths are in metres "
                                                        "(a table in micrometres needs them times 1e-6)", p.diameter));
    }
    if (std::abs(p.x) > kFarthest || std::abs(p.y) > kFarthest || std::abs(p.z) > kFarthest) {
      throw LayerError(row.line, fmt::format("position ({:g}, {:g}, {:g}) m lies over 1 m from the sample: the table's "
                                                        "lengths are in metres, the sample centred at the origin", p.x, p.y, p.z));
    }
    if (p.z < 0.0) {
      throw LayerError(row.line, fmt::format("the centre lies {:g} um below the substrate (z < 0): the substrate is z = 0",
                                                        -p.z * 1e6));
    }
    const double volume = p.diameter * p.diameter * p.diameter;
    all_volume += volume;
    if (std::abs(p.x) > half_x || std::abs(p.y) > half_y) {
      ++out.outside;
      outside_volume += volume;
      continue;
    }
    out.layer.push_back(p);
  }
  out.outside_volume_share = all_volume > 0.0 ? outside_volume / all_volume : 0.0;
  return out;
}

std::vector<double> height_map(const std::vector<LayerParticle>& particles, const MetricSettings& s) {
  const GridShape g = grid_shape(s);
  std::vector<double> height(g.size(), -1.0);  // -1: no particle over the node
  const double origin_x = -0.5 * s.square, origin_y = -0.5 * s.side_y();
  for (const auto& p : particles) {
    const double r = 0.5 * p.diameter;
    const long i0 = std::max(0L, static_cast<long>(std::ceil((p.x - r - origin_x) / s.grid)));
    const long i1 = std::min(g.nx - 1, static_cast<long>(std::floor((p.x + r - origin_x) / s.grid)));
    const long j0 = std::max(0L, static_cast<long>(std::ceil((p.y - r - origin_y) / s.grid)));
    const long j1 = std::min(g.ny - 1, static_cast<long>(std::floor((p.y + r - origin_y) / s.grid)));
    for (long j = j0; j <= j1; ++j) {
      const double dy = origin_y + static_cast<double>(j) * s.grid - p.y;
      const double span2 = r * r - dy * dy;
      if (span2 < 0.0) continue;
      for (long i = i0; i <= i1; ++i) {
        const double dx = origin_x + static_cast<double>(i) * s.grid - p.x;
        const double h2 = span2 - dx * dx;
        if (h2 < 0.0) continue;
        double& cell = height[static_cast<std::size_t>(j * g.nx + i)];
        cell = std::max(cell, p.z + std::sqrt(h2));
      }
    }
  }
  return height;
}

std::vector<double> height_map_by_rays(const std::vector<LayerParticle>& particles, const MetricSettings& s) {
  const GridShape g = grid_shape(s);
  std::vector<double> height(g.size(), -1.0);
  const double origin_x = -0.5 * s.square, origin_y = -0.5 * s.side_y();
  for (long j = 0; j < g.ny; ++j) {
    for (long i = 0; i < g.nx; ++i) {
      const double x = origin_x + static_cast<double>(i) * s.grid, y = origin_y + static_cast<double>(j) * s.grid;
      double top = -1.0;
      for (const auto& p : particles) {
        const double r = 0.5 * p.diameter;
        // A vertical ray from above hits the sphere where (x-xc)^2 + (y-yc)^2 <= r^2, first at the upper root.
        const double h2 = r * r - (y - p.y) * (y - p.y) - (x - p.x) * (x - p.x);
        if (h2 >= 0.0) top = std::max(top, p.z + std::sqrt(h2));
      }
      height[static_cast<std::size_t>(j * g.nx + i)] = top;
    }
  }
  return height;
}

SurfaceMetrics metrics_of(const std::vector<double>& raw, const std::vector<unsigned char>& covered,
                          const std::vector<LayerParticle>& particles, const MetricSettings& s) {
  const GridShape g = grid_shape(s);
  if (raw.size() != g.size() || covered.size() != g.size()) throw std::invalid_argument("the height field does not match the grid");
  SurfaceMetrics m;
  m.nodes_x = g.nx;
  m.nodes_y = g.ny;
  double weights = 0.0, sum = 0.0;
  long covered_nodes = 0;
  for (long j = 0; j < g.ny; ++j) {
    for (long i = 0; i < g.nx; ++i) {
      const double w = weight(i, j, g);
      const std::size_t k = static_cast<std::size_t>(j * g.nx + i);
      weights += w;
      sum += w * raw[k];
      covered_nodes += covered[k];
    }
  }
  m.mean_height = sum / weights;
  m.ltd = m.mean_height - s.nominal_thickness;
  m.scr = static_cast<double>(covered_nodes) / static_cast<double>(g.size());
  double z2 = 0.0, z1 = 0.0, z3 = 0.0, z4 = 0.0;
  for (long j = 0; j < g.ny; ++j) {
    for (long i = 0; i < g.nx; ++i) {
      const double w = weight(i, j, g);
      const double z = raw[static_cast<std::size_t>(j * g.nx + i)] - m.mean_height;
      z1 += w * std::abs(z);
      z2 += w * z * z;
      z3 += w * z * z * z;
      z4 += w * z * z * z * z;
    }
  }
  m.sa = z1 / weights;
  m.sq = std::sqrt(z2 / weights);
  m.ssk = m.sq > 0.0 ? z3 / weights / (m.sq * m.sq * m.sq) : 0.0;
  m.sku = m.sq > 0.0 ? z4 / weights / (m.sq * m.sq * m.sq * m.sq) : 0.0;
  double volume = 0.0;
  for (const auto& p : particles) volume += std::numbers::pi / 6.0 * p.diameter * p.diameter * p.diameter;
  m.layer_mass = s.density * volume;
  const double area = s.square * s.side_y();
  m.pd_tr = m.mean_height > 0.0 ? volume / (area * m.mean_height) : 0.0;
  return m;
}

SurfaceMetrics surface_metrics(const std::vector<LayerParticle>& particles, const MetricSettings& s) {
  std::vector<double> heights = height_map(particles, s);
  std::vector<unsigned char> covered(heights.size());
  for (std::size_t k = 0; k < heights.size(); ++k) {
    covered[k] = heights[k] >= 0.0;
    if (heights[k] < 0.0) heights[k] = 0.0;  // the substrate
  }
  return metrics_of(heights, covered, particles, s);
}

}  // namespace ptdoe::dem_spreading
