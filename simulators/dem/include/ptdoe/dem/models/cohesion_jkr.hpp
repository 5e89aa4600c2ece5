#pragma once
// The cohesion slot's `jkr` (seed 002's Johnson-Kendall-Roberts): it replaces Hertz, attaches when
// the surfaces touch and holds to the tear-off approach. Its solver (the contact radius on the
// stable branch, Newton from the last step's radius) is in contact.hpp, with the closed forms.

#include <cmath>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/models/normal_hertz.hpp"

namespace ptdoe::dem {

// JKR's hysteresis: a contact attaches when its surfaces touch and holds until the approach passes
// the tear-off distance; true while it holds.
inline bool jkr_holds(double overlap, double tear_off, bool& attached) {
  if (overlap >= 0.0) attached = true;
  else if (overlap < -tear_off) attached = false;
  return attached;
}

// JKR in place of Hertz, on the stable branch: what the normal slot gives for a solved contact;
// the load is |F + 2 F_po|, the force measured from the pull-off point, or with `repulsive_load`
// max(F, 0) (JkrLoad in contact.hpp).
inline NormalForce jkr_normal_of(const JkrContact& jkr, double pull_off, bool repulsive_load) {
  return {jkr.force, jkr.radius, repulsive_load ? std::max(jkr.force, 0.0) : std::abs(jkr.force + 2.0 * pull_off)};
}
// The same, solved from the contact radius of the last step (`radius`, updated).
inline NormalForce jkr_normal(double overlap, double r_star, const JkrConstants& constants, double pull_off, double& radius,
                              bool repulsive_load = false) {
  const JkrContact jkr = jkr_contact_fast(overlap, r_star, constants, radius);
  radius = jkr.radius;
  return jkr_normal_of(jkr, pull_off, repulsive_load);
}

}  // namespace ptdoe::dem
