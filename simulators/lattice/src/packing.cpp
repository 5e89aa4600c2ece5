#include "ptdoe/lattice/packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

namespace ptdoe::lattice {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What a disc rests against: another disc (index), a wall or the bottom.
enum class Support { disc, left_wall, right_wall, bottom };

struct Resting {
  Support kind = Support::bottom;
  std::size_t disc = 0;
};

// The height at which a disc of radius r falling at x first touches the discs or the bottom, and
// what it touches.
double landing_height(const std::vector<Disc>& discs, double x, double r, double below, Resting& on) {
  double height = r;
  on = {Support::bottom, 0};
  for (std::size_t j = 0; j < discs.size(); ++j) {
    const double reach = r + discs[j].radius, dx = x - discs[j].centre.x;
    if (std::abs(dx) >= reach) continue;
    const double y = discs[j].centre.y + std::sqrt(reach * reach - dx * dx);
    if (y > height && y < below - 1e-12 * r) {  // below where it starts falling
      height = y;
      on = {Support::disc, j};
    }
  }
  return height;
}

// Rolling a disc (radius r, centre at angle `angle` on the circle of radius R = r + r_s about
// support s) downhill toward `side` (+1: angle decreasing toward 0, the right; -1: increasing
// toward pi): the first angle at which it touches another disc, a wall or the bottom, and what;
// or the horizontal (it rolls off) with kind left as bottom and `rolls_off` set.
double roll(const std::vector<Disc>& discs, std::size_t s, double r, double angle, int side, double width, Resting& hit, bool& rolls_off) {
  const Vec2 c = discs[s].centre;
  const double big_r = r + discs[s].radius;
  const double stop = side > 0 ? 0.0 : std::numbers::pi;
  double best = stop;
  rolls_off = true;
  // Progress along the roll: how far from the start, in angle, so that the first contact wins.
  // (Strictly ahead of the start by 1e-10 rad, so that the support it rolled off is not met again.)
  auto before = [&](double a) { return side > 0 ? a > best && a < angle - 1e-10 : a < best && a > angle + 1e-10; };
  for (std::size_t k = 0; k < discs.size(); ++k) {
    if (k == s) continue;
    const Vec2 d = discs[k].centre - c;
    const double dist = length(d), reach = r + discs[k].radius;
    if (dist >= big_r + reach || dist <= std::abs(big_r - reach)) continue;
    // The circle about s meets the circle of centres touching k at angle base +- half.
    const double base = std::atan2(d.y, d.x);
    const double half = std::acos(std::clamp((big_r * big_r + dist * dist - reach * reach) / (2.0 * big_r * dist), -1.0, 1.0));
    for (const double a : {base + half, base - half}) {
      const double wrapped = std::atan2(std::sin(a), std::cos(a));
      if (before(wrapped)) {
        best = wrapped;
        hit = {Support::disc, k};
        rolls_off = false;
      }
    }
  }
  // The walls (the centre at x = r or width - r) and the bottom (y = r).
  auto wall = [&](double x_centre, Support kind) {
    const double cosine = (x_centre - c.x) / big_r;
    if (std::abs(cosine) > 1.0) return;
    for (const double a : {std::acos(cosine), -std::acos(cosine)}) {
      if (before(a)) {
        best = a;
        hit = {kind, 0};
        rolls_off = false;
      }
    }
  };
  if (side > 0) wall(width - r, Support::right_wall);
  else wall(r, Support::left_wall);
  const double sine = (r - c.y) / big_r;
  if (std::abs(sine) <= 1.0) {
    for (const double a : {std::asin(sine), std::numbers::pi - std::asin(sine)}) {
      const double wrapped = std::atan2(std::sin(a), std::cos(a));
      if (before(wrapped)) {
        best = wrapped;
        hit = {Support::bottom, 0};
        rolls_off = false;
      }
    }
  }
  return best;
}

// Whether a disc at `centre` is held where it touches, without friction: the upward reaction to
// gravity lies in the cone of two of its contact normals (from what it touches toward its centre:
// the bottom's points up, a wall's away from it), or the bottom alone holds it. A disc wedged
// under an overhang is held too.
bool held(const std::vector<Disc>& discs, Vec2 centre, double r, double width) {
  const double tolerance = 1e-9 * r;
  if (centre.y - r <= tolerance) return true;
  std::vector<Vec2> normals;
  if (centre.x - r <= tolerance) normals.push_back({1.0, 0.0});
  if (width - centre.x - r <= tolerance) normals.push_back({-1.0, 0.0});
  for (const auto& d : discs) {
    const Vec2 gap = centre - d.centre;
    if (length(gap) - d.radius - r <= tolerance) normals.push_back((1.0 / length(gap)) * gap);
  }
  auto cross = [](Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; };
  const Vec2 up{0.0, 1.0};
  for (std::size_t i = 0; i < normals.size(); ++i) {
    for (std::size_t j = i + 1; j < normals.size(); ++j) {
      const double det = cross(normals[i], normals[j]);
      if (std::abs(det) < 1e-12) continue;
      const double a = cross(up, normals[j]) / det, b = cross(normals[i], up) / det;
      if (a >= -1e-12 && b >= -1e-12) return true;
    }
  }
  return false;
}

// Deposits one disc of radius r dropped at x; returns its resting centre.
Vec2 settle(const std::vector<Disc>& discs, double x, double r, double width) {
  double ceiling = kInf;
  for (int guard = 0; guard < 1000; ++guard) {
    Resting on;
    const double y = landing_height(discs, x, r, ceiling, on);
    if (on.kind == Support::bottom) return {x, y};
    // Roll over the disc it landed on, downhill, until it is held.
    std::size_t s = on.disc;
    Vec2 centre{x, y};
    for (int step = 0; step < 1000; ++step) {
      const Vec2 c = discs[s].centre;
      const double angle = std::atan2(centre.y - c.y, centre.x - c.x);
      const int side = centre.x > c.x ? 1 : centre.x < c.x ? -1 : (s % 2 == 0 ? 1 : -1);
      Resting hit;
      bool rolls_off = false;
      const double at = roll(discs, s, r, angle, side, width, hit, rolls_off);
      const double big_r = r + discs[s].radius;
      centre = {c.x + big_r * std::cos(at), c.y + big_r * std::sin(at)};
      if (held(discs, centre, r, width)) return centre;  // (at a floor disc's equator it stands on the bottom)
      if (rolls_off) break;  // past the support's equator: it falls again from here
      // Not held: it rolls on over the disc it met if that one is below it, else it falls from here.
      if (hit.kind != Support::disc || discs[hit.disc].centre.y >= centre.y) break;
      s = hit.disc;
    }
    x = centre.x;
    ceiling = centre.y;
  }
  return {std::numeric_limits<double>::quiet_NaN(), 0.0};  // no resting place found from this drop
}

}  // namespace

void check_disc_box(double width, double mean_radius, double spread) {
  if (!(spread >= 0.0 && spread < 1.0) || !(mean_radius > 0.0)) throw std::invalid_argument("disc radii need a positive mean and a spread in [0, 1)");
  if (2.0 * mean_radius * (1.0 + spread) > width) throw std::invalid_argument("the largest disc is wider than the box");
}

std::vector<Disc> deposit_discs(int count, double width, double mean_radius, double spread, std::uint64_t seed) {
  check_disc_box(width, mean_radius, spread);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Disc> discs;
  discs.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const double r = mean_radius * (1.0 + spread * (2.0 * unit(random) - 1.0));
    // A drop that finds no resting place (a disc caught in a degenerate touch) is dropped again
    // elsewhere, from the same random stream, so the packing still follows the seed alone.
    Vec2 rest{std::numeric_limits<double>::quiet_NaN(), 0.0};
    for (int attempt = 0; attempt < 100 && std::isnan(rest.x); ++attempt) rest = settle(discs, r + unit(random) * (width - 2.0 * r), r, width);
    if (std::isnan(rest.x)) throw std::runtime_error("a disc found no resting place in 100 drops (deposition did not settle)");
    discs.push_back({rest, r});
  }
  return discs;
}

}  // namespace ptdoe::lattice
