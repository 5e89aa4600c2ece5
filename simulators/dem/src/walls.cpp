#include "ptdoe/dem/walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ptdoe::dem {

Vec3 WallMotion::offset(double t) const {
  const double s = std::max(0.0, t - start);
  const double travelled = s < ramp ? 0.5 * s * s / ramp : s - 0.5 * ramp;  // s itself without a ramp
  return velocity * travelled + amplitude * std::sin(2.0 * std::numbers::pi * frequency * s + phase);
}

Vec3 WallMotion::speed(double t) const {
  if (t < start) return {};
  const double w = 2.0 * std::numbers::pi * frequency;
  const double s = t - start;
  return velocity * (s < ramp ? s / ramp : 1.0) + amplitude * (w * std::cos(w * s + phase));
}

Wall Wall::plane(Vec3 point, Vec3 normal) {
  Wall wall;
  wall.kind_ = Kind::Plane;
  wall.origin_ = point;
  wall.normal_ = normal.unit();
  return wall;
}

Wall Wall::prism(Vec3 origin, Vec3 u, Vec3 v, std::vector<std::pair<double, double>> polygon, double from, double to) {
  if (polygon.size() < 3) throw std::invalid_argument("a prism needs a polygon of at least three corners");
  Wall wall;
  wall.kind_ = Kind::Prism;
  wall.origin_ = origin;
  wall.u_ = u.unit();
  wall.v_ = v.unit();
  wall.w_ = wall.u_.cross(wall.v_);
  wall.polygon_ = std::move(polygon);
  wall.from_ = std::min(from, to);
  wall.to_ = std::max(from, to);
  // Convex and counter-clockwise: every turn is to the left.
  const auto& p = wall.polygon_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    const auto& c = p[(i + 2) % p.size()];
    const double turn = (b.first - a.first) * (c.second - b.second) - (b.second - a.second) * (c.first - b.first);
    if (turn <= 0.0) throw std::invalid_argument("the prism's polygon must be convex and counter-clockwise");
    const double eu = b.first - a.first, ev = b.second - a.second;
    const double length = std::hypot(eu, ev);
    wall.edges_.push_back({a.first, a.second, eu, ev, ev / length, -eu / length, length * length});  // normal outward (counter-clockwise)
  }
  return wall;
}

std::optional<WallContact> Wall::prism_touch_from(const Vec3& origin, const Vec3& centre, double radius) const {
  const Vec3 d = centre - origin;
  // Prism: the closest point of the polygon in (u, v), and of [from, to] along w.
  const double pu = d.dot(u_), pv = d.dot(v_), pw = d.dot(w_);
  // Most candidates do not touch: the distance is at least the farthest of the faces' planes (the
  // prism is convex), so a sphere beyond one by a millionth of its radius (far above round-off)
  // misses, whatever the closest point.
  double beyond = std::max(from_ - pw, pw - to_);
  for (const Edge& e : edges_) beyond = std::max(beyond, (pu - e.au) * e.nu + (pv - e.av) * e.nv);
  if (beyond >= radius * (1.0 + 1e-6)) return std::nullopt;
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  double cu = pu, cv = pv;  // closest point on the boundary
  double depth = std::numeric_limits<double>::infinity();
  double inward_u = 0.0, inward_v = 0.0;  // outward normal of the nearest edge, for a centre inside
  for (const Edge& e : edges_) {
    const double signed_distance = (pu - e.au) * e.nu + (pv - e.av) * e.nv;
    if (signed_distance > 0.0) inside = false;
    if (-signed_distance < depth) {
      depth = -signed_distance;
      inward_u = e.nu;
      inward_v = e.nv;
    }
    const double s = std::clamp(((pu - e.au) * e.eu + (pv - e.av) * e.ev) / e.length2, 0.0, 1.0);
    const double qu = e.au + s * e.eu, qv = e.av + s * e.ev;
    const double dist2 = (pu - qu) * (pu - qu) + (pv - qv) * (pv - qv);
    if (dist2 < best) {
      best = dist2;
      cu = qu;
      cv = qv;
    }
  }
  const double cw = std::clamp(pw, from_, to_);
  if (inside && pw > from_ && pw < to_) {
    // The centre is inside the solid: push out through the nearest face (side or end).
    const double end_depth = std::min(pw - from_, to_ - pw);
    if (end_depth < depth) {
      const Vec3 n = pw - from_ < to_ - pw ? w_ * -1.0 : w_;
      return WallContact{n, radius + end_depth};
    }
    return WallContact{u_ * inward_u + v_ * inward_v, radius + depth};
  }
  const Vec3 closest = origin + u_ * (inside ? pu : cu) + v_ * (inside ? pv : cv) + w_ * cw;
  const Vec3 gap = centre - closest;
  const double distance = gap.norm();
  if (distance >= radius || distance == 0.0) return std::nullopt;
  return WallContact{gap * (1.0 / distance), radius - distance};
}

}  // namespace ptdoe::dem
