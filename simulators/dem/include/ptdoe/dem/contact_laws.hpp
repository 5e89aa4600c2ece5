#pragma once
// The contact law, slot by slot: each slot a stateless kernel of its inputs (SI units), inline so
// that the engine's passes (the vectorised pair pass, the branching pair pass, the wall pass) all
// call the same code and the compiler still sees the whole law inside each loop. A contact runs the
// slots in this order:
//   normal      Hertz: the elastic force, the contact radius Mindlin's stiffnesses use, the load
//   cohesion    none | JKR (replaces Hertz; attaches on touch, holds to the tear-off approach) |
//               simplified JKR (an attraction k A on top of Hertz, the load left as Hertz's) |
//               DMT (a constant attraction 2 pi R* Gamma on top of Hertz while touching)
//   damping     viscous, 2 sqrt(5/6) zeta sqrt(S m*) for both directions
//   tangential  the history spring turned into the tangent plane, stretched by the slip, held to
//               the Coulomb limit mu * load
//   rolling     cdt: a constant torque mu_r R* load against the relative rotation, capped so
//               that it cannot reverse it within a step | edem: each particle's own torque
//               mu_r R_i load against its own rotation | epsd2: a torque spring, k_t R*^2 per
//               radian of relative rolling, held to mu_r R* load (its history slot: the torque)
// The geometry stays with the pass (a pair's centre line, a wall's touch): what the laws take of it
// is the overlap, R* (the sphere's radius against a wall), and for the simplified JKR the area
// where the surfaces cut (`sjkr_contact_area`, `sjkr_wall_contact_area`). The models are registered
// in contact_models.inc, whose header says how to add one.

#include <algorithm>
#include <cmath>

#include "ptdoe/dem/contact.hpp"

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

// Simplified JKR on top of Hertz: the attraction k A, A the area where the surfaces cut; the load
// stays Hertz's (as LIGGGHTS 3.8 takes it).
inline void add_sjkr_attraction(NormalForce& normal, double energy_density, double area) { normal.elastic -= energy_density * area; }

// DMT (Derjaguin-Muller-Toporov, the stiff-sphere limit of adhesion that seed 002's Table 4 weighs
// against JKR): the attraction 2 pi R* Gamma, the pull-off force, acts on top of Hertz while the
// surfaces touch, with no hysteresis. The contact itself carries the Hertz load (the adhesion acts
// around it), so the Coulomb and rolling limits take Hertz's.
inline double dmt_pull_off_force(double r_star, double work_of_adhesion) { return 2.0 * 3.14159265358979324 * r_star * work_of_adhesion; }
inline void add_dmt_attraction(NormalForce& normal, double pull_off) { normal.elastic -= pull_off; }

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

// Mindlin's normal and tangential stiffnesses at contact radius a.
inline double mindlin_normal_stiffness(double e_star, double contact_radius) { return 2.0 * e_star * contact_radius; }
inline double mindlin_tangential_stiffness(double g_star, double contact_radius) { return 8.0 * g_star * contact_radius; }

// The Coulomb limit of the tangential force and the rolling slot's torque limit mu_r R* load.
inline double coulomb_limit(double friction, double load) { return friction * load; }
inline double rolling_torque_limit(double rolling_friction, double r_star, double load) { return rolling_friction * r_star * load; }

// The constant rolling torque per unit of the rotation rate it opposes (so that torque = this * w
// along -w): the limit, capped at what stops the rotation `rate` in one step for the summed
// inverse inertia of the bodies it acts on. A rate of 0 gives NaN, for the caller to mask.
inline double rolling_torque_per_rate(double limit, double rate, double time_step, double inverse_inertia) {
  const double cap = rate / (time_step * inverse_inertia);
  return std::min(limit, cap) / rate;
}

// LIGGGHTS's elastic-plastic rolling spring (epsd2; after Iwashita and Oda): a torque M carried
// from step to step and grown by k_r w_t dt, where k_r = k_t R*^2 (k_t Mindlin's tangential
// stiffness; R* the pair's, a sphere's own radius against a wall) and w_t the relative rotation
// rate (i's minus j's, the half-step rates: their product with dt is the rotation over the step)
// without its twist about the normal n; then held to the limit mu_r R* load, keeping its direction.
// The torque is -M on i and +M on j. As in LIGGGHTS, the spring is neither turned with the contact
// nor damped, and it is reset when the contact ends. Selects, no branches.
inline void rolling_spring_torque(double& mx, double& my, double& mz, double nx, double ny, double nz, double wx, double wy, double wz,
                                  double tangential_stiffness, double r_star, double time_step, double limit) {
  const double twist = wx * nx + wy * ny + wz * nz;
  const double grow = tangential_stiffness * r_star * r_star * time_step;
  mx += grow * (wx - twist * nx); my += grow * (wy - twist * ny); mz += grow * (wz - twist * nz);
  const double m2 = mx * mx + my * my + mz * mz;
  const double cut = m2 > limit * limit ? limit / std::sqrt(m2) : 1.0;
  mx *= cut; my *= cut; mz *= cut;
}

// The tangential slot: the spring (sx, sy, sz) is turned into the current tangent plane keeping its
// length, stretched by the slip over the step (the half-step tangential velocity times dt: the
// displacement between the two positions), and the force -k s - c vt, with vt the velocity the
// damping sees, is held to the Coulomb limit, the spring then shortened to match. Selects in place
// of branches, so that it vectorises in the pair pass (x * 1.0 is x, bit for bit).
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
