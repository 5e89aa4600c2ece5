// A disc packing settled by the DEM engine: spheres in one plane poured into a box (packing.hpp).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/engine.hpp"
#include "ptdoe/lattice/packing.hpp"

namespace ptdoe::lattice {

// The kinetic energy over N m g R above which a settled bed counts as still moving.
constexpr double kMostKineticRatio = 1e-5;

SettledBed settle_discs(int count, double width, double mean_radius, double spread, std::uint64_t seed, const SettleSettings& settings) {
  check_disc_box(width, mean_radius, spread);
  if (!(settings.compaction >= 1.0)) throw std::invalid_argument("the compaction must be at least 1 (the bed's own weight)");
  const dem::Material grain{settings.density, settings.youngs_modulus, settings.poisson_ratio};
  const double largest = mean_radius * (1.0 + spread), smallest = mean_radius * (1.0 - spread);
  constexpr double g = 9.81;
  dem::EngineSettings engine_settings;
  engine_settings.time_step = 0.2 * dem::rayleigh_time(smallest, grain);
  engine_settings.gravity = {0.0, 0.0, -g};
  // The grains move a small fraction of their size between neighbour builds.
  engine_settings.skin = engine_settings.wall_skin = 0.1 * smallest;
  const dem::Interaction frictionless = dem::hertz_interaction(settings.restitution, 0.0, 0.0);
  dem::Engine engine({grain, grain}, {{frictionless, frictionless}, {frictionless, frictionless}}, engine_settings);
  // The DEM's x-z plane is the lattice's x-y plane.
  for (const auto& [point, normal] : {std::pair<dem::Vec3, dem::Vec3>{{0, 0, 0}, {0, 0, 1}}, {{0, 0, 0}, {1, 0, 0}}, {{width, 0, 0}, {-1, 0, 0}}}) {
    dem::Wall wall = dem::Wall::plane(point, normal);
    wall.material = 1;
    engine.add_wall(wall);
  }
  // A loose grid, a little more than the largest diameter apart, each sphere nudged sideways and
  // given a downward speed from the seed so that the pour is not a stack.
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pitch = 2.1 * largest;
  const int per_row = std::max(1, static_cast<int>(width / pitch));
  const double margin = 0.5 * (width - per_row * pitch);
  for (int i = 0; i < count; ++i) {
    const double r = mean_radius * (1.0 + spread * (2.0 * unit(random) - 1.0));
    const double x = margin + pitch * (i % per_row + 0.5) + (unit(random) - 0.5) * (pitch - 2.0 * largest);
    const double z = pitch * (i / per_row + 0.5);
    engine.add_particle({x, 0.0, z}, r, 0, {0.0, 0.0, -0.5 * std::sqrt(g * mean_radius) * unit(random)});
  }
  // Each settling runs until the kinetic energy is a small part of what a grain's fall through its
  // own radius gives (the bed at rest to the overlaps' scale), or for its duration at most.
  const double mass = settings.density * 4.0 / 3.0 * std::numbers::pi * mean_radius * mean_radius * mean_radius;
  SettledBed bed;
  const long chunk = 500;
  std::vector<double> gravity_factors{1.0};
  if (settings.compaction > 1.0) gravity_factors.push_back(settings.compaction);
  for (const double factor : gravity_factors) {
    engine.set_gravity({0.0, 0.0, -g * factor});
    const double rest = 1e-8 * count * mass * g * factor * mean_radius;
    // The first settling gives the pour time to land before the rest can count, and its duration
    // runs from there.
    const double earliest = engine.time() + (factor == 1.0 ? std::sqrt(2.0 * pitch * (count / per_row + 1) / g) : 0.1 * settings.phase_duration);
    const double until = (factor == 1.0 ? earliest : engine.time()) + settings.phase_duration;
    do {
      if (settings.between_chunks) settings.between_chunks();
      engine.run(chunk);
    } while (engine.time() < until && (engine.time() < earliest || engine.diagnostics().kinetic_energy > rest));
    bed.kinetic_energy_ratio = engine.diagnostics().kinetic_energy / (count * mass * g * factor * mean_radius);
    // Still moving at the end: its overlaps are not those of a bed at rest.
    if (!(bed.kinetic_energy_ratio <= kMostKineticRatio)) {
      throw std::runtime_error(fmt::format("the bed did not come to rest in {:.3g} s under {:.6g} times gravity (kinetic energy {:.3g} of N m g R, "
                                           "{:.0e} at most)",
                                           settings.phase_duration, factor, bed.kinetic_energy_ratio, kMostKineticRatio));
    }
  }
  const dem::Diagnostics d = engine.diagnostics();
  bed.max_overlap_ratio = d.max_overlap_ratio;
  bed.steps = engine.steps();
  const dem::Particles& p = engine.particles();
  if (p.size() != static_cast<std::size_t>(count)) throw std::runtime_error("spheres left the box while the bed settled");
  bed.discs.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) bed.discs.push_back({{p.x[i], p.z[i]}, p.radius[i]});
  return bed;
}

}  // namespace ptdoe::lattice
