#pragma once
// The cohesion slot's `sjkr` (LIGGGHTS's simplified JKR): an attraction k A on top of Hertz while
// the surfaces overlap, A the area of the circle where they cut.

#include "ptdoe/dem/models/normal_hertz.hpp"

namespace ptdoe::dem {

// The area where two overlapping spheres of radii ri, rj cut, their centres `distance` apart:
// pi/4 (d-ri-rj)(d+ri-rj)(d-ri+rj)(d+ri+rj) / d^2, written with the overlap ri + rj - d (which the
// contact loop has) so that it is exact at small overlaps.
inline double sjkr_contact_area(double overlap, double distance, double ri, double rj) {
  constexpr double kQuarterPi = 0.78539816339744831;
  return kQuarterPi * overlap * (distance + ri - rj) * (distance - ri + rj) * (distance + ri + rj) / (distance * distance);
}
// The same for a sphere of radius r cut by a plane `overlap` deep: pi (2 r delta - delta^2).
inline double sjkr_wall_contact_area(double overlap, double radius) {
  constexpr double kPiValue = 3.14159265358979324;
  return kPiValue * overlap * (2.0 * radius - overlap);
}

// The attraction k A on the Hertz force; the load stays Hertz's (as LIGGGHTS 3.8 takes it).
inline void add_sjkr_attraction(NormalForce& normal, double energy_density, double area) { normal.elastic -= energy_density * area; }

}  // namespace ptdoe::dem
