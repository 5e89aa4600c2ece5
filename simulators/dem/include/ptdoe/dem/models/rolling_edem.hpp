#pragma once
// The rolling slot's `edem` (EDEM's standard rolling friction, that of seed 002's EDEM runs): each
// particle feels its own torque mu_r R_i load, with its own radius, against its own angular
// velocity (not the pair's relative rotation), capped to stop that rotation within a step. Against
// a wall it is cdt's torque with R* the sphere's radius.

#include "ptdoe/dem/models/rolling_cdt.hpp"

namespace ptdoe::dem {

// One particle's torque per unit of its rotation rate `rate` (torque = this * w along -w):
// `friction_load` is mu_r load, `radius` the particle's own, `inverse_inertia` its own; 0 at rest.
inline double edem_rolling_torque_per_rate(double friction_load, double radius, double rate, double time_step, double inverse_inertia) {
  return rate > 0.0 ? rolling_torque_per_rate(friction_load * radius, rate, time_step, inverse_inertia) : 0.0;
}

}  // namespace ptdoe::dem
