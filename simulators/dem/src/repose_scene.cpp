// The scene `dem.repose`: the angle of repose by the lifted-cylinder method. Powder settles in a
// cylinder standing on the substrate (a ring of plates), the cylinder is lifted clear of it, the
// powder spreads into a heap that comes to rest, and the heap's slope is fitted to the tops of the particles in radial bins. The
// surface fits shared with the drum (repose.hpp) live here too.

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"
#include "ptdoe/dem/repose.hpp"
#include "ptdoe/dem/scene_parts.hpp"
#include "ptdoe/dem/size_distribution.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem {

using sim::Dimension;

namespace {
// The mean (NaN when empty) and the sample standard deviation, n - 1 form (NaN below two).
std::pair<double, double> mean_and_sample_sd(const std::vector<double>& values) {
  const std::size_t n = values.size();
  double sum = 0.0;
  for (const double v : values) sum += v;
  const double mean = n > 0 ? sum / static_cast<double>(n) : std::nan("");
  double squares = 0.0;
  for (const double v : values) squares += (v - mean) * (v - mean);
  return {mean, n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : std::nan("")};
}
}  // namespace

SlopeFit top_line_fit(const std::vector<double>& abscissa, const std::vector<double>& tops, double low, double high, int bins) {
  if (!(high > low) || bins < 3) throw std::invalid_argument("the fit needs a range with high > low and at least three bins");
  std::vector<double> top(static_cast<std::size_t>(bins), -std::numeric_limits<double>::infinity());
  const double width = (high - low) / bins;
  for (std::size_t i = 0; i < abscissa.size(); ++i) {
    const double b = std::floor((abscissa[i] - low) / width);
    if (!(b >= 0.0 && b < bins)) continue;
    auto& t = top[static_cast<std::size_t>(b)];
    t = std::max(t, tops[i]);
  }
  std::vector<double> x, y;
  for (int b = 0; b < bins; ++b) {
    if (!std::isfinite(top[static_cast<std::size_t>(b)])) continue;
    x.push_back(low + (b + 0.5) * width);
    y.push_back(top[static_cast<std::size_t>(b)]);
  }
  if (x.size() < 3) throw std::runtime_error("too few occupied bins to fit a slope");
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  SlopeFit out;
  out.slope = sxy / sxx;
  out.angle = std::atan(-out.slope);
  out.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 0.0;
  out.bins_used = static_cast<int>(x.size());
  return out;
}

SlopeFit heap_slope(const std::vector<Vec3>& centres, const std::vector<double>& radii, double inner, double outer, int bins) {
  std::vector<double> rho, tops;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    rho.push_back(std::hypot(centres[i].x, centres[i].y));
    tops.push_back(centres[i].z + radii[i]);
  }
  return top_line_fit(rho, tops, inner, outer, bins);
}

RestingParticles resting_particles(const std::vector<Vec3>& centres, const std::vector<double>& radii, const std::vector<Vec3>& velocities,
                                   double speed) {
  if (centres.size() != radii.size() || centres.size() != velocities.size())
    throw std::invalid_argument("resting_particles needs one radius and one velocity a centre");
  RestingParticles out;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    if (velocities[i].dot(velocities[i]) < speed * speed) {
      out.centres.push_back(centres[i]);
      out.radii.push_back(radii[i]);
    } else {
      ++out.left_out;
    }
  }
  return out;
}

SectorSlopes heap_sector_slopes(const std::vector<Vec3>& centres, const std::vector<double>& radii, double inner, double outer, int bins,
                                int sectors) {
  if (sectors < 1) throw std::invalid_argument("the sector fits need at least one sector");
  std::vector<std::vector<double>> rho(static_cast<std::size_t>(sectors)), tops(static_cast<std::size_t>(sectors));
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const double phi = std::atan2(centres[i].y, centres[i].x) + std::numbers::pi;  // 0 .. 2 pi
    const int s = std::min(sectors - 1, static_cast<int>(phi / (2.0 * std::numbers::pi) * sectors));
    rho[static_cast<std::size_t>(s)].push_back(std::hypot(centres[i].x, centres[i].y));
    tops[static_cast<std::size_t>(s)].push_back(centres[i].z + radii[i]);
  }
  SectorSlopes out;
  for (int s = 0; s < sectors; ++s) {
    try {
      out.angles.push_back(top_line_fit(rho[static_cast<std::size_t>(s)], tops[static_cast<std::size_t>(s)], inner, outer, bins).angle);
    } catch (const std::runtime_error&) {  // too few occupied bins in this sector: left out
    }
  }
  std::tie(out.mean, out.spread) = mean_and_sample_sd(out.angles);
  return out;
}

SlopeFit drum_surface(const std::vector<Vec3>& centres, const std::vector<double>& radii, double tilt, double half_width, int bins) {
  // A turn by `tilt` about +y: x' = x cos + z sin, z' = -x sin + z cos.
  const double c = std::cos(tilt), s = std::sin(tilt);
  std::vector<double> across, tops;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    across.push_back(c * centres[i].x + s * centres[i].z);
    tops.push_back(-s * centres[i].x + c * centres[i].z + radii[i]);
  }
  return top_line_fit(across, tops, -half_width, half_width, bins);
}

Avalanches find_avalanches(const std::vector<double>& angles, double drop) {
  Avalanches out;
  // The series starts as an avalanche ends: the surface must first rise `drop` above its lowest
  // angle. A freshly settled bed that slumps as the drum starts was never lifted to failure, and
  // its drop is no avalanche; the start's low is no rest angle either.
  bool falling = true;  // inside an avalanche (or the start): looking for the rest angle
  double extreme = angles.empty() ? 0.0 : angles.front();
  for (double a : angles) {
    if (!falling) {
      extreme = std::max(extreme, a);
      if (a < extreme - drop) {
        out.peaks.push_back(extreme);
        falling = true;
        extreme = a;
      }
    } else {
      extreme = std::min(extreme, a);
      if (a > extreme + drop) {
        if (!out.peaks.empty()) out.rests.push_back(extreme);  // the first rise ends the start, no avalanche
        falling = false;
        extreme = a;
      }
    }
  }
  return out;
}

double Avalanches::peak_spread() const { return mean_and_sample_sd(peaks).second; }

namespace {

class ReposeScene final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& scene, const sim::TrialContext& context) override {
    const sim::ParameterSet p = coarse_grained(scene, "particles", {"contact", "wall_contact"});
    const auto start = std::chrono::steady_clock::now();
    const double radius = p.number("cylinder.radius"), height = p.number("cylinder.height");
    const Material particle = material_of(p, "material");
    const Material steel = material_of(p, "wall_material");
    const Interaction pp = interaction_of(p, "contact");
    const Interaction pw = interaction_of(p, "wall_contact");
    // On `floor: powder` the heap rests on a plane of its own material and contact (material 2).
    const bool powder_floor = p.text("floor") == "powder";
    std::mt19937_64 random(context.seed);
    const std::vector<double> radii = sample_radii(p, "particles", random);
    // Fill the square around the cylinder's section loosely (30 % solid, which random insertion
    // reaches) up to the height that volume needs, then keep what lies inside the circle; the
    // cylinder must be at least that tall.
    double volume = 0.0;
    for (double r : radii) volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double fill = volume / (0.3 * 4.0 * radius * radius);
    if (fill > height) {
      throw sim::InvalidParameters(fmt::format("{} particles fill the cylinder loosely to {:.3g} mm, above its height {:.3g} mm: "
                                               "make it taller or use fewer particles",
                                               radii.size(), fill * 1e3, height * 1e3));
    }
    const auto placed = insert_without_overlap(radii, {-radius, -radius, 0.0}, {radius, radius, fill}, random, 2000);
    double r_min = placed.front().radius;
    for (const auto& q : placed) r_min = std::min(r_min, q.radius);
    EngineSettings settings;
    // The Rayleigh fraction, unless cohesive contacts need less (a calibration raises Gamma).
    settings.time_step = scene_time_step(p.number("time_step_fraction"), r_min, particle, steel, pp, pw);
    settings.threads = static_cast<int>(p.integer("threads"));
    settings.sort_every = 10;  // contact partners close in memory
    settings.skin = p.number("skin");
    settings.air_drag = p.flag("air_drag");
    // The powder floor's cohesive step is the particles' own against a plane, which
    // scene_time_step already takes (cohesive_time_step's radius is a sphere's on a plane).
    Engine engine = powder_floor ? Engine({particle, steel, particle}, {{pp, pw, pp}, {pw, pw, pw}, {pp, pw, pw}}, settings)
                                 : Engine({particle, steel}, {{pp, pw}, {pw, pw}}, settings);
    attach_snapshots(engine, p, context);
    Wall floor = Wall::plane({0, 0, 0}, {0, 0, 1});
    floor.material = powder_floor ? 2 : 1;
    engine.add_wall(floor);
    // The cylinder: thin plates round the circle in (x, y), extruded along y x x = -z from -1.5
    // height to 0, i.e. z from 0 to 1.5 height.
    const int plates = 24;
    for (Wall& plate : ring_of_plates(radius, 0.05 * radius, plates, 0.0, {1, 0, 0}, {0, 1, 0}, -1.5 * height, 0.0)) engine.add_wall(std::move(plate));
    for (const auto& q : placed) {
      if (std::hypot(q.centre.x, q.centre.y) + q.radius < radius) engine.add_particle(q.centre, q.radius, 0);
    }
    // The column settles in the standing cylinder; then the cylinder rises until its bottom has
    // cleared the column's top by the largest particle, and the heap comes to rest.
    const double min_settle = p.number("settle.min_time"), max_settle = p.number("settle.max_time"), rest_speed = p.number("settle.rest_speed");
    const long fill_steps = settle(engine, min_settle, max_settle, rest_speed, context, "the powder in the cylinder");
    double top = 0.0, d_max = 0.0;
    for (std::size_t i = 0; i < engine.particles().size(); ++i) {
      top = std::max(top, engine.particles().z[i] + engine.particles().radius[i]);
      d_max = std::max(d_max, 2.0 * engine.particles().radius[i]);
    }
    const double lift_speed = p.number("lift_speed");
    for (int k = 1; k <= plates; ++k) {
      engine.wall_motion(static_cast<std::size_t>(k)).velocity = {0.0, 0.0, lift_speed};
      engine.wall_motion(static_cast<std::size_t>(k)).start = engine.time();
    }
    const long lift_steps = std::lround((top + d_max) / lift_speed / settings.time_step);
    for (long s = 0; s < lift_steps; ++s) {
      if (s % 1000 == 0) context.throw_if_cancelled();
      engine.step();
    }
    // The cylinder is gone once clear (a plate that kept rising would carry what sticks to it).
    for (int k = 1; k <= plates; ++k) engine.replace_wall(static_cast<std::size_t>(k), Wall::plane({0.0, 0.0, 10.0}, {0.0, 0.0, -1.0}));
    const long rest_steps = settle(engine, p.number("rest_time"), max_settle, rest_speed, context, "the heap");
    const auto& q = engine.particles();
    std::vector<Vec3> centres;
    std::vector<double> rs;
    std::vector<Vec3> velocities;
    for (std::size_t i = 0; i < q.size(); ++i) {
      centres.push_back(q.position(i));
      rs.push_back(q.radius[i]);
      velocities.push_back(q.velocity(i));
    }
    // The heap's radius: 95 % of the particles lie within it (a few strays roll far).
    std::vector<double> distance;
    for (std::size_t i = 0; i < q.size(); ++i) distance.push_back(std::hypot(q.x[i], q.y[i]));
    std::sort(distance.begin(), distance.end());
    const double extent = distance[static_cast<std::size_t>(0.95 * static_cast<double>(distance.size() - 1))];
    const RestingParticles surface = resting_particles(centres, rs, velocities, rest_speed);
    const double inner = p.number("fit.inner") * extent, outer = p.number("fit.outer") * extent;
    const SlopeFit fit = heap_slope(surface.centres, surface.radii, inner, outer, 12);
    const SectorSlopes sectors = heap_sector_slopes(surface.centres, surface.radii, inner, outer, 12, 8);
    sim::TrialOutcome out;
    out.responses["repose_angle"] = fit.angle;
    out.responses["repose_angle_sectors"] = sectors.mean;
    out.diagnostics["repose_angle_sector_sd"] = sectors.spread;
    out.diagnostics["sectors_fitted"] = static_cast<double>(sectors.angles.size());
    out.diagnostics["moving_particles_left_out"] = static_cast<double>(surface.left_out);
    if (extent < 1.05 * radius) {
      // Cohesion held the column up: its flank is the ring's vertical wall, not a slope (and 90 deg
      // keeps the response growing with Gamma, as a calibration needs).
      out.responses["repose_angle"] = 0.5 * std::numbers::pi;
      out.responses["repose_angle_sectors"] = 0.5 * std::numbers::pi;
      out.stand_ins = {"repose_angle", "repose_angle_sectors"};
      out.notes["repose_angle"] = "the column stood by itself (heap radius within 1.05 ring radii): reported as 90 deg, a stand-in, "
                                  "not a slope; a wider ring or less cohesion gives one";
    }
    out.responses["fit_r2"] = fit.r2;
    out.responses["heap_radius"] = extent;
    out.diagnostics["particles"] = static_cast<double>(q.size());
    out.diagnostics["steps"] = static_cast<double>(engine.steps());
    out.diagnostics["fill_settle_time_s"] = static_cast<double>(fill_steps) * settings.time_step;
    out.diagnostics["heap_settle_time_s"] = static_cast<double>(rest_steps) * settings.time_step;
    out.diagnostics["time_step_s"] = settings.time_step;
    out.diagnostics["bins_used"] = fit.bins_used;
    out.diagnostics["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report_snapshots(engine, p, context, out);
    return out;
  }
};

}  // namespace

sim::EngineInfo repose_engine_info() {
  sim::EngineInfo info;
  info.kind = "dem.repose";
  info.summary = "DEM: angle of repose by lifting a cylinder of powder off the substrate";
  info.scene = sim::object_field("scene", {
      output_fields(),
      sim::object_field("cylinder", {
          sim::quantity_field("radius", Dimension::Length, "mm", "inner radius of the cylinder").above(0.0).def(0.25e-3),
          sim::quantity_field("height", Dimension::Length, "mm", "height of the cylinder's wall").above(0.0).def(1.5e-3),
      }, "the cylinder"),
      powder_fields("particles", 1500.0, 10.0, "particles generated (those outside the circle are dropped)", {}, "the powder"),
      material_fields("material", 3820.0, 1e7, 0.3, "particle material (alumina at the paper's reduced G)"),
      material_fields("wall_material", 8000.0, 193e9 / (2.0 * 1.275), 0.275, "cylinder and substrate (steel 304: E = 193 GPa)"),
      interaction_fields("contact", 0.5, 0.34, 0.05, "particle-particle contact"),
      interaction_fields("wall_contact", 0.52, 0.2, 0.05, "particle-steel contact"),
      sim::choice_field("floor", {"steel", "powder"},
                        "what the heap rests on: steel (the substrate, a smooth plate with wall_contact's law, on which a heap's "
                        "base can slide out) or powder (a plane of the particles' own material and contact law, as a base covered "
                        "with the powder, its roughness left out)")
          .def(std::string("steel"))
          .added_later(),
      sim::quantity_field("lift_speed", Dimension::Velocity, "mm/s", "speed at which the cylinder rises once the fill has settled").above(0.0).def(0.05),
      sim::quantity_field("rest_time", Dimension::Time, "ms", "least time after the lift before the heap counts as at rest").at_least(0.0).def(5e-3),
      sim::object_field("settle", {
          sim::quantity_field("min_time", Dimension::Time, "ms", "least time the fill falls before the cylinder rises").at_least(0.0).def(2e-3),
          sim::quantity_field("max_time", Dimension::Time, "ms", "the trial stops if the fill or the heap has not settled by then").above(0.0).def(300e-3),
          sim::quantity_field("rest_speed", Dimension::Velocity, "mm/s", "settled: 99 % of the particles slower than this").above(0.0).def(5e-3),
      }, "when the fill and the heap count as at rest"),
      sim::real_field("time_step_fraction", "time step / Rayleigh time of the smallest particle (less where cohesion needs it)").above(0.0).at_most(1.0).def(0.2),
      sim::quantity_field("skin", Dimension::Length, "um", "Verlet skin").above(0.0).def(2e-6),
      coarse_grain_field(),
      sim::boolean_field("air_drag", "Schiller-Naumann drag in still air (seed 002's spreading runs have it; off: no drag term is evaluated)").def(0.0).added_later(),
      sim::integer_field("threads", "threads").at_least(1).def(1.0).neutral(),
      sim::object_field("fit", {
          sim::real_field("inner", "fit from this fraction of the heap radius").at_least(0.0).below(1.0).def(0.25),
          sim::real_field("outer", "to this fraction").above(0.0).at_most(1.0).def(0.85),
      }, "the radial range of the slope fit"),
  }, "settings of dem.repose");
  info.responses = {
      {"repose_angle", Dimension::Angle, "angle of the heap's flank"},
      {"repose_angle_sectors", Dimension::Angle,
       "the flank's angle fitted in each of 8 sectors of azimuth on its own, averaged (repose_angle fits the highest tops over every "
       "azimuth, which lean to the heap's steepest side)"},
      {"fit_r2", Dimension::Dimensionless, "R^2 of the flank's straight-line fit"},
      {"heap_radius", Dimension::Length, "radius within which 95 % of the particles lie"},
  };
  info.check = [](const sim::ParameterSet& p) {
    if (p.number("fit.inner") >= p.number("fit.outer")) throw sim::InvalidParameters("fit.inner must be below fit.outer");
    check_powder(p, "particles");
    // In air the coarse grains fall faster: the rest speed is checked against theirs (and sjkr refused).
    check_rest_speed_in_air(coarse_grained(p, "particles", {"contact", "wall_contact"}), "particles", "material");
    check_interaction(p, "contact");
    check_interaction(p, "wall_contact");
  };
  info.make = [] { return std::make_unique<ReposeScene>(); };
  return info;
}

}  // namespace ptdoe::dem
