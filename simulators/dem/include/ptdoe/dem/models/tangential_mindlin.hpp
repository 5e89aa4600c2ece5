#pragma once
// The tangential slot: Mindlin's history spring (stiffness mindlin_tangential_stiffness), held to
// the Coulomb limit mu * load.

#include <cmath>

namespace ptdoe::dem {

inline double coulomb_limit(double friction, double load) { return friction * load; }

// The spring (sx, sy, sz) is turned into the current tangent plane keeping its length, stretched by
// the slip over the step (the half-step tangential velocity times dt: the displacement between the
// two positions), and the force -k s - c vt, with vt the velocity the damping sees, is held to the
// Coulomb limit, the spring then shortened to match. Selects in place of branches, so that it
// vectorises in the pair pass (x * 1.0 is x, bit for bit).
struct TangentialForce {
  double x, y, z;
};

inline TangentialForce tangential_force(double& sx, double& sy, double& sz, double nx, double ny, double nz, double slip_x,
                                        double slip_y, double slip_z, double vtx, double vty, double vtz, double stiffness,
                                        double damping, double limit) {
  const double old = sx * sx + sy * sy + sz * sz;
  const double sdn = sx * nx + sy * ny + sz * nz;
  sx -= sdn * nx; sy -= sdn * ny; sz -= sdn * nz;
  const double now = sx * sx + sy * sy + sz * sz;
  const double keep = now > 0.0 ? std::sqrt(old / now) : 1.0;
  sx *= keep; sy *= keep; sz *= keep;
  sx += slip_x; sy += slip_y; sz += slip_z;
  TangentialForce f{-stiffness * sx - damping * vtx, -stiffness * sy - damping * vty, -stiffness * sz - damping * vtz};
  const double f2 = f.x * f.x + f.y * f.y + f.z * f.z;
  const bool slides = f2 > limit * limit;
  const double cut = slides ? limit / std::sqrt(f2) : 1.0;
  f.x *= cut; f.y *= cut; f.z *= cut;
  const bool shorten = slides && stiffness > 0.0;
  const double compliance = -1.0 / stiffness;
  sx = shorten ? f.x * compliance : sx;
  sy = shorten ? f.y * compliance : sy;
  sz = shorten ? f.z * compliance : sz;
  return f;
}

}  // namespace ptdoe::dem
