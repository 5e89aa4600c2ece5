// The scene `dem.bed`: powder poured into a box (optionally periodic in y) and left to settle;
// its responses are the packing fraction in a horizontal slab and the coordination number. It is
// the poured bed of the LIGGGHTS baseline when started from the baseline's insertion state.

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/packing.hpp"
#include "ptdoe/dem/scene_parts.hpp"
#include "ptdoe/dem/size_distribution.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem {

using sim::Dimension;

namespace {

class BedScene final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    const auto start = std::chrono::steady_clock::now();
    const Vec3 box{p.number("box.x"), p.number("box.y"), p.number("box.z")};
    const bool periodic = p.flag("box.periodic_y");
    DumpState loaded;
    std::mt19937_64 random(context.seed);
    if (!p.text("particles.from_file").empty()) {
      try {
        loaded = read_liggghts_dump(p.text("particles.from_file"), p.integer("particles.from_file_timestep"));
      } catch (const std::runtime_error& error) {
        throw sim::InvalidParameters(std::string("particles.from_file: ") + error.what());
      }
    } else {
      const std::vector<double> radii = sample_radii(p, "particles", random);
      loaded.placements = insert_without_overlap(radii, {0.0, 0.0, p.number("insertion.z_low")},
                                                 {box.x, box.y, p.number("insertion.z_high")}, random, 1000, periodic);
      loaded.velocities.assign(loaded.placements.size(), {0.0, 0.0, p.number("insertion.velocity_z")});
    }
    const Material particle = material_of(p, "material");
    const Material wall = material_of(p, "wall_material");
    double r_min = loaded.placements.front().radius;
    for (const auto& q : loaded.placements) r_min = std::min(r_min, q.radius);
    EngineSettings settings;
    settings.time_step = p.number("time_step_fraction") * rayleigh_time(r_min, particle);
    settings.skin = p.number("skin");
    settings.air_drag = p.flag("air_drag");
    settings.threads = static_cast<int>(p.integer("threads"));
    settings.sort_every = 10;  // contact partners close in memory
    settings.periodic_y = periodic;
    settings.period_high_y = box.y;
    settings.remove_outside = true;
    settings.domain_low = {-box.x, periodic ? -1.0 : -box.y, -box.z};
    settings.domain_high = {2 * box.x, periodic ? 1.0 : 2 * box.y, 2 * box.z};
    Engine engine({particle, wall}, {{interaction_of(p, "contact"), interaction_of(p, "wall_contact")},
                                     {interaction_of(p, "wall_contact"), interaction_of(p, "wall_contact")}},
                  settings);
    attach_snapshots(engine, p, context);
    std::vector<std::pair<Vec3, Vec3>> planes = {{{0, 0, 0}, {0, 0, 1}}, {{0, 0, box.z}, {0, 0, -1}}, {{0, 0, 0}, {1, 0, 0}},
                                                 {{box.x, 0, 0}, {-1, 0, 0}}};
    if (!periodic) planes.insert(planes.end(), {{{0, 0, 0}, {0, 1, 0}}, {{0, box.y, 0}, {0, -1, 0}}});
    for (const auto& [point, normal] : planes) {
      Wall w = Wall::plane(point, normal);
      w.material = 1;
      engine.add_wall(w);
    }
    for (std::size_t i = 0; i < loaded.placements.size(); ++i) engine.add_particle(loaded.placements[i].centre, loaded.placements[i].radius, 0, loaded.velocities[i]);
    const long steps = std::max(1L, std::lround(p.number("duration") / settings.time_step));
    for (long s = 0; s < steps; ++s) {
      if (s % 1000 == 0) context.throw_if_cancelled();
      engine.step();
    }
    const Diagnostics d = engine.diagnostics();
    const auto& q = engine.particles();
    const double z0 = p.number("measure.z_low"), z1 = p.number("measure.z_high");
    double solid = 0.0, top = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      solid += sphere_slab_volume(q.z[i], q.radius[i], z0, z1);
      top = std::max(top, q.z[i] + q.radius[i]);
    }
    sim::TrialOutcome out;
    out.responses["packing_fraction"] = solid / (box.x * box.y * (z1 - z0));
    out.responses["coordination_number"] = q.size() ? 2.0 * static_cast<double>(d.contacts) / static_cast<double>(q.size()) : 0.0;
    out.responses["coordination_with_walls"] =
        q.size() ? (2.0 * static_cast<double>(d.contacts) + static_cast<double>(d.wall_contacts)) / static_cast<double>(q.size()) : 0.0;
    out.responses["bed_top"] = top;
    out.responses["kinetic_energy"] = d.kinetic_energy;
    out.diagnostics["particles"] = static_cast<double>(q.size());
    out.diagnostics["particles_inserted"] = static_cast<double>(loaded.placements.size());
    out.diagnostics["steps"] = static_cast<double>(steps);
    out.diagnostics["time_step"] = settings.time_step;
    out.diagnostics["max_overlap_ratio"] = d.max_overlap_ratio;
    out.diagnostics["neighbour_builds"] = static_cast<double>(d.neighbour_builds);
    const double wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.diagnostics["wall_time_s"] = wall_time;
    out.diagnostics["particle_steps_per_s"] = static_cast<double>(q.size()) * static_cast<double>(steps) / wall_time;
    const auto& t = engine.timings();
    out.notes["time_split"] = fmt::format("neighbour {:.2f} s, contacts {:.2f} s, walls {:.2f} s, integration {:.2f} s", t.neighbour_s,
                                          t.contacts_s, t.walls_s, t.integration_s);
    report_snapshots(engine, p, context, out);
    return out;
  }
};

}  // namespace

sim::EngineInfo bed_engine_info() {
  sim::EngineInfo info;
  info.kind = "dem.bed";
  info.summary = "DEM: powder poured into a box and settled; packing fraction and coordination number";
  info.scene = sim::object_field("scene", {
      output_fields(),
      sim::object_field("box", {
          sim::quantity_field("x", Dimension::Length, "mm", "box length in x").above(0.0).def(1e-3),
          sim::quantity_field("y", Dimension::Length, "mm", "box length in y").above(0.0).def(1e-3),
          sim::quantity_field("z", Dimension::Length, "mm", "box height (a lid closes it)").above(0.0).def(1.2e-3),
          sim::boolean_field("periodic_y", "periodic in y instead of walls at y = 0 and y = box.y").def(1.0),
      }, "the box: substrate at z = 0, walls at x = 0 and x = box.x"),
      powder_fields("particles", 2000.0, 1.0, "particles generated",
                    {sim::string_field("from_file", "start from a LIGGGHTS dump (id type radius x y z vx vy vz) instead")
                         .def(std::string("")),
                     sim::integer_field("from_file_timestep", "the dump's frame to start from, by its timestep; -1: the last")
                         .at_least(-1).def(-1.0)},
                    "the powder"),
      sim::object_field("insertion", {
          sim::quantity_field("z_low", Dimension::Length, "mm", "bottom of the insertion region").at_least(0.0).def(0.4e-3),
          sim::quantity_field("z_high", Dimension::Length, "mm", "top of the insertion region").above(0.0).def(1.2e-3),
          sim::quantity_field("velocity_z", Dimension::Velocity, "m/s", "initial vertical velocity").def(-0.3),
      }, "where and how particles start (without overlaps)"),
      material_fields("material", 3820.0, 1e7, 0.3, "particle material (alumina at the paper's reduced G)"),
      material_fields("wall_material", 8000.0, 193e9 / (2.0 * 1.275), 0.275, "wall material (steel 304: E = 193 GPa)"),
      interaction_fields("contact", 0.5, 0.34, 0.05, "particle-particle contact"),
      interaction_fields("wall_contact", 0.52, 0.2, 0.05, "particle-wall contact"),
      sim::real_field("time_step_fraction", "time step as a fraction of the Rayleigh time of the smallest particle")
          .above(0.0).at_most(1.0).def(0.2),
      sim::quantity_field("skin", Dimension::Length, "um", "Verlet skin of the neighbour list").above(0.0).def(2e-6),
      sim::quantity_field("duration", Dimension::Time, "ms", "simulated time").above(0.0).def(2e-3),
      sim::boolean_field("air_drag", "Schiller-Naumann drag in still air").def(0.0),
      sim::integer_field("threads", "threads for the engine").at_least(1).at_most(256).def(1.0).neutral(),
      sim::object_field("measure", {
          sim::quantity_field("z_low", Dimension::Length, "mm", "bottom of the slab where the packing fraction is measured").at_least(0.0).def(0.1e-3),
          sim::quantity_field("z_high", Dimension::Length, "mm", "top of that slab").above(0.0).def(0.3e-3),
      }, "measurement slab"),
  }, "settings of dem.bed");
  info.responses = {
      {"packing_fraction", Dimension::Dimensionless, "solid fraction in the measurement slab"},
      {"coordination_number", Dimension::Dimensionless, "particle-particle contacts per particle"},
      {"coordination_with_walls", Dimension::Dimensionless, "contacts per particle counting wall contacts"},
      {"bed_top", Dimension::Length, "height of the highest particle top"},
      {"kinetic_energy", Dimension::Energy, "kinetic energy at the end"},
  };
  info.check = [](const sim::ParameterSet& p) {
    if (p.number("insertion.z_high") > p.number("box.z")) throw sim::InvalidParameters("insertion.z_high lies above the box");
    if (p.number("insertion.z_low") >= p.number("insertion.z_high")) throw sim::InvalidParameters("insertion.z_low must be below insertion.z_high");
    if (p.number("measure.z_low") >= p.number("measure.z_high")) throw sim::InvalidParameters("measure.z_low must be below measure.z_high");
    check_powder(p, "particles");
    check_interaction(p, "contact");
    check_interaction(p, "wall_contact");
  };
  info.make = [] { return std::make_unique<BedScene>(); };
  return info;
}

}  // namespace ptdoe::dem
