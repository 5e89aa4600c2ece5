// The scene `dem.drum`: the avalanche angle in a rotating drum (the test a revolution powder
// analyser makes). A slice of a horizontal drum (axis along y, periodic in y) is part filled with
// powder that settles; the drum then turns steadily and the angle of the powder's surface is
// followed: it steepens as the drum lifts the bed until the bed fails and avalanches back.
//
// The engine works in the drum's own frame: the drum's wall stands still, gravity turns against
// the rotation, and the frame's Coriolis and centrifugal forces act on every particle (see
// EngineSettings::frame_spin), which is exact for a steady rotation and needs no moving curved wall.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"
#include "ptdoe/dem/repose.hpp"
#include "ptdoe/dem/scene_parts.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem {

using sim::Dimension;

namespace {

constexpr double kPi = std::numbers::pi;

// The responses of a history of surface angles: the avalanches' onsets, what they fall to, the
// angle from the first onset on (with the diagnostics and notes they need).
sim::TrialOutcome angles_outcome(const std::vector<double>& angles, const sim::ParameterSet& p) {
  const Avalanches found = find_avalanches(angles, p.number("measure.drop"));
  const bool none = found.peaks.empty();
  const double steepest = *std::max_element(angles.begin(), angles.end());
  if (none && p.flag("measure.require_avalanche")) {
    throw SimulationError(fmt::format("no avalanche in {:.3g} revolutions (the surface rose from {:.1f} to at most {:.1f} deg): turn "
                                      "further, or slower if the powder flows continuously",
                                      p.number("rotation.revolutions"), angles.front() * 180.0 / kPi, steepest * 180.0 / kPi));
  }
  auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
  };
  sim::TrialOutcome out;
  out.responses["avalanche_angle"] = none ? steepest : mean(found.peaks);
  out.responses["rest_angle"] = found.rests.empty() ? std::nan("") : mean(found.rests);
  // The dynamic angle: the mean surface angle from the first avalanche on.
  std::size_t first = 0;
  while (first < angles.size() && angles[first] < (none ? steepest : found.peaks.front())) ++first;
  out.responses["dynamic_angle"] = mean(std::vector<double>(angles.begin() + static_cast<long>(first), angles.end()));
  out.diagnostics["avalanches"] = static_cast<double>(found.peaks.size());
  out.diagnostics["first_avalanche_angle"] = none ? std::nan("") : found.peaks.front();
  out.diagnostics["avalanche_angle_sd"] = found.peak_spread();  // within the run (NaN below two avalanches)
  out.diagnostics["initial_angle"] = angles.front();
  if (none) {
    out.notes["avalanche_angle"] = "no avalanche: the steepest angle the surface reached (a lower bound)";
  } else if (found.rests.empty()) {
    out.notes["rest_angle"] = "the run ended inside the only avalanche: no rest angle";
  }
  return out;
}

class DrumScene final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& scene, const sim::TrialContext& context) override {
    const sim::ParameterSet p = coarse_grained(scene, "particles", {"contact", "wall_contact"});
    const auto start = std::chrono::steady_clock::now();
    const double radius = p.number("drum.radius"), width = p.number("drum.width");
    const int sides = static_cast<int>(p.integer("drum.sides"));
    const Material particle = material_of(p, "material");
    const Material wall = material_of(p, "wall_material");
    const Interaction pp = interaction_of(p, "contact");
    const Interaction pw = interaction_of(p, "wall_contact");
    std::mt19937_64 random(context.seed);

    // The powder: its solid volume a fraction `fill` of the drum's, placed loosely in the square
    // around the drum's section (4/pi of it, since only what lies inside the circle is kept).
    const double drum_volume = kPi * radius * radius * width;
    const std::vector<double> radii = sample_radii_for_volume(p, "particles", 4.0 / kPi * p.number("fill") * drum_volume, random);
    const double d_max = p.number("particles.d_max");
    if (width < d_max) {
      throw sim::InvalidParameters(fmt::format("drum.width ({:.3g} um) must be at least the largest particle ({:.3g} um)", width * 1e6,
                                               d_max * 1e6));
    }
    std::vector<Placement> placed;
    try {
      placed = insert_without_overlap(radii, {-radius, -0.5 * width, -radius}, {radius, 0.5 * width, radius}, random, 2000, true);
    } catch (const std::runtime_error& error) {
      throw sim::InvalidParameters(fmt::format("fill {} cannot be placed loosely in the drum ({}): lower it", p.number("fill"), error.what()));
    }
    EngineSettings settings;
    double r_min = placed.front().radius;
    for (const auto& q : placed) r_min = std::min(r_min, q.radius);
    settings.time_step = scene_time_step(p.number("time_step_fraction"), r_min, particle, wall, pp, pw);
    settings.threads = static_cast<int>(p.integer("threads"));
    settings.sort_every = 10;  // contact partners close in memory
    settings.skin = p.number("skin");
    settings.air_drag = p.flag("air_drag");
    settings.periodic_y = true;
    settings.period_low_y = -0.5 * width;
    settings.period_high_y = 0.5 * width;
    Engine engine({particle, wall}, {{pp, pw}, {pw, pw}}, settings);
    attach_snapshots(engine, p, context);
    // The drum's wall: thin plates round the circle in (x, z), extruded along z x x = +y across the period.
    for (Wall& plate : ring_of_plates(radius, 0.05 * radius, sides, 0.5, {1, 0, 0}, {0, 0, 1}, -width, width)) engine.add_wall(std::move(plate));
    // The plates' flats lie inside the circle by up to R (1 - cos(pi / sides)).
    const double inner = radius * std::cos(kPi / sides);
    for (const auto& q : placed) {
      if (std::hypot(q.centre.x, q.centre.z) + q.radius < inner) engine.add_particle(q.centre, q.radius, 0);
    }
    const std::size_t count = engine.particles().size();
    if (count < 10) throw sim::InvalidParameters(fmt::format("only {} particles fit in the drum: raise fill", count));

    // Settle with the drum at rest until 99 % of the particles are slower than the rest speed.
    const double dt = settings.time_step;
    const long settle_steps = settle(engine, p.number("settle.min_time"), p.number("settle.max_time"), p.number("settle.rest_speed"), context,
                                     "the powder in the drum");

    // Turn: the bed starts at rest in the drum's frame, i.e. turning with the drum.
    const double omega = 2.0 * kPi * p.number("rotation.speed");
    const double g = 9.81;
    engine.set_frame_spin({0.0, omega, 0.0});
    const double turn = 2.0 * kPi * p.number("rotation.revolutions");
    const long turn_steps = std::lround(turn / omega / dt);
    const long sample = std::max(1L, std::lround(p.number("measure.interval") / dt));
    const double half_width = p.number("measure.half_width") * radius;
    const int bins = static_cast<int>(p.integer("measure.bins"));
    const double t0 = engine.time();
    std::vector<double> history, angles;
    auto measure = [&] {
      const double tilt = omega * (engine.time() - t0);
      const auto& q = engine.particles();
      std::vector<Vec3> centres;
      for (std::size_t i = 0; i < q.size(); ++i) centres.push_back(q.position(i));
      const SlopeFit fit = drum_surface(centres, q.radius, tilt, half_width, bins);
      angles.push_back(fit.angle);
      history.insert(history.end(), {engine.time() - t0, tilt, fit.angle});
    };
    for (long s = 0; s < turn_steps; ++s) {
      if (s % sample == 0) {
        context.throw_if_cancelled();
        measure();
      }
      // Gravity seen from the drum: the laboratory's (0, 0, -g) turned back by the drum's angle.
      const double tilt = omega * (engine.time() - t0);
      engine.set_gravity({g * std::sin(tilt), 0.0, -g * std::cos(tilt)});
      engine.step();
    }
    measure();

    sim::TrialOutcome out = angles_outcome(angles, p);
    out.diagnostics["particles"] = static_cast<double>(count);
    out.diagnostics["particles_left"] = static_cast<double>(engine.particles().size());
    double solid = 0.0;
    for (double r : engine.particles().radius) solid += 4.0 / 3.0 * kPi * r * r * r;
    out.diagnostics["fill"] = solid / drum_volume;
    out.diagnostics["froude_number"] = omega * omega * radius / g;
    out.diagnostics["settle_time_s"] = static_cast<double>(settle_steps) * dt;
    out.diagnostics["steps"] = static_cast<double>(engine.steps());
    out.diagnostics["time_step_s"] = dt;
    out.diagnostics["time_step_rayleigh_fraction"] = dt / rayleigh_time(r_min, particle);
    out.diagnostics["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report_snapshots(engine, p, context, out);
    out.artifacts.push_back({"surface_angle", {history.size() / 3, 3}, std::move(history), "s, rad, rad", 0.0, {"time", "drum_angle", "surface_angle"}, {"s", "rad", "rad"}});
    return out;
  }
};

}  // namespace

sim::EngineInfo drum_engine_info() {
  sim::EngineInfo info;
  info.kind = "dem.drum";
  info.summary = "DEM: avalanche angle of a powder in a rotating drum (a periodic slice, in the drum's frame)";
  info.scene = sim::object_field("scene", {
      output_fields(),
      sim::object_field("drum", {
          sim::quantity_field("radius", Dimension::Length, "mm", "inner radius of the drum").above(0.0).def(0.5e-3),
          sim::quantity_field("width", Dimension::Length, "mm", "length of the periodic slice along the axis (at least d_max)").above(0.0).def(0.15e-3),
          sim::integer_field("sides", "flat plates that make the drum's wall").at_least(12).at_most(720).def(72.0),
      }, "the drum"),
      sim::real_field("fill", "solid volume of the powder / the drum's volume (0.25 is about half full)").above(0.0).at_most(0.4).def(0.25),
      sim::object_field("particles", powder_size_fields(), "the powder's sizes"),
      material_fields("material", 3820.0, 1e7, 0.3, "particle material (alumina at the paper's reduced G)"),
      material_fields("wall_material", 8000.0, 193e9 / (2.0 * 1.275), 0.275, "drum wall (steel 304: E = 193 GPa)"),
      interaction_fields("contact", 0.5, 0.34, 0.05, "particle-particle contact"),
      interaction_fields("wall_contact", 0.52, 0.2, 0.05, "particle-wall contact"),
      sim::object_field("rotation", {
          sim::quantity_field("speed", Dimension::Frequency, "rpm",
                              "rotation rate of the drum (slow enough that an avalanche ends long before the next begins)")
              .above(0.0).def(10.0 / 60.0),
          sim::real_field("revolutions", "how far the drum turns after the powder has settled").above(0.0).at_most(100.0).def(0.25),
      }, "the drum's rotation (about +y; the bed rises on the -x side)"),
      sim::object_field("settle", {
          sim::quantity_field("min_time", Dimension::Time, "ms", "least time the powder falls before the drum turns").at_least(0.0).def(10e-3),
          sim::quantity_field("max_time", Dimension::Time, "ms", "the trial stops if the powder has not settled by then").above(0.0).def(200e-3),
          sim::quantity_field("rest_speed", Dimension::Velocity, "mm/s", "settled: 99 % of the particles slower than this").above(0.0).def(5e-3),
      }, "the fill settling before the drum turns"),
      sim::object_field("measure", {
          sim::quantity_field("interval", Dimension::Time, "ms", "how often the surface angle is measured").above(0.0).def(0.5e-3),
          sim::real_field("half_width", "the surface is fitted across |x| < this fraction of the radius (laboratory frame)").above(0.0).at_most(1.0).def(0.5),
          sim::integer_field("bins", "bins across the fitted width (the highest top in each)").at_least(3).at_most(1000).def(16.0),
          sim::quantity_field("drop", Dimension::Angle, "deg", "an avalanche: the angle falls this far below its peak").above(0.0).def(2.0 * kPi / 180.0),
          sim::boolean_field("require_avalanche",
                             "stop with an error when the surface never avalanched (off: report the steepest angle reached as avalanche_angle)")
              .def(1.0),
      }, "the surface angle and the avalanches"),
      sim::real_field("time_step_fraction", "time step / Rayleigh time of the smallest particle (less where cohesion needs it)").above(0.0).at_most(1.0).def(0.3),
      sim::quantity_field("skin", Dimension::Length, "um", "Verlet skin").above(0.0).def(2e-6),
      coarse_grain_field(),
      sim::boolean_field("air_drag",
                         "Schiller-Naumann drag in air turning with the drum (the frame of the run; off: no drag term is evaluated)").def(0.0).added_later(),
      sim::integer_field("threads", "threads").at_least(1).def(1.0).neutral(),
  }, "settings of dem.drum");
  info.responses = {
      {"avalanche_angle", Dimension::Angle, "mean surface angle at the onset of the avalanches"},
      {"rest_angle", Dimension::Angle, "mean surface angle after the avalanches"},
      {"dynamic_angle", Dimension::Angle, "mean surface angle from the first avalanche on"},
  };
  info.check = [](const sim::ParameterSet& p) {
    check_powder(p, "particles");
    // In air the coarse grains fall faster: the rest speed is checked against theirs (and sjkr refused).
    check_rest_speed_in_air(coarse_grained(p, "particles", {"contact", "wall_contact"}), "particles", "material");
    check_interaction(p, "contact");
    check_interaction(p, "wall_contact");
  };
  info.make = [] { return std::make_unique<DrumScene>(); };
  return info;
}

}  // namespace ptdoe::dem
