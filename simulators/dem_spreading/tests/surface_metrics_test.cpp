#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "ptdoe/dem_spreading/surface_metrics.hpp"

namespace ptdoe::dem_spreading {
namespace {

constexpr double kPi = std::numbers::pi;

// Touching equal spheres resting on the substrate in a square lattice filling the square exactly.
// Per 2r x 2r cell the disc covers pi/4; heights are r + sqrt(r^2 - rho^2) there and 0 elsewhere, so
// mean = (pi r^3 + 2 pi r^3 / 3) / (4 r^2) = 5 pi r / 12, E[h^2] = 17 pi r^2 / 24, and the volume
// (4/3) pi r^3 over 4 r^2 times the mean height gives PD_tr = 4/5.
TEST(SurfaceMetrics, SquareLatticeClosedForm) {
  const double r = 25e-6, side = 1e-3;
  std::vector<LayerParticle> layer;
  for (int i = 0; i < 20; ++i) {
    // Shifted off the grid by a fraction of a node so that no node falls exactly on a disc's rim.
    for (int j = 0; j < 20; ++j) layer.push_back({2 * r, -side / 2 + r + 2 * r * i + 0.31e-6, -side / 2 + r + 2 * r * j + 0.47e-6, r});
  }
  MetricSettings settings;
  const SurfaceMetrics m = surface_metrics(layer, settings);
  EXPECT_EQ(m.nodes_x, 1001);
  EXPECT_EQ(m.nodes_y, 1001);
  // The 1 um grid samples each 25 um disc's rim: area-type quantities agree to 0.5%.
  EXPECT_NEAR(m.scr, kPi / 4.0, 0.005 * kPi / 4.0);
  EXPECT_NEAR(m.mean_height, 5.0 * kPi * r / 12.0, 0.005 * 5.0 * kPi * r / 12.0);
  const double sq = r * std::sqrt(17.0 * kPi / 24.0 - 25.0 * kPi * kPi / 144.0);
  EXPECT_NEAR(m.sq, sq, 0.005 * sq);
  EXPECT_NEAR(m.pd_tr, 0.8, 0.005 * 0.8);
  EXPECT_NEAR(m.ltd, m.mean_height - 100e-6, 1e-15);
  EXPECT_NEAR(m.layer_mass, 400 * 3820.0 * 4.0 / 3.0 * kPi * r * r * r, 1e-9 * m.layer_mass);
}

// Touching spheres in a hexagonal (triangular) lattice: covered fraction pi / (2 sqrt 3), mean
// height 5 pi r / (6 sqrt 3), E[h^2] = 17 pi r^2 / (12 sqrt 3), PD_tr = 4/5 again. The square is not
// a whole number of lattice periods in y, hence 1%.
TEST(SurfaceMetrics, HexagonalLatticeClosedForm) {
  const double r = 10e-6, side = 1e-3;
  std::vector<LayerParticle> layer;
  const double row = std::sqrt(3.0) * r;
  for (int j = -60; j <= 60; ++j) {
    for (int i = -60; i <= 60; ++i) {
      const double x = 2 * r * i + (j % 2 != 0 ? r : 0.0) + 0.31e-6, y = row * j + 0.47e-6;
      if (std::abs(x) < side && std::abs(y) < side) layer.push_back({2 * r, x, y, r});
    }
  }
  const SurfaceMetrics m = surface_metrics(layer, MetricSettings{});
  EXPECT_NEAR(m.scr, kPi / (2 * std::sqrt(3.0)), 0.01 * kPi / (2 * std::sqrt(3.0)));
  const double mean = 5.0 * kPi * r / (6.0 * std::sqrt(3.0));
  EXPECT_NEAR(m.mean_height, mean, 0.01 * mean);
  const double sq = std::sqrt(17.0 * kPi * r * r / (12.0 * std::sqrt(3.0)) - mean * mean);
  EXPECT_NEAR(m.sq, sq, 0.01 * sq);
}

// Random layers: the rasterised height map equals one ray per node against every particle, and so
// do all the metrics (to round-off).
TEST(SurfaceMetrics, RasterisationMatchesRayCasting) {
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), d(5e-6, 75e-6), z(0.0, 1.0);
  MetricSettings settings;
  settings.square = 2e-4;
  settings.width = 1.5e-4;  // a rectangle: x and y node counts differ, so a swapped index would show
  settings.grid = 1e-6;
  std::vector<LayerParticle> layer;
  for (int k = 0; k < 300; ++k) {
    const double diameter = d(random);
    layer.push_back({diameter, 1.2e-4 * u(random), 1.2e-4 * u(random), 0.5 * diameter + 5e-5 * z(random)});
  }
  const auto fast = height_map(layer, settings);
  const auto slow = height_map_by_rays(layer, settings);
  ASSERT_EQ(fast.size(), slow.size());
  for (std::size_t k = 0; k < fast.size(); ++k) ASSERT_NEAR(fast[k], slow[k], 1e-15) << k;
  std::vector<unsigned char> covered(slow.size());
  std::vector<double> heights = slow;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    covered[k] = heights[k] >= 0.0;
    heights[k] = std::max(heights[k], 0.0);
  }
  const SurfaceMetrics reference = metrics_of(heights, covered, layer, settings);
  const SurfaceMetrics m = surface_metrics(layer, settings);
  for (auto [a, b] : {std::pair{m.mean_height, reference.mean_height}, {m.scr, reference.scr}, {m.sq, reference.sq},
                      {m.sa, reference.sa}, {m.ssk, reference.ssk}, {m.sku, reference.sku}, {m.pd_tr, reference.pd_tr}}) {
    EXPECT_NEAR(a, b, 1e-12 * std::abs(b));
  }
  EXPECT_LT(m.ssk, 0.0 + 10.0);  // defined (finite)
}

// The square lattice over a 1 mm x 0.4 mm rectangle: the same closed forms hold per cell.
TEST(SurfaceMetrics, SquareLatticeOnARectangle) {
  const double r = 25e-6;
  MetricSettings settings;
  settings.width = 0.4e-3;
  std::vector<LayerParticle> layer;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 8; ++j) layer.push_back({2 * r, -0.5e-3 + r + 2 * r * i + 0.31e-6, -0.2e-3 + r + 2 * r * j + 0.47e-6, r});
  }
  const SurfaceMetrics m = surface_metrics(layer, settings);
  EXPECT_EQ(m.nodes_x, 1001);
  EXPECT_EQ(m.nodes_y, 401);
  EXPECT_NEAR(m.scr, kPi / 4.0, 0.005 * kPi / 4.0);
  EXPECT_NEAR(m.mean_height, 5.0 * kPi * r / 12.0, 0.005 * 5.0 * kPi * r / 12.0);
  EXPECT_NEAR(m.pd_tr, 0.8, 0.005 * 0.8);
}

TEST(SurfaceMetrics, EmptyLayerAndBadGrids) {
  const SurfaceMetrics m = surface_metrics({}, MetricSettings{});
  EXPECT_EQ(m.scr, 0.0);
  EXPECT_EQ(m.mean_height, 0.0);
  EXPECT_NEAR(m.ltd, -100e-6, 1e-18);
  EXPECT_EQ(m.sq, 0.0);
  MetricSettings bad;
  bad.grid = 3e-6;  // does not divide 1 mm
  EXPECT_THROW(surface_metrics({}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace ptdoe::dem_spreading
