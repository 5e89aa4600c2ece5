#include "ptdoe/dem/scene_parts.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "ptdoe/dem/contact.hpp"
#include "ptdoe/dem/size_distribution.hpp"
#include "ptdoe/sim/simulator.hpp"

namespace ptdoe::dem {

using sim::Dimension;

Material material_of(const sim::ParameterSet& p, const std::string& prefix) {
  const double poisson = p.number(prefix + ".poisson_ratio");
  return {p.number(prefix + ".density"), 2.0 * p.number(prefix + ".shear_modulus") * (1.0 + poisson), poisson};
}

namespace {

// A slot's models as the registry lists them (contact_models.inc).
struct Model {
  int id;
  const char* name;
  const char* doc;
  const char* parameter;
};
#define PTDOE_COHESION_MODEL(id, name, doc, parameter) {static_cast<int>(Cohesion::id), name, doc, parameter},
#define PTDOE_ROLLING_MODEL(id, name, doc, parameter)
const Model kCohesionModels[] = {
#include "ptdoe/dem/contact_models.inc"
};
#undef PTDOE_COHESION_MODEL
#undef PTDOE_ROLLING_MODEL
#define PTDOE_COHESION_MODEL(id, name, doc, parameter)
#define PTDOE_ROLLING_MODEL(id, name, doc, parameter) {static_cast<int>(Rolling::id), name, doc, parameter},
const Model kRollingModels[] = {
#include "ptdoe/dem/contact_models.inc"
};
#undef PTDOE_COHESION_MODEL
#undef PTDOE_ROLLING_MODEL
// The load JKR's Coulomb and rolling limits see (JkrLoad), chosen like a model; none takes a
// parameter.
const Model kJkrLoads[] = {
    {static_cast<int>(JkrLoad::effective), "effective",
     "|F + 2 F_po|, Thornton and Yin's: an adhesion-held contact resists sliding, 2 F_po at zero applied load", ""},
    {static_cast<int>(JkrLoad::repulsive), "repulsive",
     "max(F, 0): none at zero applied load, so a powder held by adhesion creeps and does not settle", ""},
    {static_cast<int>(JkrLoad::hertzian), "hertzian",
     "the JKR force's repulsive term 4 E* a^3 / (3 R*), 4 F_po at zero applied load, EDEM's reading", ""},
};
// The radius of JKR's stiffnesses and dampings (JkrStiffness), chosen the same way.
const Model kJkrStiffnesses[] = {
    {static_cast<int>(JkrStiffness::contact_radius), "contact_radius",
     "the JKR contact radius a: the adhesive contact's own stiffness, held in tension down to the tear-off", ""},
    {static_cast<int>(JkrStiffness::overlap), "overlap",
     "Hertz-Mindlin's from the overlap, 8 G* sqrt(R* delta) tangentially: 1/sqrt(3) of the other at zero applied load, none "
     "where the contact is stretched beyond touching (EDEM's Hertz-Mindlin with JKR)", ""},
};

template <std::size_t N>
const Model& model_named(const Model (&models)[N], const std::string& name) {
  for (const Model& m : models) {
    if (name == m.name) return m;
  }
  throw std::invalid_argument("no contact model '" + name + "'");  // the schema's choice lets none through
}

template <std::size_t N>
std::vector<std::string> names_of(const Model (&models)[N]) {
  std::vector<std::string> out;
  for (const Model& m : models) out.emplace_back(m.name);
  return out;
}

// The models that take `parameter` (the keys only_with ties to them).
template <std::size_t N>
std::vector<std::string> models_taking(const Model (&models)[N], const std::string& parameter) {
  std::vector<std::string> out;
  for (const Model& m : models) {
    if (parameter == m.parameter) out.emplace_back(m.name);
  }
  return out;
}

template <std::size_t N>
std::string documentation(const std::string& what, const Model (&models)[N]) {
  std::string text = what + ":";
  for (std::size_t k = 0; k < N; ++k) text += fmt::format("{} {} ({})", k == 0 ? "" : ";", models[k].name, models[k].doc);
  return text;
}

}  // namespace

Interaction interaction_of(const sim::ParameterSet& p, const std::string& prefix) {
  Interaction i;
  i.restitution = p.number(prefix + ".restitution");
  i.friction = p.number(prefix + ".friction");
  const Model& cohesion = model_named(kCohesionModels, p.text(prefix + ".cohesion"));
  const Model& rolling = model_named(kRollingModels, p.text(prefix + ".rolling"));
  i.cohesion = static_cast<Cohesion>(cohesion.id);
  i.rolling = static_cast<Rolling>(rolling.id);
  i.jkr_load = static_cast<JkrLoad>(model_named(kJkrLoads, p.text(prefix + ".jkr_load")).id);
  i.jkr_stiffness = static_cast<JkrStiffness>(model_named(kJkrStiffnesses, p.text(prefix + ".jkr_stiffness")).id);
  // Only the chosen models' parameters reach the engine, the others none (not Interaction's
  // defaults: rolling: none with its 0.05 was refused as a rolling friction without a model).
  i.work_of_adhesion = std::string(cohesion.parameter) == "work_of_adhesion" ? p.number(prefix + ".work_of_adhesion") : 0.0;
  i.cohesion_energy_density =
      std::string(cohesion.parameter) == "cohesion_energy_density" ? p.number(prefix + ".cohesion_energy_density") : 0.0;
  i.rolling_friction = std::string(rolling.parameter) == "rolling_friction" ? p.number(prefix + ".rolling_friction") : 0.0;
  return i;
}

sim::Field coarse_grain_field() {
  return sim::real_field("coarse_grain",
                         "coarse graining k: grains k times the powder's diameters, the work of adhesion k times (the powder's "
                         "cohesive strength kept), the skin k times; for a test of the laboratory's size with a small test's particles")
      .at_least(1.0)
      .at_most(1000.0)
      .def(1.0)
      .added_later();
}

sim::ParameterSet coarse_grained(const sim::ParameterSet& p, const std::string& powder, const std::vector<std::string>& contacts) {
  const double k = p.number("coarse_grain");
  if (k == 1.0) return p;
  sim::ParameterSet out = p;
  for (const char* size : {".d10", ".d50", ".d90", ".d_min", ".d_max"}) out.set_number(powder + size, k * p.number(powder + size));
  out.set_number("skin", k * p.number("skin"));
  for (const auto& contact : contacts) {
    // By the model's parameter, so that a cohesion model added to the registry is scaled or refused.
    const Model& cohesion = model_named(kCohesionModels, p.text(contact + ".cohesion"));
    const std::string parameter = cohesion.parameter;
    if (parameter == "work_of_adhesion") {
      out.set_number(contact + ".work_of_adhesion", k * p.number(contact + ".work_of_adhesion"));
    } else if (!parameter.empty()) {
      throw sim::InvalidParameters(fmt::format("coarse_grain {} with {}.cohesion {}: no rule scales its {} for coarse grains; use jkr or dmt, "
                                               "or coarse_grain: 1", k, contact, cohesion.name, parameter));
    }
  }
  return out;
}

void check_interaction(const sim::ParameterSet& p, const std::string& prefix) {
  // A chosen cohesion model needs its parameter (a rolling coefficient of 0 is merely no resistance).
  const Model& cohesion = model_named(kCohesionModels, p.text(prefix + ".cohesion"));
  const std::string parameter = cohesion.parameter;
  if (!parameter.empty() && !(p.number(prefix + "." + parameter) > 0.0)) {
    throw sim::InvalidParameters(fmt::format("{0}.cohesion is {1} but {0}.{2} is 0: give it, or cohesion: none", prefix, cohesion.name, parameter));
  }
}

sim::Field material_fields(const std::string& name, double density, double shear, double poisson, const std::string& doc) {
  return sim::object_field(name, {
      sim::quantity_field("density", Dimension::Density, "kg/m3", "solid density").above(0.0).def(density),
      sim::quantity_field("shear_modulus", Dimension::Pressure, "Pa", "shear modulus G (E = 2 G (1 + nu))").above(0.0).def(shear),
      sim::real_field("poisson_ratio", "Poisson's ratio").above(-1.0).below(0.5).def(poisson),
  }, doc);
}

sim::Field interaction_fields(const std::string& name, double restitution, double friction, double rolling, const std::string& doc,
                              double work_of_adhesion) {
  return sim::object_field(name, {
      sim::real_field("restitution", "coefficient of restitution").above(0.0).at_most(1.0).def(restitution),
      sim::real_field("friction", "Coulomb friction coefficient").at_least(0.0).at_most(10.0).def(friction),
      sim::choice_field("cohesion", names_of(kCohesionModels), documentation("cohesion model", kCohesionModels))
          .def(std::string(work_of_adhesion > 0.0 ? "jkr" : "none")),
      sim::choice_field("jkr_load", names_of(kJkrLoads), documentation("the load JKR's Coulomb and rolling limits see", kJkrLoads))
          .def(std::string("effective"))
          .only_with("cohesion", {"jkr"}),
      sim::choice_field("jkr_stiffness", names_of(kJkrStiffnesses),
                        documentation("the radius that gives JKR's normal and tangential stiffness and so their damping", kJkrStiffnesses))
          .def(std::string("contact_radius"))
          .only_with("cohesion", {"jkr"})
          .added_later(),
      sim::choice_field("rolling", names_of(kRollingModels),
                        documentation("rolling resistance model (cdt and edem capped so that they cannot reverse a rotation within a step)", kRollingModels))
          .def(std::string("cdt")),
      sim::real_field("rolling_friction", "rolling friction coefficient mu_r").at_least(0.0).at_most(1.0).def(rolling)
          .only_with("rolling", models_taking(kRollingModels, "rolling_friction")),
      sim::quantity_field("work_of_adhesion", Dimension::SurfaceEnergy, "J/m2", "work of adhesion Gamma (JKR, DMT)")
          .at_least(0.0).at_most(100.0).def(work_of_adhesion).only_with("cohesion", models_taking(kCohesionModels, "work_of_adhesion")),
      sim::quantity_field("cohesion_energy_density", Dimension::Pressure, "J/m3",
                          "simplified JKR's k: an attraction k A while the surfaces overlap, A the area where they cut; friction and "
                          "rolling limits on the Hertz force alone, as in LIGGGHTS")
          .at_least(0.0).at_most(1e9).def(0.0).only_with("cohesion", models_taking(kCohesionModels, "cohesion_energy_density")),
  }, doc);
}

std::vector<sim::Field> powder_size_fields() {
  return {
      sim::quantity_field("d10", Dimension::Length, "um", "10% quantile of the diameter").above(0.0).def(8.2e-6),
      sim::quantity_field("d50", Dimension::Length, "um", "median diameter").above(0.0).def(21e-6),
      sim::quantity_field("d90", Dimension::Length, "um", "90% quantile of the diameter").above(0.0).def(47.5e-6),
      sim::choice_field("fit", {"two_quantile", "least_squares"},
                        "lognormal fit: the paper's from D10 and D50, or least squares to all three").def(std::string("two_quantile")),
      sim::quantity_field("d_min", Dimension::Length, "um", "smallest diameter kept").above(0.0).def(5e-6),
      sim::quantity_field("d_max", Dimension::Length, "um", "largest diameter kept").above(0.0).def(75e-6),
  };
}

sim::Field powder_fields(const std::string& name, double count, double min_count, const std::string& count_doc, std::vector<sim::Field> extra,
                         const std::string& doc) {
  std::vector<sim::Field> fields = {sim::integer_field("count", count_doc).at_least(min_count).at_most(1e7).def(count)};
  for (auto& f : powder_size_fields()) fields.push_back(std::move(f));
  for (auto& f : extra) fields.push_back(std::move(f));
  return sim::object_field(name, std::move(fields), doc);
}

namespace {

TruncatedSampler sampler_of(const sim::ParameterSet& p, const std::string& prefix) {
  const double d10 = p.number(prefix + ".d10"), d50 = p.number(prefix + ".d50"), d90 = p.number(prefix + ".d90");
  const Lognormal law = p.text(prefix + ".fit") == "least_squares" ? fit_three_quantiles(d10, d50, d90) : fit_two_quantiles(d10, d50);
  return TruncatedSampler(law, p.number(prefix + ".d_min"), p.number(prefix + ".d_max"));
}

}  // namespace

std::vector<double> sample_radii(const sim::ParameterSet& p, const std::string& prefix, std::mt19937_64& random) {
  const TruncatedSampler sample = sampler_of(p, prefix);
  std::vector<double> radii;
  for (long i = 0; i < p.integer(prefix + ".count"); ++i) radii.push_back(0.5 * sample(random));
  return radii;
}

std::vector<double> sample_radii_for_volume(const sim::ParameterSet& p, const std::string& prefix, double volume, std::mt19937_64& random) {
  const TruncatedSampler sample = sampler_of(p, prefix);
  std::vector<double> radii;
  for (double solid = 0.0; solid < volume;) {
    radii.push_back(0.5 * sample(random));
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(radii.back(), 3);
  }
  return radii;
}

double scene_time_step(double fraction, double r_min, const Material& particle, const Material& wall, const Interaction& pp,
                       const Interaction& pw) {
  return std::min({fraction * rayleigh_time(r_min, particle), cohesive_time_step(r_min, particle, particle, pp),
                   cohesive_time_step(r_min, particle, wall, pw)});
}

std::vector<Wall> ring_of_plates(double radius, double thickness, int sides, double phase, const Vec3& e1, const Vec3& e2, double from,
                                 double to) {
  const double chord = 2.0 * (radius + thickness) * std::tan(std::numbers::pi / sides) * 1.02;
  std::vector<Wall> plates;
  for (int k = 0; k < sides; ++k) {
    const double a = 2.0 * std::numbers::pi * (k + phase) / sides;
    const Vec3 normal = e1 * std::cos(a) + e2 * std::sin(a);
    const Vec3 tangent = e1 * -std::sin(a) + e2 * std::cos(a);  // tangent x normal = e2 x e1
    // In the plate's (u = tangent, v = normal) plane: a rectangle from the circle outwards.
    Wall plate = Wall::prism(normal * radius, tangent, normal,
                             {{-chord / 2, 0.0}, {chord / 2, 0.0}, {chord / 2, thickness}, {-chord / 2, thickness}}, from, to);
    plate.material = 1;
    plates.push_back(std::move(plate));
  }
  return plates;
}

double speed_quantile(const Particles& particles, double fraction) {
  std::vector<double> speed;
  speed.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) speed.push_back(particles.velocity(i).norm());
  if (speed.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(speed.size() - 1));
  std::nth_element(speed.begin(), speed.begin() + static_cast<long>(k), speed.end());
  return speed[k];
}

long settle(Engine& engine, double min_time, double max_time, double rest_speed, const sim::TrialContext& context, const std::string& what) {
  const double dt = engine.settings().time_step;
  const long check = std::max(1L, std::lround(0.5e-3 / dt));
  const long min_steps = std::lround(min_time / dt), max_steps = std::lround(max_time / dt);
  for (long s = 0; s < max_steps; ++s) {
    if (s % check == 0) {
      context.throw_if_cancelled();
      if (s >= min_steps && speed_quantile(engine.particles(), 0.99) < rest_speed) return s;
    }
    engine.step();
  }
  throw SimulationError(fmt::format("{} had not settled after {:.3g} ms (99 % of the particles slower than {:.3g} mm/s)", what, max_time * 1e3,
                                    speed_quantile(engine.particles(), 0.99) * 1e3));
}

void check_powder(const sim::ParameterSet& p, const std::string& prefix) {
  if (p.number(prefix + ".d_min") >= p.number(prefix + ".d_max")) {
    throw sim::InvalidParameters(prefix + ".d_min must be below " + prefix + ".d_max");
  }
  if (!(p.number(prefix + ".d10") < p.number(prefix + ".d50") && p.number(prefix + ".d50") < p.number(prefix + ".d90"))) {
    throw sim::InvalidParameters("the quantiles must grow: d10 < d50 < d90");
  }
}

void check_rest_speed_in_air(const sim::ParameterSet& p, const std::string& powder, const std::string& material, const std::string& rest_key) {
  if (!p.flag("air_drag")) return;
  const EngineSettings air;  // (the engine's air and gravity)
  const double d_min = p.number(powder + ".d_min");
  const double falling = terminal_speed(d_min, p.number(material + ".density"), std::abs(air.gravity.z), air.air_density, air.air_viscosity);
  const double rest_speed = p.number(rest_key);
  if (rest_speed >= falling) {
    throw sim::InvalidParameters(fmt::format(
        "with air_drag, {} ({:.3g} mm/s) must lie below the terminal speed in air of the smallest grains ({:.3g} mm/s "
        "at {}.d_min = {:.3g} um): a grain still falling would count as at rest; set {} to {:.2g} mm/s or less",
        rest_key, rest_speed * 1e3, falling * 1e3, powder, d_min * 1e6, rest_key, 0.5 * falling * 1e3));
  }
}

sim::Field output_fields() {
  return sim::object_field("output", {
      sim::object_field("snapshots", {
          sim::quantity_field("every", sim::Dimension::Time, "ms",
                              "simulated time between snapshots of every particle (position, radius, velocity, spin, force) for "
                              "ParaView; 0: none")
              .at_least(0.0).def(0.0),
          sim::string_field("folder", "folder for the snapshot files, under the run's directory (doe sim: the current one)")
              .def(std::string("snapshots")),
          sim::integer_field("most", "most snapshots a trial writes").at_least(1).at_most(100000).def(1000.0),
      }, "snapshots of the particles (HDF5 files and an XDMF index, NAME.xmf, that ParaView opens)"),
  }, "files a trial writes besides its results");
}

namespace {
std::filesystem::path snapshot_folder(const sim::ParameterSet& p, const sim::TrialContext& context) {
  const std::filesystem::path folder = p.text("output.snapshots.folder");
  return folder.is_absolute() || context.output_dir.empty() ? folder : context.output_dir / folder;
}
std::string snapshot_name(const sim::TrialContext& context) { return fmt::format("trial_{:04d}", context.trial); }
}  // namespace

void attach_snapshots(Engine& engine, const sim::ParameterSet& p, const sim::TrialContext& context) {
  const double every = p.number("output.snapshots.every");
  if (!(every > 0.0)) return;
  engine.set_snapshots(std::make_shared<SnapshotSeries>(snapshot_folder(p, context), snapshot_name(context)), every,
                       static_cast<int>(p.integer("output.snapshots.most")));
}

void report_snapshots(const Engine& engine, const sim::ParameterSet& p, const sim::TrialContext& context, sim::TrialOutcome& out) {
  if (!(p.number("output.snapshots.every") > 0.0)) return;
  out.diagnostics["snapshots"] = engine.snapshots_written();
  out.notes["snapshots"] = (snapshot_folder(p, context) / (snapshot_name(context) + ".xmf")).string();
  if (engine.snapshots_written() >= p.integer("output.snapshots.most")) {
    out.notes["snapshots_most"] = "output.snapshots.most reached: the later part of the run has no snapshots";
  }
}

}  // namespace ptdoe::dem
