#pragma once
// The rolling slot's `cdt` (LIGGGHTS's constant directional torque): one torque mu_r R* load
// against the pair's relative rotation, capped so that it cannot reverse that rotation within a
// step. Against a wall R* is the sphere's radius. Its limit is also epsd2's.

#include <algorithm>

namespace ptdoe::dem {

// The rolling slot's torque limit mu_r R* load.
inline double rolling_torque_limit(double rolling_friction, double r_star, double load) { return rolling_friction * r_star * load; }

// The constant rolling torque per unit of the rotation rate it opposes (so that torque = this * w
// along -w): the limit, capped at what stops the rotation `rate` in one step for the summed
// inverse inertia of the bodies it acts on. A rate of 0 gives NaN, for the caller to mask.
inline double rolling_torque_per_rate(double limit, double rate, double time_step, double inverse_inertia) {
  const double cap = rate / (time_step * inverse_inertia);
  return std::min(limit, cap) / rate;
}

}  // namespace ptdoe::dem
