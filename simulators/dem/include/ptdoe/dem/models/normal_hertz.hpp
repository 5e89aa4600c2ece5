#pragma once
// The normal slot's model: Hertz, with Mindlin's stiffnesses at its contact radius. A cohesion model
// (cohesion_*.hpp) adds to its force or, JKR, takes its place.

#include <algorithm>
#include <cmath>

namespace ptdoe::dem {

// What the normal slot (with its cohesion) gives a contact: the normal elastic force (positive
// repulsive), the contact radius that Mindlin's stiffnesses S_n = 2 E* a and S_t = 8 G* a take, and
// the load that the Coulomb and rolling limits see.
struct NormalForce {
  double elastic = 0.0, contact_radius = 0.0, load = 0.0;
};

// Hertz: a = sqrt(R* delta), F = 4/3 E* a delta; the load is F (never negative).
inline NormalForce hertz_normal(double e_star, double r_star, double overlap) {
  const double contact_radius = std::sqrt(r_star * overlap);
  const double force = 4.0 / 3.0 * e_star * contact_radius * overlap;
  return {force, contact_radius, std::max(force, 0.0)};
}

// Mindlin's normal and tangential stiffnesses at contact radius a.
inline double mindlin_normal_stiffness(double e_star, double contact_radius) { return 2.0 * e_star * contact_radius; }
inline double mindlin_tangential_stiffness(double g_star, double contact_radius) { return 8.0 * g_star * contact_radius; }

}  // namespace ptdoe::dem
