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

// The load JKR's Coulomb and rolling limits see (JkrLoad in contact.hpp): |F + 2 F_po|, the force
// measured from the pull-off point; max(F, 0); or the Hertzian term 4 E* a^3 / (3 R*) of the JKR
// force (4 F_po at zero applied load). Only the chosen one is computed.
inline double jkr_limit_load(const JkrContact& jkr, double pull_off, JkrLoad load, double e_star, double r_star) {
  const double effective = std::abs(jkr.force + 2.0 * pull_off);
  if (load == JkrLoad::effective) return effective;
  const double repulsive = std::max(jkr.force, 0.0);
  if (load == JkrLoad::repulsive) return repulsive;
  const double hertzian = 4.0 * e_star * jkr.radius * jkr.radius * jkr.radius / (3.0 * r_star);
  return hertzian;
}

// The radius the stiffnesses take (JkrStiffness): the JKR contact radius, or Hertz-Mindlin's
// sqrt(R* delta), zero at and beyond touching.
inline double jkr_stiffness_radius(const JkrContact& jkr, JkrStiffness stiffness, double overlap, double r_star) {
  if (stiffness == JkrStiffness::contact_radius) return jkr.radius;  // (no square root where it is not asked for)
  return std::sqrt(r_star * std::max(overlap, 0.0));
}

// JKR in place of Hertz, on the stable branch: what the normal slot gives for a solved contact at
// `overlap` (its stiffnesses' radius as `stiffness` says).
inline NormalForce jkr_normal_of(const JkrContact& jkr, double pull_off, JkrLoad load, double e_star, double r_star,
                                 JkrStiffness stiffness, double overlap) {
  return {jkr.force, jkr_stiffness_radius(jkr, stiffness, overlap, r_star), jkr_limit_load(jkr, pull_off, load, e_star, r_star)};
}
// The same, solved from the contact radius of the last step (`radius`, updated to the JKR contact
// radius whichever radius the stiffnesses take).
inline NormalForce jkr_normal(double overlap, double r_star, const JkrConstants& constants, double pull_off, double& radius,
                              JkrLoad load = JkrLoad::effective, JkrStiffness stiffness = JkrStiffness::contact_radius) {
  const JkrContact jkr = jkr_contact_fast(overlap, r_star, constants, radius);
  radius = jkr.radius;
  return jkr_normal_of(jkr, pull_off, load, constants.e_star, r_star, stiffness, overlap);
}

}  // namespace ptdoe::dem
