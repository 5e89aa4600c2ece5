#pragma once
// The rolling slot's `epsd2` (LIGGGHTS's elastic-plastic rolling spring, after Iwashita and Oda):
// a torque carried from step to step (its history slot, `rolling.spring_torque_*` in restart
// files), held to cdt's limit mu_r R* load.

#include <cmath>

namespace ptdoe::dem {

// The spring M grows by k_r w_t dt, where k_r = k_t R*^2 (k_t Mindlin's tangential stiffness; R* the
// pair's, a sphere's own radius against a wall) and w_t the relative rotation rate (i's minus j's,
// the half-step rates: their product with dt is the rotation over the step) without its twist
// about the normal n; then it is held to `limit`, keeping its direction. The torque is -M on i and
// +M on j. As in LIGGGHTS, the spring is neither turned with the contact nor damped, and it is
// reset when the contact ends. Selects, no branches.
inline void rolling_spring_torque(double& mx, double& my, double& mz, double nx, double ny, double nz, double wx, double wy, double wz,
                                  double tangential_stiffness, double r_star, double time_step, double limit) {
  const double twist = wx * nx + wy * ny + wz * nz;
  const double grow = tangential_stiffness * r_star * r_star * time_step;
  mx += grow * (wx - twist * nx); my += grow * (wy - twist * ny); mz += grow * (wz - twist * nz);
  const double m2 = mx * mx + my * my + mz * mz;
  const double cut = m2 > limit * limit ? limit / std::sqrt(m2) : 1.0;
  mx *= cut; my *= cut; mz *= cut;
}

}  // namespace ptdoe::dem
