#include "ptdoe/compaction_mc/engine.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ptdoe/janssen/janssen.hpp"

namespace ptdoe::compaction_mc {

using sim::Dimension;

namespace {

constexpr double kInch = 0.0254;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTonForce = 2240.0 * 4.4482216152605;  // long ton-force (2240 lbf), the thesis's "ton"

CumulativeCurve curve_from(const sim::ParameterSet& p, const std::string& prefix, const char* what) {
  CumulativeCurve curve{p.list(prefix + "_size"), p.list(prefix + "_cumulative")};
  try {
    curve.validate(what);
  } catch (const std::invalid_argument& e) {
    throw sim::InvalidParameters(e.what());
  }
  return curve;
}

void check_parameters(const sim::ParameterSet& p) {
  if (p.number("particles.d_max") < p.number("particles.d_min")) {
    throw sim::InvalidParameters(fmt::format("particles.d_max = {:.4g} um is below particles.d_min = {:.4g} um",
                                             p.number("particles.d_max") * 1e6, p.number("particles.d_min") * 1e6));
  }
  if (p.number("particles.d_max") >= 0.5 * p.number("diameter")) {
    throw sim::InvalidParameters("particles.d_max must be well below the die radius (diameter / 2)");
  }
}

}  // namespace

Scene scene_from(const sim::ParameterSet& p) {
  check_parameters(p);
  Scene scene;
  WalkSettings& s = scene.settings;
  s.diameter = p.number("diameter");
  s.height = p.number("height");
  s.wall_friction = p.number("wall_friction");
  s.model = p.text("contact_model") == "sphere" ? ContactModel::Sphere : ContactModel::Irregular;
  const std::string tensile = p.text("tensile_contacts");
  s.tensile = tensile == "reverse"    ? TensileContacts::Reverse
              : tensile == "resample" ? TensileContacts::Resample
              : (s.model == ContactModel::Sphere ? TensileContacts::Resample : TensileContacts::Reverse);
  s.mode = p.text("mode") == "faithful" ? Mode::Faithful : Mode::Stable;
  s.top_reflects = p.text("top_punch") == "reflect";
  s.d_min = p.number("particles.d_min");
  s.d_max = p.number("particles.d_max");
  const bool measured_feret = !p.list("particles.feret_size").empty() || !p.list("particles.feret_cumulative").empty();
  const bool measured_filament =
      !p.list("particles.filament_size").empty() || !p.list("particles.filament_cumulative").empty();
  scene.feret = measured_feret ? curve_from(p, "particles.feret", "particles.feret_size/feret_cumulative")
                               : uniform_size_curve(s.d_min, s.d_max);
  scene.filament = measured_filament
                       ? curve_from(p, "particles.filament", "particles.filament_size/filament_cumulative")
                       : sphere_chord_curve(scene.feret);
  s.mean_diameter = scene.feret.mean();
  s.max_steps = p.integer("max_steps");
  s.profile_slices = static_cast<int>(p.integer("profile_slices"));
  s.grid_dr = p.number("grid.dr");
  s.grid_dz = p.number("grid.dz");
  const double cells = static_cast<double>(s.grid_cells());
  if (cells > 4e6) {
    throw sim::InvalidParameters(fmt::format(
        "grid.dr = {:.4g} mm and grid.dz = {:.4g} mm give {:.3g} force-diagram cells over the die (at most 4e6); "
        "use a coarser grid", s.grid_dr * 1e3, s.grid_dz * 1e3, cells));
  }
  scene.voidage = p.number("voidage");
  s.surface_spacing = surface_spacing(s.mean_diameter, scene.voidage);
  if (s.mean_diameter >= 0.5 * s.diameter) {
    throw sim::InvalidParameters(fmt::format("particles of {:.4g} mm do not fit a die of diameter {:.4g} mm",
                                             s.mean_diameter * 1e3, s.diameter * 1e3));
  }
  scene.applied_load = p.number("applied_load");
  scene.internal_friction = p.number("internal_friction");
  scene.walks = p.integer("walks");
  scene.target_error = p.number("target_error");
  scene.max_walks = p.integer("max_walks");
  scene.threads = static_cast<int>(p.integer("threads"));
  scene.particle_pool = p.integer("particle_pool");
  return scene;
}

RunResult run_scene(const Scene& scene, std::uint64_t seed, const sim::TrialContext* context) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<SectionSampler> sampler;
  if (scene.settings.model == ContactModel::Irregular) {
    sampler = std::make_unique<SectionSampler>(scene.feret, scene.filament);
  }
  RunResult result;
  result.tally.resize(scene.settings, 16);
  std::unique_ptr<ParticlePool> pool;
  if (scene.particle_pool > 0) {
    const auto drawing = std::chrono::steady_clock::now();
    pool = std::make_unique<ParticlePool>(
        draw_particle_pool(scene.settings, sampler.get(), seed, scene.particle_pool, scene.threads));
    result.tally.rejected_sets += pool->rejected_sets;
    result.tally.singular_sets += pool->singular_sets;
    result.tally.tensile_contacts += pool->tensile_contacts;
    result.pool_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - drawing).count();
  }
  long done = 0;
  long next = scene.target_error > 0.0 ? std::min<long>(scene.walks, 4096) : scene.walks;
  // Rounds of walks; the walk index continues, so more walks only add to the same sequence.
  constexpr long kRound = 1L << 16;
  while (done < next) {
    const long count = std::min(next - done, kRound);
    result.tally.add(run_walks(scene.settings, sampler.get(), seed, done, count, scene.threads, 16, pool.get()));
    done += count;
    if (context != nullptr) context->throw_if_cancelled();
    if (done == next && scene.target_error > 0.0) {
      const Summary s = summarise(result.tally, scene.settings);
      if (!(s.bottom_fraction_error <= scene.target_error) && done < scene.max_walks) {
        // The error falls as 1/sqrt(walks): aim at the target with 20 % to spare.
        const double ratio = s.bottom_fraction_error / scene.target_error;
        const double wanted = std::isfinite(ratio) ? static_cast<double>(done) * ratio * ratio * 1.2 : 2.0 * done;
        next = std::min(scene.max_walks, std::max(done + 4096, static_cast<long>(wanted)));
      }
    }
  }
  result.summary = summarise(result.tally, scene.settings);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

class McSimulator final : public sim::Simulator {
 public:
  sim::TrialOutcome run(const sim::ParameterSet& p, const sim::TrialContext& context) override {
    const Scene scene = scene_from(p);
    const RunResult r = run_scene(scene, context.seed, &context);
    const Summary& s = r.summary;
    const WalkSettings& w = scene.settings;
    const double p0 = scene.applied_load / (kPi * 0.25 * w.diameter * w.diameter);
    sim::TrialOutcome out;
    out.responses["bottom_fraction"] = s.bottom_fraction;
    out.responses["friction_loss_fraction"] = s.friction_loss_fraction;
    out.responses["top_fraction"] = s.top_fraction;
    out.responses["wall_pressure_upper"] = p0 * wall_pressure_at(s, w, 0.25 * w.height);
    out.responses["wall_pressure_mid"] = p0 * wall_pressure_at(s, w, 0.5 * w.height);
    out.responses["wall_pressure_lower"] = p0 * wall_pressure_at(s, w, 0.75 * w.height);
    out.responses["lateral_spread_diameters"] = s.lateral_spread / w.mean_diameter;
    out.diagnostics["walks"] = static_cast<double>(r.tally.walks);
    out.diagnostics["bottom_fraction_error"] = s.bottom_fraction_error;
    out.diagnostics["friction_loss_error"] = s.friction_loss_error;
    out.diagnostics["conservation_error"] = s.conservation_error;
    out.diagnostics["subsystem_balance_error"] = s.subsystem_balance_error;
    out.diagnostics["abandoned_fraction"] = s.abandoned_fraction;
    out.diagnostics["mean_particles_per_walk"] = s.mean_steps;
    out.diagnostics["rejected_contact_sets"] = static_cast<double>(r.tally.rejected_sets);
    out.diagnostics["singular_contact_sets"] = static_cast<double>(r.tally.singular_sets);
    out.diagnostics["top_returns_per_walk"] = static_cast<double>(r.tally.top_returns) / static_cast<double>(r.tally.walks);
    out.diagnostics["tensile_particles"] = static_cast<double>(r.tally.tensile_contacts);
    out.diagnostics["surface_particles"] =
        static_cast<double>(surface_particles(w.diameter, w.surface_spacing).size());
    out.diagnostics["walks_per_second"] = static_cast<double>(r.tally.walks) / r.seconds;
    out.diagnostics["wall_seconds"] = r.seconds;
    if (w.mode == Mode::Faithful) {
      out.diagnostics["underflow_fraction"] = s.underflow_fraction;
      if (std::isfinite(s.underflow_depth)) {
        out.diagnostics["underflow_depth"] = s.underflow_depth;
        out.diagnostics["underflow_particles"] = s.underflow_steps;
      }
      out.diagnostics["smallest_force"] = r.tally.smallest_force;
    }
    // The closed-form reference at the same wall friction (where Unckel's relation has a root).
    if (w.wall_friction <= janssen::max_wall_friction(scene.internal_friction)) {
      const double beta = janssen::unckel_stress_ratio(w.wall_friction, scene.internal_friction);
      out.diagnostics["janssen_bottom_fraction"] =
          janssen::axial_pressure(1.0, w.wall_friction, beta, w.height, w.diameter);
    }
    if (s.bottom_fraction > 0.0 && s.bottom_fraction < 1.0 && w.wall_friction > 0.0) {
      // The mu * beta that a Janssen curve through the bottom fraction would need.
      out.diagnostics["effective_stress_ratio"] =
          -std::log(s.bottom_fraction) * w.diameter / (4.0 * w.wall_friction * w.height);
    }
    out.notes["contact_model"] = w.model == ContactModel::Sphere ? "sphere" : "irregular";
    out.notes["mode"] = w.mode == Mode::Stable ? "stable" : "faithful";
    out.notes["tensile_contacts"] = w.tensile == TensileContacts::Reverse ? "reverse" : "resample";
    const std::size_t n = s.profile.depth.size();
    sim::Artifact profile{"depth_profile", {n, 4}, {}, "m, 1, 1, 1", 0.0, {"depth", "transmitted", "friction_loss", "wall_pressure"}, {"m", "1", "1", "1"}};
    for (std::size_t i = 0; i < n; ++i) {
      profile.values.insert(profile.values.end(), {s.profile.depth[i], s.profile.transmitted[i],
                                                   s.profile.friction_loss[i], s.profile.wall_pressure[i]});
    }
    out.artifacts.push_back(std::move(profile));
    const auto rows = static_cast<std::size_t>(r.tally.grid_nr + 1);
    const auto cols = static_cast<std::size_t>(r.tally.grid_nz + 1);
    const double per_walk = 1.0 / r.tally.injected;
    auto diagram = [&](const char* name, const std::vector<double>& values) {
      sim::Artifact a{name, {rows, cols}, values, "1", 0.0, {}, {}};
      for (double& v : a.values) v *= per_walk;
      out.artifacts.push_back(std::move(a));
    };
    diagram("force_diagram_vertical_r", r.tally.vertical_r);
    diagram("force_diagram_vertical_z", r.tally.vertical_z);
    diagram("force_diagram_horizontal_r", r.tally.horizontal_r);
    diagram("force_diagram_horizontal_z", r.tally.horizontal_z);
    return out;
  }
};


}  // namespace

sim::EngineInfo engine_info() {
  sim::EngineInfo info;
  info.kind = "compaction.mc";
  info.summary =
      "Monte Carlo force transmission in a cylindrical die (de Silva): force quanta walk particle to "
      "particle through frictionless contact equilibria to the punch, the wall or the top";
  using sim::choice_field;
  using sim::integer_field;
  using sim::list_field;
  using sim::object_field;
  using sim::quantity_field;
  using sim::real_field;
  info.scene = object_field("scene", {
      quantity_field("diameter", Dimension::Length, "mm", "die diameter D").above(0.0).at_most(10.0).def(1.0 * kInch),
      quantity_field("height", Dimension::Length, "mm", "powder height H").above(0.0).at_most(100.0).def(0.4 * kInch),
      quantity_field("applied_load", Dimension::Force, "kN",
                     "load on the top punch (default 2 tons, the thesis's lightest pressing)")
          .above(0.0).def(2.0 * kTonForce),
      real_field("wall_friction", "Coulomb friction coefficient at the die wall").at_least(0.0).at_most(2.0).def(0.15),
      real_field("internal_friction",
                 "internal friction mu_i, used only for the Janssen/Unckel reference in the diagnostics")
          .above(0.0).at_most(10.0).def(0.25),
      real_field("voidage", "voidage of the compact; spaces the surface particles 2r / (1 - voidage) apart "
                            "(thesis Table 5.1: 0.53 at 2 tons, 0.4 inch)")
          .at_least(0.0).below(1.0).def(0.53),
      object_field("particles", {
          quantity_field("d_min", Dimension::Length, "um", "smallest particle diameter (uniform by number)")
              .above(0.0).def(200e-6),
          quantity_field("d_max", Dimension::Length, "um", "largest particle diameter").above(0.0).def(300e-6),
          list_field("feret_size", quantity_field("size", Dimension::Length, "um", "Feret diameter").at_least(0.0),
                     "measured Feret-diameter curve: sizes (default: the sphere diameters)"),
          list_field("feret_cumulative", real_field("fraction", "cumulative undersize").at_least(0.0).at_most(1.0),
                     "measured Feret-diameter curve: cumulative number fraction below each size"),
          list_field("filament_size", quantity_field("size", Dimension::Length, "um", "filament length").at_least(0.0),
                     "measured random-filament curve: lengths (default: chords of the spheres)"),
          list_field("filament_cumulative", real_field("fraction", "cumulative undersize").at_least(0.0).at_most(1.0),
                     "measured random-filament curve: cumulative number fraction below each length"),
      }, "particle statistics"),
      choice_field("contact_model", {"irregular", "sphere"},
                   "irregular: six contacts from the Feret and filament statistics; sphere: three contacts "
                   "with radial normals (polar CDF 1 - cos theta)")
          .def(std::string("irregular")),
      choice_field("tensile_contacts", {"auto", "reverse", "resample"},
                   "a frictionless contact cannot pull: reverse turns the contact round as the thesis does, "
                   "resample draws the particle's contacts again; auto = resample for spheres, reverse otherwise")
          .def(std::string("auto")),
      choice_field("mode", {"stable", "faithful"},
                   "stable: the followed contact is drawn in proportion to its force and every quantum keeps "
                   "its weight; faithful: the thesis's scheme (always the last contact, the force carried in "
                   "plain doubles from 1e50), which underflows")
          .def(std::string("stable")),
      choice_field("top_punch", {"reflect", "absorb"},
                   "a quantum coming back up to the loaded punch: reflect sends it down again (the press "
                   "holds its load, so all of it ends at the bottom or the wall); absorb ends the walk "
                   "there, as the thesis's walks did")
          .def(std::string("reflect")),
      integer_field("walks", "random walks (with target_error: the first round)").at_least(1).at_most(1e10).def(100000.0),
      real_field("target_error", "stop when the standard error of bottom_fraction is at most this (0: run `walks`)")
          .at_least(0.0).at_most(1.0).def(0.0),
      integer_field("max_walks", "upper limit on walks when aiming at target_error").at_least(1).at_most(1e10).def(1e7),
      integer_field("particle_pool",
                    "particle responses drawn in advance, from which the walks pick (each particle's response "
                    "is independent of the walk, so this only replaces the model's distribution by a "
                    "million-sample copy of it, about twelve times faster per particle); 0 draws contacts at every particle")
          .at_least(0).at_most(1e8).def(1048576.0),
      integer_field("max_steps", "particles a walk may pass before it is abandoned (counted)").at_least(1).at_most(1e9).def(1e6),
      integer_field("profile_slices", "depth slices of the profiles").at_least(1).at_most(100000).def(40.0),
      object_field("grid", {
          quantity_field("dr", Dimension::Length, "in", "radial spacing of the force diagram").above(0.0).def(0.02 * kInch),
          quantity_field("dz", Dimension::Length, "in", "axial spacing of the force diagram").above(0.0).def(0.1 * kInch),
      }, "force-diagram grid (the thesis: 0.02 x 0.1 inch)"),
      integer_field("threads", "threads for the walks").at_least(1).at_most(256).def(1.0).neutral(),
  }, "settings of compaction.mc");
  info.responses = {
      {"bottom_fraction", Dimension::Dimensionless, "fraction of the applied load reaching the bottom punch", 0.0, 1.0},
      {"friction_loss_fraction", Dimension::Dimensionless, "fraction of the applied load taken by wall friction", 0.0, 1.0},
      {"top_fraction", Dimension::Dimensionless, "fraction of the load that ends at the top punch (0 unless top_punch: absorb)", 0.0, 1.0},
      {"wall_pressure_upper", Dimension::Pressure, "side-wall pressure at a quarter of the height"},
      {"wall_pressure_mid", Dimension::Pressure, "side-wall pressure at half the height"},
      {"wall_pressure_lower", Dimension::Pressure, "side-wall pressure at three quarters of the height"},
      {"lateral_spread_diameters", Dimension::Dimensionless,
       "rms horizontal travel of the load reaching the bottom, in mean particle diameters"},
  };
  info.check = check_parameters;
  info.make = [] { return std::make_unique<McSimulator>(); };
  // A walk crosses the compact's height particle by particle at least: walks x layers.
  info.cost = [](const sim::ParameterSet& p) {
    return p.number("walks") * p.number("height") / (0.5 * (p.number("particles.d_min") + p.number("particles.d_max")));
  };
  return info;
}

}  // namespace ptdoe::compaction_mc
