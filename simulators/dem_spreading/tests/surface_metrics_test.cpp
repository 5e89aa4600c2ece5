#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "ptdoe/dem_spreading/surface_metrics.hpp"

namespace ptdoe::dem_spreading {
namespace {

constexpr double kPi = std::numbers::pi;

// Closed forms for a lattice of touching equal spheres resting on the substrate, covering a
// fraction phi of the area (pi / 4 square, pi / (2 sqrt 3) hexagonal). Over a disc, with
// t = sqrt(1 - (rho / r)^2), the height is r (1 + t) and the area element 2 pi r^2 t dt, so the raw
// moments are E[h^n] = 2 phi r^n I_n with I_n = int_0^1 t (1 + t)^n dt (I_1..I_4 = 5/6, 17/12,
// 49/20, 43/10); the uncovered rest has h = 0. Sa needs the absolute deviation: the mean m lies
// between r and 2 r, so with c = m / r - 1 the disc part is 2 phi r int_0^1 t |t - c| dt =
// 2 phi r (1/3 - c/2 + c^3/3) and the bare substrate adds (1 - phi) m.
struct LatticeMoments {
  double mean, sa, sq, ssk, sku;
};
LatticeMoments lattice_moments(double phi, double r) {
  const double h1 = 2 * phi * r * 5.0 / 6.0, h2 = 2 * phi * r * r * 17.0 / 12.0;
  const double h3 = 2 * phi * r * r * r * 49.0 / 20.0, h4 = 2 * phi * r * r * r * r * 43.0 / 10.0;
  const double m = h1, c = m / r - 1.0;
  const double mu2 = h2 - m * m;
  const double mu3 = h3 - 3 * m * h2 + 2 * m * m * m;
  const double mu4 = h4 - 4 * m * h3 + 6 * m * m * h2 - 3 * m * m * m * m;
  const double sa = (1.0 - phi) * m + 2 * phi * r * (1.0 / 3.0 - c / 2.0 + c * c * c / 3.0);
  return {m, sa, std::sqrt(mu2), mu3 / std::pow(mu2, 1.5), mu4 / (mu2 * mu2)};
}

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
  // The other roughness parameters from the same disc integrals. Ssk and Sku divide by Sq^3 and
  // Sq^4, which triples and quadruples the rim's sampling error (seen: Ssk 0.6 %, Sku 0.7 % off), hence
  // 1.5 % there; the mutations these guard against (a sign, a factor 0.8 or 1.5) are far beyond.
  const LatticeMoments exact = lattice_moments(kPi / 4.0, r);
  EXPECT_NEAR(exact.sq, sq, 1e-12 * sq);  // the helper agrees with the formula above
  EXPECT_NEAR(m.sa, exact.sa, 0.005 * exact.sa);
  EXPECT_NEAR(m.ssk, exact.ssk, 0.015 * std::abs(exact.ssk));
  EXPECT_NEAR(m.sku, exact.sku, 0.015 * exact.sku);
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
  const LatticeMoments exact = lattice_moments(kPi / (2 * std::sqrt(3.0)), r);
  // 10 um spheres on the 1 um grid sample their rims more coarsely (seen: Sa 0.7 %, Ssk 0.5 %, Sku 1.2 % off).
  EXPECT_NEAR(m.sa, exact.sa, 0.01 * exact.sa);
  EXPECT_NEAR(m.ssk, exact.ssk, 0.02 * std::abs(exact.ssk));
  EXPECT_NEAR(m.sku, exact.sku, 0.02 * exact.sku);
}

// A bed of two heights, a fraction q of the area at height a above the rest (spheres far bigger
// than the sample, so that each node sees a flat cap): the two-point distribution gives
// Sa = 2 q (1 - q) a, Sq = a sqrt(q (1 - q)), Ssk = (1 - 2 q) / sqrt(q (1 - q)) and
// Sku = (1 - 3 q (1 - q)) / (q (1 - q)). Its skewness is positive for q < 1/2 and negative
// beyond, so a flipped sign or a power off by one fails at once.
TEST(SurfaceMetrics, TwoLevelFieldClosedForm) {
  MetricSettings settings;
  settings.square = 1e-4;
  settings.grid = 1e-6;
  const GridShape g = grid_shape(settings);
  for (const double q : {0.2, 0.7}) {
    const double a = 3e-6;
    std::vector<double> heights(g.size());
    std::vector<unsigned char> covered(g.size(), 1);
    // Columns i < q (nx - 1) raised: with the trapezoid weights the raised share is exactly q when
    // the step falls midway between two nodes; the columns are placed so.
    const long step = std::lround(q * static_cast<double>(g.nx - 1));
    double raised = 0.0, total = 0.0;
    for (long j = 0; j < g.ny; ++j) {
      for (long i = 0; i < g.nx; ++i) {
        const double w = (i == 0 || i == g.nx - 1 ? 1.0 : 2.0) * (j == 0 || j == g.ny - 1 ? 1.0 : 2.0);
        const bool up = i < step;
        heights[static_cast<std::size_t>(j * g.nx + i)] = 10e-6 + (up ? a : 0.0);
        raised += up ? w : 0.0;
        total += w;
      }
    }
    const double share = raised / total;  // the weighted share, within 1 / nx of q
    ASSERT_NEAR(share, q, 0.02);
    const SurfaceMetrics m = metrics_of(heights, covered, {}, settings);
    const double v = share * (1.0 - share);
    EXPECT_NEAR(m.mean_height, 10e-6 + share * a, 1e-18);
    EXPECT_NEAR(m.sa, 2.0 * v * a, 1e-12 * a);
    EXPECT_NEAR(m.sq, a * std::sqrt(v), 1e-12 * a);
    EXPECT_NEAR(m.ssk, (1.0 - 2.0 * share) / std::sqrt(v), 1e-9);
    EXPECT_NEAR(m.sku, (1.0 - 3.0 * v) / v, 1e-9);
  }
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
