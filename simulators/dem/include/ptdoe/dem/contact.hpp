#pragma once

#include <numbers>
#include <cmath>
// Contact physics of the DEM engine as plain functions of their inputs (SI units), each with a
// closed-form test: Hertz-Mindlin normal and tangential stiffness, viscous damping set from the
// coefficient of restitution, the Coulomb limit, constant-torque rolling friction, JKR cohesion,
// Schiller-Naumann drag and the Rayleigh time step.

namespace ptdoe::dem {

struct Material {
  double density = 3820.0;
  double youngs_modulus = 2.6e7;
  double poisson_ratio = 0.3;
};

// The models of the contact law's cohesion and rolling slots (contact_laws.hpp), chosen by name in
// a scene (`cohesion: jkr`, `rolling: cdt`).
// The values come from the registry, contact_models.inc.
#define PTDOE_COHESION_MODEL(id, name, doc, parameter) id,
#define PTDOE_ROLLING_MODEL(id, name, doc, parameter)
enum class Cohesion {
#include "ptdoe/dem/contact_models.inc"
};
#undef PTDOE_COHESION_MODEL
#undef PTDOE_ROLLING_MODEL
#define PTDOE_COHESION_MODEL(id, name, doc, parameter)
#define PTDOE_ROLLING_MODEL(id, name, doc, parameter) id,
// cdt: one constant torque mu_r R* F_n against the relative rotation (LIGGGHTS's name); edem: EDEM's
// standard rolling friction, each particle's own torque mu_r R_i F_n against its own rotation.
enum class Rolling {
#include "ptdoe/dem/contact_models.inc"
};
#undef PTDOE_COHESION_MODEL
#undef PTDOE_ROLLING_MODEL
// The load JKR's Coulomb and rolling limits see: effective, |F_JKR + 2 F_po| (Thornton and Yin: the
// force measured from the pull-off point, so an adhesion-held contact resists sliding); repulsive,
// max(F_JKR, 0) (no resistance at zero applied load: a powder held by adhesion creeps and never
// settles); hertzian, the repulsive term 4 E* a^3 / (3 R*) of the JKR force, 4 F_po at zero applied
// load (EDEM's manual: its friction "depends on the positive repulsive part" of the JKR force).
enum class JkrLoad { effective, repulsive, hertzian };
// Which radius gives a JKR contact's normal and tangential stiffness (and so its damping):
// contact_radius, the JKR contact radius a (the adhesive contact's own elastic response, finite in
// tension down to the tear-off); overlap, Hertz-Mindlin's sqrt(R* delta) from the overlap, none
// where the contact is stretched beyond touching (EDEM's "Hertz-Mindlin with JKR", whose manual
// computes the tangential elastic force and both dampings as Hertz-Mindlin does).
enum class JkrStiffness { contact_radius, overlap };

// What a pair of materials shares in contact. A cohesion model's parameter must be zero unless that
// model is chosen (the engine refuses it otherwise).
struct Interaction {
  double restitution = 0.5;
  double friction = 0.34;          // Coulomb (static = dynamic)
  double rolling_friction = 0.05;  // dimensionless coefficient: torque = mu_r * R* * F_n
  double work_of_adhesion = 0.0;   // JKR Gamma [J/m2]; 0 = no cohesion
  // Simplified JKR (LIGGGHTS's `cohesion sjkr`): an attraction k A while the surfaces overlap, A the
  // area of the circle where they cut; k [J/m3], 0 = none. Exclusive with work_of_adhesion. The
  // Coulomb and rolling limits take the Hertz force without it, as LIGGGHTS 3.8 does by default.
  double cohesion_energy_density = 0.0;
  Cohesion cohesion = Cohesion::none;
  Rolling rolling = Rolling::cdt;
  JkrLoad jkr_load = JkrLoad::effective;
  JkrStiffness jkr_stiffness = JkrStiffness::contact_radius;
};

// Interactions for C++ callers, each naming its cohesion model (rolling: cdt).
inline Interaction hertz_interaction(double restitution, double friction, double rolling_friction) {
  return {restitution, friction, rolling_friction, 0.0, 0.0, Cohesion::none};
}
inline Interaction jkr_interaction(double restitution, double friction, double rolling_friction, double work_of_adhesion) {
  return {restitution, friction, rolling_friction, work_of_adhesion, 0.0, Cohesion::jkr};
}
inline Interaction sjkr_interaction(double restitution, double friction, double rolling_friction, double energy_density) {
  return {restitution, friction, rolling_friction, 0.0, energy_density, Cohesion::sjkr};
}
inline Interaction dmt_interaction(double restitution, double friction, double rolling_friction, double work_of_adhesion) {
  return {restitution, friction, rolling_friction, work_of_adhesion, 0.0, Cohesion::dmt};
}

// Effective moduli of a pair: 1/E* = sum (1 - nu^2) / E, 1/G* = sum 2 (2 - nu)(1 + nu) / E.
double effective_youngs_modulus(const Material& a, const Material& b);
double effective_shear_modulus(const Material& a, const Material& b);

// Hertz normal force 4/3 E* sqrt(R*) delta^(3/2) and the tangent stiffnesses of Mindlin's model,
// S_n = 2 E* sqrt(R* delta) and S_t = 8 G* sqrt(R* delta).
double hertz_force(double e_star, double r_star, double overlap);
double normal_stiffness(double e_star, double r_star, double overlap);
double tangential_stiffness(double g_star, double r_star, double overlap);

// Damping as in Hertz-Mindlin codes: F = -2 sqrt(5/6) zeta sqrt(S m*) v, with zeta from the
// coefficient of restitution. With that scaling the Hertz rebound is the one the linear-spring
// mapping zeta = -ln e / sqrt(ln^2 e + pi^2) gives, whatever the speed; here zeta is found by
// bisection on the integrated dimensionless impact, which checks that (a test: within 3e-5).
double damping_ratio_for_restitution(double restitution);
// The restitution that damping ratio `zeta` gives a Hertz contact (independent of velocity).
double restitution_for_damping_ratio(double zeta);
// damping_coefficient, the slot's force per velocity: models/damping_viscous.hpp.

// Duration of an elastic Hertz impact at approach speed v: 2.868266 (m*^2 / (R* E*^2 v))^(1/5).
double hertz_contact_duration(double reduced_mass, double r_star, double e_star, double speed);

// JKR (seed 002, eq. 4-7): pull-off force 3/2 pi R* Gamma; tear-off approach
// (3 F_po^2 / (16 R* E*^2))^(1/3); force and approach as functions of the contact radius a.
inline double jkr_pull_off_force(double r_star, double work_of_adhesion) { return 1.5 * std::numbers::pi * r_star * work_of_adhesion; }
double jkr_tear_off_distance(double r_star, double e_star, double work_of_adhesion);
double jkr_force_of_radius(double a, double r_star, double e_star, double work_of_adhesion);
double jkr_approach_of_radius(double a, double r_star, double e_star, double work_of_adhesion);
// The contact radius on the stable branch for an approach delta >= -tear-off distance (Newton).
double jkr_contact_radius(double overlap, double r_star, double e_star, double work_of_adhesion);
// The same, by Newton's method from the radius of the previous step (`guess`); falls back to the
// robust solution when the guess is unusable or lies near the branch's end.
double jkr_contact_radius_from(double overlap, double r_star, double e_star, double work_of_adhesion, double guess);

// The hot-loop forms, with the pair's constants computed once: c = sqrt(2 pi Gamma / E*), so that
// delta(a) = a^2 / R* - c sqrt(a) and F(a) = E* a (4 a^2 / (3 R*) - 2 c sqrt(a)).
struct JkrConstants {
  double e_star = 0.0, gamma = 0.0, c = 0.0;
  JkrConstants() = default;
  JkrConstants(double e_star_, double gamma_);
};
inline double jkr_force_fast(double a, double r_star, const JkrConstants& k) {
  return k.e_star * a * (4.0 * a * a / (3.0 * r_star) - 2.0 * k.c * std::sqrt(a));
}
// A JKR contact's radius and force at an approach, on the stable branch.
struct JkrContact {
  double radius = 0.0, force = 0.0;
};
// Newton's method for the contact radius runs on s = sqrt(a), in which delta = s^4 / R* - c s is a
// polynomial, so that a step takes no square root, nor does the force E* s^2 (4 s^4 / (3 R*) - 2 c s).
// One step toward delta = overlap from s (1 / R* given): moves s, and returns 1 with the root in
// `root` once the step is below 5e-9 s (Newton converges quadratically here, so the error is then
// of order 1e-16 s), 0 to go on, or -1 where the step is unusable (at or below the branch's end
// a_min, where 4 s^3 / R* = c, or past zero: the robust solver decides). Selects, no branches: the
// pair pass runs it over a batch of contacts in vector lanes, the scalar callers one by one.
inline int jkr_newton_step(double& s, double overlap, double inverse_r, double c, double& root) {
  const double s2 = s * s;
  const double f = s2 * s2 * inverse_r - c * s - overlap;
  const double df = 4.0 * s2 * s * inverse_r - c;
  const double next = s - f / df;
  const bool usable = (df > 0.0) & (next > 0.0);
  const bool converged = usable & (std::abs(next - s) <= 5e-9 * s);
  root = converged ? next : root;
  s = usable ? next : s;
  return converged ? 1 : usable ? 0 : -1;
}
// The most Newton steps from the last step's radius before the robust solver takes over.
inline constexpr int kJkrNewtonSteps = 8;
// The contact at Newton's converged root s = sqrt(a).
inline JkrContact jkr_contact_of_root(double root, double inverse_r, double e_star, double c) {
  const double a = root * root;
  return {a, e_star * a * (4.0 / 3.0 * a * a * inverse_r - 2.0 * c * root)};
}
// The contact by the robust solver (jkr_contact_radius), where Newton from the last radius fails.
inline JkrContact jkr_contact_robust(double overlap, double r_star, const JkrConstants& k) {
  const double a = jkr_contact_radius(overlap, r_star, k.e_star, k.gamma);
  return {a, jkr_force_fast(a, r_star, k)};
}
// As jkr_contact_radius_from, with the force; inline since it runs for every cohesive contact at
// every step.
inline JkrContact jkr_contact_fast(double overlap, double r_star, const JkrConstants& k, double guess) {
  if (guess > 0.0) {
    const double inverse_r = 1.0 / r_star;
    double s = std::sqrt(guess), root = 0.0;
    for (int i = 0; i < kJkrNewtonSteps; ++i) {
      const int state = jkr_newton_step(s, overlap, inverse_r, k.c, root);
      if (state > 0) return jkr_contact_of_root(root, inverse_r, k.e_star, k.c);
      if (state < 0) break;
    }
  }
  return jkr_contact_robust(overlap, r_star, k);
}
// The simplified JKR's areas (sjkr_contact_area, sjkr_wall_contact_area): models/cohesion_sjkr.hpp.

// Normal JKR force at an approach (positive repulsive), on the stable branch.
double jkr_force(double overlap, double r_star, double e_star, double work_of_adhesion);

// Schiller-Naumann drag on a sphere of diameter d at relative speed v in a fluid:
// F = 3 pi mu d v (1 + 0.15 Re^0.687), Re = rho d v / mu (valid to Re ~ 1000).
double schiller_naumann_drag(double diameter, double speed, double fluid_density, double fluid_viscosity);

// The speed at which that drag holds a sphere of diameter d and solid density rho up against
// gravity g (Stokes's rho g d^2 / (18 mu) where Re << 1).
double terminal_speed(double diameter, double density, double gravity, double fluid_density, double fluid_viscosity);

// Rayleigh time of the smallest particle: pi r / (0.8766 + 0.163 nu) sqrt(rho / G).
double rayleigh_time(double radius, const Material& material);

// The largest omega dt at which the engine's synchronised step keeps a damped oscillator
// x'' = -omega^2 x - 2 zeta omega u stable, u being the velocity the damping sees (the half-step
// velocity advanced by half a step of the old acceleration): 2 without damping, less with it
// (0.96 at zeta = 0.4), because that velocity lags.
double synchronized_stability_limit(double zeta);

// A time step bound for cohesive contacts, which the Rayleigh time (a Hertz wave speed) misses: a
// JKR contact holds its zero-load radius a0 = (9 pi Gamma R*^2 / (2 E*))^(1/3) however lightly it
// is loaded, so a small particle glued to its neighbours carries a tangential stiffness 8 G* a0
// per contact, which together with its rotation (inverse mass 1/m + r^2/I = 3.5/m) makes the
// fastest, and most damped, mode of a packing. For a particle of radius r against a much larger one
// or a wall (R* = r) with `coordination` such contacts the bound is
// synchronized_stability_limit(zeta_mode) / omega, omega^2 = coordination 3.5 k_t / m,
// zeta_mode = 2 sqrt(5/6) zeta sqrt(3.5) / 2. Infinite without cohesion.
double cohesive_time_step(double radius, const Material& particle, const Material& other, const Interaction& contact,
                          double coordination = 6.0);

}  // namespace ptdoe::dem
