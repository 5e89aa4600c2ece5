#pragma once
// Random polydisperse disc packings for the lattice model (seed 001's conclusion names them as the
// next step beyond its regular array): discs deposited one at a time between two vertical walls on
// a flat bottom, each falling straight down and then rolling over what it lands on until it rests
// on two supports (discs, a wall or the bottom) that straddle its centre, or on the bottom (the
// sequential deposition of Visscher and Bolsterli). Every contact of the result touches exactly (to
// round-off), and every disc is held against gravity.

#include <cstdint>
#include <functional>
#include <vector>

#include "ptdoe/lattice/truss.hpp"

namespace ptdoe::lattice {

struct Disc {
  Vec2 centre;
  double radius = 0.0;
};

// Throws std::invalid_argument unless the radii have a positive mean and a spread in [0, 1) and the
// largest disc fits in a box `width` wide (what both packings below need).
void check_disc_box(double width, double mean_radius, double spread);

// `count` discs of radii uniform in [mean (1 - spread), mean (1 + spread)] deposited between walls
// at x = 0 and x = width, the bottom at y = 0, their drop positions from `seed`. Throws
// std::invalid_argument for a disc wider than the box.
std::vector<Disc> deposit_discs(int count, double width, double mean_radius, double spread, std::uint64_t seed);

// A bed settled by the DEM engine (ptdoe::dem): `count` spheres of the grains' material, radii
// uniform in [mean (1 - spread), mean (1 + spread)], their centres in one vertical plane (no force
// leaves it, so the bed is exactly two-dimensional), dropped from a loose grid between frictionless
// walls at x = 0 and x = width onto a frictionless bottom at y = 0, settled under gravity, then
// pressed by `compaction` times gravity and settled again (a denser, better connected bed; 1: its
// weight alone). Friction is left out so that the bed is as dense as a pour makes it: held by
// friction a bed is looser and its network weaker. The discs overlap as the spheres did at the end
// (Hertz, a few per cent of a radius where the compaction is large); touches are overlaps.
struct SettleSettings {
  double density = 2650.0;          // quartz [kg/m3]
  double youngs_modulus = 6895e6;   // [Pa]
  double poisson_ratio = 0.25;
  double compaction = 1.0;          // the second settling's gravity over the first's
  double restitution = 0.3;         // the collisions' damping: enough to come to rest soon
  double phase_duration = 2.5;      // [s] of simulated time at most for each settling (the first after the pour has landed)
  std::function<void()> between_chunks;  // called every few hundred steps (a trial's cancellation check)
};
struct SettledBed {
  std::vector<Disc> discs;
  double kinetic_energy_ratio = 0.0;  // at the end: kinetic energy over count m g R (the rest reached)
  double max_overlap_ratio = 0.0;     // deepest overlap over the smaller radius
  long steps = 0;
};
// Throws std::invalid_argument for a disc wider than the box, and std::runtime_error where the
// engine stops the run (a sphere pressed through another, say) or the bed is still moving at the
// end of a settling (kinetic energy over 1e-5 of N m g R).
SettledBed settle_discs(int count, double width, double mean_radius, double spread, std::uint64_t seed, const SettleSettings& settings);

}  // namespace ptdoe::lattice
