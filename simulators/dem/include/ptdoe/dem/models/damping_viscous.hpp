#pragma once
// The damping slot: viscous, as in Hertz-Mindlin codes, in both directions, with zeta from the
// coefficient of restitution (damping_ratio_for_restitution, contact.hpp).

#include <cmath>

namespace ptdoe::dem {

// F = -2 sqrt(5/6) zeta sqrt(S m*) v at the slot's stiffness S (Mindlin's normal or tangential).
inline double damping_coefficient(double zeta, double stiffness, double reduced_mass) {
  return 1.8257418583505538 * zeta * std::sqrt(stiffness * reduced_mass);  // 2 sqrt(5/6)
}

}  // namespace ptdoe::dem
