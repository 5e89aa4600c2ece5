#pragma once
// Walls: an infinite plane, or a finite convex prism (a convex polygon extruded along an axis over
// a finite length: a box, a plate, a blade profile). Both move rigidly with a prescribed
// translation (from rest, or ramped up) plus a sinusoidal oscillation, and their velocity enters
// the contact.

#include <optional>
#include <vector>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/vec3.hpp"

namespace ptdoe::dem {

struct WallMotion {
  Vec3 velocity;       // constant translation [m/s]
  Vec3 amplitude;      // oscillation: offset = velocity s + amplitude sin(2 pi f s + phase), s = t - start
  double frequency = 0.0;
  double phase = 0.0;
  double start = 0.0;  // the wall rests (at its offset for s = 0) until this time
  // The translation grows from rest at a constant acceleration over this time, then goes on at
  // `velocity` (v s^2 / 2 ramp, then v (s - ramp / 2)); 0: at full velocity from the start.
  double ramp = 0.0;
  Vec3 offset(double t) const;
  Vec3 speed(double t) const;
};

// The closest point of a wall to a sphere centre, when the sphere may touch it.
struct WallContact {
  Vec3 normal;     // unit, from the wall towards the sphere centre
  double overlap;  // radius - distance (> 0 in contact)
};

class Wall {
 public:
  // The half-space below a plane through `point` with outward `normal` (particles live on the
  // side the normal points to).
  static Wall plane(Vec3 point, Vec3 normal);
  // A convex polygon (counter-clockwise in the (u, v) coordinates of the plane spanned by unit
  // vectors `u` and `v`, relative to `origin`) extruded along u x v from `from` to `to`.
  static Wall prism(Vec3 origin, Vec3 u, Vec3 v, std::vector<std::pair<double, double>> polygon, double from, double to);

  std::optional<WallContact> touch(const Vec3& centre, double radius, double t) const {
    return touch_from(origin_at(t), centre, radius);
  }
  // The same with the wall's reference point already placed (origin_at(t)), so that a caller
  // evaluates the motion once a step rather than once a particle.
  // (The plane's case inline: most candidates of a bed are the floor's, every step.)
  std::optional<WallContact> touch_from(const Vec3& origin, const Vec3& centre, double radius) const {
    if (kind_ != Kind::Plane) return prism_touch_from(origin, centre, radius);
    const double distance = (centre - origin).dot(normal_);
    if (distance >= radius) return std::nullopt;
    return WallContact{normal_, radius - distance};
  }
  Vec3 origin_at(double t) const { return origin_ + motion_.offset(t); }
  // A plane's contact normal never turns; a prism's does at its edges and corners.
  bool is_plane() const { return kind_ == Kind::Plane; }
  const WallMotion& motion() const { return motion_; }
  WallMotion& motion() { return motion_; }
  int material = 1;

 private:
  std::optional<WallContact> prism_touch_from(const Vec3& origin, const Vec3& centre, double radius) const;
  enum class Kind { Plane, Prism } kind_ = Kind::Plane;
  Vec3 origin_;
  Vec3 normal_;  // plane
  Vec3 u_, v_, w_;  // prism frame
  std::vector<std::pair<double, double>> polygon_;
  // Each polygon edge from (au, av) along (eu, ev), its outward unit normal and squared length.
  struct Edge {
    double au, av, eu, ev, nu, nv, length2;
  };
  std::vector<Edge> edges_;
  double from_ = 0.0, to_ = 0.0;
  WallMotion motion_;
};

}  // namespace ptdoe::dem
